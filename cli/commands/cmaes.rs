use anyhow::{Result, bail};
use babble_cmaes::{Cmaes, CmaesError, Options, StopOptions, functions};
use clap::Args;

/// Run this project's CMA-ES on one of pycma's test functions (`cma.ff`) and print JSON.
#[derive(Args)]
pub struct CmaesArgs {
    /// sphere, elli, cigar, tablet, rosen, diffpow or rastrigin.
    #[arg(long)]
    function: String,
    #[arg(long)]
    dim: usize,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Start point: every coordinate set to this value.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    x0: f64,
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    sigma0: f64,
    /// Box bounds LO,HI for every coordinate.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    bounds: Option<Vec<f64>>,
    #[arg(long)]
    ftarget: Option<f64>,
    /// Population size (default 4 + ⌊3 ln n⌋).
    #[arg(long)]
    popsize: Option<usize>,
}

pub fn run(args: CmaesArgs) -> Result<()> {
    let Some(f) = functions::by_name(&args.function) else {
        bail!("unknown --function {}; valid: {}", args.function, functions::NAMES.join(", "));
    };
    if args.dim == 0 {
        bail!("--dim must be at least 1");
    }
    let bounds = match args.bounds.as_deref() {
        None => None,
        Some([lo, hi]) => Some((vec![*lo; args.dim], vec![*hi; args.dim])),
        Some(other) => bail!("--bounds takes LO,HI (two numbers), got {} values", other.len()),
    };
    let options = Options {
        lambda: args.popsize,
        bounds,
        stop: StopOptions { ftarget: args.ftarget, ..StopOptions::default() },
        seed: args.seed,
    };
    let es = Cmaes::new(&vec![args.x0; args.dim], args.sigma0, options)?;
    let mut problem =
        babble_cmaes::Generations(|_, xs: &[Vec<f64>]| Ok::<_, CmaesError>(xs.iter().map(|x| f(x)).collect()));
    let outcome = babble_cmaes::run(es, &mut problem).map_err(babble_cmaes::ExecError::flatten)?;
    let (es, ask_tell, evaluating) =
        (outcome.es, outcome.timing.engine.as_secs_f64(), outcome.timing.evaluating.as_secs_f64());
    let out = serde_json::json!({
        "function": args.function,
        "dim": args.dim,
        "seed": args.seed,
        "popsize": es.params.lambda,
        "evaluations": es.evaluations(),
        "iterations": es.generation(),
        "best_f": es.best().1,
        "stop": es.stop().map(|s| s.label()),
        "sigma": es.sigma(),
        "ask_tell_us_per_iteration": ask_tell / es.generation().max(1) as f64 * 1e6,
        "evaluation_us_per_iteration": evaluating / es.generation().max(1) as f64 * 1e6,
    });
    println!("{}", serde_json::to_string(&out)?);
    Ok(())
}
