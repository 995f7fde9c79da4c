//! verbal_perception's speech side on ROS: the instruction outbox as the library's
//! `Outbox`, and an `Answer` as the messages it becomes (the reply on /considerate/say,
//! the SpeechResult on /considerate/verbal/result) and the log line that says what
//! happened.

use crate::error::Result;
use crate::instruction_outbox::Outbox as InstructionOutbox;
use crate::node::advertise;
use crate::publish::SendLogged;
use crate::verbal_io::{excerpt, instruction_msg};
use considerate_planning::InstructionSpec;
use considerate_verbal::{Answer, Outbox, VerbalError};
use rosrust_msg::considerate_msgs::{Instruction as InstructionMsg, SpeechResult};
use rosrust_msg::std_msgs::{Header, String as StringMsg};

/// The node's outbox to the task planner, with its id allocator.
pub struct PlannerOutbox(pub InstructionOutbox);

impl Outbox for PlannerOutbox {
    type Message = InstructionMsg;
    fn next_id(&mut self) -> i64 {
        self.0.ids().peek()
    }
    fn reserve(&mut self, n: usize) -> considerate_verbal::Result<i64> {
        self.0.ids().reserve(n).map_err(|e| VerbalError::IdAllocator { problem: e.to_string() })
    }
    fn encode(&self, x: &InstructionSpec) -> considerate_verbal::Result<InstructionMsg> {
        instruction_msg(x).map_err(|e| VerbalError::Outbox { problem: e.to_string() })
    }
    fn push(&mut self, m: &InstructionMsg) -> considerate_verbal::Result<()> {
        self.0.push(m.clone()).map_err(|e| VerbalError::Outbox { problem: e.to_string() })
    }
    fn flush(&mut self) {
        self.0.flush();
    }
}

/// Where the node answers.
pub struct SpeechOutputs {
    say: rosrust::Publisher<StringMsg>,
    result: rosrust::Publisher<SpeechResult>,
}

impl SpeechOutputs {
    pub fn advertise() -> Result<SpeechOutputs> {
        Ok(SpeechOutputs {
            say: advertise("/considerate/say", 10)?,
            result: advertise("/considerate/verbal/result", 50)?,
        })
    }

    /// Log and publish the answer to `text` from `device`, heard on `topic`.
    pub fn answer(&self, topic: &str, device: &[u8], text: &[u8], a: &Answer<InstructionMsg>) {
        let result = speech_result(a, topic, &String::from_utf8_lossy(device), rosrust::now());
        let said = format!("{:?} ({} bytes)", excerpt(text, 80), text.len());
        match &a.outcome {
            Ok(accepted) => {
                let list: Vec<String> = accepted.messages.iter().map(describe).collect();
                rosrust::ros_info!(
                    "verbal_perception: {} ({}) on {topic}: {said}: {} {:+.4} -> [{}]; says {:?}",
                    result.speaker,
                    result.device_address,
                    result.mood,
                    result.compound,
                    list.join(", "),
                    result.reply
                );
            }
            Err(r) => {
                rosrust::ros_warn!(
                    "verbal_perception: rejected {:?} on {topic}: {said}: {}",
                    excerpt(result.device_address.as_bytes(), 64),
                    r.reason
                );
            }
        }
        self.publish(result);
    }

    /// Log and publish the answer to a message on `topic` that could not be parsed.
    pub fn unreadable(&self, topic: &str, device: &str, problem: &crate::error::Error) {
        rosrust::ros_warn!("verbal_perception: rejected a message on {topic}: {problem}");
        let a = Answer::<InstructionMsg>::unreadable(problem.to_string());
        self.publish(speech_result(&a, topic, device, rosrust::now()));
    }

    fn publish(&self, result: SpeechResult) {
        self.say.send_logged(StringMsg { data: result.reply.clone() });
        self.result.send_logged(result);
    }
}

