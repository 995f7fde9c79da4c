//! The whole verbal pipeline of Fig. 3-15: identify the sender by device
//! address, check the text, score its sentiment, extract the requested
//! functions, places and people, and turn them into prioritised (and, for
//! multi-step requests, chained) instructions plus a reply for the robot to say:
//! an answer to a question, or a clarifying question when it is not sure.

use crate::answers::answer;
use crate::clarify::{reply_to, Need, Pending, Reply, PENDING_TTL_S};
use crate::dictionary::{Dictionary, Owner};
use crate::error::{Result, VerbalError};
use crate::human_db::HumanDb;
use crate::ids::IdAllocator;
use crate::input::{check_text, text_from_bytes};
use crate::jobs::{finish, Context, Job};
use crate::matcher::{find, Matched, NameKey};
use crate::moment::Moment;
use crate::places::{HomeAliases, Places};
use crate::plan::plan;
use crate::reply;
use crate::resolve::{resolve, Resolved};
use crate::select::{select, Selection};
use crate::sentiment::{Sentiment, SentimentAnalyzer};
use crate::text::words;
use crate::timing;
use considerate_planning::{InstructionSpec, Priority, PriorityTable};
use serde::Serialize;

/// What one sentence became (serialisable, for logs and debugging topics).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    /// The speaker's name (from the Human database).
    pub source: String,
    pub sentiment: Sentiment,
    /// Conditions stated and not negated ("headache", "lonely").
    pub conditions: Vec<String>,
    /// Functions carried out or answered, in the order they were asked for.
    pub functions: Vec<String>,
    /// Of `functions`, the questions answered at once ("tell_time").
    pub answered: Vec<String>,
    /// Known people named in the sentence.
    pub mentioned: Vec<String>,
    /// Instructions for the task planner; chained steps carry `previous_id`.
    /// Empty when the sentence asks for nothing the robot goes to do.
    pub instructions: Vec<InstructionSpec>,
    /// What the robot says back.
    pub reply: String,
    /// The reply ends with a clarifying question; `pending` waits for the answer.
    pub asking: bool,
    #[serde(skip)]
    pub pending: Option<Pending>,
}

pub struct VerbalAnalyzer {
    dictionary: Dictionary,
    priorities: PriorityTable,
    sentiment: SentimentAnalyzer,
    places: Places,
}

impl Default for VerbalAnalyzer {
    /// The built-in dictionary and Table 5-5, no places.
    fn default() -> Self {
        VerbalAnalyzer::new(Dictionary::default_dictionary(), PriorityTable::default())
    }
}

impl VerbalAnalyzer {
    pub fn new(dictionary: Dictionary, priorities: PriorityTable) -> VerbalAnalyzer {
        VerbalAnalyzer {
            dictionary,
            priorities,
            sentiment: SentimentAnalyzer::new(),
            places: Places::default(),
        }
    }

    /// Places named from the graph's `nodes` (id, name), the dictionary's room
    /// names and the home's own (`origin`: its file, for errors).
    pub fn with_places(
        mut self,
        nodes: &[(i64, String)],
        home: &HomeAliases,
        origin: &str,
    ) -> Result<VerbalAnalyzer> {
        self.set_places(nodes, home, origin)?;
        Ok(self)
    }

    /// [`VerbalAnalyzer::with_places`] in place; on an error the places stay as they were.
    pub fn set_places(
        &mut self,
        nodes: &[(i64, String)],
        home: &HomeAliases,
        origin: &str,
    ) -> Result<()> {
        let dict = &self.dictionary;
        self.places = Places::new(nodes, &dict.spec.place_aliases, home, origin, &|w| {
            dict.ignore.contains(w)
        })?;
        Ok(())
    }

    pub fn dictionary(&self) -> &Dictionary {
        &self.dictionary
    }

    pub fn places(&self) -> &Places {
        &self.places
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
        self.analyze_in(db, device_address, bytes, &Moment::planner(time), None, ids)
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
        self.analyze_in(db, device_address, text.as_bytes(), &Moment::planner(time), None, ids)
    }

    /// The full form: raw bytes, the moment with the local clock when known, and
    /// the speaker's question still waiting for an answer (see `Analysis::pending`).
    pub fn analyze_in(
        &self,
        db: &HumanDb,
        device_address: &str,
        bytes: &[u8],
        moment: &Moment,
        pending: Option<&Pending>,
        ids: &mut dyn IdAllocator,
    ) -> Result<Analysis> {
        let speaker = db.device_index(device_address)?;
        let text = check_text(text_from_bytes(bytes)?)?;
        let t = moment.planner_s;
        if !(t.is_finite() && t >= 0.0) {
            return Err(VerbalError::invalid(
                "request",
                "time",
                format!("{t} must be a finite number >= 0"),
            ));
        }
        self.analyze_for(db, speaker, text, moment, pending, ids)
    }

