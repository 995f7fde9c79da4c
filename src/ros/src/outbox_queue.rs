//! The bookkeeping behind `instruction_outbox`, without ROS: the instructions a node has
//! published and the task planner has not yet answered, in order, kept in a file so that a
//! restart of the node loses none. Every change is written (atomically) before it counts.

use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use considerate_planning::instruction::Instruction as CoreInstruction;
use rosrust_msg::considerate_msgs::Instruction;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::instruction_msg::{from_msg, to_msg};

/// The planner's answer to one instruction id.
#[derive(Debug, Clone, PartialEq)]
pub enum Ack {
    Accepted,
    Rejected(String),
}

/// What settling the answers did to one queued instruction.
#[derive(Debug, Clone, PartialEq)]
pub enum Settled {
    Accepted(Instruction),
    /// A re-send of one the planner already holds: its first answer was lost.
    AlreadyHeld(Instruction),
    Rejected(Instruction, String),
    /// Its id was somebody else's: it goes out again under `new`.
    Renumbered {
        old: i32,
        new: i32,
    },
    /// It needed a new id and none could be had.
    Dropped(Instruction, String),
}

#[derive(Serialize, Deserialize)]
struct Stored {
    /// How often it was published (across restarts): a "duplicate id" answer to an
    /// instruction sent before means the planner holds it.
    sends: u32,
    instruction: CoreInstruction,
}

struct Pending {
    msg: Instruction,
    sends: u32,
    last: Option<Instant>,
}

pub struct OutboxQueue {
    queue: VecDeque<Pending>,
    file: Option<PathBuf>,
}

impl OutboxQueue {
    /// The queue kept in `file` (none: in memory only). A file that cannot be read is
    /// moved aside (never deleted) and the queue starts empty; the second value says so.
    pub fn open(file: Option<PathBuf>) -> (OutboxQueue, Option<String>) {
        let mut q = OutboxQueue { queue: VecDeque::new(), file };
        let Some(path) = q.file.clone() else { return (q, None) };
        if !path.exists() {
            return (q, None);
        }
        match load(&path) {
            Ok(stored) => {
                q.queue = stored
                    .into_iter()
                    .map(|s| Pending {
                        msg: to_msg(&s.instruction, Instruction::PENDING, 0.0, 0.0, ""),
                        sends: s.sends,
                        last: None,
                    })
                    .collect();
                (q, None)
            }
            Err(e) => {
                let aside = path.with_extension(format!("corrupt-{}", std::process::id()));
                let moved = match std::fs::rename(&path, &aside) {
                    Ok(()) => format!("moved aside to {}", aside.display()),
                    Err(m) => format!("could not be moved aside ({m}); it will be overwritten"),
                };
                (
                    q,
                    Some(format!(
                        "{e}; the unsent instructions in it are not resent, the file {moved}"
                    )),
                )
            }
        }
    }

    pub fn len(&self) -> usize {
        self.queue.len()
    }

    pub fn is_empty(&self) -> bool {
        self.queue.is_empty()
    }

    pub fn ids(&self) -> Vec<i32> {
        self.queue.iter().map(|p| p.msg.id).collect()
    }

    /// Queue one instruction; it is on disk when this returns Ok.
    pub fn push(&mut self, msg: Instruction) -> Result<()> {
        from_msg(&msg, msg.start_time).map_err(|e| Error::message("not queued", e))?;
        self.queue.push_back(Pending { msg, sends: 0, last: None });
        self.save().inspect_err(|_| {
            self.queue.pop_back();
        })
    }

    /// Apply the planner's answers. `next_id` hands out a fresh id for one whose id was
    /// taken; instructions chained to it (previous_id) follow it to the new id.
    pub fn settle(
        &mut self,
        acks: &HashMap<i32, Ack>,
        mut next_id: impl FnMut() -> Result<i32>,
    ) -> Result<Vec<Settled>> {
        let mut out = Vec::new();
        let mut keep = VecDeque::new();
        while let Some(mut p) = self.queue.pop_front() {
            // An answer that came before this instruction was first sent is to somebody else's.
            let ack = if p.sends == 0 { None } else { acks.get(&p.msg.id) };
            match ack {
                None => keep.push_back(p),
                Some(Ack::Accepted) => out.push(Settled::Accepted(p.msg)),
                Some(Ack::Rejected(r)) if r.contains("duplicate id") && p.sends > 1 => {
                    out.push(Settled::AlreadyHeld(p.msg))
                }
                Some(Ack::Rejected(r)) if r.contains("duplicate id") => match next_id() {
                    Ok(new) => {
                        let old = p.msg.id;
                        p.msg.id = new;
                        p.sends = 0;
                        p.last = None;
                        for q in keep.iter_mut().chain(self.queue.iter_mut()) {
                            if q.msg.previous_id == old {
                                q.msg.previous_id = new;
                            }
                        }
                        out.push(Settled::Renumbered { old, new });
                        keep.push_back(p);
                    }
                    Err(e) => out.push(Settled::Dropped(p.msg, e.to_string())),
                },
                Some(Ack::Rejected(r)) => out.push(Settled::Rejected(p.msg, r.clone())),
            }
        }
        self.queue = keep;
        if !out.is_empty() {
            self.save()?;
        }
        Ok(out)
    }

