//! A small ROS 1 node: registers with the master over XML-RPC, serves the slave API
//! other nodes call (requestTopic, publisherUpdate, …), publishes and subscribes over
//! TCPROS with the connection headers and md5sum checks rospy and roscpp expect.
//! Blocking sockets and one thread per connection: a handful of topics at 100 Hz.

use std::collections::{BTreeMap, BTreeSet};
use std::net::{TcpListener, TcpStream, ToSocketAddrs};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use babble_log::ros1::{self, MsgType};

use crate::tcpros;
use crate::xmlrpc::{self, Value};

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RosError {
    #[error("ROS master {master}: {message}")]
    Master { master: String, message: String },
    #[error("{0}")]
    Io(String),
}

#[derive(Debug, Clone)]
pub struct NodeConfig {
    /// e.g. `http://127.0.0.1:11311`
    pub master_uri: String,
    /// Node name, e.g. `/babble`.
    pub name: String,
    /// Address to bind and advertise (loopback by default: nothing leaves the machine).
    pub host: String,
    /// For XML-RPC calls and TCPROS handshakes.
    pub timeout: Duration,
}

/// One message as it arrived.
#[derive(Debug, Clone)]
pub struct Received {
    pub at: Instant,
    pub data: Vec<u8>,
}

struct PubState {
    topic: String,
    ty: &'static MsgType,
    port: u16,
    latched: bool,
    conns: Mutex<Vec<Arc<Outbox>>>,
    last: Mutex<Option<Vec<u8>>>,
    /// The Publisher was dropped: later subscribers are turned away.
    gone: AtomicBool,
}

/// Messages a publisher owes one subscriber, written by that subscriber's own thread:
/// a subscriber that stops reading fills its socket and then its queue, whose oldest
/// messages give way, and never delays the publisher or the other subscribers.
struct Outbox {
    queue: Mutex<Queue>,
    ready: std::sync::Condvar,
    /// For closing a connection whose writer is blocked on a full socket.
    stream: TcpStream,
}

#[derive(Default)]
struct Queue {
    messages: std::collections::VecDeque<Arc<[u8]>>,
    /// The connection failed (the subscriber went away): nothing more is written.
    closed: bool,
    /// The publisher is gone: write what is queued, then close.
    finishing: bool,
    /// Messages given up for this subscriber because it did not keep up.
    dropped: u64,
}

/// Messages held for one subscriber before its oldest are dropped: 100, a second of a
/// 100 Hz state topic, twenty seconds of 5 Hz commands.
pub const SUBSCRIBER_QUEUE: usize = 100;

impl Outbox {
    /// Queue `data`; false once the connection is gone.
    fn push(&self, data: &Arc<[u8]>) -> bool {
        let mut q = self.queue.lock().expect("no panics under the lock");
        if q.closed {
            return false;
        }
        if q.messages.len() >= SUBSCRIBER_QUEUE {
            q.messages.pop_front();
            q.dropped += 1;
        }
        q.messages.push_back(data.clone());
        self.ready.notify_one();
        true
    }

    /// Write what is queued (a second at most for a subscriber that does not read), then close.
    fn finish(&self) {
        let _ = self.stream.set_write_timeout(Some(Duration::from_secs(1)));
        self.queue.lock().expect("no panics under the lock").finishing = true;
        self.ready.notify_one();
    }

    fn is_open(&self) -> bool {
        !self.queue.lock().expect("no panics under the lock").closed
    }

    /// The writer: one subscriber's messages in order, until either side closes.
    fn write_all(&self, mut stream: TcpStream) {
        loop {
            let next = {
                let mut q = self.queue.lock().expect("no panics under the lock");
                loop {
                    if q.closed {
                        return;
                    }
                    if let Some(m) = q.messages.pop_front() {
                        break Some(m);
                    }
                    if q.finishing {
                        break None;
                    }
                    q = self.ready.wait(q).expect("no panics under the lock");
                }
            };
            let written = next.is_some_and(|m| tcpros::write_message(&mut stream, &m).is_ok());
            if !written {
                self.queue.lock().expect("no panics under the lock").closed = true;
                let _ = stream.shutdown(std::net::Shutdown::Both);
                return;
            }
        }
    }
}

