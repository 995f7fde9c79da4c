//! What the task planner node keeps around the `Executive`, without ROS: the goal that waits
//! for move_base's server, locating the robot at a graph node from its first pose, the
//! decision latency (instruction received -> the plan that includes it), and when the status
//! and the markers are due. The node turns topics into these calls and the returned commands
//! into messages; wall-clock instants are passed in, so everything here is testable.

use crate::executive::{Command, Executive, ExecutiveConfig};
use crate::store::journal_of;
use crate::{Graph, Instruction, PlanError, Result};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The status is re-published at least this often, changed or not.
const STATUS_PERIOD: Duration = Duration::from_secs(1);

/// A navigation goal in the map frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Goal {
    pub node: i64,
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
}

/// What to do with the goal held back while move_base was not up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HeldGoal {
    None,
    Send(Goal),
    /// still no server: say so
    Waiting,
}

/// A task-buffer file that could not be read and was moved aside.
#[derive(Debug, Clone, PartialEq)]
pub struct SetAside {
    pub from: PathBuf,
    pub to: PathBuf,
}

/// Open the durable executive at `path`. If its files cannot be read, move them aside
/// (`<file>.corrupt-<stamp>`, for a person to look at) and start with an empty buffer:
/// nothing is deleted, and a robot with a broken file still serves new requests.
/// Returns the executive, what was moved aside, and the reason it was.
pub fn open_or_set_aside(
    graph: Graph,
    start: i64,
    config: ExecutiveConfig,
    path: &Path,
    stamp: u64,
) -> Result<(Executive, Vec<SetAside>, Option<PlanError>)> {
    let reason = match Executive::new(graph.clone(), start, config.clone(), Some(path)) {
        Ok(e) => return Ok((e, Vec::new(), None)),
        Err(e) if path.exists() || journal_of(path).exists() => e,
        Err(e) => return Err(e),
    };
    let mut moved = Vec::new();
    for from in [path.to_path_buf(), journal_of(path)] {
        if from.exists() {
            let to = PathBuf::from(format!("{}.corrupt-{stamp}", from.display()));
            std::fs::rename(&from, &to).map_err(|e| {
                PlanError::invalid(
                    from.display().to_string(),
                    format!("cannot move the unreadable task buffer aside: {e}"),
                )
            })?;
            moved.push(SetAside { from, to });
        }
    }
    let exec = Executive::new(graph, start, config, Some(path))?;
    Ok((exec, moved, Some(reason)))
}

/// The node's state around the executive.
pub struct PlannerNode {
    exec: Executive,
    held_goal: Option<Goal>,
    robot: Option<(f64, f64)>,
    /// false until the robot's node is known (a start node given, or a first pose)
    located: bool,
    changed: bool,
    received_at: Option<Instant>,
    decision_latency: f64,
    last_status: Option<Instant>,
    last_markers: Option<Instant>,
    marker_period: Duration,
}

impl PlannerNode {
    /// `located`: the start node was given (otherwise the first pose decides it).
    pub fn new(exec: Executive, located: bool, marker_period: Duration) -> PlannerNode {
        PlannerNode {
            exec,
            held_goal: None,
            robot: None,
            located,
            changed: true,
            received_at: None,
            decision_latency: 0.0,
            last_status: None,
            last_markers: None,
            marker_period,
        }
    }

    pub fn executive(&self) -> &Executive {
        &self.exec
    }
    /// The learned travel model when it changed since the last call (to be saved).
    pub fn travel_to_save(&mut self) -> Option<&crate::travel::TravelModel> {
        self.exec.take_travel_changed().then(|| self.exec.travel_model())
    }
    /// The robot's last pose from localization.
    pub fn robot(&self) -> Option<(f64, f64)> {
        self.robot
    }
    /// Seconds from the newest instruction's arrival to the plan that took it in.
    pub fn decision_latency(&self) -> f64 {
        self.decision_latency
    }

    /// A new instruction, `received_at` when it came on the topic (for the decision
    /// latency; None from the service). Rejected: the buffer's reason.
    pub fn add(
        &mut self,
        x: Instruction,
        received_at: Option<Instant>,
        server_ready: bool,
    ) -> Result<Vec<Command>> {
        self.changed = true;
        let cmds = self.exec.add(x)?;
        if received_at.is_some() {
            self.received_at = received_at;
        }
        Ok(self.route(cmds, server_ready))
    }

