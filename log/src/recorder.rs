//! Recording: a [`Plant`] wrapper that writes every interaction to an MCAP file as it
//! happens — the command (`/musculature/command`), the measured state
//! (`/musculature/state`) and the marker pose (`/hand_pose`) with the arm stack's own
//! ROS 1 types, plus the stage's events on `/babble/events` and its 3-D context on
//! `/babble/markers` (visualization_msgs/MarkerArray), its progress on
//! `/babble/progress` (diagnostic_msgs/DiagnosticArray) and its metrics on
//! `/babble/metrics/<name>` (std_msgs/Float64) — all `ros1msg` schemas
//! and `ros1` encoding, so Foxglove Studio and the `mcap` tools open them. Chunks are
//! zstd-compressed by a writer thread of the log's own; on a wall-clock arm they are
//! closed at least every second, so a crash loses at most the last second.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use babble_arm::{Annotation, ArmError, Clock, Observation, Plant};
use mcap::records::MessageHeader;
use mcap::{Compression, WriteOptions, Writer};

use crate::ros1::{self, MsgType};

/// Uncompressed bytes per chunk (about 200 commands of a simulated arm): what a killed
/// simulated run loses at most, and what `--resume` re-reads past.
const CHUNK_BYTES: u64 = 256 * 1024;

pub const COMMAND_TOPIC: &str = "/musculature/command";
pub const STATE_TOPIC: &str = "/musculature/state";
pub const POSE_TOPIC: &str = "/hand_pose";
pub const EVENT_TOPIC: &str = "/babble/events";
pub const MARKER_TOPIC: &str = "/babble/markers";
pub const PROGRESS_TOPIC: &str = "/babble/progress";
/// The stage's events again, as the ROS node log rqt_console and Foxglove's Log panel show.
pub const ROSOUT_TOPIC: &str = "/rosout";
/// Metrics go to `/babble/metrics/<name>` (std_msgs/Float64), one topic per metric.
pub const METRICS_PREFIX: &str = "/babble/metrics";
/// Name of the MCAP metadata record that says what wrote the log (stage, arm, segment).
pub const METADATA_NAME: &str = "babble";

#[derive(Debug, thiserror::Error)]
pub enum LogError {
    #[error("{file}: cannot write the log: {message}")]
    Write { file: String, message: String },
}

/// An error with every cause behind it: mcap's I/O error reads "I/O error from writing,
/// or reading a compression stream", and the disk's "No space left on device" is its source.
fn with_causes(e: &dyn std::error::Error) -> String {
    let mut out = e.to_string();
    let mut source = e.source();
    while let Some(cause) = source {
        let text = cause.to_string();
        if !out.contains(&text) {
            out.push_str(": ");
            out.push_str(&text);
        }
        source = cause.source();
    }
    out
}

struct Channels {
    command: u16,
    state: u16,
    pose: u16,
    event: u16,
    markers: u16,
    progress: u16,
    rosout: u16,
    /// Added when a metric is first logged.
    metrics: BTreeMap<String, u16>,
}

/// What the arm's thread hands the log's writer thread.
enum Job {
    Message {
        channel: u16,
        seq: u32,
        nanos: u64,
        data: Vec<u8>,
    },
    /// A channel added after the log started (a metric's), with the id the arm's thread
    /// has already given its messages.
    Channel {
        t: &'static MsgType,
        topic: String,
        id: u16,
    },
}

/// Messages go to the writer in batches of this many: one wake-up of the writer per
/// message cost more than the writing. A wall-clock arm's log sends each message at
/// once (it runs at a few hertz, and a crash should lose only what the disk has not seen).
const BATCH: usize = 256;

/// How many batches may wait for the writer: a few seconds of a slow disk, and a
/// bounded loss if the process is killed.
const QUEUE: usize = 16;

