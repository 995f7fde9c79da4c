//! The lockstep protocol on ROS topics (docs/ros.md, "Lockstep"); the bookkeeping is
//! considerate_nav::sim::lockstep's.
//!
//! * [`Loop`]: counted subscriptions and publishers. Every node of the loop (the simulator
//!   and its members) counts, per publisher and topic, what it received, and per topic what
//!   it sent. The counting costs nothing worth measuring, so nodes use it in free-running
//!   mode too.
//! * [`Member`]: a node's turns. `next_turn` blocks until the simulator gives this node a
//!   turn *and* everything counted for the topics it reads has arrived; the node then runs
//!   and calls `done`.
//!
//! `/lockstep` (bool, default false) switches it on for every node of the launch;
//! `/lockstep_timeout` (wall seconds, default 5) bounds every wait, and a wait that runs out
//! is reported.
use considerate_nav::sim::lockstep::{remaps_from_args, resolve_name, Counts, InputTracker, Wake};
use rosrust_msg::considerate_msgs::{LockstepAck, LockstepStep};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError};
// a panicking callback must not take the whole node down with a poisoned lock
use crate::error::{Error, Result};
use crate::node::lock;
use crate::publish::SendLogged;
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

pub const STEP_TOPIC: &str = "/lockstep/step";
pub const ACK_TOPIC: &str = "/lockstep/ack";
/// How long a joining member waits for messages already sent to arrive (wall).
const JOIN_SETTLE: Duration = Duration::from_millis(250);
/// After this long unanswered a member says that it is not let in (wall).
const NOT_LET_IN: Duration = Duration::from_secs(20);

/// Whether this launch runs the simulation in lockstep (`/lockstep`).
pub fn enabled() -> bool {
    crate::params::param("/lockstep", false)
}

/// Whether `CONSIDERATE_LOCKSTEP_TRACE` is set: members then print every turn's inputs
/// and outputs on stderr (for finding what makes two runs differ; read once).
pub fn trace() -> bool {
    static TRACE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("CONSIDERATE_LOCKSTEP_TRACE").is_some())
}

/// The bound on every lockstep wait (`/lockstep_timeout`, wall seconds).
pub fn timeout() -> Duration {
    Duration::from_secs_f64(crate::params::param_f64("/lockstep_timeout", 5.0).clamp(0.05, 600.0))
}

/// The subscribers of a counted topic known to the master but not connected yet.
type ConnectedCheck = Box<dyn Fn(&rosrust::api::SystemState) -> Vec<String> + Send>;

#[derive(Default)]
struct Shared {
    tracker: InputTracker,
    inputs: BTreeSet<String>,
    sent: BTreeMap<String, u64>,
    /// per counted topic: are all its subscribers connected
    checks: Vec<(String, ConnectedCheck)>,
}

/// Counted subscriptions and publishers of one node.
#[derive(Clone)]
pub struct Loop {
    node: String,
    remaps: Arc<Vec<(String, String)>>,
    shared: Arc<(Mutex<Shared>, Condvar)>,
}

impl Loop {
    /// For this node (call after `rosrust::init`; no Default, which would hide that).
    #[allow(clippy::new_without_default)]
    pub fn new() -> Loop {
        let node = rosrust::name();
        let args: Vec<String> = std::env::args().skip(1).collect();
        Loop { remaps: Arc::new(remaps_from_args(&args, &node)), node, shared: Arc::default() }
    }

    pub fn node(&self) -> &str {
        &self.node
    }

    /// A topic name as every node of the loop writes it in its counts.
    pub fn resolve(&self, name: &str) -> String {
        resolve_name(name, &self.node, &self.remaps)
    }

    /// Subscribe and count each message once `callback` has handled it.
    pub fn subscribe<T, F>(
        &self,
        topic: &str,
        queue: usize,
        callback: F,
    ) -> Result<rosrust::Subscriber>
    where
        T: rosrust::Message,
        F: Fn(T) + Send + 'static,
    {
        let resolved = self.resolve(topic);
        lock(&self.shared.0).inputs.insert(resolved.clone());
        let shared = self.shared.clone();
        rosrust::subscribe_with_ids(topic, queue, move |m: T, caller: &str| {
            callback(m);
            lock(&shared.0).tracker.received(caller, &resolved);
            shared.1.notify_all();
        })
        .map_err(|e| Error::ros(format!("subscribe {topic}"), e))
    }

    /// The same, latched (as `node::advertise_latched`).
    pub fn publish_latched<T: rosrust::Message>(
        &self,
        topic: &str,
        queue: usize,
    ) -> Result<Counted<T>> {
        let mut p = self.publish(topic, queue)?;
        p.set_latching(true);
        Ok(p)
    }