    /// Cancel an open instruction; an empty reason reads "cancelled on request".
    pub fn cancel(
        &mut self,
        id: i64,
        reason: &str,
        now: f64,
        server_ready: bool,
    ) -> Result<Vec<Command>> {
        self.changed = true;
        let reason = if reason.is_empty() { "cancelled on request" } else { reason };
        let cmds = self.exec.cancel(id, reason, now)?;
        Ok(self.route(cmds, server_ready))
    }

    /// A pose from localization; the first one places a robot whose start node was not given.
    pub fn set_pose(&mut self, x: f64, y: f64) {
        self.exec.set_pose(x, y);
        self.robot = Some((x, y));
        if !self.located {
            if let Some(i) = self.exec.nearest_node(x, y) {
                self.exec.set_node(i);
                self.located = true;
            }
        }
    }

    pub fn replan_due(&self, now: f64) -> bool {
        self.exec.replan_due(now)
    }

    /// The held goal, once the server is up.
    pub fn held_goal(&mut self, server_ready: bool) -> HeldGoal {
        match self.held_goal {
            None => HeldGoal::None,
            Some(g) if server_ready => {
                self.held_goal = None;
                HeldGoal::Send(g)
            }
            Some(_) => HeldGoal::Waiting,
        }
    }

    pub fn goal_reached(&mut self, now: f64, server_ready: bool) -> Vec<Command> {
        let cmds = self.exec.goal_reached(now);
        self.route(cmds, server_ready)
    }

    pub fn goal_failed(&mut self, reason: &str, now: f64, server_ready: bool) -> Vec<Command> {
        let cmds = self.exec.goal_failed(reason, now);
        self.route(cmds, server_ready)
    }

    /// One tick of the executive at ROS time `now`; `wall` is the wall-clock instant
    /// (the decision latency is wall time: it is what a person waits).
    pub fn tick(&mut self, now: f64, wall: Instant, server_ready: bool) -> Vec<Command> {
        let replans = self.exec.replans();
        let cmds = self.exec.tick(now);
        let cmds = self.route(cmds, server_ready);
        if self.exec.replans() > replans {
            if let Some(t) = self.received_at.take() {
                self.decision_latency = wall.saturating_duration_since(t).as_secs_f64();
                self.changed = true;
            }
        }
        cmds
    }

    /// Whether to publish the status now: it changed, or a period has passed.
    pub fn status_due(&mut self, wall: Instant) -> bool {
        let due =
            self.changed || self.last_status.is_none_or(|t| wall.duration_since(t) > STATUS_PERIOD);
        if due {
            self.changed = false;
            self.last_status = Some(wall);
        }
        due
    }

    /// Whether to publish the markers now (at their rate).
    pub fn markers_due(&mut self, wall: Instant) -> bool {
        let due = self.last_markers.is_none_or(|t| wall.duration_since(t) >= self.marker_period);
        if due {
            self.last_markers = Some(wall);
        }
        due
    }

