//! A scenario file (the planner contract): a graph, a robot and a list of
//! instructions. `Scenario` is the validated form the planners work on, with
//! instruction destinations and chains resolved to indices.

use crate::error::{PlanError, Result};
use crate::graph::{Graph, GraphSpec};
use crate::instruction::{validate_instructions, Instruction, InstructionSpec};
use crate::priority::PriorityTable;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotSpec {
    pub start_node: i64,
    /// Metres per second; travel time = length / speed.
    #[serde(default = "default_speed")]
    pub speed: f64,
}

fn default_speed() -> f64 {
    1.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioSpec {
    pub graph: GraphSpec,
    pub robot: RobotSpec,
    pub instructions: Vec<InstructionSpec>,
    /// Optional override of Table 5-5 for instructions given by `priority`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub priorities: Option<PriorityTable>,
}

/// A validated scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub graph: Graph,
    /// Node index the robot starts at.
    pub start: usize,
    pub speed: f64,
    /// Seconds every trip to another node costs beyond its edges (starting, stopping, turning
    /// to face the destination): 0 unless a learned travel model says otherwise.
    pub trip_overhead: f64,
    pub instructions: Vec<Instruction>,
    /// Node index of each instruction's destination.
    pub dest: Vec<usize>,
    /// Index of each instruction's predecessor in its chain.
    pub pred: Vec<Option<usize>>,
    /// Indices of the instructions that name this one as previous.
    pub succ: Vec<Vec<usize>>,
}

impl Scenario {
    pub fn from_yaml_str(text: &str) -> Result<Scenario> {
        let spec: ScenarioSpec =
            serde_yaml_ng::from_str(text).map_err(|e| PlanError::Parse(e.to_string()))?;
        Scenario::from_spec(&spec)
    }

    pub fn from_spec(spec: &ScenarioSpec) -> Result<Scenario> {
        let graph = Graph::from_spec(&spec.graph, "graph")?;
        let priorities = spec.priorities.unwrap_or_default();
        priorities.validate("priorities")?;
        let start = graph.index(spec.robot.start_node).ok_or_else(|| {
            PlanError::invalid(
                "robot.start_node",
                format!("unknown node id {}", spec.robot.start_node),
            )
        })?;
        if !(spec.robot.speed.is_finite() && spec.robot.speed > 0.0) {
            return Err(PlanError::invalid(
                "robot.speed",
                format!("{} must be a finite number > 0", spec.robot.speed),
            ));
        }
        if spec.instructions.is_empty() {
            return Err(PlanError::invalid(
                "instructions",
                "the instruction list is empty: nothing to plan",
            ));
        }
        let instructions =
            validate_instructions(&spec.instructions, &graph, &priorities, "instructions")?;
        Ok(Scenario::new(graph, start, spec.robot.speed, instructions))
    }

    /// Build from parts that are already valid (instructions checked against
    /// this graph, chains acyclic). Used by generators and the ROS node.
    pub fn new(graph: Graph, start: usize, speed: f64, instructions: Vec<Instruction>) -> Scenario {
        let index: std::collections::HashMap<i64, usize> =
            instructions.iter().enumerate().map(|(i, x)| (x.id, i)).collect();
        let dest = instructions
            .iter()
            .map(|x| graph.index(x.destination).expect("validated destination"))
            .collect();
        let pred: Vec<Option<usize>> =
            instructions.iter().map(|x| x.previous_id.map(|p| index[&p])).collect();
        let mut succ = vec![Vec::new(); instructions.len()];
        for (i, p) in pred.iter().enumerate() {
            if let Some(p) = p {
                succ[*p].push(i);
            }
        }
        Scenario { graph, start, speed, trip_overhead: 0.0, instructions, dest, pred, succ }
    }

    /// The same scenario planned with learned travel times: each edge's learned time as its
    /// length at the model's speed, and the model's trip overhead.
    pub fn with_travel_model(self, model: &crate::travel::TravelModel) -> Scenario {
        let estimates = model.snapshot(&self.graph);
        self.with_travel_estimates(&estimates)
    }

    /// The same with a model's estimates (as a task planner reports them).
    pub fn with_travel_estimates(mut self, t: &crate::travel::TravelEstimates) -> Scenario {
        self.graph = t.time_graph(&self.graph);
        self.speed = t.speed;
        self.trip_overhead = t.trip_overhead;
        self
    }

    pub fn len(&self) -> usize {
        self.instructions.len()
    }
    pub fn is_empty(&self) -> bool {
        self.instructions.is_empty()
    }

    /// Travel time between two nodes: the path at `speed`, plus the trip overhead when the
    /// robot has to move at all.
    pub fn travel(&self, a: usize, b: usize) -> f64 {
        if a == b {
            0.0
        } else {
            self.graph.distance(a, b) / self.speed + self.trip_overhead
        }
    }
}
