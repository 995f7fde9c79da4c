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

use considerate_planning::planner_node::PlannerNode;
use considerate_ros::move_base_client::MoveBaseClient;
use considerate_ros::node::{fail, lock, now_s};
use considerate_ros::task_planner_io::{open_executive, serve, Outputs, Params, Shared};
use rosrust_msg::considerate_msgs::Instruction as InstructionMsg;
use rosrust_msg::geometry_msgs::PoseWithCovarianceStamped;
use std::sync::mpsc::{channel, Receiver};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

fn main() {
    let _registration = considerate_ros::node::init("task_planner");
    considerate_ros::keep_sockets_low_latency();
    let p = Params::read().unwrap_or_else(|e| fail(e));
    let graph = p.graph().unwrap_or_else(|e| fail(e));
    let exec = open_executive(&p, graph.clone()).unwrap_or_else(|e| fail(e));
    let shared = Arc::new(Shared {
        node: Mutex::new(PlannerNode::new(exec, p.start_node.is_some(), p.marker_period)),
        out: Outputs::advertise(&p.frame, p.config.speed, &p.travel_file)
            .unwrap_or_else(|e| fail(e)),
        client: MoveBaseClient::new(&p.move_base_ns).unwrap_or_else(|e| fail(e)),
    });
    // The topic callback only queues: a burst of thousands of instructions must never be
    // dropped by a full subscriber queue while the main loop is busy planning.
    let (queue_tx, queue_rx) = channel::<(InstructionMsg, Instant)>();
    let _sub = rosrust::subscribe("/instructions", 1000, move |m: InstructionMsg| {
        // fails only once the main loop is gone, at shutdown
        let _ = queue_tx.send((m, Instant::now()));
    })
    .unwrap_or_else(|e| fail(format!("subscribe /instructions: {e}")));
    let s = shared.clone();
    let _pose = rosrust::subscribe("/amcl_pose", 10, move |m: PoseWithCovarianceStamped| {
        lock(&s.node).set_pose(m.pose.pose.position.x, m.pose.pose.position.y);
    })
    .unwrap_or_else(|e| fail(format!("subscribe /amcl_pose: {e}")));
    let _services = serve(&shared).unwrap_or_else(|e| fail(e));
    rosrust::ros_info!(
        "task_planner: planner {}, graph {} ({} nodes), buffer {}, move_base at '{}'",
        p.config.planner,
        p.graph_path,
        graph.len(),
        p.buffer_file.display(),
        p.move_base_ns
    );
    let period = Duration::from_secs_f64(1.0 / p.rate_hz.max(1.0));
    while rosrust::is_ok() {
        take_instructions(&shared, &queue_rx, Instant::now() + period);
        let now = now_s();
        if now > 0.0 {
            shared.out.step(&mut lock(&shared.node), &shared.client, now);
        }
    }
}

/// Take instructions as they come until `tick_at`, or until a replan is due.
fn take_instructions(s: &Shared, queue: &Receiver<(InstructionMsg, Instant)>, tick_at: Instant) {
    while let Some(wait) = tick_at.checked_duration_since(Instant::now()) {
        let Ok((m, at)) = queue.recv_timeout(wait) else { break };
        let mut n = lock(&s.node);
        // a rejection is answered on /considerate/rejected
        let _ = s.out.add(&mut n, &s.client, &m, Some(at));
        if n.replan_due(now_s()) {
            break;
        }
    }
}
