use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::{Args, Subcommand};

#[derive(Args)]
pub struct LogArgs {
    #[command(subcommand)]
    command: LogCommand,
}

#[derive(Subcommand)]
enum LogCommand {
    /// Topics, types and message counts of a recording (.mcap or .bag), and whether it is complete.
    Info {
        file: PathBuf,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Write a synthetic arm-stack recording (state and pose at 100 Hz, commands at 5 Hz).
    Synth {
        #[arg(long)]
        out: PathBuf,
        /// Length of the recording in minutes.
        #[arg(long, default_value_t = 120.0)]
        minutes: f64,
        #[arg(long, default_value_t = 24)]
        muscles: usize,
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
}

pub fn run(args: LogArgs) -> Result<()> {
    match args.command {
        LogCommand::Info { file, json } => {
            let mut topics: std::collections::BTreeMap<String, (String, u64, u64, u64)> = Default::default();
            let mut md5: std::collections::BTreeMap<String, Option<String>> = Default::default();
            let summary = babble_log::read::scan_file(&file, &mut |m| {
                if !md5.contains_key(&m.channel.topic) {
                    md5.insert(m.channel.topic.clone(), m.channel.md5sum.clone());
                }
                let e =
                    topics.entry(m.channel.topic.clone()).or_insert((m.channel.type_name.clone(), 0, m.log_time, 0));
                e.1 += 1;
                e.3 = m.log_time;
                Ok(())
            })?;
            let name = file.display().to_string();
            if json {
                let t: serde_json::Map<String, serde_json::Value> = topics
                    .iter()
                    .map(|(k, (ty, n, a, b))| {
                        let md5 = md5.get(k).cloned().flatten();
                        (k.clone(), serde_json::json!({ "type": ty, "md5sum": md5, "messages": n, "first_ns": a, "last_ns": b }))
                    })
                    .collect();
                let meta: serde_json::Map<String, serde_json::Value> = summary
                    .metadata
                    .iter()
                    .map(|(n, m)| (n.clone(), serde_json::to_value(m).expect("strings")))
                    .collect();
                println!(
                    "{}",
                    serde_json::to_string_pretty(&serde_json::json!({
                        "file": name, "format": summary.format, "messages": summary.messages, "topics": t,
                        "metadata": meta, "recovery": summary.recovery_note(&name),
                    }))?
                );
                return Ok(());
            }
            println!("{name}: {}, {} messages", summary.format, summary.messages);
            for (topic, (ty, n, a, b)) in &topics {
                let span = (*b as f64 - *a as f64) / 1e9;
                println!("  {topic:<28} {ty:<40} {n:>9}  {span:>9.1} s");
            }
            for (n, m) in &summary.metadata {
                println!("  metadata {n}: {}", m.keys().cloned().collect::<Vec<_>>().join(", "));
            }
            match summary.recovery_note(&name) {
                Some(note) => println!("{note}"),
                None => println!("complete"),
            }
        }
        LogCommand::Synth { out, minutes, muscles, seed } => {
            let f = std::fs::File::create(&out).with_context(|| format!("{}: cannot create", out.display()))?;
            let n = babble_log::synth::write_arm_stack(std::io::BufWriter::new(f), minutes * 60.0, muscles, seed)
                .with_context(|| format!("{}: cannot write", out.display()))?;
            println!("{}: {n} messages, {minutes} min", out.display());
        }
    }
    Ok(())
}
