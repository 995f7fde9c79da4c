//! The task planner node's ROS side: its parameters, its publishers, the services, and the
//! executive's commands turned into messages. The decisions are in
//! `considerate_planning::planner_node::PlannerNode`.

use crate::error::{Error, Result};
use crate::instruction_msg::{from_msg, performance, task_to_msg};
use crate::move_base_client::{GoalEvent, MoveBaseClient};
use crate::node::{advertise, advertise_latched, lock, now_s, ros_home};
use crate::params::{param, param_f64};
use crate::planner_markers::{build, View};
use crate::publish::SendLogged;
use considerate_planning::executive::{Command, Executive, ExecutiveConfig};
use considerate_planning::planner_node::{open_or_set_aside, HeldGoal, PlannerNode};
use considerate_planning::travel_file::{self, Origin};
use considerate_planning::Graph;
use rosrust_msg::considerate_msgs::{
    AddInstruction, AddInstructionRes, CancelInstruction, CancelInstructionRes,
    Instruction as InstructionMsg, ListInstructions, ListInstructionsRes, PlannerStatus,
};
use rosrust_msg::std_msgs::{Header, String as StringMsg};
use rosrust_msg::visualization_msgs::MarkerArray;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The node's parameters (docs/ros.md).
pub struct Params {
    pub graph_path: String,
    pub config: ExecutiveConfig,
    /// `~start_node`, when given (>= 0)
    pub start_node: Option<i64>,
    pub buffer_file: PathBuf,
    /// `~travel_file`: the learned travel times, beside the task buffer.
    pub travel_file: PathBuf,
    /// `~travel_seed`: where to start when nothing was learned yet (a home's file).
    pub travel_seed: Option<PathBuf>,
    pub frame: String,
    pub rate_hz: f64,
    pub marker_period: Duration,
    pub move_base_ns: String,
}

impl Params {
    pub fn read() -> Result<Params> {
        let graph_path: String = param("~graph", String::new());
        if graph_path.is_empty() {
            return Err(Error::param(
                "~graph",
                "required: the graph YAML (e.g. maps/household_graph.yaml)",
            ));
        }
        let start_node: i64 = param("~start_node", -1);
        let buffer_file = format!("{}/considerate/task_buffer.json", ros_home());
        let travel_seed: String = param("~travel_seed", String::new());
        Ok(Params {
            graph_path,
            config: ExecutiveConfig {
                planner: param("~planner", "best".to_string()),
                seed: param::<i64>("~seed", 0) as u64,
                speed: param_f64("~speed", 0.3),
                max_retries: param::<i64>("~max_retries", 2).max(0) as u32,
                block_seconds: param_f64("~block_seconds", 60.0),
                replan_interval: param_f64("~replan_interval", 0.25),
                pass_radius: param_f64("~pass_radius", 0.5),
                learn_travel: param("~learn_travel", true),
            },
            start_node: (start_node >= 0).then_some(start_node),
            travel_file: match param("~travel_file", String::new()) {
                f if f.is_empty() => beside(Path::new(&param("~buffer_file", buffer_file.clone()))),
                f => PathBuf::from(f),
            },
            buffer_file: PathBuf::from(param("~buffer_file", buffer_file)),
            travel_seed: (!travel_seed.is_empty()).then(|| PathBuf::from(travel_seed)),
            frame: param("~frame_id", "map".to_string()),
            rate_hz: param_f64("~rate", 20.0),
            marker_period: Duration::from_secs_f64(1.0 / param_f64("~marker_rate", 2.0).max(0.1)),
            move_base_ns: param("~move_base_ns", "move_base".to_string()),
        })
    }
}

/// The travel times' default file: beside the task buffer, named after it
/// (`task_buffer.json` -> `task_buffer_travel_times.yaml`), so a planner with its own buffer
/// (a test, a second robot) learns on its own.
pub fn beside(buffer: &Path) -> PathBuf {
    let stem = buffer.file_stem().map_or("task_buffer".into(), |s| s.to_string_lossy());
    buffer.with_file_name(format!("{stem}_travel_times.yaml"))
}

/// The durable executive, or, when its files cannot be read, an empty one with the files
/// kept aside (logged); nothing the robot was asked to do is deleted.
pub fn open_executive(p: &Params, graph: Graph) -> Result<Executive> {
    let stamp = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let start = p.start_node.unwrap_or(graph.node(0).id);
    let (exec, set_aside, why) =
        open_or_set_aside(graph, start, p.config.clone(), &p.buffer_file, stamp)?;
    let why = why.map(|e| e.to_string()).unwrap_or_default();
    for s in &set_aside {
        rosrust::ros_err!(
            "task_planner: {why}; keeping {} as {} and starting with an empty buffer",
            s.from.display(),
            s.to.display()
        );
    }
    let mut exec = exec;
    if !p.config.learn_travel {
        rosrust::ros_info!("task_planner: planning at the fixed speed {} m/s", p.config.speed);
        return Ok(exec);
    }
    let (model, origin, note) =
        travel_file::open(&p.travel_file, p.travel_seed.as_deref(), p.config.speed, stamp)?;
    if let Some(n) = note {
        rosrust::ros_err!("task_planner: travel times: {n}");
    }
    let measured = model.measured();
    let from = match origin {
        Origin::Learned(f) => format!("learned before ({measured} legs) in {}", f.display()),
        Origin::Seed(f) => format!(
            "from the seed {} ({measured} legs), learning into {}",
            f.display(),
            p.travel_file.display()
        ),
        Origin::Prior => {
            format!("not learned yet: every edge at {} m/s until driven", p.config.speed)
        }
    };
    rosrust::ros_info!("task_planner: travel times {from}");
    exec.set_travel_model(model);
    let reloaded = exec.buffer().open().count();
    if reloaded > 0 {
        let file = p.buffer_file.display();
        rosrust::ros_info!("task_planner: continuing {reloaded} open instruction(s) from {file}");
    }
    Ok(exec)
}

