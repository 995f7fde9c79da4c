//! The online execution simulator of the planner contract: the robot starts
//! at `start` at time 0, moves along edges at `speed`, executes one
//! instruction at a time for its duration, and learns of an instruction only
//! at its `start_time`. The planner is asked again after every completion,
//! every arrival of a new instruction (even mid-edge) and every thesis step.
//! Only planners that say they are clairvoyant see instructions early.

use crate::error::{PlanError, Result};
use crate::planners::{Decision, Planner, State};
use crate::position::Position;
use crate::scenario::Scenario;
use serde::Serialize;
use std::time::Instant;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Completion {
    pub id: i64,
    pub completed_at: f64,
    pub reward: f64,
}

/// Planner `thesis` taken literally can step back and forth forever; the
/// simulator records where that happened instead of hanging.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Livelock {
    /// Simulated time at which the loop was detected for the last time.
    pub time: f64,
    /// Node ids the robot oscillated between (one id when at a node).
    pub near_nodes: Vec<i64>,
    /// Ids left undone when the run had to stop (empty if new arrivals broke the loop).
    pub stuck_ids: Vec<i64>,
    /// How many loops were detected in the run (each broken by a later arrival, except possibly the last).
    pub loops_detected: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    pub planner: String,
    /// Instruction ids in completion order.
    pub order: Vec<i64>,
    pub completions: Vec<Completion>,
    pub total_reward: f64,
    /// Completion time of the last instruction.
    pub makespan: f64,
    pub navigation_time: f64,
    pub processing_time: f64,
    /// Time spent waiting for instructions to arrive.
    pub idle_time: f64,
    /// Wall-clock time the planner spent deciding, summed over the run.
    pub decision_time_ms: f64,
    /// Eq. 5-2: processing / (processing + decision + navigation).
    pub time_ratio: f64,
    pub decisions: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub livelock: Option<Livelock>,
    /// True for planners that saw every instruction from the start.
    pub clairvoyant: bool,
}

/// A run is cut off after this many decisions: no planner needs that many,
/// so reaching it means the planner is looping.
const MAX_DECISIONS: usize = 50_000_000;

