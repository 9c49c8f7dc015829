use thiserror::Error;

#[derive(Debug, Error)]
pub enum CalibrateError {
    #[error(transparent)]
    Table(#[from] babble_schemas::SchemaError),
    #[error("{file}: {message}")]
    Recording { file: String, message: String },
    #[error("{0}")]
    Setting(String),
    #[error("CMA-ES: {0}")]
    Search(#[from] babble_cmaes::CmaesError),
}
