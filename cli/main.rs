//! `babble`: the command line over the arm boundary, the stages and their tables.

mod commands;

use anyhow::Result;
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "babble", version, about = "Motor-babbling pipeline for musculoskeletal robot arms")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a pipeline (a file, or a shipped one by name): its stages in order, tables
    /// under --out, cached when unchanged.
    Run(commands::run::RunArgs),
    /// List the pipelines built into babble (`babble run NAME` runs one), or print one.
    Pipelines(commands::pipelines::PipelinesArgs),
    /// Draw every paper figure from a run directory's tables (PNG and SVG).
    Figures(commands::figures::FiguresArgs),
    /// Write the reproduction report (Markdown and JSON) of a run directory.
    Report(commands::figures::ReportArgs),
    /// Show a Parquet table: schema with units, row count, provenance, first rows.
    Inspect(commands::inspect::InspectArgs),
    /// Run a pipeline over many seeds and settings in parallel (or in shards), then the
    /// paper's claims with confidence intervals: study.parquet, study.md, figures.
    Study(commands::study::StudyArgs),
    /// Judge methods (studies of different pipelines) on one ground truth of their simulated arm.
    Compare(commands::compare::CompareArgs),
    /// Build a ground truth of a simulated arm's task space (a preset's, or a pipeline's arm) by a method-free exploration.
    Truth(commands::compare::TruthArgs),
    /// Inspect and exercise an arm: its muscles, one command, its repeatability.
    Arm(commands::arm::ArmArgs),
    /// Fit the simulated arm to recordings of an arm: a preset file for `preset = "file:PATH"`.
    Calibrate(commands::calibrate::CalibrateArgs),
    /// Run the CMA-ES engine on a pycma test function (benchmark entry), printing JSON.
    Cmaes(commands::cmaes::CmaesArgs),
    /// Turn a recording of the arm stack (.mcap or ROS 1 .bag) into a sample table.
    Ingest(commands::ingest::IngestArgs),
    /// Look into recordings (topics, counts, completeness); write synthetic ones.
    Log(commands::log::LogArgs),
    /// Serve the simulated arm as a ROS 1 node (rehearse live runs without the robot).
    SimArm(commands::sim_arm::SimArmArgs),
    /// Fit Gaussian mixtures with BIC selection to any Parquet table with a posture column.
    Gmm(commands::gmm::GmmArgs),
}

fn main() {
    let cli = Cli::parse();
    // `babble pipelines | grep -q paper`: a reader that stops early ends a command that
    // only reads and prints, as it ends `ls`, instead of a panic on the next line.
    // Its files are written atomically, so nothing half-written is left. A command that
    // drives an arm keeps Rust's default (a failed write is an error it handles).
    if !matches!(cli.command, Command::Run(_) | Command::SimArm(_) | Command::Arm(_) | Command::Study(_)) {
        restore_sigpipe();
    }
    // Ctrl-C while an arm moves: live stages stop at the next command with their logs
    // closed (resumable); a second Ctrl-C ends the process at once. Other commands keep
    // the default (Ctrl-C ends them).
    if matches!(cli.command, Command::Run(_) | Command::SimArm(_) | Command::Arm(_)) {
        let _ = ctrlc::set_handler(|| {
            if babble_arm::interrupt::request() {
                eprintln!("interrupted again: exiting now");
                std::process::exit(130);
            }
            eprintln!("interrupted: stopping at the next command (Ctrl-C again to exit now)");
        });
    }
    let result: Result<()> = match cli.command {
        Command::Run(args) => commands::run::run(args),
        Command::Pipelines(args) => commands::pipelines::run(args),
        Command::Study(args) => commands::study::run(args),
        Command::Compare(args) => commands::compare::run(args),
        Command::Truth(args) => commands::compare::truth(args),
        Command::Inspect(args) => commands::inspect::run(args),
        Command::Figures(args) => commands::figures::run(args),
        Command::Report(args) => commands::figures::report(args),
        Command::Arm(args) => commands::arm::run(args),
        Command::Calibrate(args) => commands::calibrate::run(args),
        Command::Cmaes(args) => commands::cmaes::run(args),
        Command::Gmm(args) => commands::gmm::run(args),
        Command::Ingest(args) => commands::ingest::run(args),
        Command::Log(args) => commands::log::run(args),
        Command::SimArm(args) => commands::sim_arm::run(args),
    };
    if let Err(e) = result {
        eprintln!("error: {}", chain(&e));
        std::process::exit(1);
    }
}

#[cfg(unix)]
fn restore_sigpipe() {
    // SAFETY: setting a signal's disposition to the default before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn restore_sigpipe() {}

/// The error and its causes, each cause shown only when its text is not already part
/// of the message (library errors embed their sources in their own messages).
fn chain(e: &anyhow::Error) -> String {
    let mut out = e.to_string();
    for cause in e.chain().skip(1) {
        let text = cause.to_string();
        if !out.contains(&text) {
            out.push_str(": ");
            out.push_str(&text);
        }
    }
    out
}
