//! The keyword dictionary (the thesis's *Extract Requested Robot
//! Functions*): phrases that name robot functions, physical conditions that
//! raise a request to the physical priority, and the words that steer
//! matching. Written in YAML (see `data/keywords.yaml`, which is also
//! compiled in as the default) and validated with errors naming the file
//! and field.

pub use crate::dictionary_spec::*;
use crate::error::{Result, VerbalError};
use crate::text::{stem, words};
use std::collections::{HashMap, HashSet};
use std::path::Path;

/// The shipped dictionary, compiled in.
pub const DEFAULT_YAML: &str = include_str!("../data/keywords.yaml");

/// Who a phrase belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Owner {
    Function(usize),
    Condition(usize),
    Neutral,
    /// "can you": the sentence is a request, even if it names nothing known.
    Request,
    /// "never mind": a clarifying question is called off.
    Cancel,
    /// "the garage": a place the home does not have (or "there").
    UnknownPlace,
    /// "gone now": the conditions stated are over.
    Recovered,
    /// "later": a time that says nothing about when.
    VagueTime,
}

#[derive(Debug, Clone)]
pub(crate) struct Phrase {
    pub words: Vec<String>,
    pub owner: Owner,
}

/// A validated dictionary, ready for matching.
#[derive(Debug, Clone)]
pub struct Dictionary {
    pub spec: DictionarySpec,
    pub(crate) phrases: Vec<Phrase>,
    /// Phrase indices by their first word.
    pub(crate) by_first: HashMap<String, Vec<usize>>,
    pub(crate) ignore: HashSet<String>,
    pub(crate) negations: HashSet<String>,
    pub(crate) negation_exceptions: HashSet<String>,
    pub(crate) clause_words: HashSet<String>,
    pub(crate) speaker_words: HashSet<String>,
    pub(crate) pronouns: HashSet<String>,
    pub(crate) state_words: HashSet<String>,
    pub(crate) room_words: HashSet<String>,
    pub(crate) not_destination_words: HashSet<String>,
    pub(crate) filler_words: HashSet<String>,
    pub(crate) location_words: HashSet<String>,
    pub(crate) object_words: HashSet<String>,
    /// Fallback function index per mood: negative, neutral, positive.
    pub(crate) fallback: [Option<usize>; 3],
    /// Default function index per condition.
    pub(crate) condition_function: Vec<usize>,
}

const REPLY_PLACEHOLDERS: [&str; 5] =
    ["{source}", "{target}", "{target_state}", "{place}", "{when}"];

impl Dictionary {
    /// The compiled-in default dictionary.
    pub fn default_dictionary() -> Dictionary {
        Dictionary::from_yaml_str(DEFAULT_YAML, "keywords.yaml (built in)")
            .expect("the shipped dictionary is valid")
    }

    pub fn load(path: &Path) -> Result<Dictionary> {
        let text = std::fs::read_to_string(path).map_err(|e| VerbalError::io(path, e))?;
        Dictionary::from_yaml_str(&text, &path.display().to_string())
    }

    /// Parse and validate; `origin` names the source in errors.
    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Dictionary> {
        let spec: DictionarySpec = serde_yaml_ng::from_str(text).map_err(|e| {
            VerbalError::Parse { origin: origin.to_string(), problem: e.to_string() }
        })?;
        Dictionary::from_spec(spec, origin)
    }