struct SubState {
    topic: String,
    ty: &'static MsgType,
    tx: Mutex<Sender<Received>>,
    /// Publisher APIs with a live connection.
    connected: Mutex<BTreeSet<String>>,
    live: Arc<AtomicUsize>,
    /// Set for a topic this node publishes itself and watches for other drivers: its
    /// own API is not connected to, messages are not forwarded, and any other publisher
    /// is noted here.
    watch: Option<Arc<ForeignPublishers>>,
}

/// Other publishers of a topic this node publishes, as they became known: their API
/// (from the master's publisher list) and, once connected, their `callerid`.
#[derive(Debug, Default)]
pub struct ForeignPublishers {
    seen: Mutex<Vec<Foreign>>,
    any: AtomicBool,
}

/// One other publisher of a watched topic.
#[derive(Debug, Clone, PartialEq)]
pub struct Foreign {
    /// Its XML-RPC API, as the master listed it.
    pub api: String,
    /// Its node name, from its TCPROS header (None until it answered).
    pub callerid: Option<String>,
    /// Whether a message of it arrived.
    pub heard: bool,
    /// When it was first listed.
    pub at: Instant,
}

impl ForeignPublishers {
    /// Whether any other publisher has been seen (cheap: checked before every command).
    pub fn any(&self) -> bool {
        self.any.load(Ordering::SeqCst)
    }

    pub fn seen(&self) -> Vec<Foreign> {
        self.seen.lock().expect("no panics under the lock").clone()
    }

    fn note(&self, api: &str, update: impl FnOnce(&mut Foreign)) {
        let mut seen = self.seen.lock().expect("no panics under the lock");
        let i = match seen.iter().position(|f| f.api == api) {
            Some(i) => i,
            None => {
                seen.push(Foreign { api: api.to_string(), callerid: None, heard: false, at: Instant::now() });
                seen.len() - 1
            }
        };
        update(&mut seen[i]);
        self.any.store(true, Ordering::SeqCst);
    }
}

struct Inner {
    name: String,
    master: String,
    host: String,
    api: String,
    timeout: Duration,
    pubs: Mutex<BTreeMap<String, Arc<PubState>>>,
    subs: Mutex<BTreeMap<String, Arc<SubState>>>,
    shutdown: AtomicBool,
    /// Why the master told this node to shut down (its `shutdown` call), once it did.
    told_to_shut_down: Mutex<Option<String>>,
}

#[derive(Clone)]
pub struct Node {
    inner: Arc<Inner>,
}

pub struct Publisher {
    state: Arc<PubState>,
}

impl Publisher {
    /// Queue `data` for every connected subscriber (never blocking on any of them);
    /// returns how many are connected.
    pub fn publish(&self, data: &[u8]) -> usize {
        if self.state.latched {
            *self.state.last.lock().expect("no panics under the lock") = Some(data.to_vec());
        }
        self.queue(data)
    }

    /// Send `data` to every connected subscriber, and give subscribers that connect later
    /// `latch` instead of the last message (a latched topic whose messages are updates).
    pub fn publish_with_latch(&self, data: &[u8], latch: Vec<u8>) -> usize {
        *self.state.last.lock().expect("no panics under the lock") = Some(latch);
        self.queue(data)
    }

    fn queue(&self, data: &[u8]) -> usize {
        let data: Arc<[u8]> = Arc::from(data);
        let mut conns = self.state.conns.lock().expect("no panics under the lock");
        conns.retain(|c| c.push(&data));
        conns.len()
    }

    pub fn subscribers(&self) -> usize {
        let mut conns = self.state.conns.lock().expect("no panics under the lock");
        conns.retain(|c| c.is_open());
        conns.len()
    }

    /// Messages dropped so far for subscribers that did not keep up (connected ones).
    pub fn dropped(&self) -> u64 {
        let conns = self.state.conns.lock().expect("no panics under the lock");
        conns.iter().map(|c| c.queue.lock().expect("no panics under the lock").dropped).sum()
    }

    pub fn topic(&self) -> &str {
        &self.state.topic
    }
}

impl Drop for Publisher {
    /// Its subscribers get what was published, then the connections close.
    fn drop(&mut self) {
        let mut conns = self.state.conns.lock().expect("no panics under the lock");
        self.state.gone.store(true, Ordering::SeqCst);
        for c in conns.drain(..) {
            c.finish();
        }
    }
}