    /// Advertise a topic whose messages are counted.
    pub fn publish<T: rosrust::Message>(&self, topic: &str, queue: usize) -> Result<Counted<T>> {
        let resolved = self.resolve(topic);
        let publisher: rosrust::Publisher<T> = crate::node::advertise(topic, queue)?;
        let mut s = lock(&self.shared.0);
        s.sent.entry(resolved.clone()).or_insert(0);
        let (p, t) = (publisher.clone(), resolved.clone());
        s.checks.push((resolved.clone(), Box::new(move |state| unconnected(&p, &t, state))));
        drop(s);
        Ok(Counted { publisher, topic: resolved, shared: self.shared.clone() })
    }

    /// The first counted topic of this node with subscribers (known to the master) that are
    /// not connected yet, and their names; None when everything sent from now on reaches
    /// every subscriber.
    pub fn unconnected(&self, state: &rosrust::api::SystemState) -> Option<(String, Vec<String>)> {
        lock(&self.shared.0).checks.iter().find_map(|(t, c)| {
            let left = c(state);
            (!left.is_empty()).then(|| (t.clone(), left))
        })
    }

    /// Wait (at most `timeout`) until `unconnected` is None; Err names the topic left (or
    /// says that the master's system state could not be read).
    pub fn wait_connected(&self, timeout: Duration) -> Result<()> {
        let deadline = Instant::now() + timeout;
        loop {
            let pending = match rosrust::state() {
                Ok(s) => self.unconnected(&s).map(|(t, nodes)| {
                    Error::ros(t, format!("{} not connected yet", nodes.join(", ")))
                }),
                Err(e) => Some(Error::ros("the master's system state", e)),
            };
            match pending {
                None => return Ok(()),
                Some(e) if Instant::now() >= deadline || !rosrust::is_ok() => return Err(e),
                Some(_) => std::thread::sleep(Duration::from_millis(20)),
            }
        }
    }

    /// What this node has sent so far, per topic.
    pub fn totals(&self) -> Vec<(String, u64)> {
        lock(&self.shared.0).sent.iter().map(|(t, n)| (t.clone(), *n)).collect()
    }

    /// Start counting `publisher` afresh (it restarted).
    pub fn forget(&self, publisher: &str) {
        lock(&self.shared.0).tracker.forget(publisher);
    }

    /// Everything `sent` counts for the topics this node reads is in: the baseline.
    pub fn join(&self, sent: &Counts) {
        lock(&self.shared.0).tracker.join(sent);
    }

    /// Wait until everything `sent` counts on the topics this node reads has arrived; Err
    /// with what is still missing when `timeout` runs out.
    pub fn wait_for(
        &self,
        sent: &Counts,
        timeout: Duration,
    ) -> std::result::Result<(), Vec<(String, String, u64)>> {
        let deadline = Instant::now() + timeout;
        let mut s = lock(&self.shared.0);
        loop {
            let missing = s.tracker.missing(sent, &s.inputs, &self.node);
            if missing.is_empty() {
                return Ok(());
            }
            let now = Instant::now();
            if now >= deadline || !rosrust::is_ok() {
                return Err(missing);
            }
            s = self
                .shared
                .1
                .wait_timeout(s, (deadline - now).min(Duration::from_millis(100)))
                .unwrap_or_else(|e| e.into_inner())
                .0;
        }
    }
}

/// A publisher whose messages are counted.
pub struct Counted<T: rosrust::Message> {
    publisher: rosrust::Publisher<T>,
    topic: String,
    shared: Arc<(Mutex<Shared>, Condvar)>,
}

impl<T: rosrust::Message> Counted<T> {
    pub fn send(&self, msg: T) -> rosrust::error::Result<()> {
        self.publisher.send(msg)?;
        *lock(&self.shared.0).sent.entry(self.topic.clone()).or_insert(0) += 1;
        Ok(())
    }
    pub fn set_latching(&mut self, latching: bool) {
        self.publisher.set_latching(latching);
    }
    pub fn subscriber_count(&self) -> usize {
        self.publisher.subscriber_count()
    }
    pub fn topic(&self) -> &str {
        &self.topic
    }
}

impl<T: rosrust::Message> SendLogged<T> for Counted<T> {
    fn send_logged(&self, msg: T) {
        if let Err(e) = self.send(msg) {
            crate::publish::report(&T::msg_type(), &e);
        }
    }
}

/// The subscribers of `topic` that the master knows of and that are not connected to `p`.
fn unconnected<T: rosrust::Message>(
    p: &rosrust::Publisher<T>,
    topic: &str,
    state: &rosrust::api::SystemState,
) -> Vec<String> {
    let attached = p.subscriber_names();
    let me = rosrust::name();
    state
        .subscribers
        .iter()
        .filter(|t| t.name == topic)
        .flat_map(|t| t.connections.iter())
        .filter(|n| **n != me && !attached.iter().any(|a| a == *n))
        .cloned()
        .collect()
}

/// One turn of a member: the step's simulated time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurnAt {
    pub stamp: f64,
}

