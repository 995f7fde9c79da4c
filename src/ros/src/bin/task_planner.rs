//! task_planner: the design card's centre. Keeps the task buffer, plans
//! with the planning core (`best` by default), drives the robot one graph
//! node at a time through move_base, performs each instruction on arrival,
//! and reports everything. A thin adapter around
//! `considerate_planning::executive::Executive`.
//!
//!     rosrun considerate task_planner _graph:=GRAPH.yaml [_planner:=best] ...
//!
//! Topics in:  /instructions (considerate_msgs/Instruction), /amcl_pose
//! Topics out: /considerate/status (PlannerStatus, latched), /considerate/say,
//!             /considerate/tablet (std_msgs/String), /considerate/completed,
//!             /considerate/accepted, /considerate/rejected (Instruction
//!             with its state, and the reason when rejected),
//!             /considerate/markers (MarkerArray)
//! Services:   /considerate/add_instruction, /considerate/cancel_instruction,
//!             /considerate/list_instructions
//! Action:     move_base (client, raw topics)
//! See docs/ros.md for the parameters.

use considerate_planning::executive::{Command, Executive, ExecutiveConfig};
use considerate_planning::Graph;
use considerate_ros::instruction_msg::{from_msg, performance, task_to_msg};
use considerate_ros::move_base_client::{GoalEvent, MoveBaseClient};
use considerate_ros::node::{fail, now_s};
use considerate_ros::params::{param, param_f64};
use considerate_ros::planner_markers::{build, View};
use considerate_ros::publish::SendLogged;
use rosrust_msg::considerate_msgs::{
    AddInstruction, AddInstructionRes, CancelInstruction, CancelInstructionRes,
    Instruction as InstructionMsg, ListInstructions, ListInstructionsRes, PlannerStatus,
};
use rosrust_msg::geometry_msgs::PoseWithCovarianceStamped;
use rosrust_msg::std_msgs::{Header, String as StringMsg};
use rosrust_msg::visualization_msgs::MarkerArray;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

struct Outputs {
    status: rosrust::Publisher<PlannerStatus>,
    say: rosrust::Publisher<StringMsg>,
    tablet: rosrust::Publisher<StringMsg>,
    completed: rosrust::Publisher<InstructionMsg>,
    rejected: rosrust::Publisher<InstructionMsg>,
    accepted: rosrust::Publisher<InstructionMsg>,
    markers: rosrust::Publisher<MarkerArray>,
}

struct Node {
    exec: Executive,
    /// A goal waiting for the move_base server to come up.
    queued_goal: Option<(f64, f64, f64)>,
    robot: Option<(f64, f64)>,
    located: bool,
    changed: bool,
    /// When the newest instruction arrived (topic callback), until the plan
    /// that takes it into account is made and its goal sent (or the current
    /// goal kept): the decision latency of the status.
    received_at: Option<Instant>,
    decision_latency: f64,
}

fn journal(path: &std::path::Path) -> PathBuf {
    PathBuf::from(format!("{}.journal", path.display()))
}

/// Load the saved buffer, or, if it is unreadable, keep the file aside for a
/// person to look at and start empty. Nothing is deleted.
fn open_executive(graph: Graph, start: i64, config: ExecutiveConfig, path: PathBuf) -> Executive {
    match Executive::new(graph.clone(), start, config.clone(), Some(&path)) {
        Ok(e) => e,
        Err(e) if path.exists() || journal(&path).exists() => {
            let stamp = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_secs());
            for p in [path.clone(), journal(&path)] {
                let aside = PathBuf::from(format!("{}.corrupt-{stamp}", p.display()));
                if p.exists() {
                    rosrust::ros_err!(
                        "task_planner: {e}; keeping {} as {} and starting with an empty buffer",
                        p.display(),
                        aside.display()
                    );
                    if let Err(err) = std::fs::rename(&p, &aside) {
                        fail(format!(
                            "{}: cannot move the unreadable task buffer aside: {err}",
                            p.display()
                        ));
                    }
                }
            }
            Executive::new(graph, start, config, Some(&path))
                .unwrap_or_else(|e| fail(e.to_string()))
        }
        Err(e) => fail(e.to_string()),
    }
}

