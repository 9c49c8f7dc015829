use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use babble_log::ingest::{IngestConfig, ingest};
use babble_schemas::ingest::SAMPLES;
use babble_schemas::{BABBLE_VERSION, Provenance, Table, Values, canonical_json, sha256_hex, write_table};
use clap::Args;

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
    let started = Instant::now();
    let config = IngestConfig {
        command_topic: args.command_topic,
        state_topic: args.state_topic,
        pose_topic: args.pose_topic,
        training_topic: args.training_topic,
        settle: args.settle,
        muscles: args.muscles,
    };
    let file = args.log.display().to_string();
    let bytes = std::fs::read(&args.log).with_context(|| format!("{file}: cannot read the recording"))?;
    // The provenance hash of a two-hour recording costs as much as reading it: do both at once.
    let (ingested, input_hash) = std::thread::scope(|s| {
        let hash = s.spawn(|| sha256_hex(&bytes));
        (ingest(&bytes, &file, &config), hash.join().expect("hashing does not panic"))
    });
    let (rows, report) = ingested?;
    let width = report.muscles.len();
    let mut q_command = Vec::with_capacity(rows.len() * width);
    let mut q = Vec::with_capacity(rows.len() * width);
    for r in &rows {
        q_command.extend_from_slice(&r.q_command);
        q.extend_from_slice(&r.q);
    }
    let col = |f: &dyn Fn(&babble_log::ingest::Row) -> f64| Values::F64(rows.iter().map(f).collect());
    let table = Table::new(
        &SAMPLES,
        width,
        vec![
            ("sample", Values::U32((0..rows.len() as u32).collect())),
            ("t", col(&|r| r.t)),
            ("q_command", Values::Posture(q_command)),
            ("q", Values::Posture(q)),
            ("x", col(&|r| r.x[0])),
            ("y", col(&|r| r.x[1])),
            ("z", col(&|r| r.x[2])),
            ("state_delay", col(&|r| r.state_delay)),
            ("pose_delay", col(&|r| r.pose_delay)),
        ],
    )
    .with_context(|| format!("{file}: the ingested rows do not fit the ingest/samples contract"))?;
    let config_json = canonical_json(&config);
    let provenance = Provenance {
        table: SAMPLES.name.into(),
        stage: "ingest".into(),
        config: config_json.clone(),
        config_hash: sha256_hex(config_json.as_bytes()),
        inputs: [(file.clone(), input_hash)].into(),
        seed: 0,
        version: BABBLE_VERSION.into(),
        n_muscles: width,
        arm: "recording".into(),
    };
    let dir = args.out.join("ingest");
    let path = dir.join(SAMPLES.file_name());
    write_table(&path, &table, &provenance)?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut json = serde_json::to_value(&report)?;
    json["table"] = serde_json::Value::String(path.display().to_string());
    json["wall_seconds"] = serde_json::json!(elapsed);
    json["mb_per_s"] = serde_json::json!(bytes.len() as f64 / 1e6 / elapsed);
    json["messages_per_s"] = serde_json::json!(report.messages as f64 / elapsed);
    let text = serde_json::to_string_pretty(&json)?;
    std::fs::write(dir.join("report.json"), &text).with_context(|| format!("{}: cannot write", dir.display()))?;
    if args.json {
        println!("{text}");
        return Ok(());
    }
    if let Some(note) = &report.recovery {
        eprintln!("warning: {note}");
    }
    println!("{file}: {} ({} messages, {:.1} s of recording)", report.format, report.messages, report.seconds);
    for (topic, c) in &report.topics {
        let mark = if report.skipped_topics.contains(topic) { "  (skipped)" } else { "" };
        println!("  {topic:<28} {:<40} {:>9}{mark}", c.type_name, c.messages);
    }
    println!(
        "{} commands: {} rows, {} unmatched, {} rejected (activation mode or a missing muscle); \
         {} states and {} poses answered no command",
        report.commands,
        report.rows,
        report.unmatched_commands,
        report.rejected_commands,
        report.unused_states,
        report.unused_poses
    );
    println!("states and poses from {}; {} muscles", report.pose_source, width);
    println!(
        "{}  ({:.0} MB/s, {:.0} messages/s)",
        path.display(),
        bytes.len() as f64 / 1e6 / elapsed,
        report.messages as f64 / elapsed
    );
    Ok(())
}
