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
use considerate_nav::amcl::{AmclParams, LikelihoodField, Localizer};
use considerate_nav::sim::Wake;
use considerate_ros::deferred::{run_deferred, run_or_defer, Deferred, Defers};
use considerate_ros::lockstep::{self, Counted, Loop, Member};
use considerate_ros::nav_common::*;
use considerate_ros::publish::SendLogged;
use rosrust_msg::{geometry_msgs, nav_msgs, sensor_msgs, std_srvs, tf2_msgs};
use std::sync::{Arc, Mutex};

fn params() -> AmclParams {
    let d = AmclParams::pepper();
    let f = |n: &str, v: f64| param_f64(&format!("~{n}"), v);
    let u = |n: &str, v: usize| param::<i32>(&format!("~{n}"), v as i32).max(1) as usize;
    AmclParams {
        min_particles: u("min_particles", d.min_particles),
        max_particles: u("max_particles", d.max_particles),
        kld_err: f("kld_err", d.kld_err),
        kld_z: f("kld_z", d.kld_z),
        odom_alpha1: f("odom_alpha1", d.odom_alpha1),
        odom_alpha2: f("odom_alpha2", d.odom_alpha2),
        odom_alpha3: f("odom_alpha3", d.odom_alpha3),
        odom_alpha4: f("odom_alpha4", d.odom_alpha4),
        odom_alpha5: f("odom_alpha5", d.odom_alpha5),
        laser_z_hit: f("laser_z_hit", d.laser_z_hit),
        laser_z_rand: f("laser_z_rand", d.laser_z_rand),
        laser_sigma_hit: f("laser_sigma_hit", d.laser_sigma_hit),
        laser_likelihood_max_dist: f("laser_likelihood_max_dist", d.laser_likelihood_max_dist),
        laser_max_beams: u("laser_max_beams", d.laser_max_beams),
        laser_min_range: f("laser_min_range", d.laser_min_range),
        laser_max_range: f("laser_max_range", d.laser_max_range),
        update_min_d: f("update_min_d", d.update_min_d),
        update_min_a: f("update_min_a", d.update_min_a),
        resample_interval: u("resample_interval", d.resample_interval as usize) as u32,
        recovery_alpha_slow: f("recovery_alpha_slow", d.recovery_alpha_slow),
        recovery_alpha_fast: f("recovery_alpha_fast", d.recovery_alpha_fast),
        initial_pose_x: f("initial_pose_x", d.initial_pose_x),
        initial_pose_y: f("initial_pose_y", d.initial_pose_y),
        initial_pose_a: f("initial_pose_a", d.initial_pose_a),
        initial_cov_xx: f("initial_cov_xx", d.initial_cov_xx),
        initial_cov_yy: f("initial_cov_yy", d.initial_cov_yy),
        initial_cov_aa: f("initial_cov_aa", d.initial_cov_aa),
        seed: param::<i32>("~seed", d.seed as i32) as u64,
    }
}

struct State {
    loc: Localizer,
    odom: OdomHistory,
    expected_beams: Option<usize>,
    last_stamp: rosrust::Time,
    /// lockstep: the scans and initial poses that arrived since the last turn
    pending: Deferred<State>,
}

impl Defers for State {
    fn deferred(&mut self) -> &mut Deferred<State> {
        &mut self.pending
    }
}

type Pubs = (
    rosrust::Publisher<geometry_msgs::PoseWithCovarianceStamped>,
    rosrust::Publisher<geometry_msgs::PoseArray>,
    Counted<tf2_msgs::TFMessage>,
);

fn publish_estimate(s: &State, frame: &str, stamp: rosrust::Time, pubs: &Pubs) {
    let e = s.loc.estimate();
    let mut msg = geometry_msgs::PoseWithCovarianceStamped {
        header: header(frame, stamp),
        ..Default::default()
    };
    msg.pose.pose = ros_pose(&e.pose, 0.0);
    msg.pose.covariance = e.covariance_6x6();
    pubs.0.send_logged(msg);
    let poses = s.loc.particles().iter().map(|p| ros_pose(&p.pose, 0.0)).collect();
    pubs.1.send_logged(geometry_msgs::PoseArray { header: header(frame, stamp), poses });
}

/// amcl's laser callback: the filter update at the scan's odometry, the estimate when it ran,
/// and tf map -> odom (on every scan, stamped scan time + tolerance).
fn process_scan(
    s: &mut State,
    m: &sensor_msgs::LaserScan,
    pubs: &Pubs,
    frames: (&str, &str),
    tolerance: f64,
    tf_broadcast: bool,
) {
    // the odometry at the scan's time (amcl's tf lookup at the scan stamp)
    let odom = match s.odom.at(sec(&m.header.stamp), 0.2) {
        Some(o) => o,
        None => {
            rosrust::ros_warn_throttle!(
                5.0,
                "localizer: no odometry within 0.2 s of the scan; scan ignored"
            );
            return;
        }
    };
    let n = m.ranges.len();
    match s.expected_beams {
        None => s.expected_beams = Some(n),
        Some(e) if e != n => {
            rosrust::ros_warn!("localizer: scan with {n} beams, the laser had {e}; ignored (amcl needs a constant beam count)");
            return;
        }
        _ => {}
    }
    match s.loc.update(odom, &nav_scan(m)) {
        Ok(true) => publish_estimate(s, frames.0, m.header.stamp, pubs),
        Ok(false) => {}
        Err(e) => {
            rosrust::ros_warn!("localizer: {e}");
        }
    }
    s.last_stamp = m.header.stamp;
    if tf_broadcast {
        let stamp = time_from_sec(sec(&m.header.stamp) + tolerance);
        if let Err(e) =
            pubs.2.send(tf_message(transform(frames.0, frames.1, stamp, &s.loc.map_to_odom(), 0.0)))
        {
            rosrust::ros_warn_throttle!(5.0, "localizer: cannot publish /tf: {e}");
        }
    }
}