/// An MCAP log of arm interactions. Messages are encoded on the caller's thread and
/// written — framed, chunked, zstd-compressed — by a writer thread of the log's own, so
/// the experiment's loop does not wait for compression (a third of a simulated run's
/// work). One thread writes in order, so the file depends on the messages alone.
pub struct Log {
    path: PathBuf,
    sender: Option<std::sync::mpsc::SyncSender<Vec<Job>>>,
    /// Messages not yet handed to the writer.
    pending: Vec<Job>,
    /// Hand each message over at once (a wall-clock arm).
    unbatched: bool,
    writer: Option<std::thread::JoinHandle<Result<(), WriterError>>>,
    /// Set by the writer thread when a write fails; the next call reports it.
    failed: Arc<AtomicBool>,
    channels: Channels,
    /// The next channel id the writer will assign (ids are given in order of addition).
    next_channel: u16,
    seq: u32,
}

fn add(writer: &mut Writer<BufWriter<File>>, t: &MsgType, topic: &str) -> mcap::McapResult<u16> {
    let schema = writer.add_schema(t.name, "ros1msg", ros1::full_definition(t).as_bytes())?;
    let mut meta = BTreeMap::new();
    meta.insert("md5sum".to_string(), ros1::md5sum(t));
    writer.add_channel(schema, topic, "ros1", &meta)
}

/// Why the writer thread stopped writing.
#[derive(Debug, thiserror::Error)]
pub enum WriterError {
    /// The mcap crate's error with its causes (an I/O error says why: a full disk).
    #[error("{0}")]
    Mcap(String),
    #[error("channel {topic} was given id {added}, not the expected {id}")]
    ChannelId { topic: String, added: u16, id: u16 },
    #[error("the log's writer thread panicked")]
    Panicked,
}

/// The writer thread: every job in order, then the summary and footer. A wall-clock
/// arm's log closes a chunk at least every second, so a crash loses at most the last
/// second; a simulated arm's chunks close by size alone, so its logs are byte-identical
/// run to run.
fn write_jobs(
    mut writer: Writer<BufWriter<File>>,
    batches: std::sync::mpsc::Receiver<Vec<Job>>,
    timed_flush: bool,
    failed: &AtomicBool,
) -> Result<(), WriterError> {
    let mut last_flush = Instant::now();
    let mut run = || -> Result<(), WriterError> {
        let mcap = |e: mcap::McapError| WriterError::Mcap(with_causes(&e));
        for job in batches.iter().flatten() {
            match job {
                Job::Message { channel, seq, nanos, data } => {
                    let header =
                        MessageHeader { channel_id: channel, sequence: seq, log_time: nanos, publish_time: nanos };
                    writer.write_to_known_channel(&header, &data).map_err(mcap)?;
                    if timed_flush && last_flush.elapsed().as_secs_f64() >= 1.0 {
                        writer.flush().map_err(mcap)?;
                        last_flush = Instant::now();
                    }
                }
                Job::Channel { t, topic, id } => {
                    let added = add(&mut writer, t, &topic).map_err(mcap)?;
                    // mcap numbers channels in order of addition; were that to change,
                    // the messages already sent would name the wrong channel.
                    if added != id {
                        return Err(WriterError::ChannelId { topic, added, id });
                    }
                }
            }
        }
        writer.finish().map(|_| ()).map_err(mcap)
    };
    let done = run();
    if done.is_err() {
        failed.store(true, Ordering::Release);
    }
    done
}

