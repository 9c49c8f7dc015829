use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use babble_gmm::{EmSettings, Init, Method, TableFit, WeightPrior};
use babble_schemas::{Origin, file_hash, read_matrix};
use clap::Args;

/// Fit Gaussian mixtures P = a..b to any Parquet table with a posture column (or float
/// columns), choose P by BIC, print the table, optionally write the fits.
#[derive(Args)]
pub struct GmmArgs {
    /// Input Parquet file.
    input: PathBuf,
    /// A FixedSizeList<Float64> column, or comma-separated Float64 columns.
    #[arg(long, default_value = "q", value_delimiter = ',')]
    column: Vec<String>,
    /// Component range A..B (inclusive), or a single P.
    #[arg(long, default_value = "1..10")]
    components: String,
    #[arg(long, default_value_t = 1)]
    n_init: usize,
    #[arg(long, default_value_t = 1e-6)]
    reg_covar: f64,
    #[arg(long, default_value_t = 1e-3)]
    tol: f64,
    #[arg(long, default_value_t = 100)]
    max_iter: usize,
    /// `kmeans` or `random`.
    #[arg(long, default_value = "kmeans")]
    init: String,
    /// `em` (maximum likelihood for each P, P by BIC) or `variational` (one Bayesian
    /// mixture of the range's largest P, whose prior prunes the components it needs not).
    #[arg(long, default_value = "em")]
    method: String,
    /// `variational` only: `dirichlet-process` or `dirichlet-distribution`.
    #[arg(long, default_value = "dirichlet-process")]
    weight_prior: String,
    /// `variational` only: the weights' concentration (default 1 / P).
    #[arg(long)]
    weight_concentration: Option<f64>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Write fits.parquet and components.parquet here.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads (results do not depend on it).
    #[arg(long)]
    threads: Option<usize>,
    #[arg(long)]
    json: bool,
}

fn parse_range(s: &str) -> Result<(usize, usize)> {
    let (a, b) = match s.split_once("..") {
        Some((a, b)) => (a.trim().parse::<usize>(), b.trim().trim_start_matches('=').parse::<usize>()),
        None => (s.trim().parse::<usize>(), s.trim().parse::<usize>()),
    };
    match (a, b) {
        (Ok(a), Ok(b)) if a >= 1 && b >= a => Ok((a, b)),
        _ => bail!("--components {s}: give A..B with 1 ≤ A ≤ B (e.g. 1..10) or one number"),
    }
}

pub fn run(args: GmmArgs) -> Result<()> {
    if let Some(n) = args.threads {
        rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build_global().context("setting up the thread pool")?;
    }
    let (lo, hi) = parse_range(&args.components)?;
    let init = match args.init.as_str() {
        "kmeans" => Init::Kmeans,
        "random" => Init::Random,
        other => bail!("--init {other}: valid: kmeans, random"),
    };
    let method = match args.method.as_str() {
        "em" => Method::Em,
        "variational" => Method::Variational,
        other => bail!("--method {other}: valid: em, variational"),
    };
    let weight_prior = match args.weight_prior.as_str() {
        "dirichlet-process" => WeightPrior::DirichletProcess,
        "dirichlet-distribution" => WeightPrior::DirichletDistribution,
        other => bail!("--weight-prior {other}: valid: dirichlet-process, dirichlet-distribution"),
    };
    // One mixture of P components: a range means its upper end.
    let lo = if method == Method::Variational { 1 } else { lo };
    // The one guard gmm-fit and gmm-table apply, with the flag for the key.
    let params = EmSettings {
        components_max: hi,
        n_init: args.n_init,
        max_iter: args.max_iter,
        reg_covar: args.reg_covar,
        tol: args.tol,
        init,
        method,
        weight_prior,
        weight_concentration: args.weight_concentration,
    }
    .check_from(lo)
    .map_err(|e| {
        let flag = if e.key.starts_with("components") { "components".into() } else { e.key.replace('_', "-") };
        anyhow::anyhow!("--{flag} {}", e.message)
    })?;
    let columns: Vec<&str> = args.column.iter().map(String::as_str).collect();
    let input_hash = file_hash(&args.input)?;
    let (x, n, d) = read_matrix(&args.input, &columns)?;
    if n == 0 {
        bail!("{}: no rows to fit", args.input.display());
    }
    let start = Instant::now();
    let label = args.input.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let fit = TableFit::fit(label, &x, n, d, &params, args.seed);
    let seconds = start.elapsed().as_secs_f64();
    let rows = fit.rows();
    if let Some(dir) = &args.out {
        // A command, not a stage instance: labelled as what it is; its tables follow the
        // contracts of `gmm-table`, the stage kind that does the same within a pipeline.
        let mut origin = Origin::new(
            "babble gmm",
            "gmm-table",
            &serde_json::json!({
                "column": args.column, "components": [lo, hi], "n_init": args.n_init, "reg_covar": args.reg_covar,
                "tol": args.tol, "max_iter": args.max_iter, "init": args.init, "method": args.method,
                "weight_prior": args.weight_prior, "weight_concentration": args.weight_concentration,
            }),
        );
        // Keyed as the runner keys files a stage reads.
        origin.inputs = [(babble_rundir::InputRef::File(args.input.clone()).key(), input_hash)].into();
        origin.seed = args.seed;
        for table in fit.tables()? {
            origin.write(dir, &table)?;
        }
    }
    let table: Vec<serde_json::Value> = rows
        .iter()
        .map(|r| match &r.selection.fit {
            Ok(f) => serde_json::json!({
                "components": r.selection.components, "bic": f.bic(n), "aic": f.aic(n),
                "log_likelihood": f.log_likelihood, "lower_bound": f.lower_bound, "iterations": f.iterations,
                "converged": f.converged, "chosen": r.chosen, "effective_components": f.effective_components(),
                "weights": f.gmm.weights,
            }),
            Err(e) => serde_json::json!({ "components": r.selection.components, "skipped": e.to_string() }),
        })
        .collect();
    let chosen_p = fit.chosen_components();
    if args.json {
        let out = serde_json::json!({ "input": args.input, "samples": n, "dim": d, "chosen": chosen_p, "seconds": seconds, "fits": table });
        println!("{}", serde_json::to_string(&out)?);
    } else {
        println!("{}: {n} samples of {d} values; fitted in {seconds:.3} s", args.input.display());
        println!("{:>3} {:>14} {:>14} {:>12} {:>5} {:>9}", "P", "BIC", "AIC", "mean ll", "iter", "converged");
        for (r, t) in rows.iter().zip(&table) {
            match &r.selection.fit {
                Ok(f) => println!(
                    "{:>3} {:>14.3} {:>14.3} {:>12.5} {:>5} {:>9}{}",
                    r.selection.components,
                    f.bic(n),
                    f.aic(n),
                    f.log_likelihood,
                    f.iterations,
                    f.converged,
                    match (r.chosen, method) {
                        (true, Method::Em) => "  <- lowest BIC".to_string(),
                        (_, Method::Variational) => format!(
                            "  variational: {} effective components, lower bound {:.3}",
                            f.effective_components(),
                            f.lower_bound
                        ),
                        _ => String::new(),
                    }
                ),
                Err(_) => println!("{:>3}  skipped: {}", r.selection.components, t["skipped"]),
            }
        }
        match chosen_p {
            Some(p) if method == Method::Variational => println!("variational mixture of P = {p} (BIC not used)"),
            Some(p) => println!("chosen P = {p}"),
            None => println!("no mixture could be fitted"),
        }
    }
    Ok(())
}
