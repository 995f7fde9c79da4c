//! Exact sequencing by dynamic programming over (done set, last job), keeping
//! for each state the Pareto front of (finish time, reward so far): a label
//! that finishes later with less reward can never lead to a better plan, and
//! no other label can be dropped, because jobs decay at different rates.
//! Labels are also pruned against an optimistic bound (every remaining job
//! done as early as it could possibly be) and a known good plan.

use super::jobs::Jobs;
use super::local_search;
use super::{Decision, Planner, State};
use crate::error::{PlanError, Result};

/// `optimal` refuses more instructions than this instead of running for hours.
pub const OPTIMAL_MAX_INSTRUCTIONS: usize = 16;

#[derive(Clone, Copy)]
struct Label {
    time: f64,
    reward: f64,
    prev_last: u16,
    prev_idx: u32,
}

/// Whether an optimistic value cannot reach the best known reward (with a
/// little slack so that rounding never prunes the true optimum).
fn below(optimistic: f64, best: f64) -> bool {
    best.is_finite() && optimistic < best - 1e-12 * best.abs()
}

/// The exact search's refusal: the input is beyond what it can solve.
fn too_big(problem: String) -> PlanError {
    PlanError::Planner { planner: "optimal".into(), problem }
}

/// Labels above this count mean the fronts exploded; give up with an error.
const MAX_LABELS: usize = 40_000_000;

/// The best order of all jobs (chains respected) and its reward.
/// `incumbent` is a known feasible order used for pruning.
pub fn solve(jobs: &Jobs, incumbent: &[usize]) -> Result<(Vec<usize>, f64)> {
    let n = jobs.n;
    if n == 0 {
        return Ok((Vec::new(), 0.0));
    }
    if n > OPTIMAL_MAX_INSTRUCTIONS {
        return Err(too_big(format!(
            "{n} instructions is more than the exact limit of {OPTIMAL_MAX_INSTRUCTIONS}"
        )));
    }
    let full: usize = (1 << n) - 1;
    let pred_mask: Vec<usize> = (0..n).map(|k| jobs.pred[k].map_or(0, |p| 1 << p)).collect();
    let mut best_reward =
        if incumbent.len() == n { jobs.evaluate(incumbent) } else { f64::NEG_INFINITY };
    let mut best_order: Vec<usize> = incumbent.to_vec();
    // Optimistic reward still obtainable by the jobs not in `mask`, when the
    // last one finished at `time` at job `last`.
    let bound = |mask: usize, last: Option<usize>, time: f64| -> f64 {
        let mut ub = 0.0;
        for k in 0..n {
            if mask & (1 << k) == 0 {
                let c = (time + jobs.travel(last, k)).max(jobs.release[k]) + jobs.dur[k];
                ub += jobs.reward(k, c);
            }
        }
        ub
    };

    let mut states: Vec<Vec<Label>> = vec![Vec::new(); (full + 1) * n];
    let mut total_labels = 0usize;
    let push = |front: &mut Vec<Label>, l: Label| -> bool {
        if front.iter().any(|o| o.time <= l.time && o.reward >= l.reward) {
            return false;
        }
        front.retain(|o| !(l.time <= o.time && l.reward >= o.reward));
        front.push(l);
        true
    };
    for k in 0..n {
        if pred_mask[k] != 0 {
            continue;
        }
        let c = (jobs.t0 + jobs.start_tt[k]).max(jobs.release[k]) + jobs.dur[k];
        let l =
            Label { time: c, reward: jobs.reward(k, c), prev_last: u16::MAX, prev_idx: u32::MAX };
        if !below(l.reward + bound(1 << k, Some(k), c), best_reward) {
            states[(1 << k) * n + k].push(l);
            total_labels += 1;
        }
    }
    let mut best_final: Option<(usize, usize)> = None; // (last, label index) in the full mask
    for mask in 1..=full {
        for last in 0..n {
            if mask & (1 << last) == 0 {
                continue;
            }
            let sid = mask * n + last;
            if states[sid].is_empty() {
                continue;
            }
            if mask == full {
                for (li, l) in states[sid].iter().enumerate() {
                    if l.reward > best_reward || best_final.is_none() && l.reward >= best_reward {
                        best_reward = l.reward;
                        best_final = Some((last, li));
                    }
                }
                continue;
            }
            let labels = std::mem::take(&mut states[sid]);
            for (li, l) in labels.iter().enumerate() {
                if below(l.reward + bound(mask, Some(last), l.time), best_reward) {
                    continue;
                }
                for next in 0..n {
                    let bit = 1 << next;
                    if mask & bit != 0 || pred_mask[next] & mask != pred_mask[next] {
                        continue;
                    }
                    let c = (l.time + jobs.travel(Some(last), next)).max(jobs.release[next])
                        + jobs.dur[next];
                    let r = l.reward + jobs.reward(next, c);
                    let nmask = mask | bit;
                    if nmask != full && below(r + bound(nmask, Some(next), c), best_reward) {
                        continue;
                    }
                    let nl =
                        Label { time: c, reward: r, prev_last: last as u16, prev_idx: li as u32 };
                    if push(&mut states[nmask * n + next], nl) {
                        total_labels += 1;
                        if total_labels > MAX_LABELS {
                            return Err(too_big(format!(
                                "the search grew past {MAX_LABELS} labels"
                            )));
                        }
                    }
                }
            }
            states[sid] = labels;
        }
    }
    let Some((mut last, mut li)) = best_final else {
        // Nothing beat the incumbent: it is optimal.
        return Ok((best_order, best_reward));
    };
    best_order.clear();
    let mut mask = full;
    loop {
        best_order.push(last);
        let l = states[mask * n + last][li];
        if l.prev_last == u16::MAX {
            break;
        }
        mask &= !(1 << last);
        last = l.prev_last as usize;
        li = l.prev_idx as usize;
    }
    best_order.reverse();
    Ok((best_order, best_reward))
}

/// `optimal`: the exact offline optimum. It is clairvoyant — it sees every
/// instruction from time 0 and may drive to a place before the request there
/// is launched, then wait — so it is an upper bound for online planners, not
/// something a real robot could do. It plans once and follows the plan.
#[derive(Default)]
pub struct OptimalPlanner {
    plan: Vec<usize>,
}

impl Planner for OptimalPlanner {
    fn name(&self) -> &'static str {
        "optimal"
    }
    fn clairvoyant(&self) -> bool {
        true
    }
    fn decide(&mut self, state: &State) -> Result<Decision> {
        self.plan.retain(|&i| !state.done[i]);
        if self.plan.is_empty() {
            let todo: Vec<usize> = state.pending.to_vec();
            if todo.len() > OPTIMAL_MAX_INSTRUCTIONS {
                return Err(PlanError::Planner {
                    planner: "optimal".into(),
                    problem: format!(
                        "exact search is limited to {OPTIMAL_MAX_INSTRUCTIONS} instructions and this scenario has {}; use --planner best",
                        todo.len()
                    ),
                });
            }
            let jobs = Jobs::from_state(state, &todo);
            let incumbent = local_search::construct(&jobs);
            let (order, _) = solve(&jobs, &incumbent)?;
            self.plan = order.into_iter().map(|k| jobs.index[k]).collect();
        }
        Ok(Decision::Go(self.plan[0]))
    }
}
