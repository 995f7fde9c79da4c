//! Instructions a node makes or hears (visual perception's suggestions, verbal perception's
//! requests), sent on `/instructions` like everyone else's and kept, in a file, until the
//! task planner says accepted or rejected on `/considerate/accepted` /
//! `/considerate/rejected`. An unanswered one is sent again while a planner is connected; a
//! planner restart, a dropped message or a restart of this node loses none, and an id the
//! planner already holds is not sent twice. The bookkeeping is `outbox_queue`.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use rosrust_msg::considerate_msgs::Instruction;

use crate::error::{Error, Result};
use crate::outbox_queue::{Ack, OutboxQueue, Settled};
use crate::persistent_ids::PersistentIds;

pub struct Outbox {
    queue: OutboxQueue,
    ids: PersistentIds,
    id_base: i64,
    publisher: rosrust::Publisher<Instruction>,
    acks: Arc<Mutex<HashMap<i32, Ack>>>,
    accepted: rosrust::Subscriber,
    _rejected: rosrust::Subscriber,
    resend_after: Duration,
    log: &'static str,
}

impl Outbox {
    /// `id_base` is added to the ids `ids` hands out (a range of this node's own). `file`
    /// keeps the unanswered instructions across restarts (none: in memory only); the ones
    /// found there are sent again.
    pub fn new(
        ids: PersistentIds,
        id_base: i64,
        file: Option<PathBuf>,
        log: &'static str,
    ) -> Result<Outbox> {
        let publisher = crate::node::advertise("/instructions", 100)?;
        let acks: Arc<Mutex<HashMap<i32, Ack>>> = Arc::new(Mutex::new(HashMap::new()));
        let answers = |topic: &str, accepted: bool| {
            let a = Arc::clone(&acks);
            rosrust::subscribe(topic, 100, move |m: Instruction| {
                let ack = if accepted { Ack::Accepted } else { Ack::Rejected(m.reason.clone()) };
                a.lock().unwrap_or_else(|e| e.into_inner()).insert(m.id, ack);
            })
            .map_err(|e| Error::ros(format!("subscribe {topic}"), e))
        };
        let accepted = answers("/considerate/accepted", true)?;
        let rejected = answers("/considerate/rejected", false)?;
        let (queue, problem) = OutboxQueue::open(file);
        if let Some(p) = problem {
            rosrust::ros_err!("{log}: {p}");
        }
        if !queue.is_empty() {
            rosrust::ros_info!(
                "{log}: {} instruction(s) the planner has not answered yet, sent again: {:?}",
                queue.len(),
                queue.ids()
            );
        }
        Ok(Outbox {
            queue,
            ids,
            id_base,
            publisher,
            acks,
            accepted,
            _rejected: rejected,
            resend_after: Duration::from_secs(3),
            log,
        })
    }

    pub fn next_id(&mut self) -> Result<i32> {
        take_id(&mut self.ids, self.id_base)
    }

    /// The id allocator, for a node that numbers chains itself.
    pub fn ids(&mut self) -> &mut PersistentIds {
        &mut self.ids
    }

    /// Queue one instruction (on disk when this returns Ok); it goes out at the next flush.
    pub fn push(&mut self, msg: Instruction) -> Result<()> {
        self.queue.push(msg)
    }

    pub fn pending(&self) -> usize {
        self.queue.len()
    }

    /// Settle what was answered, send what is due.
    pub fn flush(&mut self) {
        let acks = std::mem::take(&mut *self.acks.lock().unwrap_or_else(|e| e.into_inner()));
        let (ids, id_base) = (&mut self.ids, self.id_base);
        match self.queue.settle(&acks, || take_id(ids, id_base)) {
            Ok(settled) => settled.iter().for_each(|s| self.report(s)),
            Err(e) => {
                rosrust::ros_err!("{}: {e}", self.log);
            }
        }
        // A planner is there to answer when it publishes the answers' topic.
        let answerer = self.accepted.publisher_count() > 0;
        let publisher = &self.publisher;
        if let Err(e) = self.queue.send_due(Instant::now(), self.resend_after, answerer, |m| {
            // a failed send is retried with the next resend; counted and logged meanwhile
            publisher
                .send(m.clone())
                .map_err(|e| crate::publish::report("considerate_msgs/Instruction", &e))
                .is_ok()
        }) {
            rosrust::ros_err!("{}: {e}", self.log);
        }
    }

    fn report(&self, s: &Settled) {
        let log = self.log;
        match s {
            Settled::Accepted(m) => {
                rosrust::ros_info!(
                    "{log}: the planner accepted #{} {} for {} at node {}",
                    m.id,
                    m.function,
                    m.target,
                    m.destination
                );
            }
            Settled::AlreadyHeld(m) => {
                rosrust::ros_info!("{log}: the planner already holds #{} {}", m.id, m.function);
            }
            Settled::Rejected(m, r) => {
                rosrust::ros_warn!("{log}: the planner rejected #{} {}: {r}", m.id, m.function);
            }
            Settled::Renumbered { old, new } => {
                rosrust::ros_warn!(
                    "{log}: instruction id {old} was taken; sending it again as #{new}"
                );
            }
            Settled::Dropped(m, e) => {
                rosrust::ros_err!("{log}: {e}; dropping #{} {}", m.id, m.function);
            }
        }
    }
}

/// The next id of this node's range (`base` + the allocator's next).
fn take_id(ids: &mut PersistentIds, base: i64) -> Result<i32> {
    let id = base + ids.reserve(1)?;
    i32::try_from(id)
        .map_err(|_| Error::IdsExhausted(format!("instruction id {id} does not fit an int32")))
}

/// Where a node keeps its outbox: `~outbox_file` when set (empty: in memory only), else
/// `<node>_outbox.yaml` in the folder of its id file (the node's state folder).
pub fn outbox_path(
    param: Option<String>,
    id_file: &str,
    ros_home: &str,
    node: &str,
) -> Option<PathBuf> {
    match param {
        Some(p) if p.is_empty() => None,
        Some(p) => Some(PathBuf::from(p)),
        None => {
            let dir = std::path::Path::new(id_file)
                .parent()
                .filter(|d| !id_file.is_empty() && !d.as_os_str().is_empty());
            Some(
                dir.map_or_else(
                    || PathBuf::from(format!("{ros_home}/considerate")),
                    |d| d.to_path_buf(),
                )
                .join(format!("{node}_outbox.yaml")),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_outbox_lives_beside_the_id_file_unless_told() {
        assert_eq!(
            outbox_path(None, "/s/next_id", "/h", "verbal"),
            Some(PathBuf::from("/s/verbal_outbox.yaml"))
        );
        assert_eq!(
            outbox_path(None, "", "/h", "vision"),
            Some(PathBuf::from("/h/considerate/vision_outbox.yaml"))
        );
        assert_eq!(
            outbox_path(Some("/x/o.yaml".into()), "/s/next_id", "/h", "v"),
            Some(PathBuf::from("/x/o.yaml"))
        );
        assert_eq!(outbox_path(Some(String::new()), "/s/next_id", "/h", "v"), None);
    }
}
