//! Finding dictionary phrases in a sentence. Known people's names are taken
//! out first (so "check Bob's status" meets the phrase "check status" and
//! Bob becomes the one it is about), then ignored words; clause words act
//! like commas. Overlapping phrases: the longest wins. A phrase is negated
//! when a negation stands at most `negation_window` words before it in the
//! same clause ("I don't need medicine").

use crate::dictionary::{Dictionary, Owner};
use crate::places::Places;
use crate::text::Word;

/// A phrase found in the sentence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Hit {
    pub owner: Owner,
    /// Position among the remaining (filtered) words.
    pub start: usize,
    pub len: usize,
    pub negated: bool,
}

/// Who a mention stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Who {
    /// A speaker word ("me", "my", "I").
    Speaker,
    /// A `NameKey::person` named in the sentence (or a pronoun for the last one named).
    Person(usize),
    /// A pronoun ("her") with nobody named before it.
    Unresolved,
}

impl Who {
    /// The person's index in the database, `speaker` for a speaker word; None for an
    /// unresolved pronoun.
    pub fn person(self, speaker: usize) -> Option<usize> {
        match self {
            Who::Speaker => Some(speaker),
            Who::Person(p) => Some(p),
            Who::Unresolved => None,
        }
    }
}

/// A person named or referred to in the sentence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mention {
    pub who: Who,
    /// Where the name stood: between filtered words `at - 1` and `at`.
    pub at: usize,
    /// Clause number (counting breaks from 0).
    pub clause: usize,
}

/// What a place mention names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlaceRef {
    /// Graph nodes (more than one: the name is ambiguous).
    Nodes(Vec<i64>),
    /// Someone's own room ("Bob's room", "my room").
    RoomOf(Who),
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlaceMention {
    pub place: PlaceRef,
    /// Between filtered words `at - 1` and `at`.
    pub at: usize,
    pub clause: usize,
    /// False after "from": where a thing is, not where to take it.
    pub destination: bool,
    /// After "in", "at" ...: where something happens ("Bob fell in the kitchen").
    pub located: bool,
}

#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Matched {
    /// In sentence order.
    pub hits: Vec<Hit>,
    /// Every name found, in sentence order.
    pub mentions: Vec<Mention>,
    /// Every known place named, in sentence order.
    pub places: Vec<PlaceMention>,
    /// Clause number of each filtered word.
    pub clause_of: Vec<usize>,
    /// The filtered words themselves.
    pub words: Vec<String>,
}

impl Matched {
    /// People named, in order of first mention, without repeats.
    pub fn people(&self) -> Vec<usize> {
        let mut out = Vec::new();
        for m in &self.mentions {
            if let Who::Person(p) = m.who {
                if !out.contains(&p) {
                    out.push(p);
                }
            }
        }
        out
    }

    /// The first person named who is not `skip`.
    pub fn first_person(&self, skip: usize) -> Option<usize> {
        self.people().into_iter().find(|&p| p != skip)
    }

    fn clause(&self, hit: &Hit) -> Option<usize> {
        self.clause_of.get(hit.start).copied()
    }

    /// The mention nearest to a phrase in its own clause ("check on Dana and
    /// bring Bob his pills", "Dana has a fever, chat with me").
    pub fn nearest(&self, hit: &Hit) -> Option<Who> {
        let clause = self.clause(hit);
        let distance = |at: usize| {
            if at <= hit.start {
                hit.start - at
            } else {
                at.saturating_sub(hit.start + hit.len)
            }
        };
        self.mentions
            .iter()
            .filter(|m| Some(m.clause) == clause)
            .min_by_key(|m| distance(m.at))
            .map(|m| m.who)
    }

    /// Whom a phrase is about: the nearest mention, a speaker word meaning
    /// `speaker`. None when the clause names nobody (or only an unresolved "her").
    pub fn person_for(&self, hit: &Hit, speaker: usize) -> Option<usize> {
        self.nearest(hit)?.person(speaker)
    }