impl Log {
    /// A new log at `path`, starting with a `babble` metadata record holding `metadata`
    /// (what wrote it: stage, stream, segment, the arm's description).
    pub fn create(path: &Path, timed_flush: bool, metadata: &BTreeMap<String, String>) -> Result<Self, LogError> {
        let err =
            |e: &dyn std::error::Error| LogError::Write { file: path.display().to_string(), message: with_causes(e) };
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| err(&e))?;
        }
        let file = File::create(path).map_err(|e| err(&e))?;
        // Compression runs on the writer thread itself (no zstd worker pool): the arm's
        // thread is the one that must not wait, and one more pool would compete with the
        // stages' own parallel work for the cores. Level 1 compresses these messages
        // within 1 % of level 3 at 1.5 times the speed (docs/performance.md).
        let mut writer = WriteOptions::new()
            .profile("ros1")
            .compression(Some(Compression::Zstd))
            .compression_level(1)
            .compression_threads(0)
            .chunk_size(Some(CHUNK_BYTES))
            .create(BufWriter::with_capacity(1 << 20, file))
            .map_err(|e| err(&e))?;
        let channels = Channels {
            command: add(&mut writer, &ros1::MUSCULATURE_COMMAND, COMMAND_TOPIC).map_err(|e| err(&e))?,
            state: add(&mut writer, &ros1::MUSCULATURE_STATE, STATE_TOPIC).map_err(|e| err(&e))?,
            pose: add(&mut writer, &ros1::POSE_STAMPED, POSE_TOPIC).map_err(|e| err(&e))?,
            event: add(&mut writer, &ros1::EVENT, EVENT_TOPIC).map_err(|e| err(&e))?,
            markers: add(&mut writer, &ros1::MARKER_ARRAY, MARKER_TOPIC).map_err(|e| err(&e))?,
            progress: add(&mut writer, &ros1::DIAGNOSTIC_ARRAY, PROGRESS_TOPIC).map_err(|e| err(&e))?,
            rosout: add(&mut writer, &ros1::LOG, ROSOUT_TOPIC).map_err(|e| err(&e))?,
            metrics: BTreeMap::new(),
        };
        writer
            .write_metadata(&mcap::records::Metadata { name: METADATA_NAME.into(), metadata: metadata.clone() })
            .map_err(|e| err(&e))?;
        // On disk now: a process killed before the first chunk fills still leaves a log
        // that says what it is, which --resume needs.
        writer.flush().map_err(|e| err(&e))?;
        let next_channel = channels.rosout + 1;
        let (sender, jobs) = std::sync::mpsc::sync_channel(QUEUE);
        let failed = Arc::new(AtomicBool::new(false));
        let flag = failed.clone();
        let thread = std::thread::Builder::new()
            .name("babble-log".into())
            .spawn(move || write_jobs(writer, jobs, timed_flush, &flag))
            .map_err(|e| err(&e))?;
        Ok(Log {
            path: path.to_path_buf(),
            sender: Some(sender),
            pending: Vec::with_capacity(BATCH),
            unbatched: timed_flush,
            writer: Some(thread),
            failed,
            channels,
            next_channel,
            seq: 0,
        })
    }

    fn error(&self, message: String) -> LogError {
        LogError::Write { file: self.path.display().to_string(), message }
    }

    /// The writer's error, once it has stopped (it has dropped its end of the queue).
    fn stopped(&mut self) -> LogError {
        match self.finish() {
            Err(e) => e,
            Ok(()) => self.error("already finished".into()),
        }
    }

    fn send(&mut self, job: Job) -> Result<(), LogError> {
        if self.failed.load(Ordering::Acquire) {
            return Err(self.stopped());
        }
        if self.sender.is_none() {
            return Err(self.error("already finished".into()));
        }
        self.pending.push(job);
        if self.unbatched || self.pending.len() >= BATCH { self.hand_over() } else { Ok(()) }
    }

    fn hand_over(&mut self) -> Result<(), LogError> {
        let batch = std::mem::replace(&mut self.pending, Vec::with_capacity(BATCH));
        match &self.sender {
            Some(sender) if batch.is_empty() || sender.send(batch).is_ok() => Ok(()),
            _ => Err(self.stopped()),
        }
    }

    fn write(&mut self, channel: u16, t: f64, data: Vec<u8>) -> Result<(), LogError> {
        let nanos = babble_arm::nanos(t);
        self.send(Job::Message { channel, seq: self.seq, nanos, data })
    }

    pub fn command(&mut self, t: f64, names: &[String], q: &[f64]) -> Result<(), LogError> {
        self.seq += 1;
        let data = ros1::musculature_command(self.seq, t, names, q);
        self.write(self.channels.command, t, data)
    }

    pub fn observation(&mut self, names: &[String], desired: &[f64], o: &Observation) -> Result<(), LogError> {
        let state = ros1::musculature_state(self.seq, o.t, names, desired, &o.q);
        self.write(self.channels.state, o.t, state)?;
        let pose = ros1::pose_stamped(self.seq, o.t, o.x);
        self.write(self.channels.pose, o.t, pose)
    }

    pub fn event(&mut self, t: f64, stage: &str, event: &str, data: &str) -> Result<(), LogError> {
        self.event_at(self.seq, t, stage, event, data)
    }

    /// An event stamped with command `seq` (the last one sent, or the next one).
    fn event_at(&mut self, seq: u32, t: f64, stage: &str, event: &str, data: &str) -> Result<(), LogError> {
        let msg = ros1::event(seq, t, stage, event, data);
        self.write(self.channels.event, t, msg)?;
        let level = match event {
            FAILURE_EVENT | INTRUDER_EVENT => ros1::LOG_ERROR,
            REBASE_EVENT => ros1::LOG_WARN,
            _ => ros1::LOG_INFO,
        };
        let line = ros1::event_log(seq, t, level, stage, event, data);
        self.write(self.channels.rosout, t, line)
    }

    /// The safety layer re-based on what the arm reports holding, before the next command.
    pub fn rebase(&mut self, t: f64, reported: &[f64]) -> Result<(), LogError> {
        self.event_at(self.seq + 1, t, "arm", REBASE_EVENT, &rebase_data(reported))
    }

    pub fn spheres(
        &mut self,
        t: f64,
        ns: &str,
        centres: &[[f64; 3]],
        radii: &[f64],
        rgba: [f32; 4],
    ) -> Result<(), LogError> {
        let msg = ros1::sphere_markers(self.seq, t, ns, centres, radii, rgba);
        self.write(self.channels.markers, t, msg)
    }

    /// One cloud chunk (a POINTS marker).
    pub fn points(
        &mut self,
        t: f64,
        ns: &str,
        id: u32,
        points: &[[f64; 3]],
        size: f64,
        rgba: [f32; 4],
    ) -> Result<(), LogError> {
        let spec = ros1::MarkerSpec::points(ns, id, points, size, rgba);
        let msg = ros1::marker_array([ros1::marker(self.seq, t, &spec).as_slice()]);
        self.write(self.channels.markers, t, msg)
    }

    pub fn progress(&mut self, t: f64, report: &babble_arm::ProgressReport) -> Result<(), LogError> {
        let msg = ros1::progress(self.seq, t, report);
        self.write(self.channels.progress, t, msg)
    }

    pub fn metric(&mut self, t: f64, name: &str, value: f64) -> Result<(), LogError> {
        let channel = match self.channels.metrics.get(name) {
            Some(c) => *c,
            None => {
                let topic = format!("{METRICS_PREFIX}/{name}");
                let c = self.next_channel;
                self.send(Job::Channel { t: &ros1::FLOAT64, topic, id: c })?;
                self.next_channel += 1;
                self.channels.metrics.insert(name.to_string(), c);
                c
            }
        };
        self.write(channel, t, ros1::float64(value))
    }

    /// Wait for the writer to write everything sent and the summary and footer; the file
    /// is complete after this.
    pub fn finish(&mut self) -> Result<(), LogError> {
        if !self.pending.is_empty() && self.sender.is_some() && !self.failed.load(Ordering::Acquire) {
            let batch = std::mem::take(&mut self.pending);
            let _ = self.sender.as_ref().map(|s| s.send(batch));
        }
        self.sender = None;
        if let Some(thread) = self.writer.take() {
            let done = thread.join().unwrap_or(Err(WriterError::Panicked));
            done.map_err(|e| self.error(e.to_string()))?;
        }
        Ok(())
    }
}

