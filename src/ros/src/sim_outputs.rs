//! What pepper_sim publishes each step: the state the loop's members read (odometry, tf,
//! ground truth, scans; counted for lockstep) and `~status` once per simulated second.
use crate::lockstep::Counted;
use crate::nav_common::*;
use considerate_nav::sim::{Coordinator, Simulator};
use rosrust_msg::considerate_msgs::SimStatus;
use rosrust_msg::{nav_msgs, sensor_msgs, tf2_msgs};
use std::time::Instant;

/// What the loop's members read, counted.
pub struct StatePubs {
    pub odom: Counted<nav_msgs::Odometry>,
    pub ground_truth: Counted<nav_msgs::Odometry>,
    pub scan: Counted<sensor_msgs::LaserScan>,
    pub tf: Counted<tf2_msgs::TFMessage>,
}

pub fn warn_err(topic: &str, r: rosrust::error::Result<()>) {
    if let Err(e) = r {
        rosrust::ros_warn_throttle!(5.0, "pepper_sim: cannot publish {topic}: {e}");
    }
}

/// Odometry, tf odom -> base, ground truth and (when `scan_time` is given) a scan, each
/// counted for the lockstep members.
pub fn publish_state(
    sim: &mut Simulator,
    p: &StatePubs,
    odom_frame: &str,
    base_frame: &str,
    stamp: rosrust::Time,
    scan_time: Option<f64>,
    mut c: Option<&mut Coordinator>,
) {
    let mut sent = |topic: &str, r: rosrust::error::Result<()>| match r {
        Ok(()) => {
            if let Some(c) = c.as_deref_mut() {
                c.published(topic);
            }
        }
        Err(e) => {
            rosrust::ros_warn_throttle!(5.0, "pepper_sim: cannot publish {topic}: {e}");
        }
    };
    let odom = sim.odom();
    let mut msg = nav_msgs::Odometry {
        header: header(odom_frame, stamp),
        child_frame_id: base_frame.to_string(),
        ..Default::default()
    };
    msg.pose.pose = ros_pose(&odom, 0.0);
    msg.twist.twist = ros_twist(&sim.velocity());
    sent(p.odom.topic(), p.odom.send(msg.clone()));
    sent(p.tf.topic(), p.tf.send(tf_message(transform(odom_frame, base_frame, stamp, &odom, 0.0))));
    msg.header.frame_id = "map".into();
    msg.pose.pose = ros_pose(&sim.ground_truth(), 0.0);
    sent(p.ground_truth.topic(), p.ground_truth.send(msg));
    if let Some(period) = scan_time {
        let scan = sim.scan();
        sent(p.scan.topic(), p.scan.send(ros_scan(&scan, base_frame, stamp, period)));
    }
}

/// ~status once per simulated second, with the real-time factor over that second.
pub struct StatusClock {
    next: f64,
    last: (f64, Instant),
}

impl StatusClock {
    pub fn new(t0: f64) -> Self {
        StatusClock { next: t0, last: (t0, Instant::now()) }
    }

    pub fn due(
        &mut self,
        sim: &Simulator,
        t_offset: f64,
        steps: u64,
        c: Option<&Coordinator>,
        late_commands: u64,
    ) -> Option<SimStatus> {
        let now = t_offset + sim.time();
        if now + 1e-9 < self.next {
            return None;
        }
        self.next = now + 1.0;
        let wall = self.last.1.elapsed().as_secs_f64();
        let rtf = if wall > 0.0 { (now - self.last.0) / wall } else { 0.0 };
        self.last = (now, Instant::now());
        Some(SimStatus {
            header: header("map", time_from_sec(now)),
            real_time_factor: rtf,
            lockstep: c.is_some(),
            members: c.map(|c| c.member_names()).unwrap_or_default(),
            missing: c.map(|c| c.missing()).unwrap_or_default(),
            steps,
            late_answers: c.map(|c| c.late_answers()).unwrap_or(0),
            late_commands,
            collisions: sim.collisions().len() as u32,
            clearance: sim.clearance(),
            min_clearance: sim.min_clearance(),
            trajectory_digest: format!("{:016x}", sim.trajectory_digest()),
            distance_travelled: sim.travelled(),
        })
    }
}
