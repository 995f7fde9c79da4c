//! The fetch / decode / execute / write-back cycle of Fig. 4-14 as a
//! ROS-free state machine. The task planner node feeds it events (a new or
//! cancelled instruction, the navigation goal reached or failed, the clock,
//! the robot's pose) and carries out the commands it returns (send a
//! move_base goal to a graph node, cancel it, perform an instruction).
//!
//! The robot is driven one graph node at a time, as the design card asks:
//! the planner picks the next instruction, the executive sends the next hop
//! on the shortest path to it. It replans on every new instruction,
//! completion, node arrival and navigation failure. A new plan that turns
//! the robot back mid-edge preempts the current goal.
//!
//! Failures: a goal that fails is retried `max_retries` times; after that the
//! edge is blocked for `block_seconds` and the plan goes around it, or, if
//! the node cannot be reached at all, the instructions there are deferred for
//! that long — they stay pending and are reported, never dropped.
//!
//! Every change of the task buffer is made durable (if a path is given; see
//! `store`) before the commands that depend on it are returned, so a
//! restart loses nothing.

use crate::buffer::{TaskBuffer, TaskState};
use crate::error::{PlanError, Result};
use crate::graph::{Graph, GraphSpec};
use crate::instruction::Instruction;
use crate::planners::{by_name, Decision, Planner, State};
use crate::position::Position;
use crate::store::{BufferStore, Op};
use crate::travel::{EdgeEstimate, TravelModel};
use std::path::Path;
use std::time::Instant;

#[derive(Debug, Clone)]
pub struct ExecutiveConfig {
    pub planner: String,
    pub seed: u64,
    /// Expected driving speed (m/s) for the planner's travel times.
    pub speed: f64,
    pub max_retries: u32,
    pub block_seconds: f64,
    /// New and cancelled instructions are planned at most this often
    /// (seconds): a flood of requests costs one plan per interval, not one
    /// per request. Arrivals, completions and failures replan at once.
    pub replan_interval: f64,
    /// Hand over to the next node's goal once the robot is this close (m) to a node it only
    /// passes through, so it drives through waypoints instead of parking at each; 0 stops at
    /// every node.
    pub pass_radius: f64,
    /// Learn edge times and the trip overhead from the legs driven (off: the fixed speed).
    pub learn_travel: bool,
}

