use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use babble_arm::SimParams;
use babble_calibrate::{FITTED, FitOptions, Recording};
use clap::Args;

/// Fit the simulated arm to recordings of an arm: write a preset file that
/// `[arm] preset = "file:PATH"` runs any pipeline on (see docs/calibration.md).
#[derive(Args)]
pub struct CalibrateArgs {
    /// Recordings to fit to: `ingest/samples.parquet` tables, or recordings (.mcap,
    /// .bag), which are ingested first with the default topics.
    #[arg(required_unless_present = "statistics")]
    recordings: Vec<PathBuf>,
    /// Match a robot's published statistics instead of recordings: a statistics file
    /// (targets, pipeline, seeds, parameters, held-out stage kinds; e.g.
    /// arm/presets/paper-robot.statistics.toml).
    #[arg(long, conflicts_with_all = ["recordings", "holdout", "judge"])]
    statistics: Option<PathBuf>,
    /// With --statistics: no progress bar.
    #[arg(short, long)]
    quiet: bool,
    /// Recordings that only judge the fit (else every 4th segment of the others is held out).
    #[arg(long)]
    holdout: Vec<PathBuf>,
    /// The preset the fit starts from and keeps what it does not fit (`paper`, `file:PATH`).
    #[arg(long, default_value = "paper")]
    start: String,
    /// The preset file to write.
    #[arg(long, required_unless_present = "judge")]
    out: Option<PathBuf>,
    /// Judge these presets instead of fitting: the RMS marker prediction error of each on
    /// every recording given (e.g. a robot's own parameters: its noise floor).
    #[arg(long)]
    judge: Vec<String>,
    /// Samples per segment; the twin restarts settled at each.
    #[arg(long, default_value_t = FitOptions::default().segment)]
    segment: usize,
    /// Samples at each segment's start simulated but not scored.
    #[arg(long, default_value_t = FitOptions::default().burn_in)]
    burn_in: usize,
    /// CMA-ES evaluations per fit.
    #[arg(long, default_value_t = FitOptions::default().max_evaluations)]
    evaluations: u64,
    /// Disjoint blocks refitted for the parameters' standard errors (0: none).
    #[arg(long, default_value_t = FitOptions::default().blocks)]
    blocks: usize,
    /// Use only the first N samples of each training recording (how much is needed).
    #[arg(long)]
    first: Option<usize>,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The recorded arm's own noise floor: a run directory whose `repeatability` stage
    /// measured its D on that arm (else the starting preset's camera noise is the floor).
    #[arg(long)]
    repeatability: Option<PathBuf>,
    /// Write the preset even when the fit is not a twin of the arm (marked as such in
    /// the file: its description and `fit.misfit`).
    #[arg(long)]
    force: bool,
    /// For a recording of another arm: the recorded muscle (0-based index) each of the
    /// family's 24 PAMs takes, comma-separated (default: by position, ⌊j·m/24⌋ of m).
    #[arg(long, value_delimiter = ',')]
    muscles: Option<Vec<usize>>,
    /// Print JSON instead of tables.
    #[arg(long)]
    json: bool,
}

/// D (m) of the `repeatability` stage of run `run`.
fn repeatability_d(run: &Path) -> Result<f64> {
    let record = babble_rundir::RunDir::new(run)
        .record("repeatability")
        .with_context(|| format!("--repeatability {}: its repeatability stage", run.display()))?;
    match record.summary["d_m"].as_f64() {
        Some(d) if d.is_finite() && d > 0.0 => Ok(d),
        _ => bail!("--repeatability {}: its repeatability stage reports no positive D (summary.d_m)", run.display()),
    }
}

