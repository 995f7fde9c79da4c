//! The task buffer of Fig. 4-14: every instruction the robot was given,
//! with its state, validated on the way in and saved crash-safely on every
//! change, so that nothing the robot was asked to do is lost on bad input
//! or on a restart.
//!
//! States: Pending -> Active -> Done, or Pending/Active -> Cancelled;
//! an instruction refused on the way in is never stored (the caller reports
//! the reason). A cancelled instruction cancels its chain successors too,
//! since they can never run. An Active instruction found on load (the node
//! died while driving to it or executing it) becomes Pending again: it is
//! done once, later, rather than lost.

use crate::error::{PlanError, Result};
use crate::graph::Graph;
use crate::instruction::{check_chains, check_instruction, Instruction};
use crate::persist::atomic_write;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::Path;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TaskState {
    Pending,
    Active,
    Done,
    Cancelled,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Task {
    pub instruction: Instruction,
    pub state: TaskState,
    /// Reward earned (Eq. 4-2) once done.
    #[serde(default)]
    pub reward: f64,
    #[serde(default)]
    pub completed_at: Option<f64>,
    /// Why it was cancelled; empty otherwise.
    #[serde(default)]
    pub reason: String,
}

impl Task {
    pub fn is_open(&self) -> bool {
        matches!(self.state, TaskState::Pending | TaskState::Active)
    }
}

/// What is saved: the tasks in arrival order, and the last journal
/// sequence number the snapshot includes (see `store`).
#[derive(Serialize, Deserialize)]
struct Saved {
    version: u32,
    #[serde(default)]
    seq: u64,
    tasks: Vec<Task>,
}

#[derive(Debug, Clone)]
pub struct TaskBuffer {
    graph: Graph,
    tasks: Vec<Task>,
    by_id: HashMap<i64, usize>,
}

impl TaskBuffer {
    pub fn new(graph: Graph) -> TaskBuffer {
        TaskBuffer { graph, tasks: Vec::new(), by_id: HashMap::new() }
    }

    pub fn graph(&self) -> &Graph {
        &self.graph
    }
    pub fn tasks(&self) -> &[Task] {
        &self.tasks
    }
    pub fn get(&self, id: i64) -> Option<&Task> {
        self.by_id.get(&id).map(|&k| &self.tasks[k])
    }
    /// Pending and active tasks, in arrival order.
    pub fn open(&self) -> impl Iterator<Item = &Task> {
        self.tasks.iter().filter(|t| t.is_open())
    }
    pub fn accumulated_reward(&self) -> f64 {
        self.tasks.iter().filter(|t| t.state == TaskState::Done).map(|t| t.reward).sum::<f64>()
            + 0.0
    }

    /// Accept a new instruction, or say why not (and change nothing).
    pub fn add(&mut self, x: Instruction) -> Result<()> {
        check_instruction(&x, &self.graph, "instruction")?;
        if self.by_id.contains_key(&x.id) {
            return Err(PlanError::invalid(
                "instruction.id",
                format!("duplicate id {}: the buffer already has it", x.id),
            ));
        }
        if let Some(p) = x.previous_id {
            match self.get(p) {
                None => {
                    return Err(PlanError::invalid(
                        "instruction.previous_id",
                        format!("unknown instruction id {p}"),
                    ))
                }
                Some(t) if t.state == TaskState::Cancelled => {
                    return Err(PlanError::invalid(
                        "instruction.previous_id",
                        format!("instruction {p} was cancelled, so this one could never run"),
                    ))
                }
                Some(_) => {}
            }
        }
        self.by_id.insert(x.id, self.tasks.len());
        self.tasks.push(Task {
            instruction: x,
            state: TaskState::Pending,
            reward: 0.0,
            completed_at: None,
            reason: String::new(),
        });
        Ok(())
    }

    /// Cancel an open instruction and, transitively, its chain successors.
    /// Returns the ids cancelled.
    pub fn cancel(&mut self, id: i64, reason: &str) -> Result<Vec<i64>> {
        let t = self
            .get(id)
            .ok_or_else(|| PlanError::invalid("id", format!("unknown instruction id {id}")))?;
        if !t.is_open() {
            return Err(PlanError::invalid(
                "id",
                format!("instruction {id} is already {:?}", t.state).to_lowercase(),
            ));
        }
        let mut cancelled = Vec::new();
        let mut queue = vec![(id, reason.to_string())];
        while let Some((cid, why)) = queue.pop() {
            let k = self.by_id[&cid];
            if !self.tasks[k].is_open() {
                continue;
            }
            self.tasks[k].state = TaskState::Cancelled;
            self.tasks[k].reason = why;
            cancelled.push(cid);
            for s in
                self.tasks.iter().filter(|s| s.instruction.previous_id == Some(cid) && s.is_open())
            {
                queue.push((
                    s.instruction.id,
                    format!("its previous instruction {cid} was cancelled"),
                ));
            }
        }
        Ok(cancelled)
    }

    /// Mark the one instruction being driven to or executed (others that
    /// were active go back to pending: the plan changed).
    pub fn activate(&mut self, id: i64) -> Result<()> {
        let k = *self
            .by_id
            .get(&id)
            .ok_or_else(|| PlanError::invalid("id", format!("unknown instruction id {id}")))?;
        if !self.tasks[k].is_open() {
            return Err(PlanError::invalid("id", format!("instruction {id} is not open")));
        }
        for t in self.tasks.iter_mut().filter(|t| t.state == TaskState::Active) {
            t.state = TaskState::Pending;
        }
        self.tasks[k].state = TaskState::Active;
        Ok(())
    }

    /// Record completion at time `at`; returns the reward earned.
    pub fn complete(&mut self, id: i64, at: f64) -> Result<f64> {
        let k = *self
            .by_id
            .get(&id)
            .ok_or_else(|| PlanError::invalid("id", format!("unknown instruction id {id}")))?;
        let t = &mut self.tasks[k];
        if !t.is_open() {
            return Err(PlanError::invalid(
                "id",
                format!("instruction {id} is not open (it is {:?})", t.state).to_lowercase(),
            ));
        }
        if let Some(p) = t.instruction.previous_id {
            let pk = self.by_id[&p];
            if self.tasks[pk].state != TaskState::Done {
                return Err(PlanError::invalid(
                    "id",
                    format!("instruction {id} cannot complete before instruction {p}"),
                ));
            }
        }
        let t = &mut self.tasks[k];
        t.state = TaskState::Done;
        t.completed_at = Some(at);
        t.reward = t.instruction.reward_at(at);
        Ok(t.reward)
    }

    /// The open instructions as a scenario for the planners, with the robot
    /// at node index `start` (the caller passes its real position to the
    /// planner). A chain predecessor that is already done is dropped from
    /// `previous_id`: nothing is waiting for it any more.
    pub fn scenario(&self, start: usize, speed: f64) -> Scenario {
        let open: Vec<Instruction> = self
            .open()
            .map(|t| {
                let mut x = t.instruction.clone();
                if let Some(p) = x.previous_id {
                    if self.get(p).is_some_and(|pt| pt.state == TaskState::Done) {
                        x.previous_id = None;
                    }
                }
                x
            })
            .collect();
        Scenario::new(self.graph.clone(), start, speed, open)
    }

    pub fn to_json(&self) -> String {
        self.to_json_with_seq(0)
    }

    pub fn to_json_with_seq(&self, seq: u64) -> String {
        serde_json::to_string_pretty(&Saved { version: 1, seq, tasks: self.tasks.clone() })
            .expect("tasks serialise")
    }

    /// Save atomically (see `persist::atomic_write`).
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        atomic_write(path, self.to_json().as_bytes(), 0o600)
    }

    /// Load a saved buffer, checking it against the graph. Active tasks
    /// become pending again (see the module docs).
    pub fn load(path: &Path, graph: Graph) -> Result<TaskBuffer> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| PlanError::Parse(format!("cannot read: {e}")))?;
        TaskBuffer::from_json(&text, graph)
    }

    pub fn from_json(text: &str, graph: Graph) -> Result<TaskBuffer> {
        TaskBuffer::from_json_with_seq(text, graph).map(|r| r.0)
    }

    /// Load, also returning the journal sequence number the text includes.
    pub fn from_json_with_seq(text: &str, graph: Graph) -> Result<(TaskBuffer, u64)> {
        let saved: Saved =
            serde_json::from_str(text).map_err(|e| PlanError::Parse(e.to_string()))?;
        if saved.version != 1 {
            return Err(PlanError::invalid(
                "version",
                format!("unsupported task buffer version {}", saved.version),
            ));
        }
        let mut buffer = TaskBuffer::new(graph);
        for (i, mut t) in saved.tasks.into_iter().enumerate() {
            check_instruction(&t.instruction, &buffer.graph, &format!("tasks[{i}].instruction"))?;
            if buffer.by_id.insert(t.instruction.id, i).is_some() {
                return Err(PlanError::invalid(
                    format!("tasks[{i}].instruction.id"),
                    format!("duplicate id {}", t.instruction.id),
                ));
            }
            if t.state == TaskState::Active {
                t.state = TaskState::Pending;
            }
            buffer.tasks.push(t);
        }
        let all: Vec<Instruction> = buffer.tasks.iter().map(|t| t.instruction.clone()).collect();
        check_chains(&all, "tasks")?;
        Ok((buffer, saved.seq))
    }
}