impl Default for ExecutiveConfig {
    fn default() -> Self {
        ExecutiveConfig {
            planner: "best".into(),
            seed: 0,
            speed: 0.3,
            max_retries: 2,
            block_seconds: 60.0,
            replan_interval: 0.25,
            pass_radius: 0.5,
            learn_travel: true,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// Drive to this graph node (its id and pose in the map frame); replaces
    /// any goal being driven to.
    Goal { node: i64, x: f64, y: f64, yaw: f64 },
    /// Stop driving: nothing is left to do for now.
    CancelGoal,
    /// Start performing this instruction's function (say, show, ...).
    Perform(Instruction),
    /// The instruction is done with this reward (Eq. 4-2).
    Completed { id: i64, reward: f64, at: f64 },
    /// Something a person watching should know (navigation trouble, a
    /// livelock of the thesis planner, a file that could not be saved).
    Warn(String),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Idle,
    Driving { target: i64, from: usize, goal: usize, attempts: u32, since: f64, leg: Leg },
    Executing { id: i64, until: f64, since: f64 },
}

/// The part of a drive measured for the travel model: one goal's edge, from where on it the
/// robot started (`start`, the fraction along from -> goal; below 0 when it took over from
/// the previous goal before reaching `from`), when, and whether from a standstill.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Leg {
    since: f64,
    start: f64,
    from_rest: bool,
    /// The instruction's destination, where the robot stops (it passes through other nodes).
    dest: usize,
    /// A goal that failed and was retried: recovery behaviours, not driving; not measured.
    failed: bool,
    /// When the robot came within the arrival radius of the destination.
    entered: Option<f64>,
}

impl Leg {
    /// A leg beginning `now`, `start` of the way along its edge (negative: handed over before
    /// the node it starts from), towards the instruction's destination `dest`.
    fn new(now: f64, start: f64, from_rest: bool, dest: usize) -> Leg {
        Leg { since: now, start, from_rest, dest, failed: false, entered: None }
    }
}

/// Legs end, and stops begin, this close (m) to a node even when every node is a stop.
const MIN_ARRIVAL_RADIUS: f64 = 0.3;

/// A snapshot for the status topic and the markers.
#[derive(Debug, Clone, PartialEq)]
pub struct Status {
    pub pending: Vec<i64>,
    pub active: Vec<i64>,
    pub done: Vec<i64>,
    pub accumulated_reward: f64,
    pub navigation_time: f64,
    pub processing_time: f64,
    pub decision_time: f64,
    /// Eq. 5-2: processing / (processing + decision + navigation).
    pub time_ratio: f64,
    pub last_error: String,
    /// Planned order of instruction ids (empty for planners without a plan).
    pub plan: Vec<i64>,
    /// Graph node id currently driven to, if any.
    pub goal_node: Option<i64>,
    /// Instruction being driven to or executed, if any.
    pub target: Option<i64>,
    /// The travel model in force: each edge's time and samples, the trip overhead.
    pub travel: Vec<EdgeEstimate>,
    pub trip_overhead: f64,
}

pub struct Executive {
    buffer: TaskBuffer,
    planner: Box<dyn Planner>,
    config: ExecutiveConfig,
    /// The graph minus currently blocked edges (same nodes, same indices).
    planning_graph: Graph,
    blocked_edges: Vec<(usize, usize, f64)>,
    /// Instruction ids deferred until a time (unreachable destination).
    deferred: Vec<(i64, f64)>,
    mode: Mode,
    at_node: usize,
    pose: Option<(f64, f64)>,
    navigation_time: f64,
    processing_time: f64,
    decision_time: f64,
    last_error: String,
    plan: Vec<i64>,
    store: Option<BufferStore>,
    /// Set by new or cancelled instructions; the next `tick` replans once,
    /// so a burst of requests launched together is planned together.
    needs_replan: bool,
    last_replan: f64,
    replans: u64,
    /// Earliest start_time still in the future among open instructions: an
    /// instruction is planned only once it is launched (a reminder for 5 pm
    /// waits until 5 pm), as in the simulator.
    next_launch: Option<f64>,
    travel: TravelModel,
    /// The travel model changed since the node last saved it.
    travel_changed: bool,
    /// The robot is moving through `at_node` (handed over without stopping): the next leg
    /// does not start from a standstill, and nothing is executed there before it stops.
    passing_from: Option<usize>,
}

impl Executive {
    /// `start_node`: where the robot is (node id). `path`: where the task
    /// buffer is kept; what is there already is loaded and continued.
    pub fn new(
        graph: Graph,
        start_node: i64,
        config: ExecutiveConfig,
        path: Option<&Path>,
    ) -> Result<Executive> {
        let at_node = graph.index(start_node).ok_or_else(|| {
            PlanError::invalid("start_node", format!("unknown node id {start_node}"))
        })?;
        let travel = TravelModel::prior(config.speed)?;
        if !(config.pass_radius.is_finite() && config.pass_radius >= 0.0) {
            return Err(PlanError::invalid(
                "pass_radius",
                format!("{} must be a finite distance >= 0", config.pass_radius),
            ));
        }
        let planner = by_name(&config.planner, config.seed)?;
        if planner.clairvoyant() {
            return Err(PlanError::invalid(
                "planner",
                format!("{} sees the future and cannot run on a robot", config.planner),
            ));
        }
        let (store, buffer) = match path {
            Some(p) => {
                let (s, b) = BufferStore::open(p, graph.clone())?;
                (Some(s), b)
            }
            None => (None, TaskBuffer::new(graph.clone())),
        };
        Ok(Executive {
            buffer,
            planner,
            config,
            planning_graph: graph,
            blocked_edges: Vec::new(),
            deferred: Vec::new(),
            mode: Mode::Idle,
            at_node,
            pose: None,
            navigation_time: 0.0,
            processing_time: 0.0,
            decision_time: 0.0,
            last_error: String::new(),
            plan: Vec::new(),
            store,
            // A reloaded buffer may hold work: plan at the first tick.
            needs_replan: true,
            last_replan: f64::NEG_INFINITY,
            replans: 0,
            next_launch: None,
            travel,
            travel_changed: false,
            passing_from: None,
        }
        .with_time_graph())
    }

