//! Which functions a sentence asks for, from the phrases found in it:
//! requested functions in order; an exclusive one ("remind") alone; a
//! general one ("bring something") only without a specific one; else the
//! stated conditions' functions; else the mood's fallback, but only when
//! nothing at all was named ("I don't need medicine" asks for nothing).

use crate::dictionary::{Dictionary, Owner};
use crate::matcher::{Hit, Matched};
use crate::sentiment::Mood;

pub(crate) struct Selection {
    /// Function indices, each with the phrase that asked for it (none when
    /// it came from a condition or the fallback).
    pub functions: Vec<(usize, Option<Hit>)>,
    /// Condition indices stated and not negated.
    pub conditions: Vec<usize>,
}

pub(crate) fn select(dict: &Dictionary, matched: &Matched, mood: Mood) -> Selection {
    let mut functions: Vec<(usize, Option<Hit>)> = Vec::new();
    let mut conditions = Vec::new();
    for h in matched.hits.iter().filter(|h| !h.negated) {
        match h.owner {
            Owner::Function(f) if !functions.iter().any(|(g, _)| *g == f) => functions.push((f, Some(*h))),
            Owner::Condition(c) if !conditions.contains(&c) => conditions.push(c),
            _ => {}
        }
    }
    if let Some(&exclusive) = functions.iter().find(|(f, _)| dict.function(*f).exclusive) {
        // The rest of the sentence is the content ("remind me to take my pills").
        functions = vec![exclusive];
        conditions.clear();
    }
    if functions.iter().any(|(f, _)| !dict.function(*f).general) {
        functions.retain(|(f, _)| !dict.function(*f).general);
    }
    if functions.is_empty() {
        for &c in &conditions {
            let f = dict.condition_function[c];
            if !functions.iter().any(|(g, _)| *g == f) {
                functions.push((f, None));
            }
        }
    }
    let named_anything = matched.hits.iter().any(|h| h.owner != Owner::Neutral);
    if functions.is_empty() && !named_anything {
        let fallback = match mood {
            Mood::Negative => dict.fallback[0],
            Mood::Neutral => dict.fallback[1],
            Mood::Positive => dict.fallback[2],
        };
        functions.extend(fallback.map(|f| (f, None)));
    }
    Selection { functions, conditions }
}
