//! The verbal perception node's logic without ROS: who owns the device, what the sentence
//! asks for, and what happens to the instructions (ids recorded, queued in the outbox)
//! before the speaker hears yes. Input in, [`Answer`] out; the caller publishes it.

use crate::analyzer::{Analysis, VerbalAnalyzer};
use crate::clarify::Pending;
use crate::error::{Result, VerbalError};
use crate::ids::SequentialIds;
use crate::moment::Moment;
use crate::outbox::Outbox;
use crate::people_store::PeopleStore;
use std::collections::HashMap;

pub struct Perception {
    people: PeopleStore,
    analyzer: VerbalAnalyzer,
    /// Each speaker's clarifying question still waiting for an answer (by name).
    pending: HashMap<String, Pending>,
}

/// What one input gets: a reply to say, and the result for the record.
#[derive(Debug, Clone, PartialEq)]
pub struct Answer<M> {
    /// The name of the device's owner ("" when the device is unknown).
    pub speaker: String,
    /// What the robot says back.
    pub reply: String,
    pub outcome: std::result::Result<Accepted<M>, Rejected>,
}

/// A sentence whose instructions are queued for the planner, in order (a chain first to
/// last); `messages[i]` is `analysis.instructions[i]` encoded.
#[derive(Debug, Clone, PartialEq)]
pub struct Accepted<M> {
    pub analysis: Analysis,
    pub messages: Vec<M>,
}

/// An input that gives no instruction: why (`reason`, for the log and the result), and
/// the error it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Rejected {
    pub reason: String,
    pub error: VerbalError,
}

impl<M> Answer<M> {
    fn rejected(speaker: String, reason: String, error: VerbalError) -> Self {
        Answer {
            speaker,
            reply: error.spoken().to_string(),
            outcome: Err(Rejected { reason, error }),
        }
    }

    /// The answer to a message that could not even be parsed (`problem` says why).
    pub fn unreadable(problem: String) -> Self {
        let error = VerbalError::Malformed { problem };
        Answer::rejected(String::new(), error.to_string(), error)
    }
}

impl Perception {
    pub fn new(people: PeopleStore, analyzer: VerbalAnalyzer) -> Perception {
        Perception { people, analyzer, pending: HashMap::new() }
    }

    pub fn people(&self) -> &PeopleStore {
        &self.people
    }

    pub fn people_mut(&mut self) -> &mut PeopleStore {
        &mut self.people
    }

    /// One input: `text` from the device `device` (both raw bytes, as they arrived) at
    /// `now` (seconds, the planner's clock). A rejected input takes no ids and queues
    /// nothing; the robot's own failures (ids, outbox) are rejections it apologises for.
    pub fn hear<O: Outbox>(
        &mut self,
        outbox: &mut O,
        device: &[u8],
        text: &[u8],
        now: f64,
    ) -> Answer<O::Message> {
        self.hear_at(outbox, device, text, &Moment::planner(now))
    }

    /// [`Perception::hear`] with the local clock when the robot knows it (for
    /// "at eight" and "what time is it").
    pub fn hear_at<O: Outbox>(
        &mut self,
        outbox: &mut O,
        device: &[u8],
        text: &[u8],
        moment: &Moment,
    ) -> Answer<O::Message> {
        let Ok(device) = std::str::from_utf8(device) else {
            let e = VerbalError::DeviceNotUtf8;
            return Answer::rejected(String::new(), e.to_string(), e);
        };
        match self.accept(outbox, device, text, moment) {
            Ok(accepted) => Answer {
                speaker: accepted.analysis.source.clone(),
                reply: accepted.analysis.reply.clone(),
                outcome: Ok(accepted),
            },
            Err(e) => {
                let db = self.people.db();
                let speaker =
                    db.by_device(device).map_or_else(|_| String::new(), |h| h.name.clone());
                let reason = match (&e, self.people.problem()) {
                    (VerbalError::UnknownDevice { .. }, Some(p)) => {
                        format!("{e} (the Human database is empty: {p})")
                    }
                    _ => e.to_string(),
                };
                Answer::rejected(speaker, reason, e)
            }
        }
    }