    fn with_time_graph(mut self) -> Executive {
        self.rebuild_planning_graph();
        self
    }

    /// Plan with this travel model from now on (learned before, read from its file).
    pub fn set_travel_model(&mut self, model: TravelModel) {
        self.travel = model;
        self.rebuild_planning_graph();
        self.needs_replan = true;
    }

    pub fn travel_model(&self) -> &TravelModel {
        &self.travel
    }

    /// Whether the travel model changed since the last call (the node saves it then).
    pub fn take_travel_changed(&mut self) -> bool {
        std::mem::take(&mut self.travel_changed)
    }

    pub fn buffer(&self) -> &TaskBuffer {
        &self.buffer
    }
    pub fn graph(&self) -> &Graph {
        self.buffer.graph()
    }
    pub fn planner_name(&self) -> &str {
        self.planner.name()
    }

    /// Where the robot is, in the map frame (for mid-edge replanning).
    pub fn set_pose(&mut self, x: f64, y: f64) {
        if x.is_finite() && y.is_finite() {
            self.pose = Some((x, y));
        }
    }

    /// Move the robot's last known node (e.g. after a restart, the node
    /// nearest to where localization says it is).
    pub fn set_node(&mut self, node: usize) {
        self.at_node = node;
    }

    /// The graph node nearest to a map point (nodes without x, y are skipped).
    pub fn nearest_node(&self, x: f64, y: f64) -> Option<usize> {
        let g = self.graph();
        (0..g.len())
            .filter_map(|i| Some((i, g.node(i).x?, g.node(i).y?)))
            .min_by(|a, b| ((a.1 - x).hypot(a.2 - y)).total_cmp(&(b.1 - x).hypot(b.2 - y)))
            .map(|t| t.0)
    }

    /// Make a change of the buffer durable.
    fn record(&mut self, op: Op, out: &mut Vec<Command>) {
        if let Some(store) = &mut self.store {
            if let Err(e) = store.record(op, &self.buffer) {
                let msg =
                    format!("{}: cannot save the task buffer: {e}", store.journal_path().display());
                self.last_error = msg.clone();
                out.push(Command::Warn(msg));
            }
        }
    }

    /// A new instruction (its arrival time is its own `t_arrive`). Rejected ones change
    /// nothing and return the reason.
    pub fn add(&mut self, x: Instruction) -> Result<Vec<Command>> {
        if let Err(e) = self.buffer.add(x.clone()) {
            self.last_error = format!("rejected: {e}");
            return Err(e);
        }
        let mut out = Vec::new();
        self.record(Op::Add { instruction: x }, &mut out);
        self.needs_replan = true;
        Ok(out)
    }

    /// Cancel an open instruction (and its chain successors).
    pub fn cancel(&mut self, id: i64, reason: &str, now: f64) -> Result<Vec<Command>> {
        let cancelled = self.buffer.cancel(id, reason)?;
        let mut out = Vec::new();
        self.record(Op::Cancel { id, reason: reason.to_string() }, &mut out);
        if let Mode::Executing { id: e, since, .. } = self.mode {
            if cancelled.contains(&e) {
                self.processing_time += now - since;
                self.mode = Mode::Idle;
            }
        }
        self.needs_replan = true;
        Ok(out)
    }

    /// The current navigation goal was reached (the robot stopped there).
    pub fn goal_reached(&mut self, now: f64) -> Vec<Command> {
        let mut out = Vec::new();
        if let Mode::Driving { from, goal, since, leg, .. } = self.mode {
            self.navigation_time += now - since;
            self.end_leg(from, goal, leg, now, true);
            self.at_node = goal;
            self.passing_from = None;
            self.mode = Mode::Idle;
            self.replan(now, &mut out);
        }
        out
    }

    fn arrival_radius(&self) -> f64 {
        self.config.pass_radius.max(MIN_ARRIVAL_RADIUS)
    }

    /// How far the robot is from graph node `n` (None without a pose or coordinates).
    fn distance_to_node(&self, n: usize) -> Option<f64> {
        let node = self.graph().node(n);
        let ((px, py), x, y) = (self.pose?, node.x?, node.y?);
        Some((px - x).hypot(py - y))
    }

