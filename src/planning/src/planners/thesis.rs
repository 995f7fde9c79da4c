//! Algorithm 4-2 of the thesis ("Value Iteration Task Planning"), taken
//! literally. The robot moves one step at a time; the candidate steps are
//! one step towards each neighbouring node of its state vector (Fig. 4-7),
//! and it takes the candidate with the largest summed expected reward of
//! Eq. 4-5: sum_i gamma_i * beta_i^(path time from the candidate to m_i).
//! The expected reward does not decay with time (end of Section 4.2.4).
//!
//! Choices where the thesis is vague, written down here:
//! - a candidate that lands on a node is at distance 0 from that node (the
//!   state vector's zero entry), so Eq. 4-5's min runs over the node itself
//!   and its neighbours;
//! - the exponent is travel *time* (path length / speed), since beta is a
//!   decay per second;
//! - a step is `step` length units (1, the unit of Fig. 4-7), shortened so
//!   that steps land exactly on nodes;
//! - on reaching the node of an eligible instruction it executes it (the one
//!   with the highest current reward first); chained instructions count
//!   only once their predecessor is done.
//!
//! The defect: at a junction of degree >= 3 with instructions in several
//! directions every first step lowers the sum, and the argmax then steps
//! back, forever. The decision depends only on the position and the set of
//! eligible instructions, so a repeated (position, set) proves a loop; we
//! report `Decision::Livelock` instead of hanging.

use super::{Decision, Planner, State};
use crate::error::Result;
use crate::instruction::reward;
use crate::position::Position;
use std::collections::hash_map::DefaultHasher;
use std::collections::HashSet;
use std::hash::{Hash, Hasher};

pub struct ThesisPlanner {
    step: f64,
    signature: u64,
    seen: HashSet<(usize, usize, i64)>,
}

impl Default for ThesisPlanner {
    fn default() -> Self {
        ThesisPlanner::with_step(1.0)
    }
}

impl ThesisPlanner {
    pub fn with_step(step: f64) -> Self {
        assert!(step > 0.0 && step.is_finite(), "step must be > 0");
        ThesisPlanner { step, signature: 0, seen: HashSet::new() }
    }

    fn candidates(&self, state: &State) -> Vec<(Position, f64)> {
        let g = &state.scenario.graph;
        match state.position {
            Position::Node(n) => g
                .neighbours(n)
                .iter()
                .map(|&j| {
                    let len = g.edge(n, j).expect("neighbour");
                    if self.step >= len {
                        (Position::Node(j), len)
                    } else {
                        (Position::Edge { a: n, b: j, from_a: self.step }, self.step)
                    }
                })
                .collect(),
            Position::Edge { a, b, from_a } => {
                let len = g.edge(a, b).expect("edge");
                let to_a = if self.step >= from_a {
                    (Position::Node(a), from_a)
                } else {
                    (Position::Edge { a, b, from_a: from_a - self.step }, self.step)
                };
                let to_b = if self.step >= len - from_a {
                    (Position::Node(b), len - from_a)
                } else {
                    (Position::Edge { a, b, from_a: from_a + self.step }, self.step)
                };
                vec![to_a, to_b]
            }
        }
    }

    fn position_key(p: Position) -> (usize, usize, i64) {
        match p {
            Position::Node(n) => (n, n, 0),
            Position::Edge { a, b, from_a } => (a, b, (from_a * 1e6).round() as i64),
        }
    }
}

impl Planner for ThesisPlanner {
    fn name(&self) -> &'static str {
        "thesis"
    }

    fn decide(&mut self, state: &State) -> Result<Decision> {
        let s = state.scenario;
        let eligible: Vec<usize> = state.eligible_pending().collect();
        // Execute on arrival.
        if let Position::Node(n) = state.position {
            let here = eligible.iter().copied().filter(|&i| s.dest[i] == n).max_by(|&x, &y| {
                let rx = s.instructions[x].reward_at(state.time);
                let ry = s.instructions[y].reward_at(state.time);
                rx.total_cmp(&ry).then(s.instructions[y].id.cmp(&s.instructions[x].id))
            });
            if let Some(i) = here {
                return Ok(Decision::Go(i));
            }
        }

        let mut h = DefaultHasher::new();
        let mut sorted = eligible.clone();
        sorted.sort_unstable();
        sorted.hash(&mut h);
        let signature = h.finish();
        if signature != self.signature {
            self.signature = signature;
            self.seen.clear();
        }
        if !self.seen.insert(Self::position_key(state.position)) {
            return Ok(Decision::Livelock);
        }

        let mut best: Option<(f64, Position, f64)> = None;
        for (to, distance) in self.candidates(state) {
            let to = to.normalised(&s.graph);
            let value: f64 = eligible
                .iter()
                .map(|&i| {
                    let x = &s.instructions[i];
                    reward(x.gamma, x.beta, to.distance_to(&s.graph, s.dest[i]) / s.speed)
                })
                .sum();
            if best.is_none_or(|(v, _, _)| value > v) {
                best = Some((value, to, distance));
            }
        }
        let (_, to, distance) = best.expect("a connected graph with >= 2 nodes has neighbours");
        Ok(Decision::Step { to, distance })
    }
}
