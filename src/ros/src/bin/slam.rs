//! slam: slam_gmapping's interface over considerate_nav::slam (correlative scan matching with
//! the odometry as prior, a log-odds grid that grows with the home).
//!
//!     rosrun considerate slam [_delta:=0.05 _maxUrange:=2.9 ...]
//!
//! Subscribes `scan` (sensor_msgs/LaserScan) and `/tf` (the odometry: `~odom_frame` ->
//! `~base_frame`; a scan waits for the odometry at its stamp). Publishes latched `map`
//! (cells -1/0/100) and `map_metadata` (both counted in lockstep) every
//! `~map_update_interval` while the map changes,
//! `~entropy` (std_msgs/Float64) with each map, and tf `~map_frame` -> `~odom_frame` every
//! `~transform_publish_period`, stamped that far ahead (as gmapping). Serves `dynamic_map`
//! (nav_msgs/GetMap). Parameters: gmapping's names (docs/ros.md, "SLAM"). With `/lockstep`
//! true it is a lockstep member woken by each scan, which it has processed by its turn.
use considerate_nav::sim::Wake;
use considerate_nav::slam::{SlamNode, SlamOutput, SlamParams};
use considerate_ros::lockstep::{self, Counted, Loop, Member};
use considerate_ros::nav_common::*;
use considerate_ros::nav_params::PrivateParams;
use considerate_ros::node::{advertise, fail, lock};
use considerate_ros::publish::SendLogged;
use considerate_ros::ros_grid;
use considerate_ros::ros_rate::Rate;
use rosrust_msg::{nav_msgs, sensor_msgs, std_msgs, tf2_msgs};
use std::sync::{Arc, Mutex};

fn report(out: Vec<SlamOutput>) {
    for o in out {
        match o {
            SlamOutput::Warn(w) => {
                rosrust::ros_warn!("{w}");
            }
            SlamOutput::Info(i) => {
                rosrust::ros_info!("{i}");
            }
        }
    }
}

struct Pubs {
    map: Counted<nav_msgs::OccupancyGrid>,
    meta: Counted<nav_msgs::MapMetaData>,
    entropy: rosrust::Publisher<std_msgs::Float64>,
    tf: Counted<tf2_msgs::TFMessage>,
    map_frame: String,
    odom_frame: String,
    tf_period: f64,
}

impl Pubs {
    /// map -> odom, and the map when it is due.
    fn send(&self, node: &mut SlamNode, now: f64) {
        let ahead = time_from_sec(now + self.tf_period);
        let t = transform(&self.map_frame, &self.odom_frame, ahead, &node.map_to_odom(), 0.0);
        self.tf.send_logged(tf_message(t));
        if let Some(grid) = node.map_due(now) {
            let m = ros_grid(&grid, &self.map_frame, time_from_sec(now));
            self.meta.send_logged(m.info.clone());
            self.map.send_logged(m);
            self.entropy.send_logged(std_msgs::Float64 { data: node.entropy() });
        }
    }
}

fn main() {
    let _registration = considerate_ros::node::init("slam");
    considerate_ros::keep_sockets_low_latency();
    let p = SlamParams::read(&PrivateParams);
    let base_frame: String = param("~base_frame", "base_footprint".to_string());
    let odom_frame: String = param("~odom_frame", "odom".to_string());
    let map_frame: String = param("~map_frame", "map".to_string());
    let tf_period = param_f64("~transform_publish_period", 0.05).max(0.001);
    rosrust::ros_info!(
        "slam: {} m cells, scans every {} m / {} rad, map every {} s",
        p.delta,
        p.linear_update,
        p.angular_update,
        p.map_update_interval
    );
    let state = Arc::new(Mutex::new(SlamNode::new(p)));
    let lp = Loop::new();

    let st = state.clone();
    let odometry = planar_transforms(&odom_frame, &base_frame, move |pose, stamp| {
        report(lock(&st).odom(stamp, pose));
    });
    let _tf_sub = lp.subscribe("/tf", 1000, odometry).unwrap_or_else(|e| fail(e));
    let st = state.clone();
    let _scan_sub = lp
        .subscribe("scan", 10, move |m: sensor_msgs::LaserScan| {
            report(lock(&st).scan(sec(&m.header.stamp), nav_scan(&m)));
        })
        .unwrap_or_else(|e| fail(e));
    let pubs = Pubs {
        // counted: move_base and explore read the map as of their turn
        map: lp.publish_latched("map", 1).unwrap_or_else(|e| fail(e)),
        meta: lp.publish_latched("map_metadata", 1).unwrap_or_else(|e| fail(e)),
        entropy: advertise("~entropy", 1).unwrap_or_else(|e| fail(e)),
        tf: lp.publish("/tf", 100).unwrap_or_else(|e| fail(e)),
        map_frame: map_frame.clone(),
        odom_frame,
        tf_period,
    };
    // an all-unknown map before the first scan, so move_base (waiting for one) can start
    // and join the lockstep loop that brings the scans
    let empty = lock(&state).mapper().grid().to_occupancy();
    let first = ros_grid(&empty, &map_frame, rosrust::now());
    pubs.meta.send_logged(first.info.clone());
    pubs.map.send_logged(first);
    let st = state.clone();
    let _dynamic_map =
        service::<nav_msgs::GetMap>("dynamic_map", move |_| match lock(&st).map_now() {
            Some(g) => Ok(nav_msgs::GetMapRes { map: ros_grid(&g, &map_frame, rosrust::now()) }),
            None => Err("slam: no map yet (no scan with its odometry has arrived)".to_string()),
        })
        .unwrap_or_else(|e| fail(e));

    run(&lp, &state, &pubs, tf_period);
}

/// Map -> odom and the map when due: at each lockstep turn (woken by a scan), or every
/// transform period on a free-running clock, until the node stops.
fn run(lp: &Loop, state: &Mutex<SlamNode>, pubs: &Pubs, tf_period: f64) {
    if lockstep::enabled() {
        let mut member = Member::new(lp, Wake::OnTrigger, &["scan"])
            .unwrap_or_else(|e| fail(format!("lockstep: {e}")));
        while let Some(turn) = member.next_turn() {
            pubs.send(&mut lock(state), turn.stamp);
            member.done(turn, Wake::OnTrigger);
        }
        return;
    }
    let mut rate = Rate::new(1.0 / tf_period);
    while rosrust::is_ok() {
        pubs.send(&mut lock(state), sec(&rosrust::now()));
        rate.sleep();
    }
}