fn main() {
    rosrust::init("localizer");
    considerate_ros::keep_sockets_low_latency();
    let p = params();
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
    let state = Arc::new(Mutex::new(State {
        loc,
        odom: OdomHistory::default(),
        expected_beams: None,
        last_stamp: rosrust::Time::default(),
        pending: Deferred::new(lockstep_on),
    }));
    let lp = Loop::new();

    let mut pose_pub = rosrust::publish::<geometry_msgs::PoseWithCovarianceStamped>("amcl_pose", 2)
        .expect("advertise amcl_pose");
    pose_pub.set_latching(true);
    let mut cloud_pub = rosrust::publish::<geometry_msgs::PoseArray>("particlecloud", 2)
        .expect("advertise particlecloud");
    cloud_pub.set_latching(true);
    let tf_pub = lp.publish::<tf2_msgs::TFMessage>("/tf", 100).expect("advertise /tf");
    let pubs: Arc<Pubs> = Arc::new((pose_pub, cloud_pub, tf_pub));

    let st = state.clone();
    let _odom_sub = lp
        .subscribe("odom", 100, move |m: nav_msgs::Odometry| {
            if let Some(p) = pose2d(&m.pose.pose) {
                st.lock().unwrap().odom.push(sec(&m.header.stamp), p, twist2d(&m.twist.twist));
            }
        })
        .expect("subscribe odom");

    let (st, pb) = (state.clone(), pubs.clone());
    let (gf, of) = (global_frame.clone(), odom_frame.clone());
    let _scan_sub = lp
        .subscribe("scan", 100, move |m: sensor_msgs::LaserScan| {
            let (pb, gf, of) = (pb.clone(), gf.clone(), of.clone());
            run_or_defer(&st, move |s, _| {
                process_scan(s, &m, &pb, (&gf, &of), tolerance, tf_broadcast)
            });
        })
        .expect("subscribe scan");

    let (st, pb) = (state.clone(), pubs.clone());
    let gf = global_frame.clone();
    let _init_sub =
        rosrust::subscribe("initialpose", 2, move |m: geometry_msgs::PoseWithCovarianceStamped| {
            let frame = m.header.frame_id.trim_start_matches('/');
            if frame != gf {
                rosrust::ros_warn!(
                    "localizer: ignoring initial pose in frame '{frame}'; it must be '{gf}'"
                );
                return;
            }
            let pose = match pose2d(&m.pose.pose) {
                Some(p) => p,
                None => {
                    rosrust::ros_warn!(
                        "localizer: ignoring initial pose with NaN or an invalid quaternion"
                    );
                    return;
                }
            };
            let c = &m.pose.covariance;
            if c.len() != 36 {
                rosrust::ros_warn!(
                    "localizer: ignoring initial pose with {} covariance values",
                    c.len()
                );
                return;
            }
            let cov = [[c[0], c[1], c[5]], [c[6], c[7], c[11]], [c[30], c[31], c[35]]];
            let (pb, gf) = (pb.clone(), gf.clone());
            run_or_defer(&st, move |s, _| match s.loc.set_initial_pose(pose, cov) {
                Ok(()) => {
                    rosrust::ros_info!(
                        "localizer: initial pose ({:.2}, {:.2}, {:.2})",
                        pose.x,
                        pose.y,
                        pose.theta
                    );
                    publish_estimate(s, &gf, rosrust::now(), &pb);
                }
                Err(e) => {
                    rosrust::ros_warn!("localizer: {e}");
                }
            });
        })
        .expect("subscribe initialpose");

    let (st, pb, gf) = (state.clone(), pubs.clone(), global_frame.clone());
    // services act at once, as amcl's do (their callers expect the effect when the call
    // returns; in lockstep the filter only changes in turns, so the next turn sees it)
    let _gl = rosrust::service::<std_srvs::Empty, _>("global_localization", move |_| {
        let mut s = st.lock().unwrap_or_else(|e| e.into_inner());
        s.loc.global_localization();
        rosrust::ros_info!(
            "localizer: global localization, {} particles spread over the free space",
            s.loc.particles().len()
        );
        publish_estimate(&s, &gf, rosrust::now(), &pb);
        Ok(std_srvs::EmptyRes {})
    })
    .expect("advertise global_localization");
    let st = state.clone();
    let _nm = rosrust::service::<std_srvs::Empty, _>("request_nomotion_update", move |_| {
        st.lock().unwrap_or_else(|e| e.into_inner()).loc.request_nomotion_update();
        Ok(std_srvs::EmptyRes {})
    })
    .expect("advertise request_nomotion_update");

    // the initial estimate, latched, before the first scan
    publish_estimate(&state.lock().unwrap(), &global_frame, rosrust::now(), &pubs);
    if !lockstep_on {
        rosrust::spin();
        return;
    }
    let mut member = Member::new(&lp, Wake::OnTrigger, &["scan"]).expect("join the lockstep loop");
    while let Some(turn) = member.next_turn() {
        let mut s = state.lock().unwrap_or_else(|e| e.into_inner());
        run_deferred(&mut *s, turn.stamp);
        if lockstep::trace() {
            eprintln!(
                "LOCTRACE {:.3} est {:?} m2o {:?}",
                turn.stamp,
                s.loc.estimate().pose,
                s.loc.map_to_odom()
            );
        }
        drop(s);
        member.done(turn, Wake::OnTrigger);
    }
}
