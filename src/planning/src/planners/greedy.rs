//! The classic baselines of Section 5.3: FCFS, Rand, PF and SF. Each picks
//! one eligible instruction by a simple rule; ties go to the lower id.

use super::{Decision, Planner, State};
use crate::error::{PlanError, Result};
use crate::rng::SplitMix64;

fn pick_min<K: PartialOrd>(state: &State, key: impl Fn(usize) -> K) -> Result<Decision> {
    let ids = |i: usize| state.scenario.instructions[i].id;
    let mut best: Option<(K, i64, usize)> = None;
    for i in state.eligible_pending() {
        let k = key(i);
        let better = match &best {
            None => true,
            Some((bk, bid, _)) => k < *bk || (k == *bk && ids(i) < *bid),
        };
        if better {
            best = Some((k, ids(i), i));
        }
    }
    best.map(|b| Decision::Go(b.2)).ok_or_else(|| PlanError::Planner {
        planner: "greedy".into(),
        problem: "asked with nothing eligible".into(),
    })
}

/// First come first serve: the earliest launched (then lowest id).
pub struct Fcfs;
impl Planner for Fcfs {
    fn name(&self) -> &'static str {
        "fcfs"
    }
    fn decide(&mut self, state: &State) -> Result<Decision> {
        pick_min(state, |i| state.scenario.instructions[i].start_time)
    }
}

/// Priority first: the highest initial reward gamma (then earliest launched).
pub struct PriorityFirst;
impl Planner for PriorityFirst {
    fn name(&self) -> &'static str {
        "pf"
    }
    fn decide(&mut self, state: &State) -> Result<Decision> {
        pick_min(state, |i| {
            let x = &state.scenario.instructions[i];
            (-x.gamma, x.start_time)
        })
    }
}

/// Shortest time first: the least travel time plus duration.
pub struct ShortestFirst;
impl Planner for ShortestFirst {
    fn name(&self) -> &'static str {
        "sf"
    }
    fn decide(&mut self, state: &State) -> Result<Decision> {
        pick_min(state, |i| {
            state.travel_to(state.scenario.dest[i]) + state.scenario.instructions[i].duration
        })
    }
}

/// A uniformly random eligible instruction, from a seeded generator. It
/// keeps its choice until that instruction is done, so that arrivals
/// mid-edge do not make it wander.
pub struct RandomPlanner {
    rng: SplitMix64,
    current: Option<usize>,
}
impl RandomPlanner {
    pub fn new(seed: u64) -> Self {
        RandomPlanner { rng: SplitMix64::new(seed), current: None }
    }
}
impl Planner for RandomPlanner {
    fn name(&self) -> &'static str {
        "rand"
    }
    fn decide(&mut self, state: &State) -> Result<Decision> {
        if let Some(c) = self.current {
            if state.eligible(c) && state.pending.contains(&c) {
                return Ok(Decision::Go(c));
            }
        }
        let choices: Vec<usize> = state.eligible_pending().collect();
        if choices.is_empty() {
            return Err(PlanError::Planner {
                planner: "rand".into(),
                problem: "asked with nothing eligible".into(),
            });
        }
        let c = choices[self.rng.below(choices.len())];
        self.current = Some(c);
        Ok(Decision::Go(c))
    }
}
