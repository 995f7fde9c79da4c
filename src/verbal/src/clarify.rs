//! Clarifying questions: a sentence that is a request, but not sure what or where
//! ("go there", "check on her", "set a reminder"), gets one short question, and
//! what was understood waits for the speaker's next sentence ("the kitchen",
//! "Dana", "in 20 minutes"). A new request instead, or "never mind", drops it.

use crate::dictionary::Owner;
use crate::matcher::{Matched, PlaceRef, Who};
use crate::timing::When;
use considerate_planning::Priority;

/// How long a question waits for its answer (seconds on the planner's clock).
pub const PENDING_TTL_S: f64 = 300.0;

/// What the robot asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Need {
    /// Where to do it.
    Place,
    /// Whom it is for.
    Person,
    /// When (a reminder with nothing said about it).
    When,
    /// What to do at all.
    What,
}

/// A request waiting for the answer to a clarifying question.
#[derive(Debug, Clone, PartialEq)]
pub struct Pending {
    /// Who asked (the speaker's name): only their next sentence answers.
    pub speaker: String,
    pub need: Need,
    /// The function understood (a dictionary index); none for `Need::What`.
    pub function: Option<usize>,
    pub priority: Priority,
    /// Whom it is for, when known (a name in the Human database).
    pub target: Option<String>,
    pub states: Vec<String>,
    /// A time already said ("remind her at eight").
    pub when: Option<When>,
    /// Planner clock when the question was asked.
    pub asked_at: f64,
}

/// What the next sentence says to a pending question.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Reply {
    /// "never mind".
    Cancel,
    /// Not an answer: analyse the sentence on its own.
    NotAnAnswer,
    /// A place (node) to do it at.
    Place(i64),
    /// A person: the target, done where they are.
    Person(Who),
    /// Someone's room ("Bob's room").
    RoomOf(Who),
    Time(When),
}

/// Read the next sentence as an answer to `pending`.
pub(crate) fn reply_to(pending: &Pending, matched: &Matched, when: Option<When>) -> Reply {
    if matched.hits.iter().any(|h| h.owner == Owner::Cancel) {
        return Reply::Cancel;
    }
    let asks_anew = matched
        .hits
        .iter()
        .any(|h| matches!(h.owner, Owner::Function(_) | Owner::Condition(_)) && !h.negated);
    if asks_anew || pending.need == Need::What {
        return Reply::NotAnAnswer;
    }
    let place = matched.places.iter().find_map(|p| match &p.place {
        PlaceRef::Nodes(n) if n.len() == 1 => Some(Reply::Place(n[0])),
        PlaceRef::RoomOf(w) => Some(Reply::RoomOf(*w)),
        PlaceRef::Nodes(_) => None,
    });
    let person = matched.mentions.iter().find(|m| m.who != Who::Unresolved).map(|m| m.who);
    match pending.need {
        Need::Place => place.or(person.map(Reply::Person)).unwrap_or(Reply::NotAnAnswer),
        Need::Person => match person {
            Some(w @ Who::Person(_)) => Reply::Person(w),
            _ => Reply::NotAnAnswer,
        },
        Need::When => when.map(Reply::Time).unwrap_or(Reply::NotAnAnswer),
        Need::What => Reply::NotAnAnswer,
    }
}