pub fn run(args: CalibrateArgs) -> Result<()> {
    let options = FitOptions {
        segment: args.segment,
        burn_in: args.burn_in,
        max_evaluations: args.evaluations,
        blocks: args.blocks,
        seed: args.seed,
        ..FitOptions::default()
    };
    options.validate()?;
    if let Some(path) = &args.statistics {
        return statistics(
            path,
            args.out.as_deref().expect("clap requires --out without --judge"),
            args.quiet,
            args.json,
        );
    }
    let start = SimParams::preset(&args.start).with_context(|| format!("--start {}", args.start))?;
    let work = tempdir()?;
    let muscles = args.muscles.as_deref();
    let load = |paths: &[PathBuf]| -> Result<Vec<Recording>> {
        paths.iter().enumerate().map(|(i, p)| read(p, &work.0.join(i.to_string()), muscles)).collect()
    };
    let mut train = load(&args.recordings)?;
    if let Some(n) = args.first {
        train = train.iter().map(|r| r.truncated(n)).collect();
    }
    let holdout = {
        let dir = work.0.join("holdout");
        args.holdout
            .iter()
            .enumerate()
            .map(|(i, p)| read(p, &dir.join(i.to_string()), muscles))
            .collect::<Result<Vec<_>>>()?
    };

    if !args.judge.is_empty() {
        let all: Vec<Recording> = train.into_iter().chain(holdout).collect();
        let mut rows = Vec::new();
        for name in &args.judge {
            let params = SimParams::preset(name).with_context(|| format!("--judge {name}"))?;
            rows.push((name.clone(), babble_calibrate::judge(&params, &all, &options)?));
        }
        if args.json {
            let map: serde_json::Map<String, serde_json::Value> =
                rows.iter().map(|(n, r)| (n.clone(), serde_json::json!({ "rms_m": r }))).collect();
            println!("{}", serde_json::to_string_pretty(&map)?);
        } else {
            println!("{:<40} {:>14}", "preset", "RMS error (mm)");
            for (n, r) in rows {
                println!("{n:<40} {:>14.2}", r * 1e3);
            }
        }
        return Ok(());
    }

    let out = args.out.expect("clap requires --out without --judge");
    let d = args.repeatability.as_deref().map(repeatability_d).transpose()?;
    let floor = babble_calibrate::floor_for(&train.iter().chain(&holdout).cloned().collect::<Vec<_>>(), d);
    let mut c = babble_calibrate::calibrate(&args.start, &start, &train, &holdout, &options)?;
    let judged = babble_calibrate::assess(&c, &start, &args.start, floor);
    for w in &judged.warnings {
        eprintln!("warning: {w}");
    }
    if let Some(arm) = c.preset.fit.as_ref().and_then(|f| f.recorded_arm.as_ref()) {
        eprintln!("another arm: {arm}");
    }
    eprintln!("noise floor: {:.2} mm RMS ({})", judged.floor_m * 1e3, judged.floor_from);
    if let Some(misfit) = &judged.misfit {
        if !args.force {
            bail!(
                "{misfit}. No preset written (a preset of this family would not be a twin; --force writes it, marked)"
            );
        }
        eprintln!("NOT A TWIN (written because of --force): {misfit}");
        c.preset.description = format!("NOT A TWIN (written with --force): {misfit}. {}", c.preset.description);
    }
    if let Some(fit) = c.preset.fit.as_mut() {
        fit.warnings = judged.warnings.clone();
        fit.misfit = judged.misfit.clone();
    }
    let text = format!(
        "# Written by `babble calibrate` from {} recording(s); `[arm] preset = \"file:{}\"` runs a pipeline on it.\n{}",
        train.len(),
        out.display(),
        c.preset.to_toml()
    );
    babble_schemas::write_atomic(&out, text.as_bytes())?;
    let fit = c.preset.fit.as_ref().expect("a calibration reports its fit");
    if args.json {
        println!("{}", serde_json::to_string_pretty(&c.preset)?);
        return Ok(());
    }
    let p = &c.preset.params;
    let se = |key: &str| c.preset.uncertainty.get(key).map(|v| format!("± {v:.3}")).unwrap_or_default();
    println!("{:<20} {:>10} {:>10} {:>10}", "parameter", &args.start, "fitted", "");
    for (key, _) in FITTED {
        let (s, f) = (start.value(key).unwrap_or(f64::NAN), p.value(key).unwrap_or(f64::NAN));
        println!("{key:<20} {s:>10.3} {f:>10.3} {:>10}", se(key));
    }
    println!(
        "{:<20} {:>10.4} {:>10.4} {:>10}",
        "regulator_tau (s)",
        start.regulator_tau,
        p.regulator_tau,
        se("regulator_tau")
    );
    println!("{:<20} {:>10.4} {:>10.4}", "pressure_noise", start.pressure_noise, p.pressure_noise);
    println!("{:<20} {:>10.4} {:>10.4}", "camera depth (m)", start.camera_noise_depth, p.camera_noise_depth);
    println!("{:<20} {:>10.4} {:>10.4}", "camera lateral (m)", start.camera_noise_lateral, p.camera_noise_lateral);
    println!(
        "marker RMS error: {:.2} mm on {} training samples, {:.2} mm on {} held out ({:.2} mm for `{}`); CMA-ES {} evaluations, stopped by {}",
        fit.train_rms_m * 1e3,
        fit.train_samples,
        fit.holdout_rms_m * 1e3,
        fit.holdout_samples,
        fit.start_holdout_rms_m * 1e3,
        args.start,
        fit.evaluations,
        fit.stop
    );
    for (key, why) in &fit.kept {
        println!("kept {key}: {why}");
    }
    println!("{}", out.display());
    Ok(())
}