    /// Publish (through `send`) each instruction never sent, and, when `answerer_present`,
    /// each sent more than `resend_after` ago without an answer. Without a planner to
    /// answer, a re-send would only repeat the message to other listeners.
    pub fn send_due(
        &mut self,
        now: Instant,
        resend_after: Duration,
        answerer_present: bool,
        mut send: impl FnMut(&Instruction) -> bool,
    ) -> Result<usize> {
        let mut sent = 0;
        for p in self.queue.iter_mut() {
            let due = match p.last {
                None => true,
                Some(t) => answerer_present && now.duration_since(t) >= resend_after,
            };
            if due && send(&p.msg) {
                p.sends += 1;
                p.last = Some(now);
                sent += 1;
            }
        }
        if sent > 0 {
            self.save()?;
        }
        Ok(sent)
    }

    fn save(&self) -> Result<()> {
        let Some(path) = &self.file else { return Ok(()) };
        let stored: Vec<Stored> = self
            .queue
            .iter()
            .map(|p| {
                Ok(Stored { sends: p.sends, instruction: from_msg(&p.msg, p.msg.start_time)? })
            })
            .collect::<Result<_>>()?;
        let text = serde_yaml_ng::to_string(&stored)
            .map_err(|e| Error::file(path.display(), format!("cannot encode: {e}")))?;
        crate::state_file::write_atomic(path, text.as_bytes())
    }
}

