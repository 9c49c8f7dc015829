pub mod arm;
pub mod cmaes;
pub mod gmm;
pub mod ingest;
pub mod inspect;
pub mod log;
pub mod run;
pub mod sim_arm;