    /// Within the arrival radius of the goal: hand over to the next goal without stopping when
    /// the robot only drives through the node, else note when the stop began.
    fn near_goal(&mut self, now: f64, out: &mut Vec<Command>) {
        let Mode::Driving { target, from, goal, attempts, since, leg } = self.mode else { return };
        if leg.failed || self.distance_to_node(goal).is_none_or(|d| d > self.arrival_radius()) {
            return;
        }
        if goal == leg.dest || self.config.pass_radius <= 0.0 {
            if leg.entered.is_none() {
                let leg = Leg { entered: Some(now), ..leg };
                self.mode = Mode::Driving { target, from, goal, attempts, since, leg };
            }
            return;
        }
        self.navigation_time += now - since;
        self.end_leg(from, goal, leg, now, false);
        self.at_node = goal;
        self.passing_from = Some(from);
        self.mode = Mode::Idle;
        self.replan(now, out);
    }

    /// Measure a leg that ended at `goal` (`to_rest`: with a stop) for the travel model.
    fn end_leg(&mut self, from: usize, goal: usize, leg: Leg, now: f64, to_rest: bool) {
        let Some(length) = self.graph().edge(from, goal) else { return };
        if !self.config.learn_travel || leg.failed || from == goal || length <= 0.0 {
            return;
        }
        let (a, b) = (self.graph().node(from).id, self.graph().node(goal).id);
        let ended = if to_rest { leg.entered } else { Some(now) };
        let end =
            if ended.is_some() { 1.0 - (self.arrival_radius() / length).min(1.0) } else { 1.0 };
        let seconds = ended.unwrap_or(now) - leg.since;
        let mut changed =
            self.travel.observe_leg(a, b, length, end - leg.start, seconds, leg.from_rest);
        if let (true, Some(t)) = (to_rest, leg.entered) {
            // The stop is what the last stretch costs beyond driving it.
            let stretch = (1.0 - end) * self.travel.edge_seconds(a, b, length);
            changed |= self.travel.observe_stop((now - t - stretch).max(0.0));
        }
        if changed {
            self.travel_changed = true;
            self.rebuild_planning_graph();
        }
    }

    /// The current navigation goal failed (aborted, rejected, lost).
    pub fn goal_failed(&mut self, reason: &str, now: f64) -> Vec<Command> {
        let mut out = Vec::new();
        let Mode::Driving { target, from, goal, attempts, since, leg } = self.mode else {
            return out;
        };
        let node_id = self.graph().node(goal).id;
        if attempts < self.config.max_retries {
            let leg = Leg { failed: true, ..leg };
            self.mode = Mode::Driving { target, from, goal, attempts: attempts + 1, since, leg };
            out.push(Command::Warn(format!(
                "navigation to node {node_id} failed ({reason}); retry {}",
                attempts + 1
            )));
            out.push(self.goal_command(from, goal));
            return out;
        }
        self.navigation_time += now - since;
        let until = now + self.config.block_seconds;
        // Go around the edge if the graph stays connected without it;
        // otherwise the node itself is out of reach for now.
        let (fa, ga) = (self.graph().node(from).id, node_id);
        self.blocked_edges.push((from, goal, until));
        let connected = from != goal && self.graph_without_blocked().is_ok();
        if !connected {
            self.blocked_edges.pop();
        }
        let msg = match connected {
            true => {
                self.rebuild_planning_graph();
                format!("navigation to node {node_id} failed {} times ({reason}); avoiding edge {fa}-{ga} for {:.0} s", attempts + 1, self.config.block_seconds)
            }
            false => {
                let here: Vec<i64> = self
                    .buffer
                    .open()
                    .filter(|t| t.instruction.destination == node_id)
                    .map(|t| t.instruction.id)
                    .collect();
                for &id in &here {
                    self.deferred.push((id, until));
                }
                format!(
                    "navigation to node {node_id} failed {} times ({reason}); instructions {here:?} stay pending and are deferred for {:.0} s",
                    attempts + 1,
                    self.config.block_seconds
                )
            }
        };
        self.last_error = msg.clone();
        out.push(Command::Warn(msg));
        self.mode = Mode::Idle;
        self.passing_from = None;
        // The robot is somewhere between `from` and `goal`; plan from `from`.
        self.at_node = from;
        self.replan(now, &mut out);
        out
    }

    /// How many times the planner has been asked so far.
    pub fn replans(&self) -> u64 {
        self.replans
    }