fn statistics(path: &Path, out: &Path, quiet: bool, json: bool) -> Result<()> {
    let file = babble_study::statistics::StatisticsFile::read(path)?;
    let work = tempdir()?;
    let preset = babble_study::statistics::match_statistics(&file, &work.0, !quiet)?;
    let text = format!(
        "# Written by `babble calibrate --statistics {}`; `[arm] preset = \"file:{}\"` runs a pipeline on it.\n{}",
        path.display(),
        out.display(),
        preset.to_toml()
    );
    babble_schemas::write_atomic(out, text.as_bytes())?;
    if json {
        println!("{}", serde_json::to_string_pretty(&preset)?);
        return Ok(());
    }
    let m = preset.matched.as_ref().expect("a statistics match reports its targets");
    println!("{:<28} {:>12} {:>12} {:>12}", "target (median of seeds)", "published", &m.start, "matched");
    for t in &m.targets {
        println!("{:<28} {:>12.4} {:>12.4} {:>12.4}   {}", t.name, t.published, t.start, t.matched, t.source);
    }
    let v = serde_json::to_value(&preset.params)?;
    for key in &m.fitted {
        println!("{key:<28} {:>12}", v[key]);
    }
    println!("held out (refused in the pipeline): {}", m.held_out.join(", "));
    println!("loss {:.4} after {} candidates ({}); {}", m.loss, m.evaluations, m.stop, out.display());
    Ok(())
}

/// A samples table as is; a recording through the ingest stage into `dir` first.
fn read(path: &Path, dir: &Path, muscles: Option<&[usize]>) -> Result<Recording> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let table = match ext {
        "parquet" => path.to_path_buf(),
        "mcap" | "bag" => super::ingest::ingest_recording(&std::path::absolute(path)?, dir)?,
        _ => bail!("{}: not a samples table (.parquet) or a recording (.mcap, .bag)", path.display()),
    };
    let mut rec =
        Recording::from_samples_mapped(&table, muscles).with_context(|| format!("reading {}", path.display()))?;
    rec.name = path.display().to_string();
    rec.sha256 = babble_schemas::file_hash(path)?;
    Ok(rec)
}

/// A scratch directory removed on drop (ingested tables of recordings).
struct TempDir(PathBuf);

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn tempdir() -> Result<TempDir> {
    let dir =
        std::env::temp_dir().join(format!("babble-calibrate-{}{}", std::process::id(), babble_schemas::temp_suffix()));
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    Ok(TempDir(dir))
}