/// Node names per topic, as the master lists them.
pub type TopicNodes = BTreeMap<String, Vec<String>>;

/// Messages of one topic, and how many publishers are connected right now.
pub struct Subscription {
    pub rx: Receiver<Received>,
    live: Arc<AtomicUsize>,
}

impl Subscription {
    pub fn publishers(&self) -> usize {
        self.live.load(Ordering::SeqCst)
    }
}

fn ok(v: Value) -> Value {
    Value::Array(vec![Value::Int(1), Value::from(""), v])
}

fn err(msg: &str) -> Value {
    Value::Array(vec![Value::Int(-1), Value::from(msg), Value::Int(0)])
}

impl Node {
    pub fn start(config: &NodeConfig) -> Result<Node, RosError> {
        let listener = TcpListener::bind((config.host.as_str(), 0))
            .map_err(|e| RosError::Io(format!("cannot listen on {}: {e}", config.host)))?;
        let port = listener.local_addr().map_err(|e| RosError::Io(e.to_string()))?.port();
        let inner = Arc::new(Inner {
            name: config.name.clone(),
            master: config.master_uri.clone(),
            host: config.host.clone(),
            api: format!("http://{}:{port}/", config.host),
            timeout: config.timeout,
            pubs: Mutex::new(BTreeMap::new()),
            subs: Mutex::new(BTreeMap::new()),
            shutdown: AtomicBool::new(false),
            told_to_shut_down: Mutex::new(None),
        });
        let weak = Arc::downgrade(&inner);
        std::thread::spawn(move || {
            xmlrpc::serve(listener, move |method, params| match weak.upgrade() {
                Some(inner) => slave(&inner, method, params),
                None => err("node is shut down"),
            })
        });
        let node = Node { inner };
        node.master_call("getPid", vec![Value::from(config.name.as_str())])?;
        Ok(node)
    }

    pub fn name(&self) -> &str {
        &self.inner.name
    }

    pub fn api(&self) -> &str {
        &self.inner.api
    }

    /// registerPublisher / registerSubscriber: this node's name, the topic, its type
    /// and this node's API.
    fn register(&self, method: &str, topic: &str, ty: &MsgType) -> Result<Value, RosError> {
        let (name, api) = (self.inner.name.as_str(), self.inner.api.as_str());
        self.master_call(method, vec![Value::from(name), Value::from(topic), Value::from(ty.name), Value::from(api)])
    }

    fn master_call(&self, method: &str, params: Vec<Value>) -> Result<Value, RosError> {
        let master = self.inner.master.clone();
        let v = xmlrpc::call(&master, method, &params, self.inner.timeout)
            .map_err(|e| RosError::Master { master: master.clone(), message: e.to_string() })?;
        let a = v.as_array().unwrap_or(&[]);
        match (a.first().and_then(Value::as_i32), a.get(2)) {
            (Some(1), Some(v)) => Ok(v.clone()),
            _ => Err(RosError::Master { master, message: format!("{method} was refused: {v:?}") }),
        }
    }

    /// The nodes the master lists as publishers of `topic` (getSystemState).
    pub fn publishers_of(&self, topic: &str) -> Result<Vec<String>, RosError> {
        let state = self.master_call("getSystemState", vec![Value::from(self.inner.name.as_str())])?;
        let publishers = state.as_array().and_then(|a| a.first()).and_then(Value::as_array).unwrap_or(&[]);
        Ok(publishers
            .iter()
            .filter_map(Value::as_array)
            .filter(|entry| entry.first().and_then(Value::as_str) == Some(topic))
            .flat_map(|entry| entry.get(1).and_then(Value::as_array).unwrap_or(&[]).iter())
            .filter_map(|n| n.as_str().map(String::from))
            .collect())
    }

    /// Publishers and subscribers of every topic, by topic (getSystemState).
    pub fn system_state(&self) -> Result<(TopicNodes, TopicNodes), RosError> {
        let state = self.master_call("getSystemState", vec![Value::from(self.inner.name.as_str())])?;
        let part = |k: usize| -> TopicNodes {
            let entries = state.as_array().and_then(|a| a.get(k)).and_then(Value::as_array).unwrap_or(&[]);
            entries
                .iter()
                .filter_map(Value::as_array)
                .filter_map(|e| {
                    let topic = e.first()?.as_str()?.to_string();
                    let nodes = e.get(1)?.as_array()?.iter().filter_map(|n| n.as_str().map(String::from)).collect();
                    Some((topic, nodes))
                })
                .collect()
        };
        Ok((part(0), part(1)))
    }

