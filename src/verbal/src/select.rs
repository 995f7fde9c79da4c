//! Which functions and conditions a sentence names, from the phrases found
//! in it: requested functions in order; an exclusive one ("remind") alone,
//! the rest of the sentence being its content; a general one ("bring
//! something") only without a specific one. The mood's fallback applies
//! only when nothing at all was named ("I don't need medicine" asks for
//! nothing, so the robot does not start to encourage).

use crate::dictionary::{Dictionary, Owner};
use crate::matcher::{Hit, Matched};
use crate::sentiment::Mood;

pub(crate) struct Selection {
    /// Function indices, each with the phrase that asked for it (none for
    /// the mood's fallback).
    pub functions: Vec<(usize, Option<Hit>)>,
    /// Condition indices stated and not negated, each with its phrase.
    pub conditions: Vec<(usize, Hit)>,
}

pub(crate) fn select(dict: &Dictionary, matched: &Matched, mood: Mood) -> Selection {
    let mut functions: Vec<(usize, Option<Hit>)> = Vec::new();
    let mut conditions: Vec<(usize, Hit)> = Vec::new();
    for h in matched.hits.iter().filter(|h| !h.negated) {
        match h.owner {
            Owner::Function(f) if !functions.iter().any(|(g, _)| *g == f) => {
                functions.push((f, Some(*h)))
            }
            Owner::Condition(c) => conditions.push((c, *h)),
            _ => {}
        }
    }
    if let Some(&exclusive) = functions.iter().find(|(f, _)| dict.function(*f).exclusive) {
        functions = vec![exclusive];
        conditions.clear();
    }
    if functions.iter().any(|(f, _)| !dict.function(*f).general) {
        functions.retain(|(f, _)| !dict.function(*f).general);
    }
    let named_anything = matched.hits.iter().any(|h| h.owner != Owner::Neutral);
    if !named_anything {
        let fallback = match mood {
            Mood::Negative => dict.fallback[0],
            Mood::Neutral => dict.fallback[1],
            Mood::Positive => dict.fallback[2],
        };
        functions.extend(fallback.map(|f| (f, None)));
    }
    Selection { functions, conditions }
}