    /// Whether a `tick` now would replan (new work came in and the rate
    /// limit allows it): lets the node tick at once instead of at its next
    /// period, so a lone new instruction is acted on within milliseconds.
    pub fn replan_due(&self, now: f64) -> bool {
        self.needs_replan
            && !matches!(self.mode, Mode::Executing { .. })
            && now - self.last_replan >= self.config.replan_interval
    }

    /// Advance the clock: finish an execution whose duration is over, lift
    /// blocks that have expired, and replan if new work came in. Call it
    /// often (the node does at 10 Hz).
    pub fn tick(&mut self, now: f64) -> Vec<Command> {
        let mut out = Vec::new();
        let expired = self.blocked_edges.iter().any(|b| b.2 <= now)
            || self.deferred.iter().any(|d| d.1 <= now);
        if expired {
            self.blocked_edges.retain(|b| b.2 > now);
            self.deferred.retain(|d| d.1 > now);
            self.rebuild_planning_graph();
            self.needs_replan = true;
        }
        if self.next_launch.is_some_and(|t| t <= now) {
            self.needs_replan = true;
        }
        self.near_goal(now, &mut out);
        if self.needs_replan
            && !matches!(self.mode, Mode::Executing { .. })
            && now - self.last_replan >= self.config.replan_interval
        {
            self.needs_replan = false;
            self.replan(now, &mut out);
        }
        if let Mode::Executing { id, until, since } = self.mode {
            if now >= until {
                self.processing_time += now - since;
                self.mode = Mode::Idle;
                self.needs_replan = false;
                match self.buffer.complete(id, now) {
                    Ok(reward) => {
                        self.record(Op::Complete { id, at: now }, &mut out);
                        out.push(Command::Completed { id, reward, at: now });
                    }
                    Err(e) => out.push(Command::Warn(format!("cannot complete {id}: {e}"))),
                }
                self.replan(now, &mut out);
            }
        }
        out
    }

    /// The graph without the blocked edges (an error when that disconnects it).
    fn graph_without_blocked(&self) -> Result<Graph> {
        let mut spec: GraphSpec = self.graph().to_spec();
        let ids: Vec<(i64, i64)> = self
            .blocked_edges
            .iter()
            .map(|&(a, b, _)| (self.graph().node(a).id, self.graph().node(b).id))
            .collect();
        spec.edges.retain(|e| {
            !ids.iter().any(|&(a, b)| (e.from == a && e.to == b) || (e.from == b && e.to == a))
        });
        Graph::from_spec(&spec, "")
    }

    /// What the planner plans on: the unblocked edges, each as long as its learned time.
    fn rebuild_planning_graph(&mut self) {
        let g = self.graph_without_blocked().unwrap_or_else(|_| self.graph().clone());
        self.planning_graph = self.travel.time_graph(&g);
    }

    fn goal_command(&self, from: usize, goal: usize) -> Command {
        let g = self.graph();
        let n = g.node(goal);
        let (x, y) = (n.x.unwrap_or(0.0), n.y.unwrap_or(0.0));
        let f = g.node(from);
        let yaw = match (f.x, f.y) {
            (Some(fx), Some(fy)) if from != goal => (y - fy).atan2(x - fx),
            _ => 0.0,
        };
        Command::Goal { node: n.id, x, y, yaw }
    }

    /// Where the robot is for planning: at its last node, or part-way along
    /// the edge it is driving (from the pose, else from elapsed time).
    fn position(&self, now: f64) -> Position {
        let Mode::Driving { from, goal, since, .. } = self.mode else {
            return Position::Node(self.at_node);
        };
        let g = &self.planning_graph;
        let Some(len) = g.edge(from, goal) else { return Position::Node(from) };
        let along =
            match (self.pose, g.node(from).x, g.node(from).y, g.node(goal).x, g.node(goal).y) {
                (Some((px, py)), Some(ax), Some(ay), Some(bx), Some(by)) => {
                    let (dx, dy) = (bx - ax, by - ay);
                    let d2 = dx * dx + dy * dy;
                    if d2 > 0.0 {
                        ((px - ax) * dx + (py - ay) * dy) / d2
                    } else {
                        0.0
                    }
                }
                _ => (now - since) * self.config.speed / len.max(1e-9),
            };
        Position::Edge { a: from, b: goal, from_a: along.clamp(0.0, 1.0) * len }.normalised(g)
    }