/// The SpeechResult for an answer to an input from `device` on `topic`.
pub fn speech_result(
    a: &Answer<InstructionMsg>,
    topic: &str,
    device: &str,
    stamp: rosrust::Time,
) -> SpeechResult {
    let mut r = SpeechResult {
        header: Header { seq: 0, stamp, frame_id: String::new() },
        device_address: device.to_string(),
        topic: topic.to_string(),
        speaker: a.speaker.clone(),
        reply: a.reply.clone(),
        ..Default::default()
    };
    match &a.outcome {
        Ok(accepted) => {
            let analysis = &accepted.analysis;
            r.accepted = true;
            r.mood = analysis.sentiment.mood.name().to_string();
            r.compound = analysis.sentiment.compound;
            r.functions = analysis.functions.clone();
            r.answered = analysis.answered.clone();
            r.asking = analysis.asking;
            r.conditions = analysis.conditions.clone();
            r.instruction_ids = accepted.messages.iter().map(|m| m.id).collect();
        }
        Err(rejected) => r.reason = rejected.reason.clone(),
    }
    r
}

/// One instruction in a log line: `#12 chat Alex->Alex @0 negative γ5 β0.96 after #11`.
pub fn describe(m: &InstructionMsg) -> String {
    let chain = if m.previous_id == InstructionMsg::NONE {
        String::new()
    } else {
        format!(" after #{}", m.previous_id)
    };
    format!(
        "#{} {} {}->{} @{} {} γ{} β{}{}",
        m.id, m.function, m.source, m.target, m.destination, m.status, m.gamma, m.beta, chain
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use considerate_verbal::{Accepted, Rejected, VerbalAnalyzer};

    fn accepted() -> Answer<InstructionMsg> {
        let mut db = considerate_verbal::HumanDb::new();
        let mut alex = considerate_verbal::Human::new("Alex", "10.0.0.11");
        alex.location = Some(0);
        db.register(alex).unwrap();
        let mut ids = considerate_verbal::SequentialIds::starting_at(11);
        let analysis = VerbalAnalyzer::default()
            .analyze(&db, "10.0.0.11", "Chat with me, I feel bad.", 2.0, &mut ids)
            .unwrap();
        let messages = analysis.instructions.iter().map(|x| instruction_msg(x).unwrap()).collect();
        Answer {
            speaker: "Alex".into(),
            reply: analysis.reply.clone(),
            outcome: Ok(Accepted { analysis, messages }),
        }
    }

    #[test]
    fn an_accepted_answer_carries_the_analysis_and_the_ids() {
        let r =
            speech_result(&accepted(), "/speech", "10.0.0.11", rosrust::Time { sec: 0, nsec: 0 });
        assert!(r.accepted && r.reason.is_empty());
        assert_eq!((r.speaker.as_str(), r.mood.as_str()), ("Alex", "negative"));
        assert_eq!(
            (r.functions.clone(), r.instruction_ids.clone()),
            (vec!["chat".into()], vec![11])
        );
        assert_eq!((r.topic.as_str(), r.device_address.as_str()), ("/speech", "10.0.0.11"));
        assert_eq!(r.reply, "Alex feels bad and may need to chat.");
    }

    #[test]
    fn a_rejected_answer_carries_the_reason() {
        let a: Answer<InstructionMsg> = Answer {
            speaker: String::new(),
            reply: "Sorry.".into(),
            outcome: Err(Rejected { reason: "empty text".into(), error: VerbalError::EmptyText }),
        };
        let r =
            speech_result(&a, "/speech/bob_phone", "10.0.0.12", rosrust::Time { sec: 0, nsec: 0 });
        assert!(!r.accepted && r.instruction_ids.is_empty() && r.mood.is_empty());
        assert_eq!((r.reason.as_str(), r.reply.as_str()), ("empty text", "Sorry."));
    }

    #[test]
    fn descriptions_name_the_chain() {
        let Ok(a) = accepted().outcome else { panic!() };
        let mut m = a.messages[0].clone();
        assert_eq!(describe(&m), "#11 chat Alex->Alex @0 negative γ5 β0.96");
        m.previous_id = 10;
        assert!(describe(&m).ends_with(" after #10"));
    }
}