pub fn simulate(scenario: &Scenario, planner: &mut dyn Planner) -> Result<Outcome> {
    let n = scenario.len();
    let clairvoyant = planner.clairvoyant();
    let mut released = vec![clairvoyant; n];
    let mut done = vec![false; n];
    let mut done_count = 0;
    let mut t = 0.0_f64;
    let mut pos = Position::Node(scenario.start);
    let (mut nav, mut processing, mut idle, mut decision_s) = (0.0, 0.0, 0.0, 0.0);
    let mut completions = Vec::with_capacity(n);
    let mut livelock: Option<Livelock> = None;
    let mut decisions = 0usize;
    // Unreleased instructions in order of arrival.
    let mut arrivals: Vec<usize> = (0..n).collect();
    arrivals.sort_by(|&a, &b| {
        scenario.instructions[a].start_time.total_cmp(&scenario.instructions[b].start_time)
    });
    let mut next_arrival = 0usize;
    let mut pending: Vec<usize> = Vec::new();
    if clairvoyant {
        pending = (0..n).collect();
        next_arrival = n;
    }

    while done_count < n {
        while next_arrival < n && scenario.instructions[arrivals[next_arrival]].start_time <= t {
            let i = arrivals[next_arrival];
            released[i] = true;
            pending.push(i);
            next_arrival += 1;
        }
        let next_release =
            (next_arrival < n).then(|| scenario.instructions[arrivals[next_arrival]].start_time);
        let any_eligible = pending.iter().any(|&i| scenario.pred[i].is_none_or(|p| done[p]));
        if !any_eligible {
            let Some(next) = next_release else {
                return Err(PlanError::Planner {
                    planner: planner.name().into(),
                    problem: "nothing can be done yet nothing is left to arrive".into(),
                });
            };
            idle += next - t;
            t = next;
            continue;
        }
        decisions += 1;
        if decisions > MAX_DECISIONS {
            return Err(PlanError::Planner {
                planner: planner.name().into(),
                problem: format!("gave up after {MAX_DECISIONS} decisions"),
            });
        }
        let state = State {
            scenario,
            time: t,
            position: pos,
            done: &done,
            released: &released,
            pending: &pending,
        };
        let started = Instant::now();
        let decision = planner.decide(&state)?;
        decision_s += started.elapsed().as_secs_f64();

        match decision {
            Decision::Go(i) => {
                if !pending.contains(&i) || !scenario.pred[i].is_none_or(|p| done[p]) {
                    return Err(PlanError::Planner {
                        planner: planner.name().into(),
                        problem: format!(
                            "chose instruction {} which cannot be executed now",
                            scenario.instructions[i].id
                        ),
                    });
                }
                let dest = scenario.dest[i];
                let driving = pos.distance_to(&scenario.graph, dest) / scenario.speed;
                // The overhead is paid on arrival (slowing down, turning to face the
                // destination): a trip interrupted by a new instruction pays it once, at the end.
                let travel = if pos == Position::Node(dest) {
                    0.0
                } else {
                    driving + scenario.trip_overhead
                };
                if let Some(r) = next_release {
                    if !clairvoyant && r < t + driving {
                        // Something new arrives on the way: stop there and replan.
                        let (p, _) = pos.advance(&scenario.graph, dest, (r - t) * scenario.speed);
                        nav += r - t;
                        t = r;
                        pos = p;
                        continue;
                    }
                }
                nav += travel;
                t += travel;
                pos = Position::Node(dest);
                let x = &scenario.instructions[i];
                if x.start_time > t {
                    idle += x.start_time - t;
                    t = x.start_time;
                }
                t += x.duration;
                processing += x.duration;
                done[i] = true;
                done_count += 1;
                pending.retain(|&k| k != i);
                completions.push(Completion { id: x.id, completed_at: t, reward: x.reward_at(t) });
            }
            Decision::Step { to, distance } => {
                let dt = distance / scenario.speed;
                nav += dt;
                t += dt;
                pos = to.normalised(&scenario.graph);
            }
            Decision::Livelock => {
                let near_nodes = match pos {
                    Position::Node(a) => vec![scenario.graph.node(a).id],
                    Position::Edge { a, b, .. } => {
                        vec![scenario.graph.node(a).id, scenario.graph.node(b).id]
                    }
                };
                let loops = livelock.as_ref().map_or(0, |l| l.loops_detected) + 1;
                let mut l =
                    Livelock { time: t, near_nodes, stuck_ids: Vec::new(), loops_detected: loops };
                match next_release {
                    // The robot would oscillate until the next arrival; skip ahead to it.
                    Some(r) => {
                        nav += r - t;
                        t = r;
                        livelock = Some(l);
                    }
                    None => {
                        l.stuck_ids =
                            pending.iter().map(|&k| scenario.instructions[k].id).collect();
                        livelock = Some(l);
                        break;
                    }
                }
            }
        }
    }

    // `+ 0.0`: an empty f64 sum is -0.0, which would print as "-0".
    let total_reward = completions.iter().map(|c| c.reward).sum::<f64>() + 0.0;
    let makespan = completions.iter().map(|c| c.completed_at).fold(0.0, f64::max);
    let busy = processing + nav + decision_s;
    Ok(Outcome {
        planner: planner.name().to_string(),
        order: completions.iter().map(|c| c.id).collect(),
        completions,
        total_reward,
        makespan,
        navigation_time: nav,
        processing_time: processing,
        idle_time: idle,
        decision_time_ms: decision_s * 1e3,
        time_ratio: if busy > 0.0 { processing / busy } else { 1.0 },
        decisions,
        livelock,
        clairvoyant,
    })
}