    /// Someone named in or after the phrase in its clause ("come to me", "go to Bob",
    /// "over here").
    pub fn named_after(&self, hit: &Hit) -> Option<Who> {
        let clause = self.clause(hit);
        self.mentions.iter().find(|m| Some(m.clause) == clause && m.at > hit.start).map(|m| m.who)
    }

    /// The place a phrase is to be done at: the first destination after it in its
    /// clause, else one before it in the clause; with `anywhere`, else the first
    /// destination in the sentence ("go and stand by the TV").
    pub fn place_for(&self, hit: &Hit, anywhere: bool) -> Option<&PlaceMention> {
        let clause = self.clause(hit);
        let in_clause = |p: &&PlaceMention| p.destination && Some(p.clause) == clause;
        self.places
            .iter()
            .filter(in_clause)
            .find(|p| p.at >= hit.start + hit.len)
            .or_else(|| self.places.iter().rfind(|p| in_clause(p)))
            .or_else(|| if anywhere { self.places.iter().find(|p| p.destination) } else { None })
    }

    /// Does the phrase open its clause?
    pub fn starts_clause(&self, hit: &Hit) -> bool {
        hit.start == 0 || self.clause_of.get(hit.start - 1).copied() != self.clause(hit)
    }

    /// Is the phrase a request: its clause opens with a function's phrase
    /// ("put on some music", "bring me ..."), or a request phrase ("could you ...")
    /// comes before it in its clause.
    /// `is_answer`: the function is a question ("where did Bob go" asks nothing of
    /// the robot but an answer).
    pub fn imperative(&self, hit: &Hit, is_answer: &dyn Fn(usize) -> bool) -> bool {
        let clause = self.clause(hit);
        self.hits.iter().any(|h| {
            self.clause(h) == clause
                && h.start <= hit.start
                && match h.owner {
                    Owner::Request => true,
                    Owner::Function(f) => self.starts_clause(h) && !is_answer(f),
                    _ => false,
                }
        })
    }

    /// Is the phrase's clause a statement about someone ("I love this song", "Bob
    /// likes jazz"): it opens with a speaker word or a person, and asks nothing ("I'd
    /// like a song" does)?
    pub fn statement(&self, hit: &Hit, speaker_words: &std::collections::HashSet<String>) -> bool {
        let clause = self.clause(hit);
        let Some(first) = (0..self.words.len()).find(|&k| self.clause_of.get(k).copied() == clause)
        else {
            return false;
        };
        let opens_with_someone = speaker_words.contains(&self.words[first])
            || self
                .mentions
                .iter()
                .any(|m| Some(m.clause) == clause && m.at == first && m.who != Who::Speaker);
        let asks = self.hits.iter().any(|h| h.owner == Owner::Request && self.clause(h) == clause);
        opens_with_someone && !asks
    }
}

/// A person's name as words, and whom it stands for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NameKey {
    pub words: Vec<String>,
    pub person: usize,
}

pub fn find(dict: &Dictionary, places: &Places, sentence: Vec<Word>, names: &[NameKey]) -> Matched {
    let mut mentions = Vec::new();
    let mut found_places = Vec::new();
    let words = filter(dict, places, sentence, names, &mut mentions, &mut found_places);
    let mut clause_of = Vec::with_capacity(words.len());
    let mut clause = 0;
    for w in &words {
        clause += usize::from(w.break_before);
        clause_of.push(clause);
    }

    // Every place a phrase fits without crossing a clause break.
    let mut candidates = Vec::new();
    for (i, w) in words.iter().enumerate() {
        for &p in dict.by_first.get(&w.stem).map(Vec::as_slice).unwrap_or(&[]) {
            let phrase = &dict.phrases[p];
            let len = phrase.words.len();
            let fits = i + len <= words.len()
                && (1..len)
                    .all(|k| words[i + k].stem == phrase.words[k] && !words[i + k].break_before);
            if fits {
                candidates.push((len, i, phrase.owner));
            }
        }
    }
    // Longest first, then leftmost; a word belongs to one phrase at most.
    candidates.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
    let mut taken = vec![false; words.len()];
    let mut hits = Vec::new();
    for (len, start, owner) in candidates {
        if taken[start..start + len].iter().any(|&t| t) {
            continue;
        }
        taken[start..start + len].iter_mut().for_each(|t| *t = true);
        hits.push(Hit { owner, start, len, negated: negated(dict, &words, start) });
    }
    hits.sort_by_key(|h| h.start);
    Matched {
        hits,
        mentions,
        places: found_places,
        clause_of,
        words: words.into_iter().map(|w| w.stem).collect(),
    }
}

