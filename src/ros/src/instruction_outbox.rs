//! Instructions a node makes itself (visual perception's suggestions), sent on
//! `/instructions` like everyone else's and kept until the task planner says
//! accepted or rejected on `/considerate/accepted` / `/considerate/rejected`.
//! An unanswered one is sent again; a planner restart or a dropped message
//! loses none, and an id the planner already holds is not sent twice.

use std::collections::{HashMap, VecDeque};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use rosrust_msg::considerate_msgs::Instruction;

use crate::verbal_io::PersistentIds;

#[derive(Debug, Clone, PartialEq)]
enum Ack {
    Accepted,
    Rejected(String),
}

struct Pending {
    msg: Instruction,
    sends: u32,
    last: Option<Instant>,
}

pub struct Outbox {
    queue: VecDeque<Pending>,
    ids: PersistentIds,
    id_base: i64,
    publisher: rosrust::Publisher<Instruction>,
    acks: Arc<Mutex<HashMap<i32, Ack>>>,
    _subs: Vec<rosrust::Subscriber>,
    resend_after: Duration,
    log: &'static str,
}

impl Outbox {
    /// `id_base` is added to the ids `ids` hands out (a range of this node's own).
    pub fn new(ids: PersistentIds, id_base: i64, log: &'static str) -> Result<Outbox, String> {
        let publisher = rosrust::publish("/instructions", 100).map_err(|e| format!("advertise /instructions: {e}"))?;
        let acks: Arc<Mutex<HashMap<i32, Ack>>> = Arc::new(Mutex::new(HashMap::new()));
        let mut subs = Vec::new();
        for (topic, accepted) in [("/considerate/accepted", true), ("/considerate/rejected", false)] {
            let a = Arc::clone(&acks);
            subs.push(
                rosrust::subscribe(topic, 100, move |m: Instruction| {
                    let ack = if accepted { Ack::Accepted } else { Ack::Rejected(m.reason.clone()) };
                    a.lock().unwrap_or_else(|e| e.into_inner()).insert(m.id, ack);
                })
                .map_err(|e| format!("subscribe {topic}: {e}"))?,
            );
        }
        Ok(Outbox { queue: VecDeque::new(), ids, id_base, publisher, acks, _subs: subs, resend_after: Duration::from_secs(3), log })
    }

    pub fn next_id(&mut self) -> Result<i32, String> {
        let id = self.id_base + self.ids.reserve(1)?;
        i32::try_from(id).map_err(|_| format!("instruction id {id} does not fit an int32"))
    }

    pub fn push(&mut self, msg: Instruction) {
        self.queue.push_back(Pending { msg, sends: 0, last: None });
    }

    pub fn pending(&self) -> usize {
        self.queue.len()
    }

    /// Send what is due, settle what was answered.
    pub fn flush(&mut self) {
        let acks = std::mem::take(&mut *self.acks.lock().unwrap_or_else(|e| e.into_inner()));
        let mut keep = VecDeque::new();
        while let Some(mut p) = self.queue.pop_front() {
            match acks.get(&p.msg.id) {
                Some(Ack::Accepted) => {
                    rosrust::ros_info!("{}: the planner accepted #{} {} for {} at node {}", self.log, p.msg.id, p.msg.function, p.msg.target, p.msg.destination);
                    continue;
                }
                // A re-send of one it already holds (the first answer was lost): done.
                Some(Ack::Rejected(r)) if r.contains("duplicate id") && p.sends > 1 => continue,
                Some(Ack::Rejected(r)) if r.contains("duplicate id") => match self.next_id() {
                    Ok(id) => {
                        p.msg.id = id; // someone else's id: take the next of ours
                        p.sends = 0;
                        p.last = None;
                    }
                    Err(e) => {
                        rosrust::ros_err!("{}: {e}; dropping #{}", self.log, p.msg.id);
                        continue;
                    }
                },
                Some(Ack::Rejected(r)) => {
                    rosrust::ros_warn!("{}: the planner rejected #{} {}: {r}", self.log, p.msg.id, p.msg.function);
                    continue;
                }
                None => {}
            }
            if p.last.is_none_or(|t| t.elapsed() >= self.resend_after) {
                if self.publisher.send(p.msg.clone()).is_ok() {
                    p.sends += 1;
                    p.last = Some(Instant::now());
                }
            }
            keep.push_back(p);
        }
        self.queue = keep;
    }
}