    fn accept<O: Outbox>(
        &mut self,
        outbox: &mut O,
        device: &str,
        text: &[u8],
        moment: &Moment,
    ) -> Result<Accepted<O::Message>> {
        let first = outbox.next_id();
        let mut ids = SequentialIds::starting_at(first);
        let db = self.people.db();
        let speaker = db.by_device(device).map(|h| h.name.clone()).ok();
        let waiting = speaker.as_ref().and_then(|s| self.pending.get(s));
        let analysis = self.analyzer.analyze_in(db, device, text, moment, waiting, &mut ids)?;
        let messages =
            analysis.instructions.iter().map(|x| outbox.encode(x)).collect::<Result<Vec<_>>>()?;
        // The ids are recorded as used before anything is queued or published.
        if !messages.is_empty() {
            let reserved = outbox.reserve(messages.len())?;
            if reserved != first {
                return Err(VerbalError::IdAllocator {
                    problem: format!("id allocator moved from {first} to {reserved}"),
                });
            }
        }
        // Queued (on disk) before the speaker is told yes; a chain goes out in order.
        for m in &messages {
            outbox.push(m)?;
        }
        outbox.flush();
        // A question asked waits for this speaker's next sentence; any other
        // sentence of theirs has answered or dropped the one before.
        if let Some(name) = speaker {
            match &analysis.pending {
                Some(p) => self.pending.insert(name, p.clone()),
                None => self.pending.remove(&name),
            };
        }
        Ok(Accepted { analysis, messages })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::SPOKEN_INTERNAL_FAILURE;
    use considerate_planning::InstructionSpec;

    const PEOPLE: &str = "people:
  - {name: Bob, device_address: 10.0.0.12, location: 4}
  - {name: Carol, device_address: 10.0.0.13, location: 8}
";

    /// An outbox in memory that can be told to fail.
    #[derive(Default)]
    struct Memory {
        next: i64,
        queued: Vec<i64>,
        flushes: usize,
        ids_fail: bool,
        push_fails: bool,
        moved: bool,
    }

    impl Outbox for Memory {
        type Message = i64;
        fn next_id(&mut self) -> i64 {
            self.next
        }
        fn reserve(&mut self, n: usize) -> Result<i64> {
            if self.ids_fail {
                return Err(VerbalError::IdAllocator { problem: "ids: disk full".into() });
            }
            let first = self.next + i64::from(self.moved);
            self.next = first + n as i64;
            Ok(first)
        }
        fn encode(&self, x: &InstructionSpec) -> Result<i64> {
            Ok(x.id)
        }
        fn push(&mut self, m: &i64) -> Result<()> {
            if self.push_fails {
                return Err(VerbalError::Outbox { problem: "outbox: disk full".into() });
            }
            self.queued.push(*m);
            Ok(())
        }
        fn flush(&mut self) {
            self.flushes += 1;
        }
    }

    fn perception(file: &str) -> (tempfile::TempDir, Perception) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("people.yaml");
        std::fs::write(&path, file).unwrap();
        let people = PeopleStore::open(&path, None, None, 0);
        (dir, Perception::new(people, VerbalAnalyzer::default()))
    }

    #[test]
    fn a_chain_is_reserved_queued_in_order_then_flushed() {
        let (_dir, mut p) = perception(PEOPLE);
        let mut out = Memory { next: 40, ..Memory::default() };
        let a = p.hear(&mut out, b"10.0.0.13", b"Check Bob's status.", 3.0);
        assert_eq!(
            (a.speaker.as_str(), a.reply.as_str()),
            ("Carol", "I will check on Bob and report back to Carol.")
        );
        let accepted = a.outcome.unwrap();
        assert_eq!(accepted.messages, [40, 41]);
        assert_eq!(accepted.analysis.instructions[1].previous_id, Some(40));
        assert_eq!((out.queued, out.next, out.flushes), (vec![40, 41], 42, 1));
    }

    #[test]
    fn a_rejected_input_takes_no_ids_and_queues_nothing() {
        let (_dir, mut p) = perception(PEOPLE);
        let mut out = Memory { next: 7, ..Memory::default() };
        let a = p.hear(&mut out, b"10.0.0.12", b"  ?! ", 0.0);
        assert_eq!(
            (a.speaker.as_str(), a.reply.as_str()),
            ("Bob", "Sorry, I did not hear anything.")
        );
        assert_eq!(a.outcome.unwrap_err().error, VerbalError::EmptyText);
        let a = p.hear(&mut out, b"10.0.0.\xff", b"Chat with me.", 0.0);
        let r = a.outcome.unwrap_err();
        assert_eq!(
            (r.reason.as_str(), r.error),
            ("the device address is not valid UTF-8", VerbalError::DeviceNotUtf8)
        );
        assert_eq!(a.reply, VerbalError::UnknownDevice { address: String::new() }.spoken());
        assert_eq!((out.next, out.queued.len(), out.flushes), (7, 0, 0));
    }

    #[test]
    fn an_unknown_device_is_told_why_the_database_is_empty() {
        let (_dir, mut p) = perception("people: [{name: Bob}]\n");
        let a = p.hear(&mut Memory::default(), b"10.0.0.12", b"Chat with me.", 0.0);
        let reason = a.outcome.unwrap_err().reason;
        assert!(reason.starts_with("unknown device \"10.0.0.12\""), "{reason}");
        assert!(reason.contains("(the Human database is empty: "), "{reason}");
        assert!(reason.contains("the file was moved to"), "{reason}");
    }

    #[test]
    fn the_robots_own_failures_are_apologised_for() {
        let (_dir, mut p) = perception(PEOPLE);
        for (out, reason, ids_failed) in [
            (Memory { ids_fail: true, ..Memory::default() }, "ids: disk full", true),
            (Memory { moved: true, ..Memory::default() }, "id allocator moved from 0 to 1", true),
            (Memory { push_fails: true, ..Memory::default() }, "outbox: disk full", false),
        ] {
            let mut out = out;
            let a = p.hear(&mut out, b"10.0.0.12", b"Chat with me.", 0.0);
            assert_eq!(a.reply, SPOKEN_INTERNAL_FAILURE);
            let r = a.outcome.unwrap_err();
            assert_eq!(r.reason, reason);
            assert_eq!(matches!(r.error, VerbalError::IdAllocator { .. }), ids_failed);
            assert!(!matches!(r.error, VerbalError::Sentiment));
            assert_eq!((out.queued.len(), out.flushes), (0, 0));
        }
        let a = Answer::<i64>::unreadable("malformed message: text needs 9 bytes".into());
        assert_eq!(
            (a.reply.as_str(), a.speaker.as_str()),
            ("Sorry, I could not read that message.", "")
        );
        assert_eq!(a.outcome.unwrap_err().reason, "malformed message: text needs 9 bytes");
    }
}
