//! The end of an analysis: the jobs it resolved become instructions (ids taken
//! only once every destination is known, so a failed sentence uses up nothing)
//! and the reply: what the robot will do, the answers, and a clarifying question.

use crate::analyzer::Analysis;
use crate::clarify::Need;
use crate::dictionary::{Dictionary, StepPlace};
use crate::error::{Result, VerbalError};
use crate::human_db::HumanDb;
use crate::ids::IdAllocator;
use crate::moment::Moment;
use crate::places::Places;
use crate::reply;
use crate::timing::When;
use considerate_planning::{InstructionSpec, InstructionType, Priority, PriorityTable};

/// One function to carry out, resolved.
pub(crate) struct Job {
    pub function: usize,
    pub priority: Priority,
    pub target: usize,
    pub states: Vec<String>,
    /// Where its steps at the target are done.
    pub at: i64,
    pub when: Option<When>,
}

/// What the instructions and replies are made from.
pub(crate) struct Context<'a> {
    pub dict: &'a Dictionary,
    pub priorities: &'a PriorityTable,
    pub places: &'a Places,
}

/// Turn jobs into instructions (taking ids only once every destination is
/// known, so a failed sentence uses up nothing) and write the reply.
#[allow(clippy::too_many_arguments)]
pub(crate) fn finish(
    ctx: &Context,
    out: &mut Analysis,
    db: &HumanDb,
    speaker_index: usize,
    jobs: Vec<Job>,
    answers: Vec<String>,
    moment: &Moment,
    ids: &mut dyn IdAllocator,
) -> Result<()> {
    let dict = &ctx.dict;
    let people = db.people();
    let speaker = &people[speaker_index];
    let mut steps = Vec::new();
    for (k, job) in jobs.iter().enumerate() {
        for step in dict.steps(job.function) {
            let destination = match step.at {
                StepPlace::Target => job.at,
                StepPlace::Source => speaker
                    .whereabouts()
                    .ok_or_else(|| VerbalError::NoDestination { person: speaker.name.clone() })?,
            };
            let person = match step.at {
                StepPlace::Target => &people[job.target],
                StepPlace::Source => speaker,
            };
            steps.push((k, step, person, destination));
        }
    }
    let mut previous: Option<(usize, i64)> = None;
    for (k, step, person, destination) in steps {
        let job = &jobs[k];
        let id = ids.next_id();
        // Steps of one job form a chain; a new job starts afresh.
        let chained = previous.filter(|(j, _)| *j == k).map(|(_, id)| id);
        previous = Some((k, id));
        let model = ctx.priorities.get(job.priority);
        let delay = job.when.as_ref().map_or(0.0, |w| w.delay_s);
        out.instructions.push(InstructionSpec {
            id,
            previous_id: chained,
            gamma: Some(model.gamma),
            beta: Some(model.beta),
            priority: Some(job.priority),
            kind: InstructionType::Human,
            start_time: moment.planner_s + delay,
            duration: step.duration,
            source: speaker.name.clone(),
            target: person.name.clone(),
            // Why it has its class (the sentence's mood is in the analysis).
            status: job.priority.name().into(),
            function: step.function,
            destination,
        });
    }

    let mut parts: Vec<String> = jobs
        .iter()
        .map(|job| {
            let target = &people[job.target].name;
            let states: Vec<&str> = job.states.iter().map(String::as_str).collect();
            let state = reply::target_state(target, &states);
            let when = job.when.as_ref().map_or("", |w| w.spoken.as_str());
            reply::fill_all(
                &dict.function(job.function).reply,
                &[
                    ("{source}", &speaker.name),
                    ("{target}", target),
                    ("{target_state}", &state),
                    ("{place}", &ctx.places.spoken_name(job.at)),
                    ("{when}", when),
                ],
            )
        })
        .collect();
    parts.extend(answers);
    if let Some(p) = &out.pending {
        let q = &dict.spec.questions;
        let template = match p.need {
            Need::Place => &q.where_to,
            Need::Person => &q.whom,
            Need::When => &q.when,
            Need::What => &q.what,
        };
        let known = ctx.places.all_spoken().join(", ");
        parts.push(reply::fill_all(template, &[("{source}", &speaker.name), ("{places}", &known)]));
        out.asking = true;
    }
    out.reply = if parts.is_empty() {
        reply::fill(&dict.spec.no_request_reply, &speaker.name, &speaker.name, &speaker.name)
    } else {
        // Empty placeholders ("{when}") leave no stray spaces.
        let joined = parts.join(" ").split_whitespace().collect::<Vec<_>>().join(" ");
        joined.replace(" .", ".").replace(" ,", ",").replace(" ;", ";")
    };
    Ok(())
}
