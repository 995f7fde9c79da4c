//! Planners: given what the robot knows now, decide what to do next.
//! Every planner is selectable by name (`by_name`).

mod best;
mod exact;
mod greedy;
mod jobs;
mod local_search;
mod thesis;

pub use best::{BestPlanner, LocalSearchPlanner};
pub use exact::{OptimalPlanner, OPTIMAL_MAX_INSTRUCTIONS};
pub use greedy::{Fcfs, PriorityFirst, RandomPlanner, ShortestFirst};
pub use jobs::Jobs;
pub use thesis::ThesisPlanner;

use crate::error::{PlanError, Result};
use crate::position::Position;
use crate::scenario::Scenario;

/// What the robot knows when a planner is asked.
pub struct State<'a> {
    pub scenario: &'a Scenario,
    pub time: f64,
    pub position: Position,
    pub done: &'a [bool],
    /// Whether each instruction has been launched (all true for clairvoyant planners).
    pub released: &'a [bool],
    /// Known, not yet completed instructions (indices into `scenario.instructions`).
    pub pending: &'a [usize],
}

/// The knowledge of a robot that has every instruction of a scenario and has done none (a
/// solver's benchmark, a test), to borrow a `State` from.
pub struct AllPending {
    done: Vec<bool>,
    released: Vec<bool>,
    pending: Vec<usize>,
}

impl AllPending {
    pub fn new(s: &Scenario) -> AllPending {
        let n = s.len();
        AllPending { done: vec![false; n], released: vec![true; n], pending: (0..n).collect() }
    }

    /// The state at `time`, the robot at the scenario's start node.
    pub fn at_start<'a>(&'a self, s: &'a Scenario, time: f64) -> State<'a> {
        State {
            scenario: s,
            time,
            position: Position::Node(s.start),
            done: &self.done,
            released: &self.released,
            pending: &self.pending,
        }
    }

    pub fn pending(&self) -> &[usize] {
        &self.pending
    }
}

impl State<'_> {
    /// Can be executed now: known, not done, and its chain predecessor done.
    pub fn eligible(&self, i: usize) -> bool {
        !self.done[i] && self.scenario.pred[i].is_none_or(|p| self.done[p])
    }

    /// Pending instructions that can be executed now.
    pub fn eligible_pending(&self) -> impl Iterator<Item = usize> + '_ {
        self.pending.iter().copied().filter(|&i| self.eligible(i))
    }

    /// Pending instructions whose whole chain of predecessors is known, so
    /// they can be put in a plan (a successor of an instruction that has not
    /// arrived yet cannot).
    pub fn plannable(&self) -> Vec<usize> {
        let s = self.scenario;
        let mut pending_mask = vec![false; s.len()];
        for &i in self.pending {
            pending_mask[i] = true;
        }
        self.pending
            .iter()
            .copied()
            .filter(|&i| {
                let mut at = i;
                loop {
                    match s.pred[at] {
                        None => return true,
                        Some(p) if self.done[p] => return true,
                        Some(p) if pending_mask[p] => at = p,
                        Some(_) => return false,
                    }
                }
            })
            .collect()
    }

    /// Travel time from the robot's position to node `to` (with the trip overhead unless the
    /// robot is there).
    pub fn travel_to(&self, to: usize) -> f64 {
        if self.position == Position::Node(to) {
            return 0.0;
        }
        self.position.distance_to(&self.scenario.graph, to) / self.scenario.speed
            + self.scenario.trip_overhead
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Decision {
    /// Travel to this instruction's destination and execute it.
    Go(usize),
    /// Move one step to `to`, `distance` away (the thesis planner).
    Step { to: Position, distance: f64 },
    /// The planner detected that it would repeat itself forever.
    Livelock,
}

pub trait Planner: Send {
    fn name(&self) -> &'static str;
    /// A clairvoyant planner is shown every instruction from time 0.
    fn clairvoyant(&self) -> bool {
        false
    }
    fn decide(&mut self, state: &State) -> Result<Decision>;
    /// The order of instruction ids the planner intends to follow after its
    /// last decision, for display (empty for planners without a plan).
    fn plan(&self) -> Vec<i64> {
        Vec::new()
    }
}

/// Names accepted by `by_name`, with one line each.
pub const PLANNERS: &[(&str, &str)] = &[
    ("best", "default: exact when few instructions are pending, else insertion + local search on the decay objective"),
    ("ls", "insertion + local search (or-opt) + perturbation, never exact"),
    ("thesis", "Algorithm 4-2 of the thesis, taken literally; livelocks are detected and reported"),
    ("optimal", "exact offline optimum (sees the future), at most OPTIMAL_MAX_INSTRUCTIONS instructions"),
    ("fcfs", "first come first serve: earliest launched first"),
    ("rand", "a random eligible instruction (seeded)"),
    ("pf", "priority first: highest initial reward gamma first"),
    ("sf", "shortest time first: least travel + duration first"),
];

pub fn by_name(name: &str, seed: u64) -> Result<Box<dyn Planner>> {
    Ok(match name {
        "best" => Box::new(BestPlanner::new(seed)),
        "ls" => Box::new(LocalSearchPlanner::new(seed)),
        "thesis" => Box::new(ThesisPlanner::default()),
        "optimal" => Box::new(OptimalPlanner::default()),
        "fcfs" => Box::new(Fcfs),
        "rand" => Box::new(RandomPlanner::new(seed)),
        "pf" => Box::new(PriorityFirst),
        "sf" => Box::new(ShortestFirst),
        _ => {
            let names: Vec<&str> = PLANNERS.iter().map(|p| p.0).collect();
            return Err(PlanError::invalid(
                "--planner",
                format!("unknown planner {name:?}; choose one of {}", names.join(", ")),
            ));
        }
    })
}
