//! The localizer node's ROS side over considerate_nav::amcl::AmclNode: amcl's topics and
//! services wired to it, its outputs as messages and log lines.
use crate::deferred::{run_deferred, run_or_defer, Queued};
use crate::error::{Error, Result};
use crate::lockstep::{Counted, Loop, Member};
use crate::nav_common::*;
use crate::node::{advertise, advertise_latched, lock};
use crate::publish::SendLogged;
use considerate_nav::amcl::{AmclNode, AmclOutput, InitialPose, Localizer};
use considerate_nav::sim::Wake;
use rosrust_msg::{diagnostic_msgs, geometry_msgs, nav_msgs, sensor_msgs, std_srvs, tf2_msgs};
use std::sync::{Arc, Mutex};

/// The node's state, shared with its callbacks; in lockstep scans and initial poses wait
/// for the next turn.
pub type State = Arc<Mutex<Queued<AmclNode>>>;

/// What amcl publishes, and in which frames.
pub struct Pubs {
    pose: rosrust::Publisher<geometry_msgs::PoseWithCovarianceStamped>,
    cloud: rosrust::Publisher<geometry_msgs::PoseArray>,
    tf: Counted<tf2_msgs::TFMessage>,
    global_frame: String,
    odom_frame: String,
    /// how far ahead of the scan map -> odom is stamped, s (amcl's transform_tolerance)
    tolerance: f64,
}

impl Pubs {
    /// amcl_pose and particlecloud latched, /tf counted for the lockstep loop.
    pub fn advertise(
        lp: &Loop,
        global_frame: &str,
        odom_frame: &str,
        tolerance: f64,
    ) -> Result<Pubs> {
        Ok(Pubs {
            pose: advertise_latched("amcl_pose", 2)?,
            cloud: advertise_latched("particlecloud", 2)?,
            tf: lp.publish("/tf", 100)?,
            global_frame: global_frame.to_string(),
            odom_frame: odom_frame.to_string(),
            tolerance,
        })
    }

    /// amcl_pose and particlecloud: the estimate and the particles now, stamped `stamp`.
    pub fn estimate(&self, loc: &Localizer, stamp: rosrust::Time) {
        let e = loc.estimate();
        let mut msg = geometry_msgs::PoseWithCovarianceStamped {
            header: header(&self.global_frame, stamp),
            ..Default::default()
        };
        msg.pose.pose = ros_pose(&e.pose, 0.0);
        msg.pose.covariance = e.covariance_6x6();
        self.pose.send_logged(msg);
        let poses = loc.particles().iter().map(|p| ros_pose(&p.pose, 0.0)).collect();
        let header = header(&self.global_frame, stamp);
        self.cloud.send_logged(geometry_msgs::PoseArray { header, poses });
    }

    /// Publish and say `out`, in order; `stamp`: the scan's (or now, for the services).
    pub fn send(&self, node: &AmclNode, out: Vec<AmclOutput>, stamp: rosrust::Time) {
        for o in out {
            match o {
                AmclOutput::Estimate => self.estimate(node.localizer(), stamp),
                AmclOutput::MapToOdom(m2o) => {
                    let at = time_from_sec(sec(&stamp) + self.tolerance);
                    let t = transform(&self.global_frame, &self.odom_frame, at, &m2o, 0.0);
                    self.tf.send_logged(tf_message(t));
                }
                AmclOutput::Info(t) => {
                    rosrust::ros_info!("localizer: {t}");
                }
                AmclOutput::Warn(t) => {
                    rosrust::ros_warn!("localizer: {t}");
                }
                AmclOutput::WarnRepeated(t) => {
                    rosrust::ros_warn_throttle!(5.0, "localizer: {t}");
                }
            }
        }
    }
}

/// amcl's subscriptions and services; they last as long as this.
pub struct Wiring {
    _subscribers: Vec<rosrust::Subscriber>,
    _services: Vec<rosrust::Service>,
}

/// The order a turn applies its inputs in: the scan, then a new initial pose (which replaces
/// what the scan updated).
const SCAN: u8 = 0;
const INITIAL_POSE: u8 = 1;

