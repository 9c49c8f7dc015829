//! The fit: CMA-ES over the body's scales on the marker's prediction error, the
//! regulator and the camera in closed form, the uncertainty from disjoint blocks.

use std::collections::BTreeMap;

use babble_arm::sim::preset_file::{FitReport, PresetFile, RecordingRef};
use babble_arm::sim::{Predictor, SimParams};
use babble_cmaes::bounds::Axis;
use babble_cmaes::{Cmaes, Options, StopOptions};
use rayon::prelude::*;

use crate::split::{Segment, Split};
use crate::{CalibrateError, Recording, Regulator, regulator};

/// The parameters CMA-ES fits, with the range it searches (a scale is searched on a
/// log axis: a factor of 2 either way is as far).
pub const FITTED: [(&str, Axis); 3] = [
    ("stiffness_scale", Axis { range: [0.2, 5.0], log: true }),
    ("moment_scale", Axis { range: [0.5, 2.0], log: true }),
    ("friction_scale", Axis { range: [0.0, 6.0], log: false }),
];

#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    /// Samples per segment, and how many at its start are simulated but not scored.
    pub segment: usize,
    pub burn_in: usize,
    /// Without held-out recordings, every n-th segment is held out.
    pub holdout_every: usize,
    /// CMA-ES evaluations of the full fit (each block's fit gets as many).
    pub max_evaluations: u64,
    /// Disjoint blocks of the training segments refitted for the uncertainty (0: none).
    pub blocks: usize,
    pub seed: u64,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions { segment: 60, burn_in: 10, holdout_every: 4, max_evaluations: 400, blocks: 3, seed: 1 }
    }
}

impl FitOptions {
    pub fn validate(&self) -> Result<(), CalibrateError> {
        let bad = |m: String| Err(CalibrateError::Setting(m));
        if self.burn_in == 0 || self.segment <= self.burn_in {
            return bad(format!(
                "segment ({}) must be longer than the burn-in ({}), which must be at least 1",
                self.segment, self.burn_in
            ));
        }
        if self.max_evaluations < 20 {
            return bad(format!(
                "max_evaluations = {} is too few for CMA-ES on 3 parameters (≥ 20)",
                self.max_evaluations
            ));
        }
        if self.blocks == 1 {
            return bad("blocks = 1 gives no spread; use 0 (no uncertainty) or ≥ 2".into());
        }
        Ok(())
    }
}

#[derive(Debug, Clone)]
pub struct Calibration {
    pub preset: PresetFile,
    pub regulator: Option<Regulator>,
    /// Residual standard deviation per axis after the fit (m), training samples.
    pub residual_sd: [f64; 3],
    /// The fitted values of each block's refit, in [`FITTED`] order.
    pub blocks: Vec<[f64; 3]>,
    pub split: Split,
}