    pub fn from_spec(spec: DictionarySpec, origin: &str) -> Result<Dictionary> {
        let bad = |field: String, problem: String| VerbalError::invalid(origin, field, problem);
        let stems =
            |list: &[String]| list.iter().map(|w| stem(&w.to_lowercase())).collect::<HashSet<_>>();
        let ignore = stems(&spec.ignore_words);
        let clause_words = stems(&spec.clause_words);

        // Function names: unique and non-empty.
        let mut function_index: HashMap<&str, usize> = HashMap::new();
        for (i, f) in spec.functions.iter().enumerate() {
            if f.name.trim().is_empty() {
                return Err(bad(format!("functions[{i}].name"), "must not be empty".into()));
            }
            if let Some(j) = function_index.insert(f.name.as_str(), i) {
                return Err(bad(
                    format!("functions[{i}].name"),
                    format!("{:?} is also functions[{j}]", f.name),
                ));
            }
            check_function(f, origin, &format!("functions[{i}]"))?;
        }
        let lookup = |name: &str, field: String| {
            function_index
                .get(name)
                .copied()
                .ok_or_else(|| bad(field, format!("unknown function {name:?}")))
        };
        let mut condition_function = Vec::new();
        let mut condition_names = HashSet::new();
        for (i, c) in spec.conditions.iter().enumerate() {
            if c.name.trim().is_empty() || !condition_names.insert(c.name.as_str()) {
                return Err(bad(
                    format!("conditions[{i}].name"),
                    format!("{:?} must be non-empty and unique", c.name),
                ));
            }
            if c.phrases.is_empty() {
                return Err(bad(
                    format!("conditions[{i}].phrases"),
                    "needs at least one phrase".into(),
                ));
            }
            condition_function.push(lookup(&c.function, format!("conditions[{i}].function"))?);
        }
        let fallback = [
            (spec.fallback.negative.as_deref(), "negative"),
            (spec.fallback.neutral.as_deref(), "neutral"),
            (spec.fallback.positive.as_deref(), "positive"),
        ]
        .map(|(name, mood)| name.map(|n| lookup(n, format!("fallback.{mood}"))).transpose());
        let [n, z, p] = fallback;
        let fallback = [n?, z?, p?];
        check_template(&spec.no_request_reply, &["{source}"], origin, "no_request_reply")?;
        let q = &spec.questions;
        for (text, field) in [
            (&q.where_to, "questions.where_to"),
            (&q.whom, "questions.whom"),
            (&q.when, "questions.when"),
            (&q.what, "questions.what"),
            (&q.dropped, "questions.dropped"),
        ] {
            check_template(text, &["{source}", "{places}"], origin, field)?;
        }
        if spec.negation_window == 0 || spec.negation_window > 10 {
            return Err(bad(
                "negation_window".into(),
                format!("{} must be 1..=10", spec.negation_window),
            ));
        }

        // Phrases: tokenised like sentences; each may belong to one entry only.
        let mut phrases = Vec::new();
        // Inflections listed twice for readability ("pill", "pills") stem alike
        // and are kept once; the same words under two entries are ambiguous.
        let mut seen: HashMap<Vec<String>, (Owner, String)> = HashMap::new();
        let mut add = |text: &str, owner: Owner, field: String| -> Result<()> {
            let ws: Vec<String> =
                words(text).into_iter().map(|w| w.stem).filter(|w| !ignore.contains(w)).collect();
            if ws.is_empty() {
                return Err(bad(
                    field,
                    format!("phrase {text:?} has no words left after ignore_words"),
                ));
            }
            if let Some(w) = ws.iter().find(|w| clause_words.contains(*w)) {
                return Err(bad(
                    field,
                    format!(
                        "phrase {text:?} contains the clause word {w:?}, so it could never match"
                    ),
                ));
            }
            match seen.get(&ws) {
                Some((o, _)) if *o == owner => return Ok(()),
                Some((_, other)) => {
                    return Err(bad(
                        field,
                        format!("phrase {text:?} matches the same words as {other}"),
                    ));
                }
                None => {}
            }
            seen.insert(ws.clone(), (owner, field));
            phrases.push(Phrase { words: ws, owner });
            Ok(())
        };
        for (i, f) in spec.functions.iter().enumerate() {
            for (k, p) in f.phrases.iter().enumerate() {
                add(p, Owner::Function(i), format!("functions[{i}].phrases[{k}]"))?;
            }
        }
        for (i, c) in spec.conditions.iter().enumerate() {
            for (k, p) in c.phrases.iter().enumerate() {
                add(p, Owner::Condition(i), format!("conditions[{i}].phrases[{k}]"))?;
            }
        }
        // Phrases that steer the analysis rather than name a function.
        let steering = [
            (&spec.neutral_phrases, Owner::Neutral, "neutral_phrases"),
            (&spec.request_phrases, Owner::Request, "request_phrases"),
            (&spec.recovered_phrases, Owner::Recovered, "recovered_phrases"),
            (&spec.vague_times, Owner::VagueTime, "vague_times"),
            (&spec.unknown_places, Owner::UnknownPlace, "unknown_places"),
            (&spec.cancel_phrases, Owner::Cancel, "cancel_phrases"),
        ];
        for (list, owner, name) in steering {
            for (k, p) in list.iter().enumerate() {
                add(p, owner, format!("{name}[{k}]"))?;
            }
        }
        let mut by_first: HashMap<String, Vec<usize>> = HashMap::new();
        for (i, p) in phrases.iter().enumerate() {
            by_first.entry(p.words[0].clone()).or_default().push(i);
        }
        Ok(Dictionary {
            negations: stems(&spec.negations),
            negation_exceptions: stems(&spec.negation_exceptions),
            clause_words,
            speaker_words: stems(&spec.speaker_words),
            pronouns: stems(&spec.pronouns),
            state_words: stems(&spec.state_words),
            room_words: stems(&spec.room_words),
            not_destination_words: stems(&spec.not_destination_words),
            filler_words: stems(&spec.filler_words),
            location_words: stems(&spec.location_words),
            object_words: stems(&spec.object_words),
            ignore,
            phrases,
            by_first,
            fallback,
            condition_function,
            spec,
        })
    }

