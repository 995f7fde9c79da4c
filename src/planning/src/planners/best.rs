//! `best`, the default planner, and `ls`, its heuristic half on its own.
//!
//! At every decision `best` plans an order of *all* known pending
//! instructions (chains respected) and drives to the first. It keeps its
//! previous plan between decisions: the plan is warm-started (done ones
//! dropped, new arrivals inserted at their best place) and then improved
//! by or-opt local search within a fixed budget of move evaluations, so
//! decisions stay fast with hundreds pending and results are reproducible.
//! When few instructions are pending it solves the order exactly instead.
//!
//! It cannot livelock: every decision commits to one instruction, the robot
//! drives a shortest path to it, and a change of mind happens only when new
//! information arrives (a finite number of times). So every instruction is
//! completed; the property tests check this on thousands of scenarios.

use super::exact;
use super::jobs::Jobs;
use super::local_search::{improve, insert_jobs, iterated};
use super::{Decision, Planner, State};
use crate::error::{PlanError, Result};
use crate::rng::SplitMix64;

/// Up to this many pending instructions `best` plans exactly.
pub const BEST_EXACT_LIMIT: usize = 10;
/// Move evaluations per decision for the local search.
pub const BEST_BUDGET: usize = 20_000;

/// The previous plan (instruction ids, so that it survives the caller
/// rebuilding its scenario between decisions) restricted to the current
/// jobs, with the jobs it lacks inserted at their best places.
fn warm_order(state: &State, previous: &[i64], jobs: &Jobs) -> Vec<usize> {
    let local: std::collections::HashMap<i64, usize> = jobs
        .index
        .iter()
        .enumerate()
        .map(|(k, &i)| (state.scenario.instructions[i].id, k))
        .collect();
    let kept: Vec<usize> = previous.iter().filter_map(|id| local.get(id).copied()).collect();
    // A kept order can only violate a chain if it was built without the
    // predecessor, which insertion never does; check anyway and rebuild.
    let kept = if jobs.respects_chains(&kept) { kept } else { Vec::new() };
    let mut placed_now = vec![false; jobs.n];
    for &k in &kept {
        placed_now[k] = true;
    }
    let value = |k: usize| jobs.reward(k, jobs.t0 + jobs.start_tt[k] + jobs.dur[k]);
    let mut new: Vec<usize> = (0..jobs.n).filter(|&k| !placed_now[k]).collect();
    new.sort_by(|&a, &b| value(b).total_cmp(&value(a)).then(a.cmp(&b)));
    insert_jobs(jobs, kept, &new)
}

fn nothing(planner: &str) -> PlanError {
    PlanError::Planner { planner: planner.into(), problem: "asked with nothing eligible".into() }
}

pub struct BestPlanner {
    /// Instruction ids in planned order.
    plan: Vec<i64>,
    pub exact_limit: usize,
    pub budget: usize,
}

impl BestPlanner {
    pub fn new(_seed: u64) -> Self {
        BestPlanner { plan: Vec::new(), exact_limit: BEST_EXACT_LIMIT, budget: BEST_BUDGET }
    }
}

impl Planner for BestPlanner {
    fn name(&self) -> &'static str {
        "best"
    }
    fn decide(&mut self, state: &State) -> Result<Decision> {
        let cand = state.plannable();
        if cand.is_empty() {
            return Err(nothing("best"));
        }
        let jobs = Jobs::from_state(state, &cand);
        let (order, _) = improve(&jobs, warm_order(state, &self.plan, &jobs), self.budget);
        let order = if jobs.n <= self.exact_limit {
            exact::solve(&jobs, &order).map(|r| r.0).unwrap_or(order)
        } else {
            order
        };
        self.plan = order.iter().map(|&k| state.scenario.instructions[jobs.index[k]].id).collect();
        Ok(Decision::Go(jobs.index[order[0]]))
    }
    fn plan(&self) -> Vec<i64> {
        self.plan.clone()
    }
}

/// `ls`: the same warm-started insertion and local search with random
/// restarts (iterated local search), but never exact. Reported beside
/// `best` to show what the heuristic achieves without the exact solver.
pub struct LocalSearchPlanner {
    plan: Vec<i64>,
    rng: SplitMix64,
    pub budget: usize,
}

impl LocalSearchPlanner {
    pub fn new(seed: u64) -> Self {
        LocalSearchPlanner { plan: Vec::new(), rng: SplitMix64::new(seed), budget: BEST_BUDGET }
    }
}

impl Planner for LocalSearchPlanner {
    fn name(&self) -> &'static str {
        "ls"
    }
    fn decide(&mut self, state: &State) -> Result<Decision> {
        let cand = state.plannable();
        if cand.is_empty() {
            return Err(nothing("ls"));
        }
        let jobs = Jobs::from_state(state, &cand);
        let order =
            iterated(&jobs, warm_order(state, &self.plan, &jobs), self.budget, &mut self.rng);
        self.plan = order.iter().map(|&k| state.scenario.instructions[jobs.index[k]].id).collect();
        Ok(Decision::Go(jobs.index[order[0]]))
    }
    fn plan(&self) -> Vec<i64> {
        self.plan.clone()
    }
}
