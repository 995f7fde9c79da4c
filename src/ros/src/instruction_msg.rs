//! considerate_msgs/Instruction <-> the planning core's `Instruction`.

use considerate_planning::instruction::{Instruction, InstructionType};
use considerate_planning::{PlanError, Task, TaskState};
use rosrust_msg::considerate_msgs::Instruction as Msg;

/// Turn a received message into a core instruction. Field values are
/// checked by the task buffer; this only rejects what cannot be mapped.
/// A `start_time` of 0 means "now" (`now` is the receive time).
pub fn from_msg(m: &Msg, now: f64) -> Result<Instruction, PlanError> {
    if m.id < 0 {
        return Err(PlanError::invalid("instruction.id", format!("{} must be >= 0", m.id)));
    }
    let previous_id = match m.previous_id {
        Msg::NONE => None,
        p if p >= 0 => Some(p as i64),
        p => {
            return Err(PlanError::invalid(
                "instruction.previous_id",
                format!("{p} is neither NONE (-1) nor an instruction id"),
            ))
        }
    };
    let kind = match m.type_ {
        Msg::TYPE_HUMAN => InstructionType::Human,
        Msg::TYPE_ROBOT => InstructionType::Robot,
        t => {
            return Err(PlanError::invalid(
                "instruction.type",
                format!("{t} is neither TYPE_HUMAN (0) nor TYPE_ROBOT (1)"),
            ))
        }
    };
    Ok(Instruction {
        id: m.id as i64,
        previous_id,
        gamma: m.gamma,
        beta: m.beta,
        kind,
        start_time: if m.start_time == 0.0 { now } else { m.start_time },
        duration: m.duration,
        source: m.source.clone(),
        target: m.target.clone(),
        status: m.status.clone(),
        function: m.function.clone(),
        destination: m.destination as i64,
    })
}

/// The message for an instruction with its report-back fields.
pub fn to_msg(x: &Instruction, state: u8, reward: f64, completed_at: f64, reason: &str) -> Msg {
    Msg {
        id: x.id as i32,
        previous_id: x.previous_id.map_or(Msg::NONE, |p| p as i32),
        gamma: x.gamma,
        beta: x.beta,
        type_: match x.kind {
            InstructionType::Human => Msg::TYPE_HUMAN,
            InstructionType::Robot => Msg::TYPE_ROBOT,
        },
        start_time: x.start_time,
        duration: x.duration,
        source: x.source.clone(),
        target: x.target.clone(),
        status: x.status.clone(),
        function: x.function.clone(),
        destination: x.destination as i32,
        state,
        reward,
        reason: reason.to_string(),
        completed_at,
    }
}

pub fn task_to_msg(t: &Task) -> Msg {
    let state = match t.state {
        TaskState::Pending => Msg::PENDING,
        TaskState::Active => Msg::ACTIVE,
        TaskState::Done => Msg::DONE,
        TaskState::Cancelled => Msg::CANCELLED,
    };
    to_msg(&t.instruction, state, t.reward, t.completed_at.unwrap_or(0.0), &t.reason)
}

/// What the robot says when it performs an instruction (published on
/// `/considerate/say`), and what its tablet shows (`/considerate/tablet`).
pub fn performance(x: &Instruction) -> (String, String) {
    let who = if x.target.is_empty() { "there".to_string() } else { x.target.clone() };
    let say = match x.function.as_str() {
        "chat" => format!("Hello {who}, I am here. Shall we have a chat?"),
        "encourage" => format!("{who}, you are doing well. I am here for you."),
        "check_status" => format!("{who}, how are you feeling right now?"),
        "report" => format!("{who}, here is my report on the person you asked about."),
        "remind" => format!("{who}, a gentle reminder of your schedule."),
        "play_music" => format!("{who}, here is some music for you."),
        "play_audio" => format!("{who}, here is something to listen to."),
        "tell_story" => format!("{who}, here is a story for you."),
        "play_game" => format!("{who}, shall we play a game?"),
        "dance" => format!("{who}, here is my dance for you!"),
        "assist" => format!("{who}, I am here to help. What shall we do first?"),
        "bring_water" => format!("{who}, here is something to drink."),
        "bring_item" => format!("{who}, I have come with what you asked for."),
        "go_to" => format!("I am here, {who}."),
        "bring_medicine" => format!("{who}, I have come about your medicine."),
        "call_caregiver" => format!("{who}, I am calling the caregiver for you."),
        "welcome" => format!("Welcome, {who}! Please come in."),
        "" => format!("Hello {who}."),
        f => format!("{who}, I am here to help: {}.", f.replace('_', " ")),
    };
    let tablet = format!(
        "{} for {who} (request {}, from {})",
        x.function.replace('_', " "),
        x.id,
        if x.source.is_empty() { "unknown" } else { &x.source }
    );
    (say, tablet)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn msg() -> Msg {
        Msg {
            id: 3,
            previous_id: Msg::NONE,
            gamma: 8.0,
            beta: 0.98,
            destination: 4,
            duration: 5.0,
            function: "chat".into(),
            target: "alex".into(),
            ..Default::default()
        }
    }

    #[test]
    fn maps_every_field_and_back() {
        let x = from_msg(
            &Msg { start_time: 12.5, previous_id: 1, type_: Msg::TYPE_ROBOT, ..msg() },
            99.0,
        )
        .unwrap();
        assert_eq!(
            (x.id, x.previous_id, x.kind, x.start_time, x.destination),
            (3, Some(1), InstructionType::Robot, 12.5, 4)
        );
        let m = to_msg(&x, Msg::DONE, 1.5, 20.0, "");
        assert_eq!(
            (m.id, m.previous_id, m.type_, m.state, m.reward),
            (3, 1, Msg::TYPE_ROBOT, Msg::DONE, 1.5)
        );
    }

    #[test]
    fn zero_start_time_means_now_and_bad_codes_are_named() {
        assert_eq!(from_msg(&msg(), 42.0).unwrap().start_time, 42.0);
        assert!(from_msg(&Msg { id: -2, ..msg() }, 0.0)
            .unwrap_err()
            .to_string()
            .contains("instruction.id"));
        assert!(from_msg(&Msg { previous_id: -7, ..msg() }, 0.0)
            .unwrap_err()
            .to_string()
            .contains("previous_id"));
        assert!(from_msg(&Msg { type_: 9, ..msg() }, 0.0)
            .unwrap_err()
            .to_string()
            .contains("instruction.type"));
    }

    #[test]
    fn performances_name_the_person() {
        let x = from_msg(&msg(), 1.0).unwrap();
        let (say, tablet) = performance(&x);
        assert!(say.contains("alex") && say.contains("chat"));
        assert!(tablet.contains("request 3"));
    }
}