    fn analyze_for(
        &self,
        db: &HumanDb,
        speaker_index: usize,
        text: &str,
        moment: &Moment,
        pending: Option<&Pending>,
        ids: &mut dyn IdAllocator,
    ) -> Result<Analysis> {
        let sentiment = self.sentiment.score(text)?;
        let dict = &self.dictionary;
        let people = db.people();
        let speaker = &people[speaker_index];
        let names: Vec<NameKey> = people
            .iter()
            .enumerate()
            .map(|(i, h)| NameKey {
                words: words(&h.name).into_iter().map(|w| w.stem).collect(),
                person: i,
            })
            .filter(|k| !k.words.is_empty())
            .collect();
        let matched = find(dict, &self.places, words(text), &names);
        // Times matter only to a timed request or a question waiting for one.
        let timed = matched
            .hits
            .iter()
            .any(|h| matches!(h.owner, Owner::Function(f) if dict.function(f).timed));
        let when = if timed || pending.is_some() {
            timing::find(text, moment.local.map(|l| l.day_s))
        } else {
            None
        };
        let selection = select(dict, &matched);
        let mut out = self.empty(db, speaker_index, sentiment, &matched, &selection);

        // An answer to the question asked before?
        let waiting = pending.filter(|p| {
            p.speaker == speaker.name
                && (0.0..=PENDING_TTL_S).contains(&(moment.planner_s - p.asked_at))
        });
        if let Some(p) = waiting {
            match reply_to(p, &matched, when.clone()) {
                Reply::Cancel => {
                    out.reply = reply::fill(&dict.spec.questions.dropped, &speaker.name, "", "");
                    return Ok(out);
                }
                Reply::NotAnAnswer => {}
                r => {
                    if let Some(job) = self.complete(db, speaker_index, p, r)? {
                        out.functions.push(dict.function(job.function).name.clone());
                        finish(
                            &self.context(),
                            &mut out,
                            db,
                            speaker_index,
                            vec![job],
                            Vec::new(),
                            moment,
                            ids,
                        )?;
                        return Ok(out);
                    }
                }
            }
        }

        let planned = plan(dict, &matched, &selection, people, speaker_index, sentiment.mood);
        let mut jobs = Vec::new();
        let mut answers = Vec::new();
        for p in &planned {
            let f = dict.function(p.function);
            let has_time = when.is_some();
            match resolve(dict, &matched, p, people, speaker_index, has_time)? {
                // The same thing asked twice ("I love this song, play it again").
                Resolved::At(at)
                    if jobs.iter().any(|j: &Job| {
                        j.target == p.target_index
                            && j.at == at
                            && dict.steps(j.function).first().map(|s| &s.function)
                                == dict.steps(p.function).first().map(|s| &s.function)
                    }) =>
                {
                    continue
                }
                Resolved::At(at) => jobs.push(Job {
                    function: p.function,
                    priority: p.priority,
                    target: p.target_index,
                    states: p.states.iter().map(|s| s.to_string()).collect(),
                    at,
                    when: if f.timed { when.clone() } else { None },
                }),
                Resolved::Answer(kind, about) => {
                    out.answered.push(f.name.clone());
                    answers.push(answer(kind, moment, speaker, &people[about], &self.places));
                }
                Resolved::Ask(need) if out.pending.is_none() => {
                    out.pending = Some(Pending {
                        speaker: speaker.name.clone(),
                        need,
                        function: Some(p.function),
                        priority: p.priority,
                        target: (p.target_index != speaker_index).then(|| p.target.name.clone()),
                        states: p.states.iter().map(|s| s.to_string()).collect(),
                        when: if f.timed { when.clone() } else { None },
                        asked_at: moment.planner_s,
                    });
                    continue;
                }
                Resolved::Ask(_) | Resolved::Drop => continue,
            }
            out.functions.push(f.name.clone());
        }
        let is_request = matched.hits.iter().any(|h| h.owner == Owner::Request);
        if planned.is_empty() && is_request {
            out.pending = Some(Pending {
                speaker: speaker.name.clone(),
                need: Need::What,
                function: None,
                priority: Priority::Neutral,
                target: None,
                states: Vec::new(),
                when: None,
                asked_at: moment.planner_s,
            });
        }
        finish(&self.context(), &mut out, db, speaker_index, jobs, answers, moment, ids)?;
        Ok(out)
    }

    fn context(&self) -> Context<'_> {
        Context { dict: &self.dictionary, priorities: &self.priorities, places: &self.places }
    }

    /// An analysis with nothing in it yet: who spoke, the mood, the conditions kept
    /// (not negated, not over, not a reminder's content) and the people named.
    fn empty(
        &self,
        db: &HumanDb,
        speaker: usize,
        sentiment: Sentiment,
        m: &Matched,
        selection: &Selection,
    ) -> Analysis {
        let dict = &self.dictionary;
        let people = db.people();
        let mut conditions: Vec<String> = Vec::new();
        for (c, _) in &selection.conditions {
            let name = &dict.condition(*c).name;
            if !conditions.contains(name) {
                conditions.push(name.clone());
            }
        }
        Analysis {
            source: people[speaker].name.clone(),
            sentiment,
            conditions,
            functions: Vec::new(),
            answered: Vec::new(),
            mentioned: m.people().iter().map(|&i| people[i].name.clone()).collect(),
            instructions: Vec::new(),
            reply: String::new(),
            asking: false,
            pending: None,
        }
    }

    /// The job a pending request becomes with the speaker's answer; None when the
    /// answer cannot place it after all (it is then read as a new sentence).
    fn complete(&self, db: &HumanDb, speaker: usize, p: &Pending, r: Reply) -> Result<Option<Job>> {
        let people = db.people();
        let Some(function) = p.function else { return Ok(None) };
        let named = |name: &Option<String>| {
            name.as_ref().and_then(|n| people.iter().position(|h| &h.name == n))
        };
        let mut target = named(&p.target).unwrap_or(speaker);
        let mut when = p.when.clone();
        let at = match r {
            Reply::Place(n) => Some(n),
            Reply::RoomOf(w) => w.person(speaker).and_then(|i| people[i].room),
            Reply::Person(w) => {
                target = w.person(speaker).unwrap_or(target);
                people[target].whereabouts()
            }
            Reply::Time(w) => {
                when = Some(w);
                people[target].whereabouts()
            }
            Reply::Cancel | Reply::NotAnAnswer => None,
        };
        let Some(at) = at else { return Ok(None) };
        Ok(Some(Job { function, priority: p.priority, target, states: p.states.clone(), at, when }))
    }
}
