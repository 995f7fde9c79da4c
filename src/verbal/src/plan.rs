//! Who each function is for, at which priority, and how the reply states
//! that person's condition or mood.
//!
//! A condition belongs to the person nearest to it in its clause, else to
//! the speaker ("Bob fell", "I have a fever"). A function's target: the
//! person nearest in its clause (a speaker word such as "me" meaning the
//! speaker), else the first other person named, else the speaker. A function is physical when its
//! priority says so or when its target has a condition; otherwise the
//! speaker's mood ranks it (Section 4.2.1). A person with a condition that
//! no requested function serves gets the condition's own function ("Check
//! on Dana, I have a headache" also brings the speaker medicine).

use crate::dictionary::{Dictionary, TargetRule};
use crate::human::Human;
use crate::matcher::Matched;
use crate::select::Selection;
use crate::sentiment::Mood;
use considerate_planning::Priority;

/// One function for one person, before ids are given out.
pub(crate) struct Planned<'a> {
    pub function: usize,
    pub priority: Priority,
    pub target: &'a Human,
    /// For the reply's `{target_state}`: "has a fever", "feels bad", or nothing.
    pub states: Vec<&'a str>,
}

pub(crate) fn plan<'a>(
    dict: &'a Dictionary,
    matched: &Matched,
    selection: &Selection,
    people: &'a [Human],
    speaker: usize,
    mood: Mood,
) -> Vec<Planned<'a>> {
    let person = |i: Option<usize>| i.unwrap_or(speaker);
    // (condition, person it belongs to), without repeats.
    let mut owned: Vec<(usize, usize)> = Vec::new();
    for (c, hit) in &selection.conditions {
        let owner = person(matched.person_for(hit, speaker));
        if !owned.contains(&(*c, owner)) {
            owned.push((*c, owner));
        }
    }
    let first_other = matched.first_person(speaker);

    let mut out: Vec<(usize, usize)> = Vec::new();
    for (f, hit) in &selection.functions {
        let target = match dict.function(*f).target {
            TargetRule::Speaker => speaker,
            TargetRule::Mentioned => {
                person(hit.and_then(|h| matched.person_for(&h, speaker)).or(first_other))
            }
        };
        out.push((*f, target));
    }
    // People with a condition that no requested function serves get the
    // conditions' own functions ("I fell and my head hurts": both).
    let served: Vec<usize> = out.iter().map(|&(_, t)| t).collect();
    for &(c, owner) in &owned {
        let f = dict.condition_function[c];
        if !served.contains(&owner) && !out.contains(&(f, owner)) {
            out.push((f, owner));
        }
    }
    out.into_iter()
        .map(|(function, target)| {
            let conditions: Vec<&str> = owned
                .iter()
                .filter(|&&(_, o)| o == target)
                .map(|&(c, _)| dict.condition(c).says.as_str())
                .collect();
            let fixed = dict.function(function).priority;
            let priority = fixed.unwrap_or(if conditions.is_empty() {
                mood_priority(mood)
            } else {
                Priority::Physical
            });
            let states = if !conditions.is_empty() {
                conditions
            } else if fixed.is_none() && target == speaker {
                // The mood is the speaker's; it is not said of anyone else.
                vec![mood_words(dict, mood)]
            } else {
                Vec::new()
            };
            Planned { function, priority, target: &people[target], states }
        })
        .collect()
}

/// Section 4.2.1: a request without a physical need is ranked by the mood
/// it was said in (negative before neutral before positive).
pub fn mood_priority(mood: Mood) -> Priority {
    match mood {
        Mood::Negative => Priority::Negative,
        Mood::Neutral => Priority::Neutral,
        Mood::Positive => Priority::Positive,
    }
}

fn mood_words(dict: &Dictionary, mood: Mood) -> &str {
    match mood {
        Mood::Negative => &dict.spec.moods.negative,
        Mood::Neutral => &dict.spec.moods.neutral,
        Mood::Positive => &dict.spec.moods.positive,
    }
}
