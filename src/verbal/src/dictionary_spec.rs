//! The keyword dictionary's file format (`data/keywords.yaml`), as written;
//! `Dictionary` validates it and compiles the phrases for matching.

use considerate_planning::Priority;
use serde::Deserialize;

/// Whom a function is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TargetRule {
    /// The person speaking.
    #[default]
    Speaker,
    /// The person nearest in the phrase's clause, else the first other known
    /// person named in the sentence, else the speaker.
    Mentioned,
}

/// Where one step is carried out: at the target or back at the speaker.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepPlace {
    Target,
    Source,
}

/// A question the robot answers at once, where it is, without an instruction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AnswerKind {
    /// The time of day.
    Time,
    /// The date and the day of the week.
    Date,
    /// The schedules of the person asked about (the speaker by default).
    Schedule,
    /// The weather: the robot has no source, and says so.
    Weather,
    /// Where a named person was last seen; only asked about someone else.
    Location,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum GeneralScope {
    #[default]
    Sentence,
    Clause,
}

/// What a condition says about the person it belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ConditionClass {
    /// A physical need (pain, a fall): the person's requests become physical.
    #[default]
    Physical,
    /// A negative emotional state (lonely, scared): the person's requests are
    /// raised to the negative class.
    Negative,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    pub function: String,
    pub at: StepPlace,
    /// Seconds to carry out the function at the destination.
    pub duration: f64,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FunctionEntry {
    pub name: String,
    #[serde(default)]
    pub phrases: Vec<String>,
    /// The class of Table 5-5 by what the function is (left out: neutral). A
    /// physical condition of the target makes any function physical, a negative
    /// state raises a neutral or positive one to negative.
    #[serde(default)]
    pub priority: Option<Priority>,
    #[serde(default)]
    pub target: TargetRule,
    /// When this function is asked for, other phrases in the sentence are
    /// its content ("remind me to take my medicine") and start nothing.
    #[serde(default)]
    pub exclusive: bool,
    /// Dropped when a more specific function is asked for in the same
    /// sentence ("bring me" gives way to "my medicine", "go to" to what is
    /// to be done there).
    #[serde(default)]
    pub general: bool,
    /// Where a specific function makes a general one give way: anywhere in the
    /// sentence ("go and see how Bob is"), or only in its own clause ("bring me
    /// my glasses and a glass of water" is two things).
    #[serde(default)]
    pub general_scope: GeneralScope,
    /// Called for by a condition, it sees to all the person's physical needs (the
    /// caregiver): their other conditions call for nothing more.
    #[serde(default)]
    pub serves_all: bool,
    /// A request to go somewhere ("go to", "come"): a place anywhere in the sentence is
    /// its destination, and "where Bob is" after it says where to go, not a question.
    #[serde(default)]
    pub movement: bool,
    /// Without a place or a person to go to, the robot asks where.
    #[serde(default)]
    pub needs_place: bool,
    /// A time in the sentence ("at eight", "in 20 minutes") delays the instruction.
    #[serde(default)]
    pub timed: bool,
    /// Answered at once: no instruction, no steps.
    #[serde(default)]
    pub answer: Option<AnswerKind>,
    /// Shorthand for a single step of this function at the target.
    #[serde(default)]
    pub duration: Option<f64>,
    /// Several steps become chained instructions (each waits for the one before).
    #[serde(default)]
    pub steps: Vec<Step>,
    /// What the robot says; placeholders `{source}`, `{target}`, `{place}`,
    /// `{when}` and `{target_state}` ("Alex feels bad and" / "Alex").
    /// Answers are written by the robot, and their `reply` is a fallback.
    pub reply: String,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionEntry {
    pub name: String,
    pub phrases: Vec<String>,
    #[serde(default)]
    pub class: ConditionClass,
    /// How the reply states it: "has a headache".
    pub says: String,
    /// The function to start when no requested function serves the person.
    pub function: String,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoodWords {
    pub negative: String,
    pub neutral: String,
    pub positive: String,
}

#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Fallback {
    #[serde(default)]
    pub negative: Option<String>,
    #[serde(default)]
    pub neutral: Option<String>,
    #[serde(default)]
    pub positive: Option<String>,
}

/// The robot's short questions when it is not sure (placeholders `{source}`, and
/// `{places}` for the known place names).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClarifyingQuestions {
    pub where_to: String,
    pub whom: String,
    pub when: String,
    pub what: String,
    /// Said when the speaker calls the question off ("never mind").
    pub dropped: String,
}