impl Drop for Log {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

/// A plant whose every command and observation is logged.
pub struct RecordingPlant {
    inner: Box<dyn Plant>,
    log: Log,
    stage: String,
    names: Vec<String>,
    /// Robot time of the last observation: the command's stamp (it is sent then).
    t: f64,
}

impl RecordingPlant {
    /// Record `inner` to `path` for `stage`; `metadata` goes into the log's `babble` record.
    pub fn new(
        inner: Box<dyn Plant>,
        path: &Path,
        stage: &str,
        metadata: &BTreeMap<String, String>,
    ) -> Result<Self, LogError> {
        let names = inner.info().muscles.iter().map(|m| m.name.clone()).collect();
        let log = Log::create(path, inner.clock() == Clock::Wall, metadata)?;
        Ok(RecordingPlant { inner, log, stage: stage.into(), names, t: 0.0 })
    }

    /// Drive the plant without logging: a resumed stage brings a simulated arm to the
    /// state its recorded prefix left it in (that prefix is already in an earlier segment).
    pub fn apply_unlogged(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        let o = self.inner.apply(command)?;
        self.t = o.t;
        Ok(o)
    }

    /// Continue the log's clock from a replayed prefix.
    pub fn set_time(&mut self, t: f64) {
        self.t = t;
    }
}

fn lost(e: LogError) -> ArmError {
    ArmError::Recording(e.to_string())
}

impl babble_arm::PlantLayer for RecordingPlant {
    fn inner(&self) -> &dyn Plant {
        &*self.inner
    }

