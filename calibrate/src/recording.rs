//! A recording as the calibration reads it: one row per command, the pressures the
//! arm measured after it and the marker it saw.

use std::path::Path;

use babble_arm::sim::N_MUSCLES;
use babble_schemas::ingest::{SAMPLES, samples};

use crate::CalibrateError;
use crate::error::RecordingFault;

#[derive(Debug, Clone)]
pub struct Recording {
    /// Where it was read from (or what made it), for messages and the preset file.
    pub name: String,
    /// SHA-256 of the file it was read from.
    pub sha256: String,
    /// Command times (s).
    pub t: Vec<f64>,
    /// Commanded pressures q* (MPa), one row of [`N_MUSCLES`] per sample.
    pub command: Vec<[f64; N_MUSCLES]>,
    /// Measured pressures q (MPa).
    pub q: Vec<[f64; N_MUSCLES]>,
    /// Marker positions (m).
    pub x: Vec<[f64; 3]>,
}

impl Recording {
    /// An `ingest/samples` table (`babble ingest`'s output), in time order.
    pub fn from_samples(path: &Path) -> Result<Self, CalibrateError> {
        let (table, _) = babble_schemas::read_table(path, &SAMPLES)?;
        Self::from_table(&table, &path.display().to_string(), babble_schemas::file_hash(path)?)
    }

    /// An `ingest/samples` table already read (a stage's input), named `file`, whose
    /// file has the SHA-256 `sha256`.
    pub fn from_table(table: &babble_schemas::Table, file: &str, sha256: String) -> Result<Self, CalibrateError> {
        let bad = |message: String| CalibrateError::Recording { file: file.to_string(), message };
        let posture = |rows: babble_schemas::Rows<'_>, column: &str| {
            if rows.width() != N_MUSCLES {
                return Err(bad(format!(
                    "column `{column}` has {} muscles, and the simulator family calibrate fits (the simulated PAM arm) \
                     has {N_MUSCLES}: this simulator family does not describe this arm, so no twin can be fitted to \
                     it (if it is the PAM arm recorded with other names, ingest with --muscles in its order)",
                    rows.width()
                )));
            }
            Ok(rows.iter().map(|r| std::array::from_fn(|i| r[i])).collect::<Vec<[f64; N_MUSCLES]>>())
        };
        let rec = Recording {
            name: file.to_string(),
            sha256,
            t: table.get(samples::T)?.to_vec(),
            command: posture(table.get(samples::Q_COMMAND)?, "q_command")?,
            q: posture(table.get(samples::Q)?, "q")?,
            x: table.points(samples::X, samples::Y, samples::Z)?,
        };
        rec.check().map_err(|e| bad(e.to_string()))?;
        Ok(rec)
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The first `n` samples (for measuring how much recording a fit needs).
    pub fn truncated(&self, n: usize) -> Recording {
        let n = n.min(self.len());
        Recording {
            name: format!("{} (first {n})", self.name),
            sha256: self.sha256.clone(),
            t: self.t[..n].to_vec(),
            command: self.command[..n].to_vec(),
            q: self.q[..n].to_vec(),
            x: self.x[..n].to_vec(),
        }
    }

    /// Finite values, pressures in range, times increasing: what the fit assumes.
    pub fn check(&self) -> Result<(), RecordingFault> {
        let n = self.len();
        if self.command.len() != n || self.q.len() != n || self.x.len() != n {
            return Err(RecordingFault::Ragged);
        }
        for i in 0..n {
            let pressures = self.command[i].iter().chain(&self.q[i]);
            if let Some(&p) = pressures.clone().find(|p| !p.is_finite()) {
                return Err(RecordingFault::PressureNotFinite { sample: i, pressure: p });
            }
            if let Some(&p) = pressures.clone().find(|p| !(-0.01..=0.45).contains(*p)) {
                return Err(RecordingFault::PressureOutOfRange { sample: i, pressure: p });
            }
            if let Some(&v) = self.x[i].iter().find(|v| !v.is_finite()) {
                return Err(RecordingFault::MarkerNotFinite { sample: i, value: v });
            }
            if !self.t[i].is_finite() || (i > 0 && self.t[i] < self.t[i - 1]) {
                return Err(RecordingFault::TimeNotIncreasing { sample: i, t: self.t[i] });
            }
        }
        Ok(())
    }
}
