//! The live view on ROS: what a stage records beside the arm traffic, published as it
//! happens, so rviz or Foxglove (through rosbridge or foxglove_bridge) shows the run
//! while the arm moves.
//!
//! - markers (`visualization_msgs/MarkerArray`, latched): every marker babble has drawn,
//!   each by its namespace and id. A viewer that joins late receives one array with the
//!   latest version of every marker (the goal space, X_C, the whole cloud so far), not
//!   just the last update.
//! - events (`babble_msgs/Event`, and as `rosgraph_msgs/Log` lines on `/rosout`, the
//!   node log rqt_console and Foxglove's Log panel list), progress (`diagnostic_msgs/DiagnosticArray`,
//!   latched) and one `std_msgs/Float64` topic per metric (`<metrics>/error`, `…/sigma`).
//!
//! - a static transform (`tf2_msgs/TFMessage` on `/tf_static`, latched) from
//!   `tf_parent` (default `world`) to `base_link`, and a text marker that says what the
//!   colours mean.
//!
//! Publishing runs on its own thread behind a bounded queue: a viewer that stalls (a
//! frozen rviz, a slow link) costs dropped view messages, never a late arm command.

use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::thread::JoinHandle;

use babble_arm::Annotation;
use babble_log::ros1;

use crate::arm::RosConfig;
use crate::node::{Node, Publisher, RosError};

/// View messages waiting for the publishing thread; beyond this they are dropped.
const QUEUE: usize = 256;

type MarkerKey = (String, i32);

enum Outgoing {
    Markers(Vec<(MarkerKey, Vec<u8>)>),
    Event(Vec<u8>, Vec<u8>),
    Progress(Vec<u8>),
    Metric(String, Vec<u8>),
}

pub struct LiveTopics {
    tx: Option<SyncSender<Outgoing>>,
    worker: Option<JoinHandle<()>>,
    dropped: Arc<AtomicU64>,
}

struct Worker {
    node: Node,
    markers: Publisher,
    events: Publisher,
    rosout: Publisher,
    progress: Publisher,
    metrics_prefix: String,
    metrics: BTreeMap<String, Publisher>,
    /// The latest version of every marker drawn, for viewers that join later.
    drawn: BTreeMap<MarkerKey, Vec<u8>>,
    /// The static transform's topic, kept advertised while the view lives.
    _tf: Option<Publisher>,
}

/// The namespace of the legend marker.
pub const LEGEND_NS: &str = "legend";

/// What the marker colours mean (README, "Watching a live run").
pub const LEGEND: &str = "babble markers\n\
grey dots: positions reached (goal space; 1 cm cloud)\n\
blue: goals X_C\n\
orange, translucent: prototype spheres\n\
green: goals X_S (after the outlier cut)\n\
red: the current goal, and the goals CMA-ES explores\n\
yellow: the current target";

impl Worker {
    fn run(mut self, rx: Receiver<Outgoing>) {
        for m in rx {
            match m {
                Outgoing::Markers(parts) => {
                    let msg = ros1::marker_array(parts.iter().map(|(_, b)| b.as_slice()));
                    for (key, bytes) in parts {
                        self.drawn.insert(key, bytes);
                    }
                    let all = ros1::marker_array(self.drawn.values().map(Vec::as_slice));
                    self.markers.publish_with_latch(&msg, all);
                }
                Outgoing::Event(data, line) => {
                    self.events.publish(&data);
                    self.rosout.publish(&line);
                }
                Outgoing::Progress(data) => {
                    self.progress.publish(&data);
                }
                Outgoing::Metric(name, data) => {
                    if !self.metrics.contains_key(&name) {
                        let topic = format!("{}/{name}", self.metrics_prefix);
                        match self.node.advertise(&topic, &ros1::FLOAT64, false) {
                            Ok(p) => {
                                self.metrics.insert(name.clone(), p);
                            }
                            Err(e) => {
                                eprintln!("babble: cannot advertise {topic}: {e}");
                                continue;
                            }
                        }
                    }
                    self.metrics[&name].publish(&data);
                }
            }
        }
    }
}