    fn inner_mut(&mut self) -> &mut dyn Plant {
        &mut *self.inner
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        self.log.command(self.t, &self.names, command).map_err(lost)?;
        let o = self.inner.apply(command);
        match &o {
            Ok(obs) => {
                self.t = obs.t;
                self.log.observation(&self.names, command, obs).map_err(lost)?;
            }
            Err(ArmError::Intruder { nodes, .. }) => {
                let data = serde_json::json!({ "error": o.as_ref().err().map(|e| e.to_string()), "nodes": nodes });
                self.log.event(self.t, "arm", INTRUDER_EVENT, &data.to_string()).map_err(lost)?;
            }
            Err(e) => {
                let data = format!("{{\"error\":{:?}}}", e.to_string());
                self.log.event(self.t, "arm", FAILURE_EVENT, &data).map_err(lost)?;
            }
        }
        o
    }

    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        match annotation {
            Annotation::Event { name, data } => self.log.event(self.t, &self.stage, name, data),
            Annotation::Spheres { ns, centres, radii, rgba } => self.log.spheres(self.t, ns, centres, radii, *rgba),
            Annotation::Points { ns, id, points, size, rgba } => self.log.points(self.t, ns, *id, points, *size, *rgba),
            Annotation::Metric { name, value } => self.log.metric(self.t, name, *value),
            Annotation::Progress(report) => self.log.progress(self.t, report),
            // A hint for the view above: what it draws of it arrives as spheres.
            Annotation::Focus { .. } => Ok(()),
            Annotation::Rebase { reported } => self.log.rebase(self.t, reported),
        }
        .map_err(lost)?;
        self.inner.annotate(annotation)
    }
}

/// The event a recording plant logs when a command fails (its data: `{"error": "…"}`).
pub const FAILURE_EVENT: &str = "failure";

/// The failure a recording plant logs when another node published the command topic
/// while this run drove the arm (its data: `{"error": "…", "nodes": ["/name", …]}`).
pub const INTRUDER_EVENT: &str = "intruder";

