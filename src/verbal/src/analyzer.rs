//! The whole verbal pipeline of Fig. 3-15: identify the sender by device
//! address, check the text, score its sentiment, extract the requested
//! functions, and turn them into prioritised (and, for multi-step
//! requests, chained) instructions plus a reply for the robot to say.

use crate::dictionary::{Dictionary, StepPlace};
use crate::error::{Result, VerbalError};
use crate::human_db::HumanDb;
use crate::ids::IdAllocator;
use crate::input::{check_text, text_from_bytes};
use crate::matcher::{find, NameKey};
use crate::plan::plan;
use crate::reply;
use crate::select::select;
use crate::sentiment::{Sentiment, SentimentAnalyzer};
use crate::text::words;
use considerate_planning::{InstructionSpec, InstructionType, Priority, PriorityTable};
use serde::Serialize;

/// What one sentence became (serialisable, for logs and debugging topics).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    /// The speaker's name (from the Human database).
    pub source: String,
    pub sentiment: Sentiment,
    /// Physical conditions stated and not negated ("headache").
    pub conditions: Vec<String>,
    /// Functions to carry out, in the order they were asked for.
    pub functions: Vec<String>,
    /// Known people named in the sentence.
    pub mentioned: Vec<String>,
    /// Instructions for the task planner; chained steps carry `previous_id`.
    /// Empty when the sentence asks for nothing.
    pub instructions: Vec<InstructionSpec>,
    /// What the robot says back.
    pub reply: String,
}

pub struct VerbalAnalyzer {
    dictionary: Dictionary,
    priorities: PriorityTable,
    sentiment: SentimentAnalyzer,
}

impl Default for VerbalAnalyzer {
    /// The built-in dictionary and Table 5-5.
    fn default() -> Self {
        VerbalAnalyzer::new(Dictionary::default_dictionary(), PriorityTable::default())
    }
}

impl VerbalAnalyzer {
    pub fn new(dictionary: Dictionary, priorities: PriorityTable) -> VerbalAnalyzer {
        VerbalAnalyzer { dictionary, priorities, sentiment: SentimentAnalyzer::new() }
    }

    pub fn dictionary(&self) -> &Dictionary {
        &self.dictionary
    }

    /// Analyse text that arrived as raw bytes (checked for size and UTF-8).
    pub fn analyze_bytes(
        &self,
        db: &HumanDb,
        device_address: &str,
        bytes: &[u8],
        time: f64,
        ids: &mut dyn IdAllocator,
    ) -> Result<Analysis> {
        let speaker = db.device_index(device_address)?;
        let text = text_from_bytes(bytes)?;
        self.analyze_for(db, speaker, text, time, ids)
    }

    /// Analyse one recognised sentence from the device `device_address`,
    /// said at `time` (seconds, the planner's clock). Ids are taken from
    /// `ids` only when the analysis succeeds.
    pub fn analyze(
        &self,
        db: &HumanDb,
        device_address: &str,
        text: &str,
        time: f64,
        ids: &mut dyn IdAllocator,
    ) -> Result<Analysis> {
        let speaker = db.device_index(device_address)?;
        self.analyze_for(db, speaker, text, time, ids)
    }

    fn analyze_for(
        &self,
        db: &HumanDb,
        speaker_index: usize,
        text: &str,
        time: f64,
        ids: &mut dyn IdAllocator,
    ) -> Result<Analysis> {
        let text = check_text(text)?;
        if !(time.is_finite() && time >= 0.0) {
            return Err(VerbalError::invalid(
                "request",
                "time",
                format!("{time} must be a finite number >= 0"),
            ));
        }
        let sentiment = self.sentiment.score(text)?;
        let dict = &self.dictionary;
        let people = db.people();
        let names: Vec<NameKey> = people
            .iter()
            .enumerate()
            .map(|(i, h)| NameKey {
                words: words(&h.name).into_iter().map(|w| w.stem).collect(),
                person: i,
            })
            .filter(|k| !k.words.is_empty())
            .collect();
        let matched = find(dict, words(text), &names);

        let selection = select(dict, &matched, sentiment.mood);
        let speaker = &people[speaker_index];
        let planned = plan(dict, &matched, &selection, people, speaker_index, sentiment.mood);

        // Resolve every destination before taking any id, so a failed
        // sentence uses up nothing.
        let mut steps = Vec::new();
        for p in &planned {
            for step in dict.steps(p.function) {
                let person = match step.at {
                    StepPlace::Target => p.target,
                    StepPlace::Source => speaker,
                };
                let destination = person
                    .whereabouts()
                    .ok_or_else(|| VerbalError::NoDestination { person: person.name.clone() })?;
                steps.push((p, step, person, destination));
            }
        }

        let mut instructions = Vec::with_capacity(steps.len());
        let mut previous: Option<(usize, i64)> = None;
        for (p, step, person, destination) in steps {
            let id = ids.next_id();
            // Steps of one function form a chain; a new function starts afresh.
            let chained = previous.filter(|(f, _)| *f == p.function).map(|(_, id)| id);
            previous = Some((p.function, id));
            let model = self.priorities.get(p.priority);
            instructions.push(InstructionSpec {
                id,
                previous_id: chained,
                gamma: Some(model.gamma),
                beta: Some(model.beta),
                priority: Some(p.priority),
                kind: InstructionType::Human,
                start_time: time,
                duration: step.duration,
                source: speaker.name.clone(),
                target: person.name.clone(),
                status: if p.priority == Priority::Physical {
                    "physical".into()
                } else {
                    sentiment.mood.name().into()
                },
                function: step.function,
                destination,
            });
        }

        let reply = if planned.is_empty() {
            reply::fill(&dict.spec.no_request_reply, &speaker.name, &speaker.name, &speaker.name)
        } else {
            let parts: Vec<String> = planned
                .iter()
                .map(|p| {
                    let state = reply::target_state(&p.target.name, &p.states);
                    reply::fill(
                        &dict.function(p.function).reply,
                        &speaker.name,
                        &p.target.name,
                        &state,
                    )
                })
                .collect();
            parts.join(" ")
        };

        let mut conditions: Vec<String> = Vec::new();
        for (c, _) in &selection.conditions {
            let name = &dict.condition(*c).name;
            if !conditions.contains(name) {
                conditions.push(name.clone());
            }
        }
        Ok(Analysis {
            source: speaker.name.clone(),
            sentiment,
            conditions,
            functions: planned.iter().map(|p| dict.function(p.function).name.clone()).collect(),
            mentioned: matched.people().iter().map(|&i| people[i].name.clone()).collect(),
            instructions,
            reply,
        })
    }
}
