//! The end-to-end tests, one module per file beside this one, in one test binary: one
//! link of the tree instead of one per file, and `common` compiled once (issue 42).
//! `tests/ros.rs`, which needs a ROS master, is its own binary, run by tests/run beside
//! the fuzz build. Run one file's tests: `cargo test --release --test e2e goal_babbling::`.

mod common;

mod active;
mod any_arm;
mod arm_continuity;
mod calibration;
mod cli_arm;
mod cma_babbling;
mod dataset;
mod docs_fresh;
mod faults;
mod fidelity;
mod figures;
mod fuzz_corpus;
mod gmm;
mod goal_babbling;
mod hostile_files;
mod ingest;
mod mujoco;
mod pipeline_runner;
mod python_reads_logs;
mod python_reads_tables;
mod replay_resume;
mod run_dir_owner;
mod sim_arm_calibration;
mod stage_graph;
mod stiffness;
mod study;
mod views;
