use anyhow::{Result, bail};
use babble_runner::{SHIPPED, Shipped};
use clap::Args;

#[derive(Args)]
pub struct PipelinesArgs {
    /// Print this shipped pipeline's text (to start your own: `babble pipelines paper > mine.toml`).
    name: Option<String>,
}

/// List the pipelines built into babble, or print one.
pub fn run(args: PipelinesArgs) -> Result<()> {
    match args.name {
        Some(name) => match Shipped::find(&name) {
            Some(s) => print!("{}", s.text),
            None => bail!(
                "{name}: no shipped pipeline of that name; shipped: {}",
                SHIPPED.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
            ),
        },
        None => {
            let width = SHIPPED.iter().map(|s| s.name.len()).max().unwrap_or(0);
            for s in SHIPPED {
                println!("{:<width$}  {}", s.name, s.summary());
            }
            println!("\nRun one by name (`babble run paper --out runs/paper`); a path to a file works as well.");
        }
    }
    Ok(())
}