fn apply(node: &mut Node, cmds: Vec<Command>, client: &MoveBaseClient, out: &Outputs, frame: &str) {
    for c in cmds {
        node.changed = true;
        match c {
            Command::Goal { node: id, x, y, yaw } => {
                rosrust::ros_info!("task_planner: driving to node {id} ({x:.2}, {y:.2})");
                if client.server_ready() {
                    client.send(frame, x, y, yaw);
                    node.queued_goal = None;
                } else {
                    node.queued_goal = Some((x, y, yaw));
                }
            }
            Command::CancelGoal => {
                client.cancel();
                node.queued_goal = None;
            }
            Command::Perform(x) => {
                let (say, tablet) = performance(&x);
                rosrust::ros_info!(
                    "task_planner: performing {} ({}) for {}: \"{say}\"",
                    x.id,
                    x.function,
                    x.target
                );
                out.say.send_logged(StringMsg { data: say });
                out.tablet.send_logged(StringMsg { data: tablet });
            }
            Command::Completed { id, reward, at } => {
                rosrust::ros_info!(
                    "task_planner: instruction {id} done at {at:.2} s, reward {reward:.4}"
                );
                if let Some(t) = node.exec.buffer().get(id) {
                    out.completed.send_logged(task_to_msg(t));
                }
            }
            Command::Warn(w) => {
                rosrust::ros_warn!("task_planner: {w}");
            }
        }
    }
}

fn status_msg(node: &Node, frame: &str) -> PlannerStatus {
    let s = node.exec.status();
    let ids = |v: &[i64]| v.iter().map(|&x| x as i32).collect::<Vec<i32>>();
    PlannerStatus {
        header: Header { seq: 0, stamp: rosrust::now(), frame_id: frame.to_string() },
        pending: ids(&s.pending),
        active: ids(&s.active),
        done: ids(&s.done),
        accumulated_reward: s.accumulated_reward,
        navigation_time: s.navigation_time,
        processing_time: s.processing_time,
        decision_time: s.decision_time,
        decision_latency: node.decision_latency,
        time_ratio: s.time_ratio,
        last_error: s.last_error,
        planner: node.exec.planner_name().to_string(),
        plan: ids(&s.plan),
        target: s.target.map_or(-1, |t| t as i32),
        goal_node: s.goal_node.map_or(-1, |g| g as i32),
    }
}

