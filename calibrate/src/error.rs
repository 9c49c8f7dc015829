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

/// A recording the fit cannot use, by what is wrong in it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RecordingFault {
    #[error("columns of different lengths")]
    Ragged,
    #[error("sample {sample}: pressure {pressure} is not finite")]
    PressureNotFinite { sample: usize, pressure: f64 },
    #[error("sample {sample}: pressure {pressure} MPa is outside the 0–0.4 MPa actuation range")]
    PressureOutOfRange { sample: usize, pressure: f64 },
    #[error("sample {sample}: marker coordinate {value} is not finite")]
    MarkerNotFinite { sample: usize, value: f64 },
    #[error("sample {sample}: time {t} is not after the previous sample's")]
    TimeNotIncreasing { sample: usize, t: f64 },
}

/// A twin table that does not define the simulated arm; `origin` names the table.
#[derive(Debug, Error)]
pub enum TwinError {
    #[error("{origin}: {source}")]
    Table { origin: String, source: babble_schemas::SchemaError },
    #[error("{origin}: row {row}: unknown parameter `{key}`; the simulated arm's: {}", .known.join(", "))]
    Unknown { origin: String, row: usize, key: String, known: Vec<String> },
    #[error("{origin}: row {row}: parameter `{key}` is given twice")]
    Twice { origin: String, row: usize, key: String },
    #[error("{origin}: parameter `{key}` is missing; a twin table gives every parameter")]
    Missing { origin: String, key: String },
    #[error("{origin}: {source}")]
    Shape { origin: String, source: serde_json::Error },
    #[error("{origin}: {source}")]
    Param { origin: String, source: babble_arm::ParamError },
}
