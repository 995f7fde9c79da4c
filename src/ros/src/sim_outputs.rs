//! What pepper_sim publishes: each step's state that the loop's members read (odometry, tf,
//! ground truth, scans; counted for lockstep), /clock, the events of considerate_nav's
//! SimNode (log lines, `~collision`, `~obstacles`) and `~status` once per simulated second.
use crate::error::Result;
use crate::lockstep::{Counted, Loop};
use crate::nav_common::*;
use crate::node::{advertise, advertise_latched};
use crate::publish::SendLogged;
use crate::sim_inputs::markers;
use considerate_nav::sim::{Coordinator, SimEvent, SimNode, StepState};
use considerate_nav::time;
use rosrust_msg::considerate_msgs::SimStatus;
use rosrust_msg::visualization_msgs::MarkerArray;
use rosrust_msg::{geometry_msgs, nav_msgs, rosgraph_msgs, sensor_msgs, tf2_msgs};
use std::time::Instant;

pub struct SimPubs {
    odom: Counted<nav_msgs::Odometry>,
    ground_truth: Counted<nav_msgs::Odometry>,
    scan: Counted<sensor_msgs::LaserScan>,
    tf: Counted<tf2_msgs::TFMessage>,
    /// when the simulator owns the clock
    clock: Option<rosrust::Publisher<rosgraph_msgs::Clock>>,
    collision: rosrust::Publisher<geometry_msgs::PoseStamped>,
    pub status: rosrust::Publisher<SimStatus>,
    obstacles: rosrust::Publisher<MarkerArray>,
    odom_frame: String,
    base_frame: String,
}

impl SimPubs {
    pub fn advertise(lp: &Loop, clock: bool, odom_frame: &str, base_frame: &str) -> Result<Self> {
        Ok(SimPubs {
            clock: if clock { Some(advertise("/clock", 1)?) } else { None },
            odom: lp.publish("odom", 100)?,
            ground_truth: lp.publish("base_pose_ground_truth", 100)?,
            scan: lp.publish("scan", 100)?,
            tf: lp.publish("/tf", 100)?,
            collision: advertise("~collision", 10)?,
            status: advertise("~status", 10)?,
            obstacles: advertise_latched("~obstacles", 1)?,
            odom_frame: odom_frame.to_string(),
            base_frame: base_frame.to_string(),
        })
    }

    /// /clock at `t` (when the simulator owns the clock).
    pub fn clock(&self, t: rosrust::Time) {
        if let Some(p) = &self.clock {
            p.send_logged(rosgraph_msgs::Clock { clock: t });
        }
    }

    /// Odometry, tf odom -> base, ground truth and the scan (if due, with its period), each
    /// counted for the lockstep members (`c`) once sent.
    pub fn state(
        &self,
        s: &StepState,
        stamp: rosrust::Time,
        scan_period: f64,
        mut c: Option<&mut Coordinator>,
    ) {
        let mut sent = |topic: &str, r: rosrust::error::Result<()>| match r {
            Ok(()) => {
                if let Some(c) = c.as_deref_mut() {
                    c.published(topic);
                }
            }
            Err(e) => crate::publish::report(topic, &e),
        };
        let (odom_frame, base_frame) = (&self.odom_frame, &self.base_frame);
        let mut msg = nav_msgs::Odometry {
            header: header(odom_frame, stamp),
            child_frame_id: base_frame.to_string(),
            ..Default::default()
        };
        msg.pose.pose = ros_pose(&s.odom, 0.0);
        msg.twist.twist = ros_twist(&s.velocity);
        sent(self.odom.topic(), self.odom.send(msg.clone()));
        let tf = tf_message(transform(odom_frame, base_frame, stamp, &s.odom, 0.0));
        sent(self.tf.topic(), self.tf.send(tf));
        msg.header.frame_id = "map".into();
        msg.pose.pose = ros_pose(&s.ground_truth, 0.0);
        sent(self.ground_truth.topic(), self.ground_truth.send(msg));
        if let Some(scan) = &s.scan {
            let m = ros_scan(scan, base_frame, stamp, scan_period);
            sent(self.scan.topic(), self.scan.send(m));
        }
    }

    /// Say and publish what a command or a step gave; `stamp`: the step's time.
    pub fn events(&self, events: Vec<SimEvent>, stamp: rosrust::Time) {
        for e in events {
            match e {
                SimEvent::Info(t) => {
                    rosrust::ros_info!("pepper_sim: {t}");
                }
                SimEvent::Warn(t) => {
                    rosrust::ros_warn!("pepper_sim: {t}");
                }
                SimEvent::Obstacles(list) => self.obstacles.send_logged(markers(&list, stamp)),
                SimEvent::Collision { pose, time } => {
                    let header = header("map", time_from_sec(time));
                    let pose = ros_pose(&pose, 0.0);
                    self.collision.send_logged(geometry_msgs::PoseStamped { header, pose });
                }
            }
        }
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

    /// The status when a simulated second has passed since the last one; `c`: the lockstep
    /// loop's bookkeeping.
    pub fn due(&mut self, node: &SimNode, c: Option<&Coordinator>) -> Option<SimStatus> {
        let now = node.now();
        if !time::reached(now, self.next) {
            return None;
        }
        self.next = now + 1.0;
        let wall = self.last.1.elapsed().as_secs_f64();
        let rtf = if wall > 0.0 { (now - self.last.0) / wall } else { 0.0 };
        self.last = (now, Instant::now());
        let sim = node.sim();
        Some(SimStatus {
            header: header("map", time_from_sec(now)),
            real_time_factor: rtf,
            lockstep: c.is_some(),
            members: c.map(|c| c.member_names()).unwrap_or_default(),
            missing: c.map(|c| c.missing()).unwrap_or_default(),
            steps: node.steps(),
            late_answers: c.map(|c| c.late_answers()).unwrap_or(0),
            late_commands: node.late_commands(),
            collisions: sim.collisions().len() as u32,
            clearance: sim.clearance(),
            min_clearance: sim.min_clearance(),
            trajectory_digest: format!("{:016x}", sim.trajectory_digest()),
            distance_travelled: sim.travelled(),
        })
    }
}