    /// The type of every topic the master knows (getTopicTypes).
    pub fn topic_types(&self) -> Result<BTreeMap<String, String>, RosError> {
        let types = self.master_call("getTopicTypes", vec![Value::from(self.inner.name.as_str())])?;
        Ok(types
            .as_array()
            .unwrap_or(&[])
            .iter()
            .filter_map(Value::as_array)
            .filter_map(|e| Some((e.first()?.as_str()?.to_string(), e.get(1)?.as_str()?.to_string())))
            .collect())
    }

    /// The API of the node registered as `name`, if one is (lookupNode).
    pub fn lookup_node(&self, name: &str) -> Result<Option<String>, RosError> {
        let master = self.inner.master.clone();
        let params = [Value::from(self.inner.name.as_str()), Value::from(name)];
        let v = xmlrpc::call(&master, "lookupNode", &params, self.inner.timeout)
            .map_err(|e| RosError::Master { master, message: e.to_string() })?;
        let a = v.as_array().unwrap_or(&[]);
        Ok(match (a.first().and_then(Value::as_i32), a.get(2).and_then(Value::as_str)) {
            (Some(1), Some(api)) => Some(api.to_string()),
            _ => None,
        })
    }

    /// Why the master told this node to shut down, if it has (e.g. another node
    /// registered under the same name).
    pub fn shutdown_reason(&self) -> Option<String> {
        self.inner.told_to_shut_down.lock().expect("no panics under the lock").clone()
    }

    /// Whether the master answers.
    pub fn master_alive(&self) -> bool {
        self.master_call("getPid", vec![Value::from(self.inner.name.as_str())]).is_ok()
    }

    pub fn advertise(&self, topic: &str, ty: &'static MsgType, latched: bool) -> Result<Publisher, RosError> {
        let listener = TcpListener::bind((self.inner.host.as_str(), 0))
            .map_err(|e| RosError::Io(format!("cannot listen for {topic}: {e}")))?;
        let port = listener.local_addr().map_err(|e| RosError::Io(e.to_string()))?.port();
        let state = Arc::new(PubState {
            topic: topic.into(),
            ty,
            port,
            latched,
            conns: Mutex::new(Vec::new()),
            last: Mutex::new(None),
            gone: AtomicBool::new(false),
        });
        let accept_state = state.clone();
        let name = self.inner.name.clone();
        let timeout = self.inner.timeout;
        std::thread::spawn(move || {
            for stream in listener.incoming().flatten() {
                let s = accept_state.clone();
                let name = name.clone();
                std::thread::spawn(move || accept_subscriber(stream, &s, &name, timeout));
            }
        });
        self.inner.pubs.lock().expect("no panics under the lock").insert(topic.into(), state.clone());
        self.register("registerPublisher", topic, ty)?;
        Ok(Publisher { state })
    }

    pub fn subscribe(&self, topic: &str, ty: &'static MsgType) -> Result<Subscription, RosError> {
        self.subscribe_with(topic, ty, None)
    }

    /// Watch a topic this node publishes for any other publisher, for as long as the
    /// node lives: this node subscribes to it, so the master tells it of every publisher
    /// that registers (publisherUpdate), and it connects to each one other than itself,
    /// which names the node (`callerid`) and hears whether it sends. Nothing it publishes
    /// is forwarded anywhere.
    pub fn watch_publishers(&self, topic: &str, ty: &'static MsgType) -> Result<Arc<ForeignPublishers>, RosError> {
        let watch = Arc::new(ForeignPublishers::default());
        self.subscribe_with(topic, ty, Some(watch.clone()))?;
        Ok(watch)
    }

    fn subscribe_with(
        &self,
        topic: &str,
        ty: &'static MsgType,
        watch: Option<Arc<ForeignPublishers>>,
    ) -> Result<Subscription, RosError> {
        let (tx, rx) = channel();
        let live = Arc::new(AtomicUsize::new(0));
        let state = Arc::new(SubState {
            topic: topic.into(),
            ty,
            tx: Mutex::new(tx),
            connected: Mutex::new(BTreeSet::new()),
            live: live.clone(),
            watch,
        });
        self.inner.subs.lock().expect("no panics under the lock").insert(topic.into(), state.clone());
        let publishers = self.register("registerSubscriber", topic, ty)?;
        connect_publishers(&self.inner, &state, &publishers);
        Ok(Subscription { rx, live })
    }

