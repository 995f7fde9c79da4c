//! The instruction of Table 4-1 and its reward (Eq. 4-2).
//!
//! Invariants of a validated instruction set (see `validate_instructions`):
//! ids are unique; gamma > 0; 0 < beta < 1; duration >= 0; start_time >= 0;
//! the destination is a node of the graph; a previous id names another
//! instruction of the set and chains have no cycles.

use crate::error::{PlanError, Result};
use crate::graph::Graph;
use crate::priority::{check_beta, check_gamma, Priority, PriorityTable};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// Who launched the instruction (Table 4-1's boolean `type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum InstructionType {
    #[default]
    Human,
    Robot,
}

/// An instruction as written in a scenario file. `gamma` and `beta` may be
/// left out when `priority` names a class of Table 5-5.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InstructionSpec {
    pub id: i64,
    #[serde(default)]
    pub previous_id: Option<i64>,
    #[serde(default)]
    pub gamma: Option<f64>,
    #[serde(default)]
    pub beta: Option<f64>,
    #[serde(default)]
    pub priority: Option<Priority>,
    #[serde(rename = "type", default)]
    pub kind: InstructionType,
    #[serde(default)]
    pub start_time: f64,
    pub duration: f64,
    #[serde(default)]
    pub source: String,
    #[serde(default)]
    pub target: String,
    #[serde(default)]
    pub status: String,
    #[serde(default)]
    pub function: String,
    /// Node id of the place where it is executed.
    pub destination: i64,
}

impl InstructionSpec {
    /// The instruction with this reward (gamma, beta), unchecked: `validate_instruction`
    /// checks it against Eq. 4-2 and the graph.
    pub fn with_reward(&self, gamma: f64, beta: f64) -> Instruction {
        Instruction {
            id: self.id,
            previous_id: self.previous_id,
            gamma,
            beta,
            kind: self.kind,
            start_time: self.start_time,
            duration: self.duration,
            source: self.source.clone(),
            target: self.target.clone(),
            status: self.status.clone(),
            function: self.function.clone(),
            destination: self.destination,
        }
    }
}

/// A validated instruction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Instruction {
    pub id: i64,
    pub previous_id: Option<i64>,
    pub gamma: f64,
    pub beta: f64,
    #[serde(rename = "type")]
    pub kind: InstructionType,
    pub start_time: f64,
    pub duration: f64,
    pub source: String,
    pub target: String,
    pub status: String,
    pub function: String,
    pub destination: i64,
}

impl Instruction {
    /// Eq. 4-2: gamma * beta^(t), t measured from launch to completion.
    pub fn reward_at(&self, completed_at: f64) -> f64 {
        reward(self.gamma, self.beta, completed_at - self.start_time)
    }
}

/// gamma * beta^elapsed; `elapsed` below zero counts as zero.
pub fn reward(gamma: f64, beta: f64, elapsed: f64) -> f64 {
    gamma * beta.powf(elapsed.max(0.0))
}

/// Check one instruction on its own; `field` is its path (`instructions[3]`).
pub fn validate_instruction(
    spec: &InstructionSpec,
    graph: &Graph,
    priorities: &PriorityTable,
    field: &str,
) -> Result<Instruction> {
    let defaults = spec.priority.map(|p| priorities.get(p));
    let gamma = spec.gamma.or(defaults.map(|d| d.gamma)).ok_or_else(|| {
        PlanError::invalid(
            format!("{field}.gamma"),
            "missing (give gamma and beta, or a priority class)",
        )
    })?;
    let beta = spec.beta.or(defaults.map(|d| d.beta)).ok_or_else(|| {
        PlanError::invalid(
            format!("{field}.beta"),
            "missing (give gamma and beta, or a priority class)",
        )
    })?;
    let x = spec.with_reward(gamma, beta);
    check_instruction(&x, graph, field).map(|()| x)
}

/// Check one typed instruction's values against Eq. 4-2 and the graph
/// (not its chain: that needs the other instructions).
pub fn check_instruction(x: &Instruction, graph: &Graph, field: &str) -> Result<()> {
    check_gamma(x.gamma, &format!("{field}.gamma"))?;
    check_beta(x.beta, &format!("{field}.beta"))?;
    if !(x.duration.is_finite() && x.duration >= 0.0) {
        return Err(PlanError::invalid(
            format!("{field}.duration"),
            format!("{} must be a finite number >= 0", x.duration),
        ));
    }
    if !(x.start_time.is_finite() && x.start_time >= 0.0) {
        return Err(PlanError::invalid(
            format!("{field}.start_time"),
            format!("{} must be a finite number >= 0 (the robot starts at time 0)", x.start_time),
        ));
    }
    if graph.index(x.destination).is_none() {
        return Err(PlanError::invalid(
            format!("{field}.destination"),
            format!("unknown node id {} (the graph has {} nodes)", x.destination, graph.len()),
        ));
    }
    if x.previous_id == Some(x.id) {
        return Err(PlanError::invalid(
            format!("{field}.previous_id"),
            format!("instruction {} names itself", x.id),
        ));
    }
    Ok(())
}

/// Validate a whole set: each instruction, unique ids, known previous ids,
/// and acyclic chains. `prefix` is the list's path (`instructions`).
pub fn validate_instructions(
    specs: &[InstructionSpec],
    graph: &Graph,
    priorities: &PriorityTable,
    prefix: &str,
) -> Result<Vec<Instruction>> {
    let mut out = Vec::with_capacity(specs.len());
    let mut position: HashMap<i64, usize> = HashMap::new();
    for (i, s) in specs.iter().enumerate() {
        let field = format!("{prefix}[{i}]");
        out.push(validate_instruction(s, graph, priorities, &field)?);
        if let Some(first) = position.insert(s.id, i) {
            return Err(PlanError::invalid(
                format!("{field}.id"),
                format!("duplicate id {} (also {prefix}[{first}])", s.id),
            ));
        }
    }
    check_chains(&out, prefix)?;
    Ok(out)
}

/// Every previous id exists and following previous ids never comes back
/// to where it started.
pub fn check_chains(instructions: &[Instruction], prefix: &str) -> Result<()> {
    let position: HashMap<i64, usize> =
        instructions.iter().enumerate().map(|(i, x)| (x.id, i)).collect();
    for (i, x) in instructions.iter().enumerate() {
        if let Some(p) = x.previous_id {
            if !position.contains_key(&p) {
                return Err(PlanError::invalid(
                    format!("{prefix}[{i}].previous_id"),
                    format!("unknown instruction id {p}"),
                ));
            }
        }
    }
    // Each node has at most one predecessor, so walking back from any node
    // either ends or meets a cycle within n steps.
    let n = instructions.len();
    for (i, x) in instructions.iter().enumerate() {
        let mut at = x;
        for _ in 0..n {
            match at.previous_id {
                None => break,
                Some(p) => {
                    at = &instructions[position[&p]];
                    if at.id == x.id {
                        return Err(PlanError::invalid(
                            format!("{prefix}[{i}].previous_id"),
                            format!("instruction {} is part of a cyclic chain", x.id),
                        ));
                    }
                }
            }
        }
    }
    Ok(())
}