/// Drop places and names (recording what was named), pronouns, ignored words and
/// clause words, keeping the clause breaks they stood for.
fn filter(
    dict: &Dictionary,
    places: &Places,
    sentence: Vec<Word>,
    names: &[NameKey],
    mentions: &mut Vec<Mention>,
    found_places: &mut Vec<PlaceMention>,
) -> Vec<Word> {
    let stems: Vec<&str> = sentence.iter().map(|w| w.stem.as_str()).collect();
    // The word before `i`, ignored words skipped ("from the kitchen").
    let before = |i: usize| stems[..i].iter().rev().find(|w| !dict.ignore.contains(**w)).copied();
    let destination = |i: usize| !before(i).is_some_and(|w| dict.not_destination_words.contains(w));
    let located = |i: usize| before(i).is_some_and(|w| dict.location_words.contains(w));
    let mut out: Vec<Word> = Vec::with_capacity(sentence.len());
    let mut pending_break = false;
    // Clause breaks among the words kept so far.
    let mut clause = 0;
    let mut i = 0;
    while i < sentence.len() {
        let w = &sentence[i];
        pending_break |= w.break_before;
        let here = clause + usize::from(pending_break && !out.is_empty());
        // A place name may hold a person's ("Carol's desk"), so places come first.
        let thing = i > 0 && dict.object_words.contains(stems[i - 1]);
        if let Some((len, nodes)) = places.longest_at(&stems, i).filter(|_| !thing) {
            found_places.push(PlaceMention {
                place: PlaceRef::Nodes(nodes.to_vec()),
                at: out.len(),
                clause: here,
                destination: destination(i),
                located: located(i),
            });
            i += len;
            continue;
        }
        let name = names
            .iter()
            .filter(|n| {
                i + n.words.len() <= sentence.len()
                    && n.words.iter().zip(&sentence[i..]).all(|(a, b)| *a == b.stem)
            })
            .max_by_key(|n| n.words.len());
        let (who, len, keep) = if let Some(n) = name {
            (Some(Who::Person(n.person)), n.words.len(), false)
        } else if dict.pronouns.contains(&w.stem) {
            let last = mentions.iter().rev().find_map(|m| match m.who {
                Who::Person(p) => Some(Who::Person(p)),
                _ => None,
            });
            (Some(last.unwrap_or(Who::Unresolved)), 1, false)
        } else if dict.speaker_words.contains(&w.stem) {
            // Kept as a word too: phrases such as "talk to me" contain it.
            (Some(Who::Speaker), 1, true)
        } else {
            (None, 1, true)
        };
        if let Some(who) = who {
            mentions.push(Mention { who, at: out.len(), clause: here });
            // "Bob's room", "my room", "her room".
            if stems.get(i + len).is_some_and(|s| dict.room_words.contains(*s)) {
                found_places.push(PlaceMention {
                    place: PlaceRef::RoomOf(who),
                    at: out.len(),
                    clause: here,
                    destination: destination(i),
                    located: located(i),
                });
                if !keep {
                    i += len + 1;
                    continue;
                }
            }
        }
        if !keep {
            i += len;
            continue;
        }
        if dict.clause_words.contains(&w.stem) {
            pending_break = true;
        } else if !dict.ignore.contains(&w.stem) {
            let break_before = pending_break && !out.is_empty();
            clause += usize::from(break_before);
            out.push(Word { stem: w.stem.clone(), break_before });
            pending_break = false;
        }
        // A speaker word followed by a room word: the room word is used up.
        let room_taken = who == Some(Who::Speaker)
            && stems.get(i + 1).is_some_and(|s| dict.room_words.contains(*s));
        i += 1 + usize::from(room_taken);
    }
    out
}