/// A node's part in the lockstep loop.
pub struct Member {
    lp: Loop,
    steps: Receiver<LockstepStep>,
    _step_sub: rosrust::Subscriber,
    ack: rosrust::Publisher<LockstepAck>,
    joined: bool,
    first: Wake,
    triggers: Vec<String>,
    timeout: Duration,
}

impl Member {
    /// `first`: when it runs after joining; `triggers`: topics whose messages from the
    /// simulator give it a turn. Create it after the node's counted subscriptions and
    /// publishers.
    pub fn new(lp: &Loop, first: Wake, triggers: &[&str]) -> Result<Member> {
        let (tx, rx) = channel();
        let tx = Mutex::new(tx);
        let step_sub = rosrust::subscribe(STEP_TOPIC, 100, move |m: LockstepStep| {
            // fails only once the receiver is gone, at shutdown
            let _ = lock(&tx).send(m);
        })
        .map_err(|e| Error::ros(format!("subscribe {STEP_TOPIC}"), e))?;
        let ack = crate::node::advertise(ACK_TOPIC, 100)?;
        Ok(Member {
            lp: lp.clone(),
            steps: rx,
            _step_sub: step_sub,
            ack,
            joined: false,
            first,
            triggers: triggers.iter().map(|t| lp.resolve(t)).collect(),
            timeout: timeout(),
        })
    }

    fn answer(&self, stamp: f64, next: Wake) {
        let (topics, counts): (Vec<String>, Vec<u64>) = self.lp.totals().into_iter().unzip();
        let msg = LockstepAck {
            stamp,
            node: self.lp.node().to_string(),
            next: next.to_f64(),
            triggers: self.triggers.clone(),
            topics,
            counts,
        };
        if let Err(e) = self.ack.send(msg) {
            rosrust::ros_err!("lockstep: {} cannot answer on {ACK_TOPIC}: {e}", self.lp.node());
        }
    }

    /// Block until this node's next turn with all its inputs in; None when ROS shuts down.
    /// Says hello (every 0.5 s) until the simulator lets it join.
    pub fn next_turn(&mut self) -> Option<TurnAt> {
        let mut last_hello: Option<Instant> = None;
        let (hello_since, mut warned) = (Instant::now(), false);
        while rosrust::is_ok() {
            if !self.joined && last_hello.is_none_or(|t| t.elapsed() > Duration::from_millis(500)) {
                self.answer(-1.0, self.first);
                last_hello = Some(Instant::now());
                if !warned && hello_since.elapsed() > NOT_LET_IN {
                    // the simulator ignores hellos from names it does not list
                    rosrust::ros_warn!("lockstep: {} has said hello for {} s and is not let in: is it one of the simulator's ~lockstep_members?", self.lp.node(), NOT_LET_IN.as_secs());
                    warned = true;
                }
            }
            let step = match self.steps.recv_timeout(Duration::from_millis(100)) {
                Ok(s) => s,
                Err(RecvTimeoutError::Timeout) => continue,
                Err(RecvTimeoutError::Disconnected) => return None,
            };
            if step.turn != self.lp.node() {
                continue;
            }
            let Some(sent) = Counts::from_lists(&step.publishers, &step.topics, &step.counts)
            else {
                rosrust::ros_err!("lockstep: a step whose publishers, topics and counts differ in length; ignored");
                continue;
            };
            if step.join {
                if let Err(e) = self.lp.wait_connected(self.timeout) {
                    rosrust::ros_warn!("lockstep: {} joins before everything is connected ({e}): its first messages may be lost", self.lp.node());
                }
                // what is on its way now (a latched message replayed on connecting) must be
                // in the baseline, or it would later stand in for a message not yet
                // received; what was sent before this node connected never comes
                let _ = self.lp.wait_for(&sent, JOIN_SETTLE);
                self.lp.join(&sent);
                self.joined = true;
                self.answer(step.stamp, self.first);
                rosrust::ros_info!("lockstep: {} joined at t = {:.3}", self.lp.node(), step.stamp);
                continue;
            }
            if !self.joined {
                // the simulator still counts on an earlier run of this node: answer, then
                // join properly (the hello above resets it there)
                self.answer(step.stamp, self.first);
                continue;
            }
            if let Err(missing) = self.lp.wait_for(&sent, self.timeout) {
                let list: Vec<String> =
                    missing.iter().map(|(p, t, n)| format!("{n} on {t} from {p}")).collect();
                rosrust::ros_warn!(
                    "lockstep: {} runs step t = {:.3} without {} (waited {:.1} s; /lockstep_timeout)",
                    self.lp.node(), step.stamp, list.join(", "), self.timeout.as_secs_f64()
                );
            }
            return Some(TurnAt { stamp: step.stamp });
        }
        None
    }

    /// The turn is over: everything it publishes has been sent; `next` is when it runs next.
    pub fn done(&self, turn: TurnAt, next: Wake) {
        self.answer(turn.stamp, next);
    }
}