    /// Ask the planner what to do and turn the answer into commands.
    fn replan(&mut self, now: f64, out: &mut Vec<Command>) {
        self.last_replan = now;
        self.replans += 1;
        let mut scenario = self.buffer.scenario(self.at_node, self.travel.speed());
        scenario.graph = self.planning_graph.clone();
        scenario.trip_overhead = self.travel.trip_overhead();
        let deferred: Vec<i64> = self.deferred.iter().map(|d| d.0).collect();
        let n = scenario.len();
        let launched = |i: usize| scenario.instructions[i].start_time <= now;
        self.next_launch = scenario
            .instructions
            .iter()
            .map(|x| x.start_time)
            .filter(|&t| t > now)
            .min_by(f64::total_cmp);
        let pending: Vec<usize> = (0..n)
            .filter(|&i| launched(i) && !deferred.contains(&scenario.instructions[i].id))
            .collect();
        let any_eligible = pending.iter().any(|&i| scenario.pred[i].is_none());
        if !any_eligible {
            if matches!(self.mode, Mode::Driving { .. }) {
                out.push(Command::CancelGoal);
                if let Mode::Driving { since, .. } = self.mode {
                    self.navigation_time += now - since;
                }
            }
            self.mode = Mode::Idle;
            self.passing_from = None;
            self.plan.clear();
            return;
        }
        let position = self.position(now);
        let (done, released) = (vec![false; n], vec![true; n]);
        let state = State {
            scenario: &scenario,
            time: now,
            position,
            done: &done,
            released: &released,
            pending: &pending,
        };
        let started = Instant::now();
        let decision = self.planner.decide(&state);
        self.decision_time += started.elapsed().as_secs_f64();
        self.plan = self.planner.plan();
        let (target, dest) = match decision {
            Ok(Decision::Go(i)) => (scenario.instructions[i].id, scenario.dest[i]),
            // Node-by-node driving: head for the node the step leads towards.
            Ok(Decision::Step { to, .. }) => {
                (self.plan.first().copied().unwrap_or(-1), step_heading(position, to))
            }
            Ok(Decision::Livelock) => {
                let msg = format!(
                    "planner {} is livelocked near node {}; waiting for new instructions",
                    self.planner.name(),
                    self.graph().node(self.at_node).id
                );
                self.last_error = msg.clone();
                out.push(Command::Warn(msg));
                if matches!(self.mode, Mode::Driving { .. }) {
                    out.push(Command::CancelGoal);
                }
                self.mode = Mode::Idle;
                return;
            }
            Err(e) => {
                let msg = format!("planner {} failed: {e}", self.planner.name());
                self.last_error = msg.clone();
                out.push(Command::Warn(msg));
                return;
            }
        };
        match position {
            Position::Node(at) if at == dest && self.passing_from.is_some() => {
                // Driving through the destination: stop there first, then execute.
                let from = self.passing_from.take().unwrap_or(at);
                let _ = self.buffer.activate(target);
                let leg = Leg { entered: Some(now), ..Leg::new(now, 1.0, false, dest) };
                self.mode = Mode::Driving { target, from, goal: at, attempts: 0, since: now, leg };
                out.push(self.goal_command(from, at));
            }
            Position::Node(at) if at == dest => {
                // Here already: execute (the thesis planner names no target).
                if let Some(i) = (0..n).find(|&i| {
                    scenario.dest[i] == at
                        && pending.contains(&i)
                        && scenario.pred[i].is_none()
                        && (target < 0 || scenario.instructions[i].id == target)
                }) {
                    let x = scenario.instructions[i].clone();
                    if matches!(self.mode, Mode::Driving { .. }) {
                        out.push(Command::CancelGoal);
                    }
                    // Not journalled: an active task reloads as pending anyway.
                    let _ = self.buffer.activate(x.id);
                    self.mode = Mode::Executing { id: x.id, until: now + x.duration, since: now };
                    out.push(Command::Perform(x));
                }
            }
            Position::Node(at) => {
                let hop = self.planning_graph.next_hop(at, dest);
                let _ = self.buffer.activate(target);
                if let Mode::Driving { goal, since, leg, from, .. } = self.mode {
                    if goal == hop {
                        // Still on the way to the same goal (the pose is at its start).
                        let leg = Leg { dest, ..leg };
                        self.mode = Mode::Driving { target, from, goal, attempts: 0, since, leg };
                        return;
                    }
                    self.navigation_time += now - since;
                }
                let passed = self.passing_from.take().is_some();
                // Handed over at the arrival radius before `at`: the leg began that far back.
                let start = match (passed, self.graph().edge(at, hop)) {
                    (true, Some(l)) if l > 0.0 => -(self.arrival_radius() / l).min(1.0),
                    _ => 0.0,
                };
                let leg = Leg::new(now, start, !passed, dest);
                self.mode =
                    Mode::Driving { target, from: at, goal: hop, attempts: 0, since: now, leg };
                out.push(self.goal_command(at, hop));
            }
            Position::Edge { a, b, from_a } => {
                let g = &self.planning_graph;
                let len = g.edge(a, b).expect("edge");
                let via_b = len - from_a + g.distance(b, dest);
                let via_a = from_a + g.distance(a, dest);
                let (head, back) = if via_b <= via_a { (b, a) } else { (a, b) };
                let _ = self.buffer.activate(target);
                let (since, old) = match self.mode {
                    Mode::Driving { since, from, goal, leg, .. } => {
                        (since, Some((from, goal, leg)))
                    }
                    _ => (now, None),
                };
                let along_head = if head == b { from_a / len } else { 1.0 - from_a / len };
                let leg = match old {
                    // Same edge, same way: the leg goes on, to the new destination.
                    Some((_, goal, leg)) if goal == head => Leg { dest, ..leg },
                    // Turned back: the part driven is a partial leg; a new one starts here.
                    Some((from, goal, leg)) => {
                        let physical = self.graph().edge(from, goal).unwrap_or(0.0);
                        if self.config.learn_travel && !leg.failed {
                            let driven = (1.0 - along_head) - leg.start;
                            let (ia, ib) = (self.graph().node(from).id, self.graph().node(goal).id);
                            let seconds = now - leg.since;
                            if self.travel.observe_leg(
                                ia,
                                ib,
                                physical,
                                driven,
                                seconds,
                                leg.from_rest,
                            ) {
                                self.travel_changed = true;
                            }
                        }
                        Leg::new(now, along_head, true, dest)
                    }
                    None => Leg::new(now, along_head, true, dest),
                };
                let same = matches!(old, Some((_, goal, _)) if goal == head);
                self.mode =
                    Mode::Driving { target, from: back, goal: head, attempts: 0, since, leg };
                if !same {
                    out.push(self.goal_command(back, head));
                }
            }
        }
    }