/// Is there a negation in the same clause, within the window before `start`?
fn negated(dict: &Dictionary, words: &[Word], start: usize) -> bool {
    let mut j = start;
    for _ in 0..dict.spec.negation_window {
        if j == 0 || words[j].break_before {
            return false;
        }
        j -= 1;
        let w = &words[j].stem;
        let is_negation = dict.negations.contains(w) || w.ends_with("n't");
        let excepted =
            words.get(j + 1).is_some_and(|next| dict.negation_exceptions.contains(&next.stem));
        if is_negation && !excepted {
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::words;

    fn dict() -> Dictionary {
        Dictionary::default_dictionary()
    }

    fn names() -> Vec<NameKey> {
        ["bob", "dana"]
            .iter()
            .enumerate()
            .map(|(i, n)| NameKey { words: vec![n.to_string()], person: i })
            .collect()
    }

    /// (owner name, negated) for each hit.
    fn hits(text: &str) -> Vec<(String, bool)> {
        let d = dict();
        find(&d, &Places::default(), words(text), &names())
            .hits
            .iter()
            .map(|h| {
                let name = match h.owner {
                    Owner::Function(f) => d.function(f).name.clone(),
                    Owner::Condition(c) => d.condition(c).name.clone(),
                    other => format!("{other:?}").to_lowercase(),
                };
                (name, h.negated)
            })
            .collect()
    }

    #[test]
    fn negation_reaches_a_few_words_within_the_clause() {
        assert_eq!(hits("I don't need medicine"), [("bring_medicine".into(), true)]);
        assert_eq!(hits("I do not really need any medicine"), [("bring_medicine".into(), true)]);
        // Five words back is beyond the window of four.
        assert_eq!(
            hits("not that I think I would need medicine"),
            [("bring_medicine".into(), false)]
        );
        // A comma or "but" ends the negation.
        assert_eq!(hits("no, medicine"), [("bring_medicine".into(), false)]);
        assert_eq!(hits("not tired but my head hurts"), [("headache".into(), false)]);
        // "don't forget" asks for it.
        assert_eq!(hits("don't forget my pills"), [("bring_medicine".into(), false)]);
    }

    #[test]
    fn longest_phrase_wins_and_names_are_taken_out() {
        assert_eq!(hits("I fell asleep"), [("neutral".into(), false)]);
        assert_eq!(hits("I can't fall asleep"), [("sleepless".into(), false)]);
        assert_eq!(hits("my back pain"), [("pain".into(), false)]);
        let d = dict();
        let m = find(&d, &Places::default(), words("check Bob's status, then Dana"), &names());
        assert_eq!(m.hits.len(), 1);
        assert_eq!(m.people(), [0, 1]);
        assert_eq!(m.person_for(&m.hits[0], 7), Some(0), "Bob is in the phrase's clause");
        assert_eq!(m.first_person(0), Some(1));
        let m = find(&d, &Places::default(), words("Dana has a fever, chat with me"), &names());
        assert_eq!(m.person_for(&m.hits[0], 7), Some(1));
        assert_eq!(m.person_for(&m.hits[1], 7), Some(7), "me: the speaker");
        let m = find(&d, &Places::default(), words("check on Bob for me"), &names());
        assert_eq!(m.person_for(&m.hits[0], 7), Some(0), "the nearest wins");
        let m = find(&d, &Places::default(), words("chat"), &names());
        assert_eq!(m.person_for(&m.hits[0], 7), None);
    }

    #[test]
    fn phrases_do_not_cross_clause_breaks() {
        assert_eq!(hits("sore. throat"), [("pain".into(), false)]);
        assert_eq!(hits("sore throat"), [("sore_throat".into(), false)]);
    }
}