/// The event a recording plant logs, stamped with the next command's seq, when the arm
/// reported holding something other than the last command and the safety layer bounded
/// that command from the report (its data: `{"reported": [MPa…]}`).
pub const REBASE_EVENT: &str = "rebase";

/// [`REBASE_EVENT`]'s data, as the log and the live view carry it.
pub fn rebase_data(reported: &[f64]) -> String {
    serde_json::json!({ "reported": reported }).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_arm::{SimArm, SimParams};

    /// /dev/full answers every write with ENOSPC: the log's error says so.
    #[test]
    fn a_full_disk_is_named_in_the_logs_error() {
        let full = Path::new("/dev/full");
        if !full.exists() {
            return;
        }
        let e = match Log::create(full, false, &BTreeMap::new()) {
            Err(e) => e.to_string(),
            Ok(mut log) => {
                let mut e = None;
                for k in 0..100_000 {
                    if let Err(err) = log.command(k as f64, &["m".into()], &[0.1]) {
                        e = Some(err);
                        break;
                    }
                }
                e.map(|e| e.to_string()).unwrap_or_else(|| log.finish().unwrap_err().to_string())
            }
        };
        assert!(e.contains("No space left on device"), "{e}");
    }

    /// Channels added once the writer runs (metrics) get the ids the writer gives them,
    /// in order, and everything sent before `finish` is in the file.
    #[test]
    fn metrics_added_late_land_on_their_own_topics() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("arm.mcap");
        let mut log = Log::create(&path, false, &BTreeMap::new()).unwrap();
        for k in 0..1000 {
            log.command(k as f64, &["m".into()], &[0.1]).unwrap();
            log.metric(k as f64, if k % 2 == 0 { "even" } else { "odd" }, k as f64).unwrap();
        }
        log.metric(1000.0, "last", 1.0).unwrap();
        log.finish().unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let mut values: BTreeMap<String, Vec<f64>> = BTreeMap::new();
        for m in mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            if m.channel.topic.starts_with(METRICS_PREFIX) {
                assert_eq!(m.channel.schema.as_ref().unwrap().name, "std_msgs/Float64");
                let v = f64::from_le_bytes(m.data[..8].try_into().unwrap());
                values.entry(m.channel.topic.clone()).or_default().push(v);
            }
        }
        assert_eq!(values.len(), 3);
        assert_eq!(values["/babble/metrics/even"], (0..1000).step_by(2).map(f64::from).collect::<Vec<_>>());
        assert_eq!(values["/babble/metrics/odd"], (1..1000).step_by(2).map(f64::from).collect::<Vec<_>>());
        assert_eq!(values["/babble/metrics/last"], vec![1.0]);
    }

    #[test]
    fn every_interaction_is_in_the_log_with_ros1_schemas() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("arm.mcap");
        {
            let sim = SimArm::new("paper", SimParams::paper(), 1);
            let mut plant = RecordingPlant::new(Box::new(sim), &path, "test", &BTreeMap::new()).unwrap();
            for _ in 0..5 {
                plant.apply(&[0.2; 24]).unwrap();
            }
        }
        let bytes = std::fs::read(&path).unwrap();
        let mut topics: BTreeMap<String, usize> = BTreeMap::new();
        for m in mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            assert_eq!(m.channel.message_encoding, "ros1");
            let schema = m.channel.schema.as_ref().unwrap();
            assert_eq!(schema.encoding, "ros1msg");
            assert_eq!(m.channel.metadata["md5sum"].len(), 32);
            *topics.entry(m.channel.topic.clone()).or_default() += 1;
        }
        assert_eq!(topics[COMMAND_TOPIC], 5);
        assert_eq!(topics[STATE_TOPIC], 5);
        assert_eq!(topics[POSE_TOPIC], 5);
        let summary = mcap::Summary::read(&bytes).unwrap().expect("a finished file has a summary");
        assert_eq!(summary.stats.unwrap().message_count, 15);
    }
}
