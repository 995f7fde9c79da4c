//! The sequencing view shared by the exact and local-search planners: a set
//! of instructions ("jobs") to be done in some order from the robot's
//! current position and time. Completion of the k-th job in an order is
//! `max(arrival, release) + duration`; its reward is Eq. 4-2.

use super::State;
use crate::instruction::reward;

#[derive(Debug, Clone)]
pub struct Jobs {
    pub n: usize,
    /// Current time.
    pub t0: f64,
    /// Scenario index of each job.
    pub index: Vec<usize>,
    /// Travel time from the robot to each job's destination.
    pub start_tt: Vec<f64>,
    /// Graph node index of each job's destination.
    pub node: Vec<usize>,
    /// Travel time between graph nodes, row-major, `nodes` x `nodes`: per
    /// node rather than per job pair, so thousands of pending jobs cost no
    /// more memory than the graph.
    node_tt: Vec<f64>,
    nodes: usize,
    pub dur: Vec<f64>,
    pub gamma: Vec<f64>,
    pub beta: Vec<f64>,
    /// Launch time (start_time of Table 4-1).
    pub launch: Vec<f64>,
    /// Earliest time execution may start (the launch time; only a
    /// clairvoyant planner sees jobs with launch > t0).
    pub release: Vec<f64>,
    /// Job index of the chain predecessor, if it is among the jobs.
    pub pred: Vec<Option<usize>>,
    pub succ: Vec<Vec<usize>>,
}

impl Jobs {
    /// Jobs for the given scenario indices at the state's time and position.
    pub fn from_state(state: &State, indices: &[usize]) -> Jobs {
        let s = state.scenario;
        let n = indices.len();
        let mut local = vec![usize::MAX; s.len()];
        for (k, &i) in indices.iter().enumerate() {
            local[i] = k;
        }
        let nodes = s.graph.len();
        let mut node_tt = vec![0.0; nodes * nodes];
        for a in 0..nodes {
            for b in 0..nodes {
                node_tt[a * nodes + b] = s.travel(a, b);
            }
        }
        let pred: Vec<Option<usize>> = indices
            .iter()
            .map(|&i| s.pred[i].and_then(|p| (local[p] != usize::MAX).then_some(local[p])))
            .collect();
        let mut succ = vec![Vec::new(); n];
        for (k, p) in pred.iter().enumerate() {
            if let Some(p) = p {
                succ[*p].push(k);
            }
        }
        let x = |i: usize| &s.instructions[i];
        Jobs {
            n,
            t0: state.time,
            index: indices.to_vec(),
            start_tt: indices.iter().map(|&i| state.travel_to(s.dest[i])).collect(),
            node: indices.iter().map(|&i| s.dest[i]).collect(),
            node_tt,
            nodes,
            dur: indices.iter().map(|&i| x(i).duration).collect(),
            gamma: indices.iter().map(|&i| x(i).gamma).collect(),
            beta: indices.iter().map(|&i| x(i).beta).collect(),
            launch: indices.iter().map(|&i| x(i).start_time).collect(),
            release: indices.iter().map(|&i| x(i).start_time).collect(),
            pred,
            succ,
        }
    }

    #[inline]
    pub fn travel(&self, from: Option<usize>, to: usize) -> f64 {
        match from {
            None => self.start_tt[to],
            Some(f) => self.node_tt[self.node[f] * self.nodes + self.node[to]],
        }
    }

    #[inline]
    pub fn reward(&self, job: usize, completed_at: f64) -> f64 {
        reward(self.gamma[job], self.beta[job], completed_at - self.launch[job])
    }

    /// Total reward of doing the jobs in `order` (any subset, in that order).
    pub fn evaluate(&self, order: &[usize]) -> f64 {
        let mut t = self.t0;
        let mut prev = None;
        let mut total = 0.0;
        for &k in order {
            t = (t + self.travel(prev, k)).max(self.release[k]) + self.dur[k];
            total += self.reward(k, t);
            prev = Some(k);
        }
        total
    }

    /// Whether `order` (of all jobs or some) puts every chain predecessor
    /// before its successor; a successor without its predecessor fails.
    pub fn respects_chains(&self, order: &[usize]) -> bool {
        let mut pos = vec![usize::MAX; self.n];
        for (p, &k) in order.iter().enumerate() {
            pos[k] = p;
        }
        order.iter().all(|&k| self.pred[k].is_none_or(|p| pos[p] < pos[k]))
    }
}
