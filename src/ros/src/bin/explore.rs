//! explore: maps a home without a joystick, over considerate_nav::explore. It drives through
//! move_base to the nearest reachable frontier of the SLAM map until none is left, then back
//! to where it began, saves the map when `~map_file` is set, and exits (required in the
//! launch files: the mapping launch ends with it).
//!
//!     roslaunch considerate sim.launch mapping:=true explore:=true map_file:=$HOME/flat
//!
//! Subscribes `map` (nav_msgs/OccupancyGrid from slam_gmapping, ours or upstream) and `/tf`
//! (`~global_frame` -> `~odom_frame` from SLAM, `~odom_frame` -> `~robot_base_frame` from the
//! robot); sends goals on the `move_base` action. Parameters (explore_lite's names where it
//! has them): `~planner_frequency` (Hz, 1.0), `~robot_radius` (0.335 m), `~approach` (0.6 m),
//! `~goal_clearance` (0.45 m),
//! `~min_frontier` (0.4 m), `~revisit_radius` (0.3 m), `~return_attempts` (3), `~look_around`
//! (true: a full turn on the spot first), `~map_patience` (10 s), `~progress_timeout` (30 s:
//! a goal the robot comes no closer to is given up), `~map_file`. With `/lockstep` true it
//! is a lockstep member (sim.launch names it with explore:=true): it decides at its turns,
//! every 1 / `~planner_frequency` simulated seconds, on the map, tf and goal results sent
//! before them, so an exploration depends on the machine's load far less.
use considerate_map::mapsave::{save_map, FREE, OCCUPIED};
use considerate_map::OccupancyGrid;
use considerate_nav::explore::{Command, ExploreParams, Explorer};
use considerate_nav::sim::Wake;
use considerate_nav::Pose2D;
use considerate_ros::lockstep::{self, Loop, Member};
use considerate_ros::move_base_client::{GoalEvent, MoveBaseClient};
use considerate_ros::nav_common::{grid_of, planar_transforms, sec, time_from_sec};
use considerate_ros::node::{fail, lock};
use considerate_ros::params::{param, param_f64};
use considerate_ros::ros_rate::Rate;
use rosrust_msg::{nav_msgs, tf2_msgs};
use std::sync::{Arc, Mutex};

/// The newest map with its stamp, and the two halves of the robot's pose.
#[derive(Default)]
struct Inputs {
    map: Option<(OccupancyGrid, f64)>,
    map_to_odom: Option<Pose2D>,
    odom_to_base: Option<Pose2D>,
}

fn params() -> ExploreParams {
    let d = ExploreParams::default();
    ExploreParams {
        robot_radius: param_f64("~robot_radius", d.robot_radius),
        approach: param_f64("~approach", d.approach),
        goal_clearance: param_f64("~goal_clearance", d.goal_clearance),
        min_frontier: param_f64("~min_frontier", d.min_frontier),
        revisit_radius: param_f64("~revisit_radius", d.revisit_radius),
        return_attempts: param("~return_attempts", d.return_attempts),
        look_around: param("~look_around", d.look_around),
        map_patience: param_f64("~map_patience", d.map_patience),
        progress_timeout: param_f64("~progress_timeout", d.progress_timeout),
    }
}

fn listen(lp: &Loop, inputs: &Arc<Mutex<Inputs>>) -> Vec<rosrust::Subscriber> {
    let frame = |name: &str, default: &str| param(name, default.to_string());
    let (global, odom) = (frame("~global_frame", "map"), frame("~odom_frame", "odom"));
    let base = frame("~robot_base_frame", "base_footprint");
    let (i1, i2, i3) = (inputs.clone(), inputs.clone(), inputs.clone());
    let map = move |m: nav_msgs::OccupancyGrid| {
        lock(&i1).map = Some((grid_of(&m), sec(&m.header.stamp)));
    };
    let slam = planar_transforms(&global, &odom, move |p, _| lock(&i2).map_to_odom = Some(p));
    let robot = planar_transforms(&odom, &base, move |p, _| lock(&i3).odom_to_base = Some(p));
    let tf = move |m: tf2_msgs::TFMessage| {
        slam(m.clone());
        robot(m);
    };
    let subs = [lp.subscribe("map", 10, map), lp.subscribe("/tf", 1000, tf)];
    subs.into_iter().map(|s| s.unwrap_or_else(|e| fail(e))).collect()
}

