//! localizer: amcl's interface over considerate_nav::amcl::Localizer (KLD-sampling MCL,
//! likelihood field, omni motion model).
//!
//!     rosrun considerate localizer [_use_map_topic:=true] [_initial_pose_x:=4.6 ...]
//!
//! Subscribes `scan` (sensor_msgs/LaserScan), `odom` (nav_msgs/Odometry: the odometry pose
//! of the base, which amcl reads from tf odom -> base_frame_id), `initialpose`
//! (PoseWithCovarianceStamped in the global frame) and `map` when `~use_map_topic` is true
//! (else it calls `static_map` once). Publishes latched `amcl_pose`
//! (PoseWithCovarianceStamped) and `particlecloud` (PoseArray), and tf map -> odom on every
//! scan, stamped scan time + `~transform_tolerance`. Services `global_localization` and
//! `request_nomotion_update` (std_srvs/Empty). Parameters: amcl's names (see docs/ros.md).
//! With `/lockstep` true it is a lockstep member woken by each scan: the scan is processed in
//! its turn, once the odometry of the scan's step is in, and so is an initial pose; the
//! services act at once, as amcl's do (docs/ros.md, "Lockstep").
use considerate_nav::amcl::{AmclNode, AmclParams, LikelihoodField, Localizer};
use considerate_nav::reconfigure::amcl_server;
use considerate_ros::deferred::Queued;
use considerate_ros::localizer_io::{diagnostics, lockstep_turns, wire, Pubs};
use considerate_ros::lockstep::{self, Loop};
use considerate_ros::nav_common::*;
use considerate_ros::nav_params::PrivateParams;
use considerate_ros::node::{fail, lock};
use considerate_ros::reconfigure_server::serve;
use std::sync::{Arc, Mutex};

fn main() {
    let _registration = considerate_ros::node::init("localizer");
    considerate_ros::keep_sockets_low_latency();
    let p = AmclParams::read(&PrivateParams);
    let global_frame: String = param("~global_frame_id", "map".to_string());
    let odom_frame: String = param("~odom_frame_id", "odom".to_string());
    let tolerance = param_f64("~transform_tolerance", 0.1);
    let tf_broadcast: bool = param("~tf_broadcast", true);
    let Some(grid) = wait_for_map(param("~use_map_topic", false)) else { return };
    let field = Arc::new(LikelihoodField::new(&grid, p.laser_likelihood_max_dist));
    let loc = Localizer::new(p.clone(), field);
    rosrust::ros_info!(
        "localizer: map {}x{}, {}..{} particles, initial pose ({:.2}, {:.2}, {:.2})",
        grid.width,
        grid.height,
        p.min_particles,
        p.max_particles,
        p.initial_pose_x,
        p.initial_pose_y,
        p.initial_pose_a
    );
    let lockstep_on = lockstep::enabled();
    let tables = vec![amcl_server(&p)];
    let node = AmclNode::new(loc, tf_broadcast).with_map(grid);
    let state = Arc::new(Mutex::new(Queued::new(node, lockstep_on)));
    let lp = Loop::new();
    let pubs = Pubs::advertise(&lp, &global_frame, &odom_frame, tolerance);
    let pubs = Arc::new(pubs.unwrap_or_else(|e| fail(e)));
    let _wiring = wire(&lp, &state, &pubs).unwrap_or_else(|e| fail(e));
    let _diagnostics = diagnostics(&rosrust::name(), state.clone()).unwrap_or_else(|e| fail(e));
    // dynamic_reconfigure: the parameters are read again, by the same code, and applied
    let st = state.clone();
    let reread = move || {
        let p = AmclParams::read(&PrivateParams);
        let tables = vec![amcl_server(&p)];
        lock(&st).reconfigure(p);
        tables
    };
    let _reconfigure = serve("localizer", tables, Box::new(reread)).unwrap_or_else(|e| fail(e));

    // the initial estimate, latched, before the first scan
    pubs.estimate(lock(&state).localizer(), rosrust::now());
    if lockstep_on {
        lockstep_turns(&lp, &state);
    } else {
        rosrust::spin();
    }
}