/// Fit `start` to `train` (and judge it on `holdout`, or on held-out segments of
/// `train` when there is no held-out recording).
pub fn calibrate(
    start_name: &str,
    start: &SimParams,
    train: &[Recording],
    holdout: &[Recording],
    options: &FitOptions,
) -> Result<Calibration, CalibrateError> {
    options.validate()?;
    if train.is_empty() {
        return Err(CalibrateError::Setting("no recording to fit to".into()));
    }
    let recordings: Vec<Recording> = train.iter().chain(holdout).cloned().collect();
    if let Some(other) = recordings.iter().find(|r| r.map != recordings[0].map) {
        return Err(CalibrateError::Setting(format!(
            "{} and {} are recordings of different arms (muscles, unit or range) or were mapped differently onto \
             the family: fit one arm at a time",
            recordings[0].name, other.name
        )));
    }
    let flags: Vec<bool> = (0..recordings.len()).map(|i| i >= train.len()).collect();
    let split = Split::new(&recordings, &flags, options.segment, options.burn_in, options.holdout_every);
    let needed = 3 * options.segment;
    if split.scored(&split.train) < needed || split.holdout.is_empty() {
        return Err(CalibrateError::Setting(format!(
            "{} training samples in {} segments and {} held out: too little recording; record at least {} commands \
             (the calibration protocol, pipelines/calibrate.toml, records about 4 500)",
            split.scored(&split.train),
            split.train.len(),
            split.holdout.len(),
            4 * options.segment
        )));
    }

    // The regulator and the command rate, before the body: the twin feels the
    // measured pressures, so they do not enter the marker fit.
    let mut params = start.clone();
    let mut estimated = Vec::new();
    let mut kept = BTreeMap::new();
    let mut uncertainty = BTreeMap::new();
    let reg = regulator(train);
    match &reg {
        Some(r) => {
            params.command_rate_hz = 1.0 / r.period;
            params.pressure_noise = r.noise.min(0.05);
            estimated.extend(["command_rate_hz".to_string(), "pressure_noise".to_string()]);
            match (r.tau, r.tau_se) {
                (Some(tau), Some(se)) => {
                    params.regulator_tau = tau.clamp(1e-4, 10.0);
                    uncertainty.insert("regulator_tau".into(), se);
                    estimated.push("regulator_tau".into());
                }
                _ => {
                    kept.insert(
                        "regulator_tau".into(),
                        format!(
                            "not resolved: the lag over one period is {:.2e} ± {:.1e}, within 2 standard errors of 0, \
                             so τ is well below the period / 5 and only bounded",
                            r.lag, r.lag_se
                        ),
                    );
                }
            }
        }
        None => {
            kept.insert("regulator_tau".into(), "too few command pairs away from the range's ends".into());
        }
    }

    let start_mse = mse(&params, &recordings, &split.train, split.burn_in).0;
    let (u, es) = search(&params, &recordings, &split.train, split.burn_in, start_mse, options, options.seed)?;
    params = with(&params, &u);
    let (_, offset) = mse(&params, &recordings, &split.train, split.burn_in);
    for (o, d) in params.marker_offset.iter_mut().zip(offset) {
        *o += d;
    }
    let residual_sd = residual_sd(&params, &recordings, &split.train, split.burn_in);
    params.camera_noise_depth = residual_sd[0].min(0.1);
    params.camera_bound_depth = (2.5 * params.camera_noise_depth).min(0.5);
    params.camera_noise_lateral = ((residual_sd[1].powi(2) + residual_sd[2].powi(2)) / 2.0).sqrt().min(0.1);
    params.camera_bound_lateral = (2.5 * params.camera_noise_lateral).min(0.5);
    estimated.extend(
        ["marker_offset", "camera_noise_depth", "camera_noise_lateral", "camera_bound_depth", "camera_bound_lateral"]
            .map(String::from),
    );
    for key in ["creep_amplitude", "creep_period"] {
        kept.insert(
            key.into(),
            "not identifiable from the marker over minutes: each muscle's creep phase is unknown, and its slow \
             force drift is absorbed into the residual (the camera noise estimate); measure it by repeating the \
             repeatability protocol over hours"
                .into(),
        );
    }
    kept.insert("marker_dropout".into(), "a property of the tracker's failures, not of the arm's motion".into());
    params.validate().map_err(|e| CalibrateError::Setting(format!("the fitted parameters: {e}")))?;

    // Uncertainty: the same fit on disjoint blocks of the training segments; the
    // standard error of the whole fit is the blocks' spread over √blocks.
    let mut blocks = Vec::new();
    if options.blocks >= 2 && split.train.len() >= options.blocks {
        let size = split.train.len().div_ceil(options.blocks);
        for (b, chunk) in split.train.chunks(size).enumerate() {
            let base_mse = mse(&params, &recordings, chunk, split.burn_in).0;
            let (ub, _) =
                search(start, &recordings, chunk, split.burn_in, base_mse, options, options.seed + 1 + b as u64)?;
            let p = with(start, &ub);
            blocks.push([p.stiffness_scale, p.moment_scale, p.friction_scale]);
        }
        for (k, (key, _)) in FITTED.iter().enumerate() {
            let values: Vec<f64> = blocks.iter().map(|b| b[k]).collect();
            uncertainty.insert(key.to_string(), sd(&values) / (values.len() as f64).sqrt());
        }
    }

    let rms = |p: &SimParams, segments: &[Segment]| rms(p, &recordings, segments, split.burn_in);
    let start_holdout = {
        let mut s = start.clone();
        // The start's own camera frame is unknown on another arm; give it the fitted
        // offset so the comparison is about the body, not where the camera sits.
        s.marker_offset = params.marker_offset;
        rms(&s, &split.holdout)
    };
    let fit = FitReport {
        version: env!("CARGO_PKG_VERSION").into(),
        fitted: FITTED.iter().map(|f| f.0.to_string()).collect(),
        estimated,
        kept,
        start: start_name.into(),
        train_samples: split.scored(&split.train),
        holdout_samples: split.scored(&split.holdout),
        train_rms_m: rms(&params, &split.train),
        holdout_rms_m: rms(&params, &split.holdout),
        start_holdout_rms_m: start_holdout,
        evaluations: es.evaluations(),
        stop: es.stop().map(|s| s.label().to_string()).unwrap_or_else(|| "none".into()),
        warnings: Vec::new(),
        misfit: None,
        recorded_arm: recordings[0].map.describe(),
    };
    let role = |i: usize| if flags[i] { "holdout" } else { "train" };
    let refs = recordings
        .iter()
        .enumerate()
        .map(|(i, r)| RecordingRef {
            path: r.name.clone(),
            sha256: r.sha256.clone(),
            role: role(i).into(),
            samples: r.len(),
        })
        .collect();
    let preset = PresetFile {
        description: format!("a twin of the arm recorded in {} file(s), fitted from `{start_name}`", train.len()),
        params,
        uncertainty,
        fit: Some(fit),
        matched: None,
        recordings: refs,
    };
    Ok(Calibration { preset, regulator: reg, residual_sd, blocks, split })
}