/// odom and scan (counted), initialpose, and the services global_localization,
/// request_nomotion_update and set_map, which act at once as amcl's do (their callers expect the effect
/// when the call returns; in lockstep the filter changes only in turns, so the next turn
/// sees it).
pub fn wire(lp: &Loop, state: &State, pubs: &Arc<Pubs>) -> Result<Wiring> {
    let st = state.clone();
    let odom = lp.subscribe("odom", 100, move |m: nav_msgs::Odometry| {
        if let Some(p) = pose2d(&m.pose.pose) {
            lock(&st).odom(sec(&m.header.stamp), p, twist2d(&m.twist.twist));
        }
    })?;
    let (st, pb) = (state.clone(), pubs.clone());
    let scan = lp.subscribe("scan", 100, move |m: sensor_msgs::LaserScan| {
        let pb = pb.clone();
        run_or_defer(&st, SCAN, move |s, _| {
            let out = s.scan(sec(&m.header.stamp), &nav_scan(&m));
            pb.send(s, out, m.header.stamp);
        });
    })?;
    let (st, pb) = (state.clone(), pubs.clone());
    let init = subscribe("initialpose", 2, move |m: geometry_msgs::PoseWithCovarianceStamped| {
        let (frame, pose) = (&m.header.frame_id, pose2d(&m.pose.pose));
        match InitialPose::check(frame, &pb.global_frame, pose, &m.pose.covariance) {
            Err(e) => {
                rosrust::ros_warn!("localizer: {e}");
            }
            Ok(p) => {
                let pb = pb.clone();
                run_or_defer(&st, INITIAL_POSE, move |s, _| {
                    let out = s.set_initial_pose(p);
                    pb.send(s, out, rosrust::now());
                });
            }
        }
    })?;
    let (st, pb) = (state.clone(), pubs.clone());
    let global = service::<std_srvs::Empty>("global_localization", move |_| {
        let mut s = lock(&st);
        let out = s.global_localization();
        pb.send(&s, out, rosrust::now());
        Ok(std_srvs::EmptyRes {})
    })?;
    let st = state.clone();
    let nomotion = service::<std_srvs::Empty>("request_nomotion_update", move |_| {
        lock(&st).request_nomotion_update();
        Ok(std_srvs::EmptyRes {})
    })?;
    let (st, pb) = (state.clone(), pubs.clone());
    let set_map = service::<nav_msgs::SetMap>("set_map", move |req| {
        let success = match set_map(&st, &pb, &req) {
            Ok(()) => true,
            Err(e) => {
                rosrust::ros_warn!("localizer: set_map: {e}; the map in use is kept");
                false
            }
        };
        Ok(nav_msgs::SetMapRes { success })
    })?;
    Ok(Wiring { _subscribers: vec![odom, scan, init], _services: vec![global, nomotion, set_map] })
}

/// The set_map service: a usable map and an initial pose on it replace the map (at once,
/// as amcl does).
fn set_map(st: &State, pb: &Pubs, req: &nav_msgs::SetMapReq) -> Result<()> {
    let grid = grid_of(&req.map);
    if let Some(reason) = grid.defect() {
        return Err(Error::Message { what: "the map".into(), reason });
    }
    let ip = &req.initial_pose;
    let p = InitialPose::check(
        &ip.header.frame_id,
        &pb.global_frame,
        pose2d(&ip.pose.pose),
        &ip.pose.covariance,
    )?;
    let mut s = lock(st);
    let out = s.set_map(grid, p)?;
    pb.send(&s, out, rosrust::now());
    Ok(())
}

/// amcl's diagnostic on /diagnostics, once a second: the standard deviations of the
/// estimate against ~std_warn_level_x, _y, _yaw (amcl's 0.2 m, 0.2 m, 0.1 rad).
pub fn diagnostics(node: &str, state: State) -> Result<std::thread::JoinHandle<()>> {
    let publisher = advertise::<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10)?;
    let warn = (
        param_f64("~std_warn_level_x", 0.2),
        param_f64("~std_warn_level_y", 0.2),
        param_f64("~std_warn_level_yaw", 0.1),
    );
    let name = format!("{}: Standard deviation", node.trim_start_matches('/'));
    Ok(std::thread::spawn(move || {
        let rate = rosrust::rate(1.0);
        while rosrust::is_ok() {
            let spread = lock(&state).spread(warn);
            let value = |key: &str, v: f64| diagnostic_msgs::KeyValue {
                key: key.to_string(),
                value: format!("{v}"),
            };
            let (level, message) = if spread.too_large {
                (diagnostic_msgs::DiagnosticStatus::WARN, "Too large")
            } else {
                (diagnostic_msgs::DiagnosticStatus::OK, "OK")
            };
            publisher.send_logged(diagnostic_msgs::DiagnosticArray {
                header: header("", rosrust::now()),
                status: vec![diagnostic_msgs::DiagnosticStatus {
                    level,
                    name: name.clone(),
                    message: message.to_string(),
                    hardware_id: "none".to_string(),
                    values: vec![
                        value("std_x", spread.x),
                        value("std_y", spread.y),
                        value("std_yaw", spread.yaw),
                        value("std_warn_level_x", warn.0),
                        value("std_warn_level_y", warn.1),
                        value("std_warn_level_yaw", warn.2),
                    ],
                }],
            });
            rate.sleep();
        }
    }))
}

/// A lockstep member's turns, each woken by a scan, until the node stops: what arrived is
/// applied at the turn's stamp (`LOCTRACE` lines with the lockstep trace switch).
pub fn lockstep_turns(lp: &Loop, state: &State) {
    let mut member = Member::new(lp, Wake::OnTrigger, &["scan"])
        .unwrap_or_else(|e| crate::node::fail(format!("lockstep: {e}")));
    while let Some(turn) = member.next_turn() {
        let mut s = lock(state);
        run_deferred(&mut *s, turn.stamp);
        if crate::lockstep::trace() {
            let loc = s.localizer();
            eprintln!(
                "LOCTRACE {:.3} est {:?} m2o {:?}",
                turn.stamp,
                loc.estimate().pose,
                loc.map_to_odom()
            );
        }
        drop(s);
        member.done(turn, Wake::OnTrigger);
    }
}