    /// Call a service whose request is empty (std_srvs/Empty or Trigger, as an arm
    /// stack's `/emergency_stop` is): look it up on the master, send the request over
    /// TCPROS, and return whether it answered ok. The md5sum `*` accepts either type.
    pub fn call_empty_service(&self, service: &str) -> Result<(), RosError> {
        let uri =
            self.master_call("lookupService", vec![Value::from(self.inner.name.as_str()), Value::from(service)])?;
        let uri = uri.as_str().ok_or_else(|| RosError::Io(format!("{service}: the master gave no URI")))?.to_string();
        let addr = uri
            .strip_prefix("rosrpc://")
            .and_then(|hp| hp.trim_end_matches('/').to_socket_addrs().ok())
            .and_then(|mut a| a.next())
            .ok_or_else(|| RosError::Io(format!("{service}: cannot resolve {uri}")))?;
        let io = |e: std::io::Error| RosError::Io(format!("{service} at {uri}: {e}"));
        let mut stream = TcpStream::connect_timeout(&addr, self.inner.timeout).map_err(io)?;
        stream.set_read_timeout(Some(self.inner.timeout)).map_err(io)?;
        tcpros::write_header(
            &mut stream,
            &[("callerid", self.inner.name.as_str()), ("service", service), ("md5sum", "*")],
        )
        .map_err(io)?;
        let header = tcpros::read_header(&mut stream).map_err(io)?;
        if let Some(e) = header.get("error") {
            return Err(RosError::Io(format!("{service} refused the call: {e}")));
        }
        tcpros::write_message(&mut stream, &[]).map_err(io)?;
        let mut ok = [0u8; 1];
        std::io::Read::read_exact(&mut stream, &mut ok).map_err(io)?;
        let body = tcpros::read_message(&mut stream).map_err(io)?;
        if ok[0] != 1 {
            return Err(RosError::Io(format!("{service} failed: {}", String::from_utf8_lossy(&body))));
        }
        Ok(())
    }

    /// Unregister everything from the master (best effort: it may be gone).
    pub fn shutdown(&self) {
        if self.inner.shutdown.swap(true, Ordering::SeqCst) {
            return;
        }
        let name = Value::from(self.inner.name.as_str());
        let api = Value::from(self.inner.api.as_str());
        let pubs: Vec<String> = self.inner.pubs.lock().expect("no panics under the lock").keys().cloned().collect();
        for t in pubs {
            let _ = self.master_call("unregisterPublisher", vec![name.clone(), Value::from(t), api.clone()]);
        }
        let subs: Vec<String> = self.inner.subs.lock().expect("no panics under the lock").keys().cloned().collect();
        for t in subs {
            let _ = self.master_call("unregisterSubscriber", vec![name.clone(), Value::from(t), api.clone()]);
        }
    }
}

fn accept_subscriber(mut stream: TcpStream, s: &PubState, name: &str, timeout: Duration) {
    let _ = stream.set_read_timeout(Some(timeout));
    let Ok(header) = tcpros::read_header(&mut stream) else { return };
    let md5 = ros1::md5sum(s.ty);
    let theirs = header.get("md5sum").map(String::as_str).unwrap_or("");
    if theirs != md5 && theirs != "*" {
        let msg =
            format!("{name}: md5sum mismatch on {}: {} is {md5}, the subscriber has {theirs}", s.topic, s.ty.name);
        let _ = tcpros::write_header(&mut stream, &[("error", &msg)]);
        return;
    }
    let definition = ros1::full_definition(s.ty);
    let latching = if s.latched { "1" } else { "0" };
    let reply = [
        ("callerid", name),
        ("md5sum", md5.as_str()),
        ("type", s.ty.name),
        ("message_definition", definition.as_str()),
        ("latching", latching),
        ("topic", s.topic.as_str()),
    ];
    if tcpros::write_header(&mut stream, &reply).is_err() {
        return;
    }
    let _ = stream.set_nodelay(true);
    let _ = stream.set_read_timeout(None);
    let Ok(handle) = stream.try_clone() else { return };
    let outbox = Arc::new(Outbox { queue: Mutex::default(), ready: std::sync::Condvar::new(), stream: handle });
    {
        // Under the connections' lock, so that no message published meanwhile comes
        // before the latched one or is missed.
        let mut conns = s.conns.lock().expect("no panics under the lock");
        if s.gone.load(Ordering::SeqCst) {
            return;
        }
        if let Some(last) = s.last.lock().expect("no panics under the lock").as_ref() {
            outbox.push(&Arc::from(last.as_slice()));
        }
        conns.push(outbox.clone());
    }
    // This thread (the connection's own) becomes its writer.
    outbox.write_all(stream);
}

