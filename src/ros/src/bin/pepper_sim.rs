//! pepper_sim: Pepper's holonomic base on the occupancy map (stands in for the robot and for
//! stage), over considerate_nav::sim::Simulator.
//!
//!     rosrun considerate pepper_sim [_initial_pose_x:=4.6 _initial_pose_y:=7.1 _initial_pose_a:=3.14]
//!
//! The world is the map file `~world` (map_server's YAML), else the map server's map.
//! Subscribes `cmd_vel` (clamped to Pepper's limits; NaN/inf refused with a warning, the
//! base stops); publishes `odom` (nav_msgs/Odometry, odom -> base_footprint), tf
//! odom -> base_footprint, `scan` (61 naoqi-shaped beams in base_footprint, or
//! `~laser_beams` dense ones), `base_pose_ground_truth` (nav_msgs/Odometry in map, as stage
//! does), `~collision` (geometry_msgs/PoseStamped where the base stopped) with a warning,
//! `~obstacles` (visualization_msgs/MarkerArray, latched) and, when `/use_sim_time` is true,
//! `/clock`, and `~status` (considerate_msgs/SimStatus: real-time factor, clearance of the
//! footprint now and over the run, trajectory digest, lockstep members and late answers)
//! once per simulated second.
//!
//! Clock: with `/lockstep` true (and `/use_sim_time`) the clock steps only when the members
//! `~lockstep_members` (default [amcl, move_base], in the order they run within a step)
//! have answered their turns (docs/ros.md, "Lockstep"); `~speed_up` is then a cap (<= 0:
//! as fast as they answer). Free-running, the clock runs `~speed_up` times faster than the
//! wall clock, slowed by a governor while the controller's cmd_vel falls behind
//! (`~command_period`, 0.1 s). The footprint is the URDF's (`robot_description`, else
//! Pepper's built-in numbers; `~footprint_radius` overrides the radius). Tests move things with
//! `~obstacle` (visualization_msgs/Marker: ADD a CYLINDER (scale.x = diameter) or CUBE at
//! pose, DELETE by id, DELETEALL) and `~teleport` (geometry_msgs/PoseStamped in map: the
//! ground truth jumps, odometry does not notice: a kidnap).
use considerate_nav::sim::{Pacer, SimClock, SimLoopParams, SimNode, SimParams, StaticWorld};
use considerate_ros::lockstep::{self, Loop};
use considerate_ros::lockstep_stepper::Stepper;
use considerate_ros::nav_common::*;
use considerate_ros::nav_params::PrivateParams;
use considerate_ros::node::{fail, lock, now_s};
use considerate_ros::publish::SendLogged;
use considerate_ros::sim_inputs::{subscribe_inputs, Inbox};
use considerate_ros::sim_outputs::{SimPubs, StatusClock};
use std::sync::Arc;
use std::time::{Duration, Instant};

fn main() {
    let _registration = considerate_ros::node::init("pepper_sim");
    considerate_ros::keep_sockets_low_latency();
    let Some(grid) = simulated_world().unwrap_or_else(|e| fail(e)) else { return };
    let (clock, why) = SimClock::new(param("/use_sim_time", false), lockstep::enabled(), now_s());
    if let Some(why) = why {
        rosrust::ros_err!("pepper_sim: {why}");
    }
    let params = SimLoopParams::read(&PrivateParams);
    let robot = SimParams::read(&PrivateParams, &robot_footprint("pepper_sim"));
    let odom_frame: String = param("~odom_frame_id", "odom".to_string());
    let base_frame: String = param("~base_frame_id", "base_footprint".to_string());
    let members: Vec<String> =
        param("~lockstep_members", vec!["amcl".to_string(), "move_base".to_string()]);
    let mut node = SimNode::new(Arc::new(StaticWorld::from_grid(&grid)), robot, params, clock);

    let lp = Loop::new();
    let inbox = Inbox::default();
    let _subs = subscribe_inputs(&lp, &inbox).unwrap_or_else(|e| fail(e));
    let pubs = SimPubs::advertise(&lp, clock.publishes_clock(), &odom_frame, &base_frame)
        .unwrap_or_else(|e| fail(e));
    let mut ls = (clock == SimClock::Lockstep)
        .then(|| Stepper::new(&lp, &members).unwrap_or_else(|e| fail(format!("lockstep: {e}"))));
    rosrust::ros_info!("pepper_sim: {}", node.summary());
    let p = node.params().clone();
    let t0 = time_from_sec(node.now());
    pubs.clock(t0);
    if let Some(l) = ls.as_mut() {
        // nodes that start meanwhile need a first clock value
        l.wait_for_members(&lp, Duration::from_secs_f64(p.join_timeout), || pubs.clock(t0));
    }
    let mut status = StatusClock::new(node.now());
    let mut pacer = Pacer::new(Instant::now());
    while rosrust::is_ok() {
        let now = node.now();
        let stamp = time_from_sec(now);
        if let Some(l) = ls.as_mut() {
            l.join_turns(&lp, now);
        }
        // the state of this step, then the clock, then the members' turns
        pubs.state(&node.state(), stamp, p.scan_period, ls.as_mut().map(|l| &mut l.coordinator));
        pubs.clock(stamp);
        if let Some(l) = ls.as_mut() {
            l.member_turns(&lp, now);
        }
        for c in std::mem::take(&mut *lock(&inbox)) {
            pubs.events(node.apply(c), stamp);
        }
        pubs.events(node.step(), stamp);
        let factor = node.pace_factor();
        if let Some(msg) = status.due(&node, ls.as_ref().map(|l| &l.coordinator)) {
            pubs.status.send_logged(msg);
        }
        // at most `factor` simulated seconds per wall second (none when <= 0)
        if let Some(pause) = pacer.pause(p.dt, factor, Instant::now()) {
            std::thread::sleep(pause);
        }
    }
}
