//! navigator: move_base's interface over considerate_nav::navigator::Navigator (layered
//! costmap, A* global planner, holonomic DWA local planner, recoveries). Run it with the
//! node name `move_base` so that every name is move_base's:
//!
//!     rosrun considerate navigator __name:=move_base
//!
//! Action server `move_base` (move_base_msgs/MoveBaseAction) on the raw topics
//! move_base/{goal,cancel} in and move_base/{status,feedback,result} out, with actionlib's
//! GoalStatus codes: a new goal preempts the active one (PREEMPTED), cancel gives
//! PREEMPTED, a goal in an unknown frame, with NaN or an invalid quaternion, off the map or
//! inside a wall is ABORTED with a text saying why. Also `move_base_simple/goal`
//! (PoseStamped, republished as an action goal as move_base does), services `~make_plan`
//! (nav_msgs/GetPlan) and `~clear_costmaps` (std_srvs/Empty), `cmd_vel` out, and the plans
//! for rviz on `/considerate/global_plan` and `/considerate/local_plan` (nav_msgs/Path).
//! The robot pose is tf map -> odom (from /tf, the localizer's) composed with `odom`
//! (nav_msgs/Odometry); obstacles come from `scan`. Parameters: move_base's, costmap_2d's
//! (under ~global_costmap/), global_planner's (~GlobalPlanner/) and DWA's
//! (~DWAPlannerROS/); see docs/ros.md.
//!
//! With `/lockstep` true it is a lockstep member that runs every control period in its turn:
//! goals, cancels and scans that arrived are applied at the start of the turn, at the turn's
//! simulated time, so what it does never depends on when a message happened to arrive
//! (docs/ros.md, "Lockstep").
use considerate_nav::navigator::{CostmapPublishing, Frames, MoveBaseNode, NavParams};
use considerate_nav::reconfigure::move_base_servers;
use considerate_ros::deferred::Queued;
use considerate_ros::lockstep::{self, Loop};
use considerate_ros::nav_common::*;
use considerate_ros::nav_params::PrivateParams;
use considerate_ros::navigator_io::{control_loop, wire, Pubs};
use considerate_ros::node::{fail, lock};
use considerate_ros::reconfigure_server::serve;
use std::sync::{Arc, Mutex};

fn main() {
    let _registration = considerate_ros::node::init("move_base");
    considerate_ros::keep_sockets_low_latency();
    let footprint = robot_footprint("move_base");
    let p = NavParams::read(&PrivateParams, footprint);
    let publishing = CostmapPublishing::read(&PrivateParams);
    let frames = Frames {
        global: param("~global_costmap/global_frame", "map".to_string()),
        odom: param("~odom_frame_id", "odom".to_string()),
    };
    let Some(grid) = wait_for_map(param("~use_map_topic", false)) else { return };
    rosrust::ros_info!(
        "move_base: map {}x{}, controller {} Hz, planner {} Hz, robot_radius {} m",
        grid.width,
        grid.height,
        p.controller_frequency,
        p.planner_frequency,
        p.costmap.robot_radius
    );
    let lockstep_on = lockstep::enabled();
    let lp = Loop::new();
    let tables = move_base_servers(&p, &publishing);
    let node = MoveBaseNode::new(p.clone(), grid, frames.clone()).with_publishing(publishing);
    let state = Arc::new(Mutex::new(Queued::new(node, lockstep_on)));
    let pubs = Arc::new(Pubs::advertise(&lp, &frames.global).unwrap_or_else(|e| fail(e)));
    let (m2o, _tf_sub) =
        MapToOdom::listen_in(&lp, &frames.global, &frames.odom).unwrap_or_else(|e| fail(e));
    let _wiring = wire(&lp, &state, &pubs, &m2o).unwrap_or_else(|e| fail(e));
    // dynamic_reconfigure: the parameters are read again, by the same code, and applied
    let st = state.clone();
    let reread = move || {
        let p = NavParams::read(&PrivateParams, footprint);
        let publishing = CostmapPublishing::read(&PrivateParams);
        let tables = move_base_servers(&p, &publishing);
        lock(&st).reconfigure(p, publishing);
        tables
    };
    let _reconfigure = serve("move_base", tables, Box::new(reread)).unwrap_or_else(|e| fail(e));

    control_loop(&lp, &state, &pubs, &m2o, p.controller_frequency, lockstep_on);
}