/// The map, its stamp and the robot's pose in the map, once all three have come.
fn snapshot(inputs: &Mutex<Inputs>) -> Option<(OccupancyGrid, f64, Pose2D)> {
    let i = lock(inputs);
    let pose = i.map_to_odom?.compose(&i.odom_to_base?);
    let (grid, stamp) = i.map.clone()?;
    Some((grid, stamp, pose))
}

fn finish(grid: &OccupancyGrid, map_file: &str, summary: &considerate_nav::explore::Summary) {
    let back =
        if summary.returned { "back at the start" } else { "could not get back to the start" };
    rosrust::ros_info!(
        "explore: done, {} frontier goals ({} not reached, {} second looks), {back}",
        summary.goals,
        summary.failed,
        summary.second_looks
    );
    if !map_file.is_empty() {
        match save_map(grid, std::path::Path::new(map_file), OCCUPIED, FREE) {
            Ok(yaml) => {
                rosrust::ros_info!("explore: map saved to {}", yaml.display());
            }
            Err(e) => {
                rosrust::ros_err!("explore: {e}");
            }
        }
    }
}

/// One decision at `now` (a lockstep turn's stamp when `turn_clock`): goal events, then the
/// explorer on the newest map and pose. True when exploring is over (the map saved).
fn decide(
    explorer: &mut Explorer,
    client: &MoveBaseClient,
    inputs: &Mutex<Inputs>,
    now: rosrust::Time,
    turn_clock: bool,
    map_file: &str,
) -> bool {
    if !client.server_ready() {
        return false;
    }
    let poll = || if turn_clock { client.poll_at(now) } else { client.poll() };
    while let Some(event) = poll() {
        if let GoalEvent::Failed(why) = &event {
            rosrust::ros_warn!("explore: goal not reached: {why}");
        }
        if event != GoalEvent::Cancelled {
            explorer.goal_done(event == GoalEvent::Succeeded, sec(&now));
        }
    }
    let Some((grid, stamp, robot)) = snapshot(inputs) else { return false };
    match explorer.update(&grid, stamp, robot, sec(&now)) {
        Command::Continue => {}
        Command::Cancel => {
            client.cancel();
            rosrust::ros_warn!("explore: goal given up, no progress for ~progress_timeout");
        }
        Command::Goal(g) => {
            client.send_at(now, "map", g.x, g.y, g.theta);
            let second = if explorer.is_second_look() { ", a second look" } else { "" };
            rosrust::ros_info!("explore: goal ({:.2}, {:.2}){second}", g.x, g.y);
        }
        Command::Finished(summary) => {
            client.cancel();
            finish(&grid, map_file, &summary);
            return true;
        }
    }
    false
}

fn main() {
    let _registration = considerate_ros::node::init("explore");
    let map_file: String = param("~map_file", String::new());
    let mut explorer = Explorer::new(params());
    let inputs = Arc::new(Mutex::new(Inputs::default()));
    let lp = Loop::new();
    let _subs = listen(&lp, &inputs);
    let client = MoveBaseClient::on_loop("move_base", &lp).unwrap_or_else(|e| fail(e));
    let period = 1.0 / param_f64("~planner_frequency", 1.0).max(1e-3);
    rosrust::ros_info!("explore: waiting for the map, the robot's pose and move_base");
    // decide at every tick: the nearest frontier changes as the map grows and the robot moves
    if lockstep::enabled() {
        let mut member = Member::new(&lp, Wake::NextStep, &[])
            .unwrap_or_else(|e| fail(format!("lockstep: {e}")));
        while let Some(turn) = member.next_turn() {
            let now = time_from_sec(turn.stamp);
            let over = decide(&mut explorer, &client, &inputs, now, true, &map_file);
            // once over it never runs again (the launch ends with this node)
            member.done(turn, Wake::At(if over { f64::MAX } else { turn.stamp + period }));
            if over {
                // the answer and the cancel are sent by rosrust's threads: let them go out
                std::thread::sleep(std::time::Duration::from_millis(300));
                return;
            }
        }
        return;
    }
    let mut rate = Rate::new(1.0 / period);
    while rate.sleep() {
        if decide(&mut explorer, &client, &inputs, rosrust::now(), false, &map_file) {
            return;
        }
    }
}