    /// Every command marks the status changed; a goal is held back while move_base is not
    /// up (the newest replaces an older one), and a cancel drops the held goal. The goals
    /// and cancels returned are for the node to send now.
    fn route(&mut self, cmds: Vec<Command>, server_ready: bool) -> Vec<Command> {
        let mut out = Vec::with_capacity(cmds.len());
        for c in cmds {
            self.changed = true;
            match c {
                Command::Goal { node, x, y, yaw } if !server_ready => {
                    self.held_goal = Some(Goal { node, x, y, yaw });
                    continue;
                }
                Command::Goal { .. } | Command::CancelGoal => self.held_goal = None,
                _ => {}
            }
            out.push(c);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instruction::InstructionType;

    fn household() -> Graph {
        Graph::from_yaml_str(include_str!("../../../maps/household_graph.yaml")).unwrap()
    }

    fn exec() -> Executive {
        let g = household();
        let start = g.node(0).id;
        Executive::new(g, start, ExecutiveConfig::default(), None).unwrap()
    }

    fn request(id: i64, node: i64) -> Instruction {
        Instruction {
            id,
            previous_id: None,
            gamma: 1.0,
            beta: 0.9,
            kind: InstructionType::Human,
            start_time: 0.0,
            duration: 5.0,
            source: "alex".into(),
            target: "alex".into(),
            status: "".into(),
            function: "chat".into(),
            destination: node,
        }
    }

    fn far_node(e: &Executive) -> i64 {
        e.graph().node(e.graph().len() - 1).id
    }

    #[test]
    fn a_goal_waits_for_the_server_and_is_sent_once_it_is_up() {
        let mut n = PlannerNode::new(exec(), true, Duration::from_millis(500));
        let dest = far_node(n.executive());
        let t0 = Instant::now();
        n.add(request(1, dest), Some(t0), false).unwrap();
        let cmds = n.tick(1.0, t0, false);
        assert!(!cmds.iter().any(|c| matches!(c, Command::Goal { .. })), "{cmds:?}");
        assert_eq!(n.held_goal(false), HeldGoal::Waiting);
        let HeldGoal::Send(g) = n.held_goal(true) else { panic!("no goal to send") };
        assert_eq!(g.node, n.executive().status().goal_node.unwrap());
        assert_eq!(n.held_goal(true), HeldGoal::None, "sent once");
    }

    #[test]
    fn a_cancel_drops_the_held_goal() {
        let mut n = PlannerNode::new(exec(), true, Duration::from_millis(500));
        let dest = far_node(n.executive());
        n.add(request(1, dest), None, false).unwrap();
        n.tick(1.0, Instant::now(), false);
        n.cancel(1, "", 2.0, false).unwrap();
        n.tick(2.5, Instant::now(), false);
        assert_eq!(n.held_goal(true), HeldGoal::None);
        let t = n.executive().buffer().get(1).unwrap();
        assert_eq!(t.reason, "cancelled on request");
    }

    #[test]
    fn the_decision_latency_runs_from_arrival_to_the_plan() {
        let mut n = PlannerNode::new(exec(), true, Duration::from_millis(500));
        let dest = far_node(n.executive());
        let t0 = Instant::now();
        n.add(request(1, dest), Some(t0), true).unwrap();
        let cmds = n.tick(1.0, t0 + Duration::from_millis(40), true);
        assert!(cmds.iter().any(|c| matches!(c, Command::Goal { .. })), "{cmds:?}");
        assert!((n.decision_latency() - 0.040).abs() < 1e-9, "{}", n.decision_latency());
    }

    #[test]
    fn status_when_changed_or_each_second_markers_at_their_rate() {
        let mut n = PlannerNode::new(exec(), true, Duration::from_millis(500));
        let t0 = Instant::now();
        assert!(n.status_due(t0), "first status");
        assert!(!n.status_due(t0 + Duration::from_millis(100)));
        assert!(n.status_due(t0 + Duration::from_millis(1100)), "a second later");
        n.set_pose(0.0, 0.0);
        n.add(request(1, far_node(n.executive())), None, true).unwrap();
        assert!(n.status_due(t0 + Duration::from_millis(1200)), "changed");
        assert!(n.markers_due(t0));
        assert!(!n.markers_due(t0 + Duration::from_millis(499)));
        assert!(n.markers_due(t0 + Duration::from_millis(500)));
    }

    #[test]
    fn the_first_pose_places_an_unlocated_robot_at_the_nearest_node() {
        // Believing itself at node 0, a robot would perform a request there at once;
        // placed at the far node by its pose, it drives to node 0 first.
        let mut n = PlannerNode::new(exec(), false, Duration::from_millis(500));
        let g = n.executive().graph().clone();
        let far = g.len() - 1;
        let (x, y) = (g.node(far).x.unwrap(), g.node(far).y.unwrap());
        n.set_pose(x + 0.01, y);
        assert_eq!(n.robot(), Some((x + 0.01, y)));
        n.add(request(1, g.node(0).id), None, true).unwrap();
        let cmds = n.tick(1.0, Instant::now(), true);
        assert!(cmds.iter().any(|c| matches!(c, Command::Goal { .. })), "{cmds:?}");
        assert!(!cmds.iter().any(|c| matches!(c, Command::Perform(_))), "{cmds:?}");
    }

    #[test]
    fn an_unreadable_buffer_is_set_aside_and_the_node_starts_empty() {
        let dir = std::env::temp_dir().join(format!("planner-node-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("task_buffer.json");
        std::fs::write(&path, "{ not json").unwrap();
        let g = household();
        let start = g.node(0).id;
        let (e, moved, reason) =
            open_or_set_aside(g, start, ExecutiveConfig::default(), &path, 42).unwrap();
        assert_eq!(e.buffer().tasks().len(), 0);
        assert_eq!(moved.len(), 1);
        assert_eq!(moved[0].to, dir.join("task_buffer.json.corrupt-42"));
        assert!(moved[0].to.exists());
        assert!(reason.unwrap().to_string().contains("task_buffer.json"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