/// RMS 3-D prediction error (m) of `params` on every scored sample of `recordings`,
/// segmented as a calibration would hold them out: how well a preset predicts an arm.
pub fn judge(params: &SimParams, recordings: &[Recording], options: &FitOptions) -> Result<f64, CalibrateError> {
    options.validate()?;
    let split = Split::new(recordings, &vec![true; recordings.len()], options.segment, options.burn_in, 0);
    if split.holdout.is_empty() {
        return Err(CalibrateError::Setting("the recordings are shorter than one burn-in".into()));
    }
    Ok(rms(params, recordings, &split.holdout, split.burn_in))
}

fn search(
    base: &SimParams,
    recordings: &[Recording],
    segments: &[Segment],
    burn_in: usize,
    scale: f64,
    options: &FitOptions,
    seed: u64,
) -> Result<(Vec<f64>, Cmaes), CalibrateError> {
    let u0: Vec<f64> = FITTED.iter().map(|&(key, axis)| axis.to_unit(value(base, key)).clamp(0.02, 0.98)).collect();
    let stop =
        StopOptions { maxfevals: Some(options.max_evaluations), tolx: 1e-4, tolfun: 1e-6, ..StopOptions::default() };
    let cma = Options { lambda: None, bounds: Some((vec![0.0; 3], vec![1.0; 3])), stop, seed };
    let es = Cmaes::new(&u0, 0.2, cma)?;
    let scale = if scale > 0.0 { scale } else { 1.0 };
    // Each candidate is a pure function of the recordings: a generation is scored in parallel.
    let mut problem = babble_cmaes::Generations(|_, xs: &[Vec<f64>]| {
        Ok::<_, CalibrateError>(
            xs.par_iter().map(|u| mse(&with(base, u), recordings, segments, burn_in).0 / scale).collect(),
        )
    });
    let es = babble_cmaes::run(es, &mut problem).map_err(babble_cmaes::ExecError::flatten)?.es;
    Ok((es.best().0.to_vec(), es))
}

fn value(p: &SimParams, key: &str) -> f64 {
    p.value(key).expect("FITTED names numeric parameters")
}

fn with(base: &SimParams, u: &[f64]) -> SimParams {
    let values: Vec<(&str, f64)> = FITTED.iter().zip(u).map(|(&(key, axis), &u)| (key, axis.from_unit(u))).collect();
    base.with(&values).expect("FITTED's ranges are inside the model's")
}

/// Observed minus predicted marker, on the scored samples of each segment in order.
fn residuals(params: &SimParams, recordings: &[Recording], segment: &Segment, burn_in: usize) -> Vec<[f64; 3]> {
    let rec = &recordings[segment.recording];
    let mut arm = Predictor::new(params, &rec.q[segment.start]);
    let mut out = Vec::with_capacity(segment.end - segment.start);
    for i in segment.start..segment.end {
        let x = arm.step(&rec.q[i]);
        if i >= segment.start + burn_in {
            out.push(std::array::from_fn(|k| rec.x[i][k] - x[k]));
        }
    }
    out
}