fn main() {
    rosrust::init("task_planner");
    considerate_ros::keep_sockets_low_latency();
    let graph_path: String = param("~graph", String::new());
    if graph_path.is_empty() {
        fail("~graph: required: the graph YAML (e.g. maps/household_graph.yaml)");
    }
    let text = std::fs::read_to_string(&graph_path)
        .unwrap_or_else(|e| fail(format!("{graph_path}: cannot read the graph: {e}")));
    let graph = Graph::from_yaml_str(&text).unwrap_or_else(|e| fail(format!("{graph_path}: {e}")));
    let config = ExecutiveConfig {
        planner: param("~planner", "best".to_string()),
        seed: param::<i64>("~seed", 0) as u64,
        speed: param_f64("~speed", 0.3),
        max_retries: param::<i64>("~max_retries", 2).max(0) as u32,
        block_seconds: param_f64("~block_seconds", 60.0),
        replan_interval: param_f64("~replan_interval", 0.25),
    };
    let start_param: i64 = param("~start_node", -1);
    let start = if start_param >= 0 { start_param } else { graph.node(0).id };
    let ros_home = std::env::var("ROS_HOME").unwrap_or_else(|_| {
        format!("{}/.ros", std::env::var("HOME").unwrap_or_else(|_| ".".into()))
    });
    let buffer_file =
        PathBuf::from(param("~buffer_file", format!("{ros_home}/considerate/task_buffer.json")));
    let frame: String = param("~frame_id", "map".to_string());
    let rate_hz: f64 = param_f64("~rate", 20.0);
    let marker_period = 1.0 / param_f64("~marker_rate", 2.0).max(0.1);
    let ns: String = param("~move_base_ns", "move_base".to_string());

    let exec = open_executive(graph.clone(), start, config.clone(), buffer_file.clone());
    let reloaded = exec.buffer().open().count();
    if reloaded > 0 {
        rosrust::ros_info!(
            "task_planner: continuing {reloaded} open instruction(s) from {}",
            buffer_file.display()
        );
    }
    let node = Arc::new(Mutex::new(Node {
        exec,
        queued_goal: None,
        robot: None,
        located: start_param >= 0,
        changed: true,
        received_at: None,
        decision_latency: 0.0,
    }));

    let mut status_pub =
        rosrust::publish::<PlannerStatus>("/considerate/status", 2).expect("advertise status");
    status_pub.set_latching(true);
    let out = Arc::new(Outputs {
        status: status_pub,
        say: rosrust::publish("/considerate/say", 10).expect("advertise say"),
        tablet: rosrust::publish("/considerate/tablet", 10).expect("advertise tablet"),
        completed: rosrust::publish("/considerate/completed", 100).expect("advertise completed"),
        rejected: rosrust::publish("/considerate/rejected", 100).expect("advertise rejected"),
        accepted: rosrust::publish("/considerate/accepted", 100).expect("advertise accepted"),
        markers: rosrust::publish("/considerate/markers", 2).expect("advertise markers"),
    });
    let client = Arc::new(MoveBaseClient::new(&ns).expect("move_base client"));

    // One path for topic and service: returns Ok(id) or the reason.
    let add = {
        let (node, out) = (node.clone(), out.clone());
        move |m: &InstructionMsg| -> Result<i32, String> {
            let now = now_s();
            let result = from_msg(m, now).and_then(|x| {
                let mut n = node.lock().expect("node state");
                n.changed = true;
                n.exec.add(x).map(|_| m.id).map_err(|e| e.to_string())
            });
            let mut echo = m.clone();
            match &result {
                Ok(_) => {
                    echo.state = InstructionMsg::PENDING;
                    out.accepted.send_logged(echo);
                }
                Err(reason) => {
                    rosrust::ros_warn!("task_planner: rejected instruction {}: {reason}", m.id);
                    echo.state = InstructionMsg::REJECTED;
                    echo.reason = reason.clone();
                    out.rejected.send_logged(echo);
                }
            }
            result
        }
    };
    let add = Arc::new(add);
    // The topic callback only queues: a burst of thousands of instructions
    // must never be dropped by a full subscriber queue while the main loop
    // is busy planning. The main loop drains the queue in order.
    let (queue_tx, queue_rx) = std::sync::mpsc::channel::<(InstructionMsg, Instant)>();
    let _sub = rosrust::subscribe("/instructions", 1000, move |m: InstructionMsg| {
        // fails only once the main loop is gone, at shutdown
        let _ = queue_tx.send((m, Instant::now()));
    })
    .expect("subscribe /instructions");
    let add_srv = add.clone();
    let _add_srv =
        rosrust::service::<AddInstruction, _>("/considerate/add_instruction", move |req| {
            Ok(match add_srv(&req.instruction) {
                Ok(id) => AddInstructionRes { accepted: true, reason: String::new(), id },
                Err(reason) => {
                    AddInstructionRes { accepted: false, reason, id: req.instruction.id }
                }
            })
        })
        .expect("advertise add_instruction");
    let n2 = node.clone();
    let _cancel_srv =
        rosrust::service::<CancelInstruction, _>("/considerate/cancel_instruction", move |req| {
            let mut n = n2.lock().expect("node state");
            n.changed = true;
            let reason = if req.reason.is_empty() {
                "cancelled on request".to_string()
            } else {
                req.reason.clone()
            };
            Ok(match n.exec.cancel(req.id as i64, &reason, now_s()) {
                Ok(_) => CancelInstructionRes { cancelled: true, reason: String::new() },
                Err(e) => CancelInstructionRes { cancelled: false, reason: e.to_string() },
            })
        })
        .expect("advertise cancel_instruction");
    let n3 = node.clone();
    let _list_srv =
        rosrust::service::<ListInstructions, _>("/considerate/list_instructions", move |req| {
            let n = n3.lock().expect("node state");
            let instructions = n
                .exec
                .buffer()
                .tasks()
                .iter()
                .filter(|t| req.include_finished || t.is_open())
                .map(task_to_msg)
                .collect();
            Ok(ListInstructionsRes { instructions })
        })
        .expect("advertise list_instructions");
    let n4 = node.clone();
    let _pose = rosrust::subscribe("/amcl_pose", 10, move |m: PoseWithCovarianceStamped| {
        let (x, y) = (m.pose.pose.position.x, m.pose.pose.position.y);
        let mut n = n4.lock().expect("node state");
        n.exec.set_pose(x, y);
        n.robot = Some((x, y));
        if !n.located {
            if let Some(i) = n.exec.nearest_node(x, y) {
                n.exec.set_node(i);
                n.located = true;
            }
        }
    })
    .expect("subscribe /amcl_pose");

    rosrust::ros_info!(
        "task_planner: planner {}, graph {graph_path} ({} nodes), buffer {}, move_base at '{ns}'",
        config.planner,
        graph.len(),
        buffer_file.display()
    );
    let period = Duration::from_secs_f64(1.0 / rate_hz.max(1.0));
    let mut last_markers = Instant::now() - Duration::from_secs(10);
    let mut last_status = Instant::now() - Duration::from_secs(10);
    while rosrust::is_ok() {
        // Take instructions as they come until the next tick is due.
        let tick_at = Instant::now() + period;
        while let Some(wait) = tick_at.checked_duration_since(Instant::now()) {
            match queue_rx.recv_timeout(wait) {
                Ok((m, at)) => {
                    if add(&m).is_ok() {
                        node.lock().expect("node state").received_at = Some(at);
                    }
                    if node.lock().expect("node state").exec.replan_due(now_s()) {
                        break;
                    }
                }
                Err(_) => break,
            }
        }
        let now = now_s();
        if now > 0.0 {
            let mut n = node.lock().expect("node state");
            if let Some((x, y, yaw)) = n.queued_goal {
                if client.server_ready() {
                    client.send(&frame, x, y, yaw);
                    n.queued_goal = None;
                } else {
                    rosrust::ros_warn!(
                        "task_planner: waiting for the move_base action server at '{ns}'"
                    );
                }
            }
            while let Some(ev) = client.poll() {
                let cmds = match ev {
                    GoalEvent::Succeeded => n.exec.goal_reached(now),
                    GoalEvent::Failed(reason) => n.exec.goal_failed(&reason, now),
                    GoalEvent::Cancelled => Vec::new(),
                };
                apply(&mut n, cmds, &client, &out, &frame);
            }
            let replans = n.exec.replans();
            let cmds = n.exec.tick(now);
            apply(&mut n, cmds, &client, &out, &frame);
            if n.exec.replans() > replans {
                if let Some(t) = n.received_at.take() {
                    n.decision_latency = t.elapsed().as_secs_f64();
                    n.changed = true;
                }
            }
            if n.changed || last_status.elapsed() > Duration::from_secs(1) {
                out.status.send_logged(status_msg(&n, &frame));
                n.changed = false;
                last_status = Instant::now();
            }
            if last_markers.elapsed().as_secs_f64() >= marker_period {
                let status = n.exec.status();
                let robot = n
                    .robot
                    .or_else(|| client.feedback().map(|p| (p.pose.position.x, p.pose.position.y)));
                let view = View {
                    graph: n.exec.graph(),
                    tasks: n.exec.buffer().tasks(),
                    status: &status,
                    now,
                    speed: config.speed,
                    frame_id: &frame,
                    robot,
                };
                out.markers.send_logged(build(&view));
                last_markers = Instant::now();
            }
        }
    }
}
