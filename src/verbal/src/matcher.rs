//! Finding dictionary phrases in a sentence. Known people's names are taken
//! out first (so "check Bob's status" meets the phrase "check status" and
//! Bob becomes the one it is about), then ignored words; clause words act
//! like commas. Overlapping phrases: the longest wins. A phrase is negated
//! when a negation stands at most `negation_window` words before it in the
//! same clause ("I don't need medicine").

use crate::dictionary::{Dictionary, Owner};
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
    /// A `NameKey::person` named in the sentence.
    Person(usize),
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

#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Matched {
    /// In sentence order.
    pub hits: Vec<Hit>,
    /// Every name found, in sentence order.
    pub mentions: Vec<Mention>,
    /// Clause number of each filtered word.
    pub clause_of: Vec<usize>,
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

    /// Whom a phrase is about: the person nearest to it in its own clause,
    /// a speaker word meaning `speaker` ("check on Dana and bring Bob his
    /// pills", "Dana has a fever, chat with me"). None when the clause
    /// names nobody.
    pub fn person_for(&self, hit: &Hit, speaker: usize) -> Option<usize> {
        let clause = self.clause_of.get(hit.start).copied();
        let distance = |m: &Mention| {
            if m.at <= hit.start {
                hit.start - m.at
            } else {
                m.at.saturating_sub(hit.start + hit.len)
            }
        };
        let nearest = self
            .mentions
            .iter()
            .filter(|m| Some(m.clause) == clause)
            .min_by_key(|m| distance(m))?;
        Some(match nearest.who {
            Who::Speaker => speaker,
            Who::Person(p) => p,
        })
    }
}

/// A person's name as words, and whom it stands for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NameKey {
    pub words: Vec<String>,
    pub person: usize,
}

pub fn find(dict: &Dictionary, sentence: Vec<Word>, names: &[NameKey]) -> Matched {
    let mut mentions = Vec::new();
    let words = filter(dict, sentence, names, &mut mentions);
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
    Matched { hits, mentions, clause_of }
}

/// Drop names (recording who was named), ignored words and clause words,
/// keeping the clause breaks they stood for.
fn filter(
    dict: &Dictionary,
    sentence: Vec<Word>,
    names: &[NameKey],
    mentions: &mut Vec<Mention>,
) -> Vec<Word> {
    let mut out: Vec<Word> = Vec::with_capacity(sentence.len());
    let mut pending_break = false;
    // Clause breaks among the words kept so far.
    let mut clause = 0;
    let mut i = 0;
    while i < sentence.len() {
        let w = &sentence[i];
        pending_break |= w.break_before;
        let name = names
            .iter()
            .filter(|n| {
                i + n.words.len() <= sentence.len()
                    && n.words.iter().zip(&sentence[i..]).all(|(a, b)| *a == b.stem)
            })
            .max_by_key(|n| n.words.len());
        if let Some(n) = name {
            let starts_clause = pending_break && !out.is_empty();
            mentions.push(Mention {
                who: Who::Person(n.person),
                at: out.len(),
                clause: clause + usize::from(starts_clause),
            });
            i += n.words.len();
            continue;
        }
        if dict.speaker_words.contains(&w.stem) {
            // Kept as a word too: phrases such as "talk to me" contain it.
            let starts_clause = pending_break && !out.is_empty();
            mentions.push(Mention {
                who: Who::Speaker,
                at: out.len(),
                clause: clause + usize::from(starts_clause),
            });
        }
        if dict.clause_words.contains(&w.stem) {
            pending_break = true;
        } else if !dict.ignore.contains(&w.stem) {
            let break_before = pending_break && !out.is_empty();
            clause += usize::from(break_before);
            out.push(Word { stem: w.stem.clone(), break_before });
            pending_break = false;
        }
        i += 1;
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
        find(&d, words(text), &names())
            .hits
            .iter()
            .map(|h| {
                let name = match h.owner {
                    Owner::Function(f) => d.function(f).name.clone(),
                    Owner::Condition(c) => d.condition(c).name.clone(),
                    Owner::Neutral => "neutral".into(),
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
        assert_eq!(hits("I can't fall asleep"), [("play_music".into(), false)]);
        assert_eq!(hits("my back pain"), [("pain".into(), false)]);
        let d = dict();
        let m = find(&d, words("check Bob's status, then Dana"), &names());
        assert_eq!(m.hits.len(), 1);
        assert_eq!(m.people(), [0, 1]);
        assert_eq!(m.person_for(&m.hits[0], 7), Some(0), "Bob is in the phrase's clause");
        assert_eq!(m.first_person(0), Some(1));
        let m = find(&d, words("Dana has a fever, chat with me"), &names());
        assert_eq!(m.person_for(&m.hits[0], 7), Some(1));
        assert_eq!(m.person_for(&m.hits[1], 7), Some(7), "me: the speaker");
        let m = find(&d, words("check on Bob for me"), &names());
        assert_eq!(m.person_for(&m.hits[0], 7), Some(0), "the nearest wins");
        let m = find(&d, words("chat"), &names());
        assert_eq!(m.person_for(&m.hits[0], 7), None);
    }

    #[test]
    fn phrases_do_not_cross_clause_breaks() {
        assert_eq!(hits("sore. throat"), [("pain".into(), false)]);
        assert_eq!(hits("sore throat"), [("sore_throat".into(), false)]);
    }
}
