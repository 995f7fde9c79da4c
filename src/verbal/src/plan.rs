//! Who each function is for, at which priority, and how the reply states
//! that person's condition or mood.
//!
//! A condition belongs to the person nearest to it in its clause (a pronoun
//! standing for the last person named), else to the speaker ("Bob fell", "I
//! have a fever", "talk to Bob, he is lonely"). A function's target: the person
//! nearest in its clause (a speaker word such as "me" meaning the speaker), else
//! the first other person named, else the speaker.
//!
//! Priority by what the request is (Table 5-5): the function's own class
//! (physical for medicine, positive for leisure, else neutral); physical when
//! its target has a physical condition; raised to negative when its target is
//! in a negative state: a negative emotion ("lonely", "scared"), or a negative
//! VADER score on a sentence that says how someone is ("I feel awful").
//! Politeness or cheer never changes the class. A person with a condition that
//! no requested function serves gets the condition's own function ("Check on
//! Dana, I have a headache" also brings the speaker medicine); of several
//! emotions only the first one's.

use crate::dictionary::{ConditionClass, Dictionary, Owner, TargetRule};
use crate::human::Human;
use crate::matcher::{Hit, Matched};
use crate::select::Selection;
use crate::sentiment::Mood;
use considerate_planning::Priority;

/// One function for one person, before destinations and ids.
pub(crate) struct Planned<'a> {
    pub function: usize,
    pub priority: Priority,
    pub target: &'a Human,
    /// The person's index in the database.
    pub target_index: usize,
    /// For the reply's `{target_state}`: "has a fever", "feels bad", or nothing.
    pub states: Vec<&'a str>,
    /// The phrase that asked for it, or the condition that called for it.
    pub hit: Option<Hit>,
    /// Asked for in words (not only called for by a condition or the mood).
    pub requested: bool,
}

/// How urgent each class is, for "raise to at least negative".
fn rank(p: Priority) -> u8 {
    match p {
        Priority::Physical => 4,
        Priority::Negative => 3,
        Priority::Neutral => 2,
        Priority::Positive => 1,
        Priority::SelfGenerated => 0,
    }
}

/// Whose negative mood a negative VADER score states: the person nearest the
/// first state word ("I feel", "Bob seems"), when the sentence has one.
fn mood_owner(dict: &Dictionary, matched: &Matched, mood: Mood, speaker: usize) -> Option<usize> {
    if mood != Mood::Negative {
        return None;
    }
    let at = matched.words.iter().position(|w| dict.state_words.contains(w))?;
    let probe = Hit { owner: Owner::Neutral, start: at, len: 1, negated: false };
    Some(matched.person_for(&probe, speaker).unwrap_or(speaker))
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
    // (condition, person it belongs to, phrase), without repeats.
    let mut owned: Vec<(usize, usize, Hit)> = Vec::new();
    for (c, hit) in &selection.conditions {
        // A clause naming nobody goes on about the person before ("Eli cut
        // himself and there's blood everywhere").
        let before = owned.last().map(|&(_, o, _)| o);
        let owner = matched.person_for(hit, speaker).or(before).unwrap_or(speaker);
        if !owned.iter().any(|&(d, o, _)| (d, o) == (*c, owner)) {
            owned.push((*c, owner, *hit));
        }
    }
    let physical = |c: usize| dict.condition(c).class == ConditionClass::Physical;
    let moody = mood_owner(dict, matched, mood, speaker);
    let first_other = matched.first_person(speaker);

    let mut out: Vec<(usize, usize, Option<Hit>, bool)> = Vec::new();
    for (f, hit) in &selection.functions {
        let target = match dict.function(*f).target {
            TargetRule::Speaker => speaker,
            TargetRule::Mentioned => {
                person(hit.and_then(|h| matched.person_for(&h, speaker)).or(first_other))
            }
        };
        out.push((*f, target, *hit, hit.is_some()));
    }
    // People with a condition that no requested function serves get the
    // conditions' own functions ("I fell and my head hurts": both); of their
    // emotions only the first, and none beside a physical need.
    let served: Vec<usize> = out.iter().map(|&(_, t, _, _)| t).collect();
    let has_physical = |o: usize| owned.iter().any(|&(c, p, _)| p == o && physical(c));
    let requested_any = !out.is_empty();
    // A caregiver called for someone sees to all their needs ("I fell and my knee
    // hurts" is the caregiver, not medicine too).
    let covered = |o: usize| {
        owned
            .iter()
            .any(|&(c, p, _)| p == o && dict.function(dict.condition_function[c]).serves_all)
    };
    for &(c, owner, hit) in &owned {
        let f = dict.condition_function[c];
        if covered(owner) && physical(c) && !dict.function(f).serves_all {
            continue;
        }
        // An emotion calls for its function only when nothing was asked for
        // ("I'm worried about Bob, check on him" is the check alone).
        let emotion_served = !physical(c)
            && (requested_any
                || has_physical(owner)
                || out.iter().any(|&(_, t, _, r)| t == owner && !r));
        if !served.contains(&owner)
            && !emotion_served
            && !out.iter().any(|o| (o.0, o.1) == (f, owner))
        {
            out.push((f, owner, Some(hit), false));
        }
    }
    if let (Some(owner), Some(f)) = (moody, dict.fallback[0]) {
        if !requested_any && !out.iter().any(|&(_, t, _, _)| t == owner) {
            out.push((f, owner, None, false));
        }
    }
    out.into_iter()
        .map(|(function, target, hit, requested)| {
            let conditions: Vec<(usize, &str)> = owned
                .iter()
                .filter(|&&(_, o, _)| o == target)
                .map(|&(c, _, _)| (c, dict.condition(c).says.as_str()))
                .collect();
            let base = dict.function(function).priority.unwrap_or(Priority::Neutral);
            let negative = moody == Some(target) || conditions.iter().any(|&(c, _)| !physical(c));
            let priority = if conditions.iter().any(|&(c, _)| physical(c)) {
                Priority::Physical
            } else if negative && rank(base) < rank(Priority::Negative) {
                Priority::Negative
            } else {
                base
            };
            let mut states: Vec<&str> = conditions.iter().map(|&(_, s)| s).collect();
            if states.is_empty() && moody == Some(target) {
                states.push(&dict.spec.moods.negative);
            }
            Planned {
                function,
                priority,
                target: &people[target],
                target_index: target,
                states,
                hit,
                requested,
            }
        })
        .collect()
}