impl LiveTopics {
    /// Advertise the view topics of `config` on `node`.
    pub fn advertise(node: &Node, config: &RosConfig) -> Result<Self, RosError> {
        // Latched, so a viewer that joins later still gets it, as long as the node lives.
        let tf = if config.tf_parent.is_empty() {
            None
        } else {
            let tf = node.advertise(&config.tf_static_topic, &ros1::TF_MESSAGE, true)?;
            tf.publish(&ros1::static_transform(0.0, &config.tf_parent, ros1::BASE_FRAME));
            Some(tf)
        };
        let worker = Worker {
            _tf: tf,
            node: node.clone(),
            markers: node.advertise(&config.markers_topic, &ros1::MARKER_ARRAY, true)?,
            events: node.advertise(&config.events_topic, &ros1::EVENT, false)?,
            rosout: node.advertise(&config.log_topic, &ros1::LOG, false)?,
            progress: node.advertise(&config.progress_topic, &ros1::DIAGNOSTIC_ARRAY, true)?,
            metrics_prefix: config.metrics_topic.trim_end_matches('/').to_string(),
            metrics: BTreeMap::new(),
            drawn: BTreeMap::new(),
        };
        let (tx, rx) = sync_channel(QUEUE);
        // What the marker colours mean, drawn beside the arm (and in the README).
        let legend = ros1::text_marker(LEGEND_NS, 0, [0.15, 0.3, -0.4], 0.012, [1.0, 1.0, 1.0, 0.9], LEGEND);
        let _ = tx.try_send(Outgoing::Markers(vec![((LEGEND_NS.to_string(), 0), legend)]));
        let worker = std::thread::Builder::new()
            .name("babble-live-view".into())
            .spawn(move || worker.run(rx))
            .map_err(|e| RosError::Io(format!("cannot start the live view thread: {e}")))?;
        Ok(LiveTopics { tx: Some(tx), worker: Some(worker), dropped: Arc::new(AtomicU64::new(0)) })
    }

    /// Publish `annotation` (stamped `t`, sequence `seq`, from `stage`). Never blocks.
    pub fn send(&self, seq: u32, t: f64, stage: &str, annotation: &Annotation) {
        let out = match annotation {
            Annotation::Event { name, data } => Outgoing::Event(
                ros1::event(seq, t, stage, name, data),
                ros1::event_log(seq, t, ros1::LOG_INFO, stage, name, data),
            ),
            Annotation::Spheres { ns, centres, radii, rgba } => Outgoing::Markers(
                ros1::sphere_specs(ns, centres, radii, *rgba)
                    .iter()
                    .map(|m| ((m.ns.to_string(), m.id), ros1::marker(seq, t, m)))
                    .collect(),
            ),
            Annotation::Points { ns, id, points, size, rgba } => {
                let spec = ros1::MarkerSpec::points(ns, *id, points, *size, *rgba);
                Outgoing::Markers(vec![((ns.to_string(), spec.id), ros1::marker(seq, t, &spec))])
            }
            Annotation::Progress(report) => Outgoing::Progress(ros1::progress(seq, t, report)),
            Annotation::Metric { name, value } => Outgoing::Metric(name.to_string(), ros1::float64(*value)),
            Annotation::Focus { .. } => return,
            Annotation::Rebase { reported } => {
                let data = babble_log::recorder::rebase_data(reported);
                let event = babble_log::recorder::REBASE_EVENT;
                Outgoing::Event(
                    ros1::event(seq, t, "arm", event, &data),
                    ros1::event_log(seq, t, ros1::LOG_WARN, "arm", event, &data),
                )
            }
        };
        if let Some(tx) = &self.tx
            && let Err(TrySendError::Full(_) | TrySendError::Disconnected(_)) = tx.try_send(out)
        {
            self.dropped.fetch_add(1, Ordering::Relaxed);
        }
    }

    /// View messages dropped because a viewer could not keep up.
    pub fn dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }
}

impl Drop for LiveTopics {
    /// Send what is queued (the stage's last markers and progress), then stop.
    fn drop(&mut self) {
        self.tx.take();
        if let Some(w) = self.worker.take() {
            let _ = w.join();
        }
        let dropped = self.dropped();
        if dropped > 0 {
            eprintln!("babble: {dropped} live view messages were dropped: a viewer could not keep up");
        }
    }
}
