use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use babble_ingest::IngestSummary;
use babble_runner::{Pipeline, RunOptions};
use babble_schemas::Summary;
use clap::Args;
/// Turn a recording of the arm stack (.mcap or ROS 1 .bag) into the sample table
/// OUT/ingest/samples.parquet, with a report of what was matched, dropped and skipped.
#[derive(Args)]
pub struct IngestArgs {
    /// The recording: an MCAP file (ours or any ros1-encoded one) or a ROS 1 bag (format 2.0).
    log: PathBuf,
    /// The run directory to write ingest/samples.parquet (and its record) into.
    #[arg(long)]
    out: PathBuf,
    #[arg(long, default_value = "/musculature/command")]
    command_topic: String,
    #[arg(long, default_value = "/musculature/state")]
    state_topic: String,
    #[arg(long, default_value = "/hand_pose")]
    pose_topic: String,
    /// arl_hand_tracker_msgs/TrainingData: used when the state or pose topic is absent.
    #[arg(long, default_value = "/training/state_data")]
    training_topic: String,
    /// Seconds after a command within which the state and pose answering it are taken.
    #[arg(long, default_value_t = 0.2)]
    settle: f64,
    /// The clock that aligns commands with answers: `receipt`, when the recorder got
    /// each message (one clock; a loaded recorder can get a command before the last
    /// frames of the posture before it), or `header`, the stamps the publishers set
    /// (immune to arrival order; needs their clocks in step: one machine, NTP or PTP).
    #[arg(long, value_enum, default_value_t = StampsArg::Receipt)]
    stamps: StampsArg,
    /// Muscle order of the table (comma-separated names); default: the first command's order.
    #[arg(long, value_delimiter = ',')]
    muscles: Vec<String>,
    /// The recorded arm's command unit, for a recording that does not carry it (a rosbag
    /// of an arm that is not the PAM arm; babble's own logs carry it). With --range.
    #[arg(long, requires = "range")]
    unit: Option<String>,
    /// The recorded arm's command range, `MIN,MAX` in --unit.
    #[arg(long, value_delimiter = ',', requires = "unit")]
    range: Option<Vec<f64>>,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum StampsArg {
    Receipt,
    Header,
}

pub fn run(args: IngestArgs) -> Result<()> {
    // The ingest stage, alone in a pipeline: the same provenance, atomic writes and
    // cache as any stage (an unchanged recording and settings are not read again).
    let config = serde_json::json!({
        "recording": args.log,
        "command_topic": args.command_topic,
        "state_topic": args.state_topic,
        "pose_topic": args.pose_topic,
        "training_topic": args.training_topic,
        "settle": args.settle,
        "muscles": args.muscles,
    });
    let mut config = config;
    // Only when asked: a default left out keeps earlier runs' config hash.
    if args.stamps == StampsArg::Header {
        config["stamps"] = serde_json::json!("header");
    }
    if let (Some(unit), Some(range)) = (&args.unit, &args.range) {
        config["unit"] = serde_json::json!(unit);
        config["range"] = serde_json::json!(range);
    }
    let (report, path) = ingest(config, &args.out)?;
    let stored = &report.stages[0].summary;
    if args.json {
        println!("{}", serde_json::to_string_pretty(stored)?);
        return Ok(());
    }
    let s = IngestSummary::from_json(stored).context("the ingest stage's summary has another shape (a bug)")?;
    let r = &s.report;
    if let Some(note) = &r.recovery {
        eprintln!("warning: {note}");
    }
    println!("{}: {} ({} messages, {:.1} s of recording)", args.log.display(), r.format, r.messages, r.seconds);
    for (topic, c) in &r.topics {
        let mark = if r.skipped_topics.contains(topic) { "  (skipped)" } else { "" };
        println!("  {topic:<28} {:<40} {:>9}{mark}", c.type_name, c.messages);
    }
    println!(
        "{} commands: {} rows, {} unmatched, {} rejected (activation mode or a missing muscle); \
         {} states and {} poses answered no command",
        r.commands, r.rows, r.unmatched_commands, r.rejected_commands, r.unused_states, r.unused_poses
    );
    let clock = if args.stamps == StampsArg::Header { "header stamps" } else { "receive time" };
    println!("states and poses from {}, aligned on {clock}; {} muscles", r.pose_source, r.muscles.len());
    let status = &report.stages[0].status;
    println!("{}  ({status}; {:.0} MB/s, {:.0} messages/s)", path.display(), s.mb_per_s, s.messages_per_s);
    Ok(())
}

/// Run the ingest stage with `config` (its keys) into `out`; the sample table's path.
fn ingest(config: serde_json::Value, out: &Path) -> Result<(babble_runner::RunReport, PathBuf)> {
    let mut stages = toml::Table::new();
    stages.insert("ingest".into(), toml::Value::try_from(&config)?);
    let mut file = toml::Table::new();
    file.insert("seed".into(), toml::Value::Integer(0));
    file.insert("stages".into(), toml::Value::Table(stages));
    let pipeline = Pipeline::parse(&toml::to_string(&file)?, "babble ingest", &[])?;
    let options = RunOptions { out: out.to_path_buf(), quiet: true, ..Default::default() };
    let report = babble_runner::run(&pipeline, &options)?;
    Ok((report, out.join("ingest").join(babble_schemas::ingest::SAMPLES.file_name())))
}

/// A recording with the default topics and settle time into `out`: the sample table's path.
pub fn ingest_recording(log: &Path, out: &Path) -> Result<PathBuf> {
    let config = serde_json::json!({ "recording": log });
    Ok(ingest(config, out).with_context(|| format!("ingesting {}", log.display()))?.1)
}