    pub fn status(&self) -> Status {
        let ids = |s: TaskState| {
            self.buffer
                .tasks()
                .iter()
                .filter(|t| t.state == s)
                .map(|t| t.instruction.id)
                .collect::<Vec<_>>()
        };
        let busy = self.processing_time + self.navigation_time + self.decision_time;
        let (goal_node, target) = match self.mode {
            Mode::Idle => (None, None),
            Mode::Driving { target, goal, .. } => (Some(self.graph().node(goal).id), Some(target)),
            Mode::Executing { id, .. } => (None, Some(id)),
        };
        Status {
            pending: ids(TaskState::Pending),
            active: ids(TaskState::Active),
            done: ids(TaskState::Done),
            accumulated_reward: self.buffer.accumulated_reward(),
            navigation_time: self.navigation_time,
            processing_time: self.processing_time,
            decision_time: self.decision_time,
            time_ratio: if busy > 0.0 { self.processing_time / busy } else { 0.0 },
            last_error: self.last_error.clone(),
            plan: self.plan.clone(),
            goal_node,
            target,
            travel: self.travel.estimates(self.graph()),
            trip_overhead: self.travel.trip_overhead(),
        }
    }
}

/// The node a one-step move from `from` to `to` is heading for.
fn step_heading(from: Position, to: Position) -> usize {
    match (from, to) {
        (_, Position::Node(b)) => b,
        (Position::Node(n), Position::Edge { a, b, .. }) => {
            if n == a {
                b
            } else {
                a
            }
        }
        (Position::Edge { from_a: f, .. }, Position::Edge { a, b, from_a }) => {
            if from_a > f {
                b
            } else {
                a
            }
        }
    }
}