impl Params {
    pub fn graph(&self) -> Result<Graph> {
        let text = std::fs::read_to_string(&self.graph_path)
            .map_err(|e| Error::file(&self.graph_path, format!("cannot read the graph: {e}")))?;
        Graph::from_yaml_str(&text).map_err(|e| Error::file(&self.graph_path, e))
    }
}

/// The topics the node publishes.
pub struct Outputs {
    status: rosrust::Publisher<PlannerStatus>,
    say: rosrust::Publisher<StringMsg>,
    tablet: rosrust::Publisher<StringMsg>,
    completed: rosrust::Publisher<InstructionMsg>,
    rejected: rosrust::Publisher<InstructionMsg>,
    accepted: rosrust::Publisher<InstructionMsg>,
    markers: rosrust::Publisher<MarkerArray>,
    frame: String,
    speed: f64,
    travel_file: PathBuf,
}

impl Outputs {
    pub fn advertise(frame: &str, speed: f64, travel_file: &std::path::Path) -> Result<Outputs> {
        Ok(Outputs {
            status: advertise_latched("/considerate/status", 2)?,
            say: advertise("/considerate/say", 10)?,
            tablet: advertise("/considerate/tablet", 10)?,
            completed: advertise("/considerate/completed", 100)?,
            rejected: advertise("/considerate/rejected", 100)?,
            accepted: advertise("/considerate/accepted", 100)?,
            markers: advertise("/considerate/markers", 2)?,
            frame: frame.to_string(),
            speed,
            travel_file: travel_file.to_path_buf(),
        })
    }

    /// Carry out the executive's commands: goals and cancels to move_base, the rest as
    /// messages and log lines.
    pub fn execute(&self, cmds: Vec<Command>, node: &PlannerNode, client: &MoveBaseClient) {
        for c in cmds {
            match c {
                Command::Goal { node: id, x, y, yaw } => {
                    rosrust::ros_info!("task_planner: driving to node {id} ({x:.2}, {y:.2})");
                    client.send(&self.frame, x, y, yaw);
                }
                Command::CancelGoal => client.cancel(),
                Command::Perform(x) => {
                    let (say, tablet) = performance(&x);
                    rosrust::ros_info!(
                        "task_planner: performing {} ({}) for {}: \"{say}\"",
                        x.id,
                        x.function,
                        x.target
                    );
                    self.say.send_logged(StringMsg { data: say });
                    self.tablet.send_logged(StringMsg { data: tablet });
                }
                Command::Completed { id, reward, at } => {
                    rosrust::ros_info!(
                        "task_planner: instruction {id} done at {at:.2} s, reward {reward:.4}"
                    );
                    if let Some(t) = node.executive().buffer().get(id) {
                        self.completed.send_logged(task_to_msg(t));
                    }
                }
                Command::Warn(w) => {
                    rosrust::ros_warn!("task_planner: {w}");
                }
            }
        }
    }

    /// One instruction from the topic (`received_at` set) or the service: accepted (its id,
    /// echoed on /considerate/accepted) or rejected (the reason, echoed with it).
    pub fn add(
        &self,
        node: &mut PlannerNode,
        client: &MoveBaseClient,
        m: &InstructionMsg,
        received_at: Option<Instant>,
    ) -> std::result::Result<i32, considerate_planning::PlanError> {
        let result =
            from_msg(m, now_s()).and_then(|x| node.add(x, received_at, client.server_ready()));
        let mut echo = m.clone();
        match result {
            Ok(cmds) => {
                self.execute(cmds, node, client);
                echo.state = InstructionMsg::PENDING;
                self.accepted.send_logged(echo);
                Ok(m.id)
            }
            Err(e) => {
                rosrust::ros_warn!("task_planner: rejected instruction {}: {e}", m.id);
                echo.state = InstructionMsg::REJECTED;
                echo.reason = e.to_string();
                self.rejected.send_logged(echo);
                Err(e)
            }
        }
    }