    pub fn function(&self, i: usize) -> &FunctionEntry {
        &self.spec.functions[i]
    }

    pub fn condition(&self, i: usize) -> &ConditionEntry {
        &self.spec.conditions[i]
    }

    /// The steps of a function: its `steps`, or one step from `duration`;
    /// none for an answer.
    pub fn steps(&self, i: usize) -> Vec<Step> {
        let f = self.function(i);
        if f.answer.is_some() {
            return Vec::new();
        }
        if f.steps.is_empty() {
            vec![Step {
                function: f.name.clone(),
                at: StepPlace::Target,
                duration: f.duration.unwrap_or(0.0),
            }]
        } else {
            f.steps.clone()
        }
    }
}

/// One function entry on its own: steps or duration (not both), durations
/// finite and >= 0, replies with known placeholders only.
fn check_function(f: &FunctionEntry, origin: &str, field: &str) -> Result<()> {
    let bad = |fld: String, problem: String| Err(VerbalError::invalid(origin, fld, problem));
    if f.answer.is_some() {
        if f.duration.is_some() || !f.steps.is_empty() {
            return bad(
                format!("{field}.answer"),
                "an answer is given at once: leave out duration and steps".into(),
            );
        }
        return check_template(&f.reply, &REPLY_PLACEHOLDERS, origin, &format!("{field}.reply"));
    }
    match (f.duration, f.steps.is_empty()) {
        (Some(_), false) => {
            return bad(
                format!("{field}.duration"),
                "give either duration or steps, not both".into(),
            )
        }
        (None, true) => {
            return bad(
                format!("{field}.steps"),
                "give steps, or a duration for a single step".into(),
            )
        }
        _ => {}
    }
    let durations = f.duration.into_iter().map(|d| (format!("{field}.duration"), d));
    let step_durations = f
        .steps
        .iter()
        .enumerate()
        .map(|(k, s)| (format!("{field}.steps[{k}].duration"), s.duration));
    for (fld, d) in durations.chain(step_durations) {
        if !(d.is_finite() && d >= 0.0) {
            return bad(fld, format!("{d} must be a finite number of seconds >= 0"));
        }
    }
    for (k, s) in f.steps.iter().enumerate() {
        if s.function.trim().is_empty() {
            return bad(format!("{field}.steps[{k}].function"), "must not be empty".into());
        }
    }
    check_template(&f.reply, &REPLY_PLACEHOLDERS, origin, &format!("{field}.reply"))
}

/// Every `{...}` in a template (the value at `origin`/`field`) must be one of `allowed`.
fn check_template(template: &str, allowed: &[&str], origin: &str, field: &str) -> Result<()> {
    let bad = |problem: String| Err(VerbalError::invalid(origin, field, problem));
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let Some(close) = rest[open..].find('}').map(|c| c + open) else {
            return bad(format!("{template:?}: unclosed '{{'"));
        };
        let placeholder = &rest[open..=close];
        if !allowed.contains(&placeholder) {
            return bad(format!(
                "{template:?}: unknown placeholder {placeholder} (known: {})",
                allowed.join(", ")
            ));
        }
        rest = &rest[close + 1..];
    }
    if template.trim().is_empty() {
        return bad("must not be empty".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_dictionary_is_valid() {
        let d = Dictionary::from_yaml_str(DEFAULT_YAML, "keywords.yaml");
        assert!(d.is_ok(), "{}", d.unwrap_err());
    }
}