/// The file as written.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DictionarySpec {
    /// Words dropped before matching ("the", "please").
    #[serde(default)]
    pub ignore_words: Vec<String>,
    /// Words that negate a phrase shortly after them; any word ending in
    /// "n't" negates too.
    #[serde(default)]
    pub negations: Vec<String>,
    /// A negation directly followed by one of these does not negate ("don't forget").
    #[serde(default)]
    pub negation_exceptions: Vec<String>,
    /// How many words before a phrase a negation reaches.
    pub negation_window: usize,
    /// Words that start a new clause, like a comma ("but").
    #[serde(default)]
    pub clause_words: Vec<String>,
    /// Words by which the speaker refers to themself ("me", "my").
    #[serde(default)]
    pub speaker_words: Vec<String>,
    /// Words that stand for the last other person named ("him", "her").
    #[serde(default)]
    pub pronouns: Vec<String>,
    /// Words that say how someone is ("feel", "am"): with a negative VADER score
    /// they state a negative mood even without an emotion phrase.
    #[serde(default)]
    pub state_words: Vec<String>,
    /// Words after a person that mean their own room ("Bob's room", "my room").
    #[serde(default)]
    pub room_words: Vec<String>,
    /// A place right after one of these is not a destination ("water from the kitchen").
    #[serde(default)]
    pub not_destination_words: Vec<String>,
    /// Phrases that make a sentence a request ("can you"): one that names nothing
    /// the robot can do gets a clarifying question instead of a polite non-answer.
    #[serde(default)]
    pub request_phrases: Vec<String>,
    /// Places no graph node is named for ("the garage", "over there"): a request
    /// to do something there gets the question where.
    #[serde(default)]
    pub unknown_places: Vec<String>,
    /// A place name right after one of these is a thing ("phone charger").
    #[serde(default)]
    pub object_words: Vec<String>,
    /// A place right after one of these is where something happened ("fell in
    /// the kitchen"); a condition is served there.
    #[serde(default)]
    pub location_words: Vec<String>,
    /// Words that say nothing about what a timed request is for ("set a
    /// reminder for me" says neither what nor when: the robot asks when).
    #[serde(default)]
    pub filler_words: Vec<String>,
    /// Phrases that say a condition is over ("my headache's gone now"): the
    /// sentence's conditions call for nothing.
    #[serde(default)]
    pub recovered_phrases: Vec<String>,
    /// Times that say nothing about when ("later"): a timed request asks when.
    #[serde(default)]
    pub vague_times: Vec<String>,
    /// Phrases that call a clarifying question off ("never mind").
    #[serde(default)]
    pub cancel_phrases: Vec<String>,
    /// Groups of room names that mean the same kind of place: a graph node whose
    /// name is one of a group's entries answers to all of them.
    #[serde(default)]
    pub place_aliases: Vec<Vec<String>>,
    /// Phrases that mean nothing to the robot but would otherwise match
    /// ("fell asleep" is not a fall).
    #[serde(default)]
    pub neutral_phrases: Vec<String>,
    /// How a mood reads in `{target_state}`.
    pub moods: MoodWords,
    /// Function to start when a sentence of this mood asks for nothing.
    #[serde(default)]
    pub fallback: Fallback,
    /// Reply when nothing is to be done; placeholder `{source}`.
    pub no_request_reply: String,
    pub questions: ClarifyingQuestions,
    pub conditions: Vec<ConditionEntry>,
    pub functions: Vec<FunctionEntry>,
}