fn connect_publishers(inner: &Arc<Inner>, s: &Arc<SubState>, publishers: &Value) {
    for api in publishers.as_array().unwrap_or(&[]).iter().filter_map(Value::as_str) {
        if let Some(watch) = &s.watch {
            // This node's own publisher is the one expected; any other is noted at once,
            // before a connection names it.
            if same_api(api, &inner.api) {
                continue;
            }
            watch.note(api, |_| {});
        }
        if !s.connected.lock().expect("no panics under the lock").insert(api.to_string()) {
            continue;
        }
        let (inner, s, api) = (inner.clone(), s.clone(), api.to_string());
        std::thread::spawn(move || {
            if let Err(e) = read_publisher(&inner, &s, &api)
                && !inner.shutdown.load(Ordering::SeqCst)
            {
                eprintln!("{}: {} from {api}: {e}", inner.name, s.topic);
            }
            s.connected.lock().expect("no panics under the lock").remove(&api);
        });
    }
}

/// Two spellings of one XML-RPC API (a trailing slash or not).
fn same_api(a: &str, b: &str) -> bool {
    a.trim_end_matches('/') == b.trim_end_matches('/')
}

/// Why a subscription's connection to one publisher ended (printed, never fatal).
#[derive(Debug, thiserror::Error)]
enum SubscribeError {
    #[error(transparent)]
    XmlRpc(#[from] xmlrpc::XmlRpcError),
    #[error(transparent)]
    Io(#[from] std::io::Error),
    #[error("requestTopic gave no TCPROS endpoint: {0}")]
    NoEndpoint(String),
    #[error("no address")]
    NoAddress,
    #[error("the publisher refused: {0}")]
    Refused(String),
    #[error("md5sum mismatch: {ty} is {here} here, {there} there")]
    Md5 { ty: &'static str, here: String, there: String },
}

/// Ask the publisher at `api` for a TCPROS connection and forward its messages.
fn read_publisher(inner: &Inner, s: &SubState, api: &str) -> Result<(), SubscribeError> {
    let params = [
        Value::from(inner.name.as_str()),
        Value::from(s.topic.as_str()),
        Value::Array(vec![Value::Array(vec![Value::from("TCPROS")])]),
    ];
    let reply = xmlrpc::call(api, "requestTopic", &params, inner.timeout)?;
    let a = reply.as_array().unwrap_or(&[]);
    let proto = a.get(2).and_then(Value::as_array).unwrap_or(&[]);
    let (Some("TCPROS"), Some(host), Some(port)) = (
        proto.first().and_then(Value::as_str),
        proto.get(1).and_then(Value::as_str),
        proto.get(2).and_then(Value::as_i32),
    ) else {
        return Err(SubscribeError::NoEndpoint(format!("{reply:?}")));
    };
    let addr = (host, port as u16).to_socket_addrs()?.next().ok_or(SubscribeError::NoAddress)?;
    let mut stream = TcpStream::connect_timeout(&addr, inner.timeout)?;
    let md5 = ros1::md5sum(s.ty);
    let definition = ros1::full_definition(s.ty);
    tcpros::write_header(
        &mut stream,
        &[
            ("callerid", inner.name.as_str()),
            ("topic", s.topic.as_str()),
            ("md5sum", md5.as_str()),
            ("type", s.ty.name),
            ("message_definition", definition.as_str()),
            ("tcp_nodelay", "1"),
        ],
    )?;
    stream.set_read_timeout(Some(inner.timeout))?;
    let header = tcpros::read_header(&mut stream)?;
    if let Some(e) = header.get("error") {
        return Err(SubscribeError::Refused(e.clone()));
    }
    if let Some(watch) = &s.watch {
        let callerid = header.get("callerid").cloned();
        watch.note(api, |f| f.callerid = callerid.or(f.callerid.take()));
    }
    if header.get("md5sum").is_some_and(|m| m != &md5 && m != "*") {
        return Err(SubscribeError::Md5 { ty: s.ty.name, here: md5, there: header["md5sum"].clone() });
    }
    // Quiet topics are not errors: block until the publisher closes. A watch forwards
    // nothing, so it wakes now and then to end with its node.
    stream.set_read_timeout(s.watch.as_ref().map(|_| inner.timeout))?;
    s.live.fetch_add(1, Ordering::SeqCst);
    let result = loop {
        match tcpros::read_message(&mut stream) {
            Ok(_) if s.watch.is_some() => {
                if let Some(watch) = &s.watch {
                    watch.note(api, |f| f.heard = true);
                }
            }
            Ok(data) => {
                let tx = s.tx.lock().expect("no panics under the lock").clone();
                if tx.send(Received { at: Instant::now(), data }).is_err() {
                    break Ok(());
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => break Ok(()),
            Err(e)
                if s.watch.is_some()
                    && matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) =>
            {
                if inner.shutdown.load(Ordering::SeqCst) {
                    break Ok(());
                }
            }
            Err(e) => break Err(SubscribeError::Io(e)),
        }
    };
    s.live.fetch_sub(1, Ordering::SeqCst);
    result
}

/// The slave API, as rosmaster and other nodes call it.
fn slave(inner: &Arc<Inner>, method: &str, params: &[Value]) -> Value {
    let topics = |pubs: bool| -> Value {
        let list: Vec<Value> = if pubs {
            let p = inner.pubs.lock().expect("no panics under the lock");
            p.values().map(|s| Value::Array(vec![Value::from(s.topic.as_str()), Value::from(s.ty.name)])).collect()
        } else {
            let p = inner.subs.lock().expect("no panics under the lock");
            p.values().map(|s| Value::Array(vec![Value::from(s.topic.as_str()), Value::from(s.ty.name)])).collect()
        };
        ok(Value::Array(list))
    };
    match method {
        "getPid" => ok(Value::Int(std::process::id() as i32)),
        "getMasterUri" => ok(Value::from(inner.master.as_str())),
        "getBusStats" => ok(Value::Array(vec![Value::Array(vec![]), Value::Array(vec![]), Value::Array(vec![])])),
        "getBusInfo" => ok(Value::Array(vec![])),
        "getPublications" => topics(true),
        "getSubscriptions" => topics(false),
        "paramUpdate" => ok(Value::Int(0)),
        "shutdown" => {
            let why = params.get(1).and_then(Value::as_str).filter(|m| !m.is_empty()).unwrap_or("no reason given");
            let caller = params.first().and_then(Value::as_str).unwrap_or("?");
            *inner.told_to_shut_down.lock().expect("no panics under the lock") = Some(format!("{caller}: {why}"));
            inner.shutdown.store(true, Ordering::SeqCst);
            ok(Value::Int(0))
        }
        "requestTopic" => {
            let topic = params.get(1).and_then(Value::as_str).unwrap_or("");
            match inner.pubs.lock().expect("no panics under the lock").get(topic) {
                Some(s) => Value::Array(vec![
                    Value::Int(1),
                    Value::from("ready"),
                    Value::Array(vec![
                        Value::from("TCPROS"),
                        Value::from(inner.host.as_str()),
                        Value::Int(s.port as i32),
                    ]),
                ]),
                None => err(&format!("{} does not publish {topic}", inner.name)),
            }
        }
        "publisherUpdate" => {
            let topic = params.get(1).and_then(Value::as_str).unwrap_or("");
            let sub = inner.subs.lock().expect("no panics under the lock").get(topic).cloned();
            if let (Some(s), Some(publishers)) = (sub, params.get(2)) {
                connect_publishers(inner, &s, publishers);
            }
            ok(Value::Int(0))
        }
        _ => err(&format!("unknown method {method}")),
    }
}

/// Seconds since the Unix epoch, as ROS (without simulated time) stamps headers: what
/// a recorder aligning on header stamps compares across publishers.
pub fn ros_now() -> f64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64())
}
