//! Where each planned function is done, or why it is not yet: a place named
//! for it ("play music in the kitchen"), someone's room ("go to Bob's room"),
//! else where its target was last seen. A request the robot cannot place or
//! aim ("go there", "check on her", an unknown room, "set a reminder") becomes
//! a clarifying question; a movement word that is not a request ("my daughter
//! is coming to visit") is dropped.

use crate::clarify::Need;
use crate::dictionary::{AnswerKind, Dictionary, Owner, TargetRule};
use crate::error::{Result, VerbalError};
use crate::human::Human;
use crate::matcher::{Hit, Matched, PlaceRef, Who};
use crate::plan::Planned;
use considerate_planning::Priority;

pub(crate) enum Resolved {
    /// Done at this node (the steps at the target).
    At(i64),
    /// A question answered at once, about this person.
    Answer(AnswerKind, usize),
    Ask(Need),
    Drop,
}

fn whereabouts(person: &Human) -> Result<i64> {
    person.whereabouts().ok_or_else(|| VerbalError::NoDestination { person: person.name.clone() })
}

/// Does the clause of `hit` say anything beyond the phrase itself, the speaker
/// and filler words ("remind me to feed the cat" does; "set a reminder for me"
/// does not)?
fn has_content(dict: &Dictionary, matched: &Matched, hit: &Hit) -> bool {
    let clause = matched.clause_of[hit.start];
    let other_hits = |k: usize| {
        matched
            .hits
            .iter()
            .any(|h| h.owner == Owner::Request && (h.start..h.start + h.len).contains(&k))
    };
    (0..matched.words.len()).any(|k| {
        let w = &matched.words[k];
        matched.clause_of[k] == clause
            && !(hit.start..hit.start + hit.len).contains(&k)
            && !other_hits(k)
            && !dict.speaker_words.contains(w)
            && !dict.filler_words.contains(w)
    })
}

pub(crate) fn resolve(
    dict: &Dictionary,
    matched: &Matched,
    p: &Planned,
    people: &[Human],
    speaker: usize,
    has_time: bool,
) -> Result<Resolved> {
    let f = dict.function(p.function);
    let Some(hit) = p.hit else {
        return Ok(Resolved::At(whereabouts(p.target)?));
    };
    if !p.requested {
        // Called for by a condition: where it happened, else where they are.
        let at = matched.place_for(&hit, false).filter(|m| m.located);
        return Ok(match at.map(|m| &m.place) {
            Some(PlaceRef::Nodes(n)) if n.len() == 1 => Resolved::At(n[0]),
            _ => Resolved::At(whereabouts(p.target)?),
        });
    }
    let nobody_named = matched.people().iter().all(|&q| q == speaker);
    if f.target == TargetRule::Mentioned
        && matched.nearest(&hit) == Some(Who::Unresolved)
        && nobody_named
    {
        return Ok(Resolved::Ask(Need::Person));
    }
    if let Some(kind) = f.answer {
        // "Where are my pills?" is not a question about a person, and "go to where
        // Bob is" is a destination.
        let going = matched.hits.iter().any(|h| {
            h.start < hit.start
                && matches!(h.owner, Owner::Function(g) if dict.function(g).movement)
        });
        if kind == AnswerKind::Location && (p.target_index == speaker || going) {
            return Ok(Resolved::Drop);
        }
        return Ok(Resolved::Answer(kind, p.target_index));
    }
    let movement = f.movement || f.general;
    // A reminder's places are its content ("to lock the back door").
    let place = if f.exclusive { None } else { matched.place_for(&hit, movement) };
    if let Some(place) = place {
        return Ok(match &place.place {
            PlaceRef::Nodes(n) if n.len() == 1 => Resolved::At(n[0]),
            PlaceRef::Nodes(_) => Resolved::Ask(Need::Place),
            PlaceRef::RoomOf(w) => match w.person(speaker).and_then(|i| people.get(i)?.room) {
                Some(room) => Resolved::At(room),
                None => Resolved::Ask(Need::Place),
            },
        });
    }
    let clause = matched.clause_of[hit.start];
    let unknown_place = matched.hits.iter().any(|h| {
        h.owner == Owner::UnknownPlace
            && matched.clause_of[h.start] == clause
            && h.start >= hit.start + hit.len
    });
    if unknown_place && !f.exclusive {
        return Ok(Resolved::Ask(Need::Place));
    }
    let imperative = matched.imperative(&hit, &|g| dict.function(g).answer.is_some());
    // Leisure named in a statement is not a request ("I love this song").
    if f.priority == Some(Priority::Positive) && matched.statement(&hit, &dict.speaker_words) {
        return Ok(Resolved::Drop);
    }
    let named_after = matched.named_after(&hit).is_some_and(|w| w != Who::Unresolved);
    if f.needs_place && !named_after {
        return Ok(if imperative { Resolved::Ask(Need::Place) } else { Resolved::Drop });
    }
    if f.general && !imperative && !named_after {
        return Ok(Resolved::Drop);
    }
    let vague = matched.hits.iter().any(|h| h.owner == Owner::VagueTime);
    if f.timed && !has_time && (vague || !has_content(dict, matched, &hit)) {
        return Ok(Resolved::Ask(Need::When));
    }
    Ok(Resolved::At(whereabouts(p.target)?))
}