fn load(path: &Path) -> Result<Vec<Stored>> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::file(path.display(), format!("cannot read: {e}")))?;
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    serde_yaml_ng::from_str(&text)
        .map_err(|e| Error::file(path.display(), format!("not an instruction outbox: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn msg(id: i32, previous_id: i32) -> Instruction {
        Instruction {
            id,
            previous_id,
            gamma: 1.0,
            beta: 0.9,
            destination: 3,
            duration: 30.0,
            start_time: 100.0,
            function: "remind".into(),
            target: "bob".into(),
            type_: Instruction::TYPE_ROBOT,
            ..Default::default()
        }
    }

    fn folder() -> PathBuf {
        let d = std::env::temp_dir().join(format!(
            "outbox-test-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let _ = std::fs::remove_dir_all(&d);
        d
    }

    fn send_all(q: &mut OutboxQueue, now: Instant, present: bool) -> Vec<i32> {
        let mut got = Vec::new();
        q.send_due(now, Duration::from_secs(3), present, |m| {
            got.push(m.id);
            true
        })
        .unwrap();
        got
    }

    #[test]
    fn unanswered_instructions_survive_a_restart_and_answered_ones_leave() {
        let file = folder().join("outbox.yaml");
        let (mut q, problem) = OutboxQueue::open(Some(file.clone()));
        assert_eq!(problem, None);
        q.push(msg(7, Instruction::NONE)).unwrap();
        q.push(msg(8, 7)).unwrap();
        let t0 = Instant::now();
        assert_eq!(send_all(&mut q, t0, false), vec![7, 8]);
        // no planner: nothing is repeated; with one, after 3 s, both are
        assert!(send_all(&mut q, t0 + Duration::from_secs(10), false).is_empty());
        assert!(send_all(&mut q, t0 + Duration::from_secs(1), true).is_empty());
        assert_eq!(send_all(&mut q, t0 + Duration::from_secs(4), true), vec![7, 8]);
        drop(q);
        let (mut q, problem) = OutboxQueue::open(Some(file.clone()));
        assert_eq!(problem, None);
        assert_eq!(q.ids(), vec![7, 8]);
        let acks = HashMap::from([(7, Ack::Accepted)]);
        let settled = q.settle(&acks, || Err(Error::IdsExhausted("unused".into()))).unwrap();
        assert!(matches!(&settled[..], [Settled::Accepted(m)] if m.id == 7));
        let (q, _) = OutboxQueue::open(Some(file.clone()));
        assert_eq!(q.ids(), vec![8]);
        let _ = std::fs::remove_dir_all(file.parent().unwrap());
    }

    #[test]
    fn a_taken_id_is_replaced_and_the_chain_follows_while_a_resend_counts_as_held() {
        let (mut q, _) = OutboxQueue::open(None);
        q.push(msg(7, Instruction::NONE)).unwrap();
        q.push(msg(8, 7)).unwrap();
        q.push(msg(9, Instruction::NONE)).unwrap();
        let t0 = Instant::now();
        send_all(&mut q, t0, true);
        send_all(&mut q, t0 + Duration::from_secs(5), true); // 9 now sent twice
        let mut fresh = 100;
        let acks = HashMap::from([
            (7, Ack::Rejected("duplicate id 7".into())),
            (9, Ack::Rejected("duplicate id 9".into())),
        ]);
        // both were sent twice: the planner holds them
        let settled = q
            .settle(&acks, || {
                fresh += 1;
                Ok(fresh)
            })
            .unwrap();
        assert_eq!(settled.len(), 2);
        assert!(settled.iter().all(|s| matches!(s, Settled::AlreadyHeld(_))));
        assert_eq!(q.ids(), vec![8]);

        let (mut q, _) = OutboxQueue::open(None);
        q.push(msg(7, Instruction::NONE)).unwrap();
        q.push(msg(8, 7)).unwrap();
        send_all(&mut q, t0, true);
        let acks = HashMap::from([
            (7, Ack::Rejected("duplicate id 7".into())),
            (8, Ack::Rejected("bad destination".into())),
        ]);
        let settled = q.settle(&acks, || Ok(500)).unwrap();
        assert!(settled.contains(&Settled::Renumbered { old: 7, new: 500 }));
        assert!(settled
            .iter()
            .any(|s| matches!(s, Settled::Rejected(m, r) if m.id == 8 && r == "bad destination")));
        assert_eq!(q.ids(), vec![500]);
        // renumbered: sent again at once
        assert_eq!(send_all(&mut q, t0, false), vec![500]);
    }

    #[test]
    fn chained_instructions_follow_a_renumbered_parent() {
        let (mut q, _) = OutboxQueue::open(None);
        q.push(msg(7, Instruction::NONE)).unwrap();
        q.push(msg(8, 7)).unwrap();
        send_all(&mut q, Instant::now(), true);
        let acks = HashMap::from([(7, Ack::Rejected("duplicate id 7".into()))]);
        q.settle(&acks, || Ok(41)).unwrap();
        let mut prev = Vec::new();
        q.send_due(Instant::now() + Duration::from_secs(10), Duration::from_secs(3), true, |m| {
            prev.push((m.id, m.previous_id));
            true
        })
        .unwrap();
        assert_eq!(prev, vec![(41, Instruction::NONE), (8, 41)]);
    }

    #[test]
    fn a_corrupt_file_is_moved_aside_and_named() {
        let dir = folder();
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("outbox.yaml");
        std::fs::write(&file, "{ this is: [not an outbox").unwrap();
        let (q, problem) = OutboxQueue::open(Some(file.clone()));
        let problem = problem.unwrap();
        assert!(problem.contains("outbox.yaml") && problem.contains("moved aside"), "{problem}");
        assert!(q.is_empty());
        assert!(!file.exists());
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "the corrupt file is kept");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_answer_before_the_first_send_is_somebody_elses() {
        let (mut q, _) = OutboxQueue::open(None);
        q.push(msg(7, Instruction::NONE)).unwrap();
        let settled = q.settle(&HashMap::from([(7, Ack::Accepted)]), || Ok(1)).unwrap();
        assert!(settled.is_empty());
        assert_eq!(send_all(&mut q, Instant::now(), false), vec![7]);
    }

    #[test]
    fn an_instruction_that_cannot_be_mapped_is_refused_not_queued() {
        let (mut q, _) = OutboxQueue::open(None);
        assert!(q
            .push(msg(-3, Instruction::NONE))
            .unwrap_err()
            .to_string()
            .contains("instruction.id"));
        assert!(q.is_empty());
    }
}