/// Mean squared 3-D error (m²) with the constant camera offset profiled out, and that offset.
fn mse(params: &SimParams, recordings: &[Recording], segments: &[Segment], burn_in: usize) -> (f64, [f64; 3]) {
    let r: Vec<[f64; 3]> = segments.iter().flat_map(|s| residuals(params, recordings, s, burn_in)).collect();
    let n = r.len().max(1) as f64;
    let mean: [f64; 3] = std::array::from_fn(|k| r.iter().map(|v| v[k]).sum::<f64>() / n);
    let mse = r.iter().map(|v| (0..3).map(|k| (v[k] - mean[k]).powi(2)).sum::<f64>()).sum::<f64>() / n;
    (if mse.is_finite() { mse } else { f64::MAX }, mean)
}

fn rms(params: &SimParams, recordings: &[Recording], segments: &[Segment], burn_in: usize) -> f64 {
    let sums: Vec<(f64, usize)> = segments
        .par_iter()
        .map(|s| {
            let r = residuals(params, recordings, s, burn_in);
            (r.iter().map(|v| v.iter().map(|e| e * e).sum::<f64>()).sum::<f64>(), r.len())
        })
        .collect();
    let (sse, n) = sums.iter().fold((0.0, 0), |(a, b), (s, k)| (a + s, b + k));
    (sse / n.max(1) as f64).sqrt()
}

fn residual_sd(params: &SimParams, recordings: &[Recording], segments: &[Segment], burn_in: usize) -> [f64; 3] {
    let r: Vec<[f64; 3]> = segments.iter().flat_map(|s| residuals(params, recordings, s, burn_in)).collect();
    let n = r.len().max(2) as f64;
    std::array::from_fn(|k| {
        let m = r.iter().map(|v| v[k]).sum::<f64>() / n;
        (r.iter().map(|v| (v[k] - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    })
}

fn sd(v: &[f64]) -> f64 {
    let n = v.len() as f64;
    if v.len() < 2 {
        return 0.0;
    }
    let m = v.iter().sum::<f64>() / n;
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_arm::sim::N_MUSCLES;
    use babble_arm::{Arm, SafetyConfig, SimArm};
    use rand::RngExt;

    /// `n` commands of random postures reached through via-points, as motor babbling
    /// sends them, recorded off a simulated arm with `params`.
    pub(crate) fn record(params: &SimParams, seed: u64, n: usize) -> Recording {
        let mut arm = Arm::new(Box::new(SimArm::new("hidden", params.clone(), seed)), SafetyConfig::default());
        let mut rng = babble_seeds::stream!(seed, "test", "postures");
        let (mut t, mut command, mut q, mut x) = (vec![], vec![], vec![], vec![]);
        while t.len() < n {
            let target: Vec<f64> = (0..N_MUSCLES).map(|_| rng.random_range(0.0..=0.4)).collect();
            for step in arm.reach(&target).unwrap() {
                t.push(step.observation.t);
                command.push(std::array::from_fn(|i| step.sent[i]));
                q.push(std::array::from_fn(|i| step.observation.q[i]));
                x.push(step.observation.x);
            }
        }
        Recording::of_pam_arm(&format!("sim seed {seed}"), t, command, q, x).truncated(n)
    }

    #[test]
    fn a_stiffer_rougher_arm_is_recovered_to_its_noise_floor() {
        let hidden =
            SimParams { stiffness_scale: 2.0, friction_scale: 2.0, creep_amplitude: 0.0, ..SimParams::paper() };
        let train = record(&hidden, 1, 1500);
        let holdout = record(&hidden, 2, 600);
        let t0 = std::time::Instant::now();
        let c =
            calibrate("paper", &SimParams::paper(), &[train], std::slice::from_ref(&holdout), &FitOptions::default())
                .unwrap();
        let p = &c.preset.params;
        let fit = c.preset.fit.as_ref().unwrap();
        let floor = judge(&hidden, &[holdout], &FitOptions::default()).unwrap();
        eprintln!(
            "{:.1}s {p:?}\n{fit:?}\nfloor {floor} unc {:?} reg {:?}",
            t0.elapsed().as_secs_f64(),
            c.preset.uncertainty,
            c.regulator
        );
        assert!(fit.holdout_rms_m < 1.2 * floor, "{} vs floor {floor}", fit.holdout_rms_m);
        assert!((p.stiffness_scale / 2.0 - 1.0).abs() < 0.15, "{}", p.stiffness_scale);
        assert!((p.friction_scale / 2.0 - 1.0).abs() < 0.25, "{}", p.friction_scale);
        assert!(fit.start_holdout_rms_m > 1.5 * fit.holdout_rms_m, "the default is worse: {}", fit.start_holdout_rms_m);
    }
}
