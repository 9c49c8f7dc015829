//! A recording as the calibration reads it: one row per command, the pressures the
//! arm measured after it and the marker it saw.

use std::path::Path;

use babble_arm::sim::N_MUSCLES;
use babble_schemas::ingest::{SAMPLES, samples};

use crate::error::RecordingFault;
use crate::{CalibrateError, MuscleMap};

#[derive(Debug, Clone)]
pub struct Recording {
    /// Where it was read from (or what made it), for messages and the preset file.
    pub name: String,
    /// SHA-256 of the file it was read from.
    pub sha256: String,
    /// Command times (s).
    pub t: Vec<f64>,
    /// Commanded pressures q* (MPa), one row of [`N_MUSCLES`] per sample: the
    /// recorded arm's commands through [`Self::map`].
    pub command: Vec<[f64; N_MUSCLES]>,
    /// Measured pressures q (MPa).
    pub q: Vec<[f64; N_MUSCLES]>,
    /// Marker positions (m).
    pub x: Vec<[f64; 3]>,
    /// How the recorded arm's muscles became the family's.
    pub map: MuscleMap,
    /// A key of each sample's whole recorded command (every muscle, before the map):
    /// equal keys are the same posture, revisited (the repeatability protocol's).
    pub posture: Vec<u64>,
}

impl Recording {
    /// An `ingest/samples` table (`babble ingest`'s output), in time order.
    pub fn from_samples(path: &Path) -> Result<Self, CalibrateError> {
        Self::from_samples_mapped(path, None)
    }

    /// As [`Self::from_samples`], through the map `muscles` (see [`Self::from_table_mapped`]).
    pub fn from_samples_mapped(path: &Path, muscles: Option<&[usize]>) -> Result<Self, CalibrateError> {
        let (table, _) = babble_schemas::read_table(path, &SAMPLES)?;
        Self::from_table_mapped(&table, &path.display().to_string(), babble_schemas::file_hash(path)?, muscles)
    }

    /// An `ingest/samples` table already read (a stage's input), named `file`, whose
    /// file has the SHA-256 `sha256`, mapped onto the family by position.
    pub fn from_table(table: &babble_schemas::Table, file: &str, sha256: String) -> Result<Self, CalibrateError> {
        Self::from_table_mapped(table, file, sha256, None)
    }

    /// As [`Self::from_table`], the family's muscles taking the recorded muscles
    /// `muscles` (0-based indices, one per family muscle) when given.
    pub fn from_table_mapped(
        table: &babble_schemas::Table,
        file: &str,
        sha256: String,
        muscles: Option<&[usize]>,
    ) -> Result<Self, CalibrateError> {
        let bad = |message: String| CalibrateError::Recording { file: file.to_string(), message };
        let commands = table.get(samples::Q_COMMAND)?;
        let width = commands.width();
        let map = match muscles {
            Some(from) => MuscleMap::given(from, width, table.commands()),
            None => MuscleMap::by_position(width, table.commands()),
        }
        .map_err(|e| bad(e.to_string()))?;
        let mapped = |rows: babble_schemas::Rows<'_>| rows.iter().map(|r| map.map(r)).collect::<Vec<_>>();
        let rec = Recording {
            name: file.to_string(),
            sha256,
            t: table.get(samples::T)?.to_vec(),
            command: mapped(commands),
            q: mapped(table.get(samples::Q)?),
            x: table.points(samples::X, samples::Y, samples::Z)?,
            posture: commands.iter().map(posture_key).collect(),
            map: map.clone(),
        };
        rec.check().map_err(|e| bad(e.to_string()))?;
        Ok(rec)
    }

    /// A recording of the PAM arm held in memory (commands and measured pressures in
    /// MPa, 24 muscles): the identity map.
    pub fn of_pam_arm(
        name: &str,
        t: Vec<f64>,
        command: Vec<[f64; N_MUSCLES]>,
        q: Vec<[f64; N_MUSCLES]>,
        x: Vec<[f64; 3]>,
    ) -> Self {
        let map = MuscleMap::by_position(N_MUSCLES, &babble_schemas::Commands::pam()).expect("24 muscles");
        let posture = command.iter().map(|c| posture_key(c)).collect();
        Recording { name: name.into(), sha256: String::new(), t, command, q, x, map, posture }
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
            map: self.map.clone(),
            posture: self.posture[..n.min(self.posture.len())].to_vec(),
        }
    }

    /// The arm's repeatability D (m) measured on the recording's revisited postures:
    /// over every sample of a posture commanded 3 or more times (the repeatability
    /// protocol's visits, and its via-points, which repeat with them), the mean
    /// distance of the marker from that posture's mean marker (the protocol's D,
    /// `babble_arm::repeatability`). None when fewer than 3 postures are commanded so
    /// often (no protocol in the recording).
    pub fn revisit_d(recordings: &[Recording]) -> Option<(f64, usize)> {
        let mut groups: std::collections::BTreeMap<u64, Vec<[f64; 3]>> = Default::default();
        for r in recordings {
            for i in 0..r.posture.len().min(r.len()) {
                groups.entry(r.posture[i]).or_default().push(r.x[i]);
            }
        }
        let revisited: Vec<&Vec<[f64; 3]>> = groups.values().filter(|g| g.len() >= 3).collect();
        if revisited.len() < 3 {
            return None;
        }
        let (mut sum, mut n) = (0.0, 0usize);
        for g in &revisited {
            let k = g.len() as f64;
            let mean: [f64; 3] = std::array::from_fn(|a| g.iter().map(|x| x[a]).sum::<f64>() / k);
            for x in g.iter() {
                sum += (0..3).map(|a| (x[a] - mean[a]).powi(2)).sum::<f64>().sqrt();
                n += 1;
            }
        }
        Some((sum / n as f64, revisited.len()))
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

/// A key of a command row's bits (FNV-1a): equal rows, equal keys.
fn posture_key(row: &[f64]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in row {
        for b in v.to_bits().to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn d_is_measured_on_postures_commanded_three_times_or_more() {
        // Postures a, b, c each commanded 3 times, the marker 1 mm on either side of a
        // centre and once on it; d commanded twice (not enough): D = mean(1, 0, 1) mm.
        let posture = |v: f64| [v; N_MUSCLES];
        let mut command = Vec::new();
        let mut x = Vec::new();
        for round in 0..3 {
            for (k, v) in [0.1, 0.2, 0.3].into_iter().enumerate() {
                command.push(posture(v));
                x.push([k as f64, 0.0, 0.001 * (round as f64 - 1.0)]);
            }
            if round < 2 {
                command.push(posture(0.4));
                x.push([9.0, 9.0, 9.0 * round as f64]);
            }
        }
        let n = command.len();
        let t = (0..n).map(|i| i as f64).collect();
        let rec = Recording::of_pam_arm("r", t, command.clone(), command, x);
        let (d, postures) = Recording::revisit_d(std::slice::from_ref(&rec)).unwrap();
        assert_eq!(postures, 3);
        assert!((d - 0.002 / 3.0).abs() < 1e-15, "{d}");
        assert!(Recording::revisit_d(&[rec.truncated(6)]).is_none(), "two visits each are too few");
    }
}