    /// Goal events, the held goal, one tick, and the status and markers when due.
    pub fn step(&self, node: &mut PlannerNode, client: &MoveBaseClient, now: f64) {
        let ready = client.server_ready();
        match node.held_goal(ready) {
            HeldGoal::Send(g) => {
                client.send(&self.frame, g.x, g.y, g.yaw);
            }
            HeldGoal::Waiting => {
                rosrust::ros_warn!(
                    "task_planner: waiting for the move_base action server at '{}'",
                    client.namespace()
                );
            }
            HeldGoal::None => {}
        }
        while let Some(ev) = client.poll() {
            let cmds = match ev {
                GoalEvent::Succeeded => node.goal_reached(now, ready),
                GoalEvent::Failed(reason) => node.goal_failed(&reason, now, ready),
                GoalEvent::Cancelled => Vec::new(),
            };
            self.execute(cmds, node, client);
        }
        let cmds = node.tick(now, Instant::now(), ready);
        self.execute(cmds, node, client);
        if let Some(model) = node.travel_to_save() {
            if let Err(e) = travel_file::save(&self.travel_file, model) {
                rosrust::ros_err!(
                    "task_planner: cannot save the travel times to {}: {e}",
                    self.travel_file.display()
                );
            }
        }
        if node.status_due(Instant::now()) {
            self.status.send_logged(self.status_msg(node));
        }
        if node.markers_due(Instant::now()) {
            let status = node.executive().status();
            let robot = node
                .robot()
                .or_else(|| client.feedback().map(|p| (p.pose.position.x, p.pose.position.y)));
            let view = View {
                graph: node.executive().graph(),
                tasks: node.executive().buffer().tasks(),
                status: &status,
                now,
                speed: self.speed,
                frame_id: &self.frame,
                robot,
                travel: &status.travel,
            };
            self.markers.send_logged(build(&view));
        }
    }

    fn status_msg(&self, node: &PlannerNode) -> PlannerStatus {
        let s = node.executive().status();
        let ids = |v: &[i64]| v.iter().map(|&x| x as i32).collect::<Vec<i32>>();
        PlannerStatus {
            header: Header { seq: 0, stamp: rosrust::now(), frame_id: self.frame.clone() },
            pending: ids(&s.pending),
            active: ids(&s.active),
            done: ids(&s.done),
            accumulated_reward: s.accumulated_reward,
            navigation_time: s.navigation_time,
            processing_time: s.processing_time,
            decision_time: s.decision_time,
            decision_latency: node.decision_latency(),
            time_ratio: s.time_ratio,
            last_error: s.last_error,
            planner: node.executive().planner_name().to_string(),
            plan: ids(&s.plan),
            target: s.target.map_or(-1, |t| t as i32),
            goal_node: s.goal_node.map_or(-1, |g| g as i32),
            trip_overhead: s.trip_overhead,
            edge_from: s.travel.iter().map(|e| e.from as i32).collect(),
            edge_to: s.travel.iter().map(|e| e.to as i32).collect(),
            edge_seconds: s.travel.iter().map(|e| e.seconds).collect(),
            edge_samples: s.travel.iter().map(|e| e.samples.min(i32::MAX as u64) as i32).collect(),
        }
    }
}

/// What the services and callbacks share with the main loop.
pub struct Shared {
    pub node: Mutex<PlannerNode>,
    pub out: Outputs,
    pub client: MoveBaseClient,
}

/// The add, cancel and list services (kept alive by the returned handles).
pub fn serve(shared: &Arc<Shared>) -> Result<Vec<rosrust::Service>> {
    let s = shared.clone();
    let add = rosrust::service::<AddInstruction, _>("/considerate/add_instruction", move |req| {
        let mut n = lock(&s.node);
        Ok(match s.out.add(&mut n, &s.client, &req.instruction, None) {
            Ok(id) => AddInstructionRes { accepted: true, reason: String::new(), id },
            Err(e) => {
                AddInstructionRes { accepted: false, reason: e.to_string(), id: req.instruction.id }
            }
        })
    });
    let s = shared.clone();
    let cancel =
        rosrust::service::<CancelInstruction, _>("/considerate/cancel_instruction", move |req| {
            let mut n = lock(&s.node);
            let ready = s.client.server_ready();
            Ok(match n.cancel(req.id as i64, &req.reason, now_s(), ready) {
                Ok(cmds) => {
                    s.out.execute(cmds, &n, &s.client);
                    CancelInstructionRes { cancelled: true, reason: String::new() }
                }
                Err(e) => CancelInstructionRes { cancelled: false, reason: e.to_string() },
            })
        });
    let s = shared.clone();
    let list =
        rosrust::service::<ListInstructions, _>("/considerate/list_instructions", move |req| {
            let n = lock(&s.node);
            let tasks = n.executive().buffer().tasks();
            let instructions = tasks
                .iter()
                .filter(|t| req.include_finished || t.is_open())
                .map(task_to_msg)
                .collect();
            Ok(ListInstructionsRes { instructions })
        });
    [("add_instruction", add), ("cancel_instruction", cancel), ("list_instructions", list)]
        .into_iter()
        .map(|(name, s)| s.map_err(|e| Error::ros(format!("advertise /considerate/{name}"), e)))
        .collect()
}
