use std::path::PathBuf;

use anyhow::Result;
use babble_runner::{Pipeline, RunOptions};
use clap::Args;
use serde_json::Value;
/// Turn a recording of the arm stack (.mcap or ROS 1 .bag) into the sample table
/// OUT/ingest/samples.parquet, with a report of what was matched, dropped and skipped.
#[derive(Args)]
pub struct IngestArgs {
    /// The recording: an MCAP file (ours or any ros1-encoded one) or a ROS 1 bag (format 2.0).
    log: PathBuf,
    /// Directory to write ingest/samples.parquet and ingest/report.json into.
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
    /// Muscle order of the table (comma-separated names); default: the first command's order.
    #[arg(long, value_delimiter = ',')]
    muscles: Vec<String>,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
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
    let mut stages = toml::Table::new();
    stages.insert("ingest".into(), toml::Value::try_from(&config)?);
    let mut file = toml::Table::new();
    file.insert("seed".into(), toml::Value::Integer(0));
    file.insert("stages".into(), toml::Value::Table(stages));
    let pipeline = Pipeline::parse(&toml::to_string(&file)?, "babble ingest", &[])?;
    let options = RunOptions { out: args.out.clone(), quiet: true, ..Default::default() };
    let report = babble_runner::run(&pipeline, &options)?;
    let r = &report.stages[0].summary;
    let path = args.out.join("ingest").join(babble_schemas::ingest::SAMPLES.file_name());
    if args.json {
        println!("{}", serde_json::to_string_pretty(r)?);
        return Ok(());
    }
    let n = |k: &str| r[k].as_u64().unwrap_or(0);
    if let Some(note) = r["recovery"].as_str() {
        eprintln!("warning: {note}");
    }
    println!(
        "{}: {} ({} messages, {:.1} s of recording)",
        args.log.display(),
        r["format"].as_str().unwrap_or("?"),
        n("messages"),
        r["seconds"].as_f64().unwrap_or(0.0)
    );
    let skipped: Vec<&str> = r["skipped_topics"].as_array().into_iter().flatten().filter_map(Value::as_str).collect();
    for (topic, c) in r["topics"].as_object().into_iter().flatten() {
        let mark = if skipped.contains(&topic.as_str()) { "  (skipped)" } else { "" };
        println!("  {topic:<28} {:<40} {:>9}{mark}", c["type_name"].as_str().unwrap_or("?"), c["messages"]);
    }
    println!(
        "{} commands: {} rows, {} unmatched, {} rejected (activation mode or a missing muscle); \
         {} states and {} poses answered no command",
        n("commands"),
        n("rows"),
        n("unmatched_commands"),
        n("rejected_commands"),
        n("unused_states"),
        n("unused_poses")
    );
    println!(
        "states and poses from {}; {} muscles",
        r["pose_source"].as_str().unwrap_or("?"),
        r["muscles"].as_array().map_or(0, Vec::len)
    );
    let status = &report.stages[0].status;
    println!(
        "{}  ({status}; {:.0} MB/s, {:.0} messages/s)",
        path.display(),
        r["mb_per_s"].as_f64().unwrap_or(0.0),
        r["messages_per_s"].as_f64().unwrap_or(0.0)
    );
    Ok(())
}
