//! The last line of defence between the local planner and the base (the role of a collision
//! monitor): the newest laser points, the footprint disc plus the safety margin, and the
//! command rolled out over the time the base needs to stop. A command whose roll-out would
//! bring the footprint closer than `margin` to a point is scaled down until it does not (or,
//! already closer, until it does not get closer); none is left: stop.
//!
//! It knows only the scans, kept in the odometry frame (the navigator gives it odometry
//! poses), so a localization error, or a correction of it, cannot fool it the way it fools
//! a check against the map.
use crate::footprint::Footprint;
use crate::geometry::{integrate, Pose2D, Twist};
use crate::scan::{Beam, LaserScan};
use crate::time;

#[derive(Debug, Clone, PartialEq)]
pub struct MonitorParams {
    pub footprint: Footprint,
    /// clearance to keep, m
    pub margin: f64,
    /// the base's deceleration, m/s² and rad/s² (the roll-out covers the stop)
    pub acc_lim_trans: f64,
    /// extra look-ahead beyond the stopping time, s (a control period and the latency)
    pub reaction_time: f64,
    /// laser points older than this are forgotten, s
    pub memory: f64,
}

impl Default for MonitorParams {
    fn default() -> Self {
        MonitorParams {
            footprint: Footprint::default(),
            margin: crate::pepper::SAFETY_MARGIN,
            acc_lim_trans: crate::pepper::ACC_LIM_XY,
            reaction_time: 0.3,
            memory: 1.0,
        }
    }
}

/// What the monitor did to a command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    Pass,
    /// scaled to this share of the planner's command
    Slowed(f64),
    Stopped,
}

#[derive(Debug, Clone)]
pub struct CollisionMonitor {
    params: MonitorParams,
    /// laser points in the frame the poses are given in, with their scan time
    points: Vec<(f64, f64, f64)>,
}

const SCALES: [f64; 5] = [1.0, 0.7, 0.45, 0.25, 0.1];

impl CollisionMonitor {
    pub fn new(params: MonitorParams) -> Self {
        CollisionMonitor { params, points: vec![] }
    }

    pub fn params(&self) -> &MonitorParams {
        &self.params
    }

    /// A scan taken at `pose` at time `now`: its hits join the memory (older points, and
    /// those of an earlier scan with the same stamp, leave).
    pub fn add_scan(&mut self, now: f64, pose: &Pose2D, scan: &LaserScan) {
        let memory = self.params.memory;
        self.points.retain(|p| !time::exceeded(now - p.2, memory) && time::exceeded(now, p.2));
        for i in 0..scan.ranges.len() {
            if let Beam::Hit(r) = scan.beam(i) {
                let a = pose.theta + scan.angle(i);
                self.points.push((pose.x + r * a.cos(), pose.y + r * a.sin(), now));
            }
        }
    }

    pub fn forget(&mut self) {
        self.points.clear();
    }

    /// The footprint's clearance to the remembered points at `pose`.
    pub fn clearance(&self, pose: &Pose2D) -> f64 {
        let fp = &self.params.footprint;
        let (c, s) = (pose.theta.cos(), pose.theta.sin());
        let (cx, cy) = (
            pose.x + c * fp.offset_x - s * fp.offset_y,
            pose.y + s * fp.offset_x + c * fp.offset_y,
        );
        self.points.iter().map(|p| (p.0 - cx).hypot(p.1 - cy)).fold(f64::INFINITY, f64::min)
            - fp.radius
    }

    /// The smallest clearance along the command's roll-out from `pose` (constant velocity
    /// for the stopping time plus the reaction time).
    fn rollout_clearance(&self, pose: &Pose2D, cmd: &Twist) -> f64 {
        let horizon = cmd.speed() / self.params.acc_lim_trans.max(1e-3) + self.params.reaction_time;
        let steps = (horizon / 0.05).ceil().max(1.0) as usize;
        let dt = horizon / steps as f64;
        (1..=steps)
            .map(|k| self.clearance(&integrate(pose, cmd, dt * k as f64)))
            .fold(f64::INFINITY, f64::min)
    }

    /// The command to send instead of `cmd` at `pose`.
    pub fn check(&self, pose: &Pose2D, cmd: &Twist) -> (Twist, Verdict) {
        if self.points.is_empty() || (cmd.speed() < 1e-9 && cmd.wz.abs() < 1e-9) {
            return (*cmd, Verdict::Pass);
        }
        let now = self.clearance(pose);
        for &s in &SCALES {
            let c = Twist::new(cmd.vx * s, cmd.vy * s, cmd.wz * s);
            let ahead = self.rollout_clearance(pose, &c);
            // never into the margin; within 1 cm of it, sliding along a wall may lose up to
            // 1 cm to the gaps between beams (a wall looks scalloped) but not the margin;
            // already inside (a localization jump), only what does not close in
            let m = self.params.margin;
            let ok = ahead >= m + 0.01 || ahead >= now || (ahead >= now - 0.01 && ahead >= m);
            if ok {
                return (c, if s == 1.0 { Verdict::Pass } else { Verdict::Slowed(s) });
            }
        }
        (Twist::ZERO, Verdict::Stopped)
    }
}

/// A straight wall across the front, `dist` ahead, 61 beams over +-120 degrees (tests).
#[cfg(test)]
pub(crate) fn wall_scan(dist: f64) -> LaserScan {
    // a straight wall across the front, `dist` ahead, 61 beams over +-120 degrees
    let n = 61;
    let angle_min: f64 = -2.0944;
    let inc = 2.0 * 2.0944 / n as f64;
    let ranges = (0..n)
        .map(|i| {
            let a = angle_min + inc * i as f64;
            if a.cos() > 0.05 {
                (dist / a.cos()).min(3.5) as f32
            } else {
                f32::INFINITY
            }
        })
        .collect();
    LaserScan { angle_min, angle_increment: inc, range_min: 0.1, range_max: 3.0, ranges }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_free_commands_slows_near_and_stops_at_the_margin() {
        let mut m = CollisionMonitor::new(MonitorParams::default());
        let at = Pose2D::default();
        m.add_scan(0.0, &at, &wall_scan(2.0));
        let fast = Twist::new(0.35, 0.0, 0.0);
        assert_eq!(m.check(&at, &fast), (fast, Verdict::Pass));
        // 0.55 m to the wall: the disc's front is 0.225 m ahead of base_footprint, 0.325 m of
        // room; at 0.35 m/s the stop and reaction take 0.69 m: slower
        m.forget();
        m.add_scan(0.0, &at, &wall_scan(0.55));
        let (c, v) = m.check(&at, &fast);
        assert!(matches!(v, Verdict::Slowed(_)), "{v:?}");
        assert!(c.vx < fast.vx && c.vx > 0.0);
        // at the margin: forward stops, backing off and turning away pass
        m.forget();
        m.add_scan(0.0, &at, &wall_scan(0.225 + 0.055));
        assert_eq!(m.check(&at, &fast).1, Verdict::Stopped);
        let back = Twist::new(-0.2, 0.0, 0.0);
        assert_eq!(m.check(&at, &back), (back, Verdict::Pass));
        // sideways along the wall does not get closer
        let side = Twist::new(0.0, 0.2, 0.0);
        assert_eq!(m.check(&at, &side).1, Verdict::Pass);
        // deep inside the margin (a localization error pushed it there): moving away passes,
        // so the robot can never be locked in
        m.forget();
        m.add_scan(0.0, &at, &wall_scan(0.225 + 0.01));
        assert_eq!(m.check(&at, &side).1, Verdict::Stopped);
        assert_eq!(m.check(&at, &back), (back, Verdict::Pass));
    }

    #[test]
    fn remembers_points_for_a_while_in_the_fixed_frame() {
        let mut m = CollisionMonitor::new(MonitorParams::default());
        m.add_scan(0.0, &Pose2D::default(), &wall_scan(0.3));
        // the robot turned its back to the wall (blind there): the memory still has it
        let turned = Pose2D::new(0.0, 0.0, std::f64::consts::PI);
        let backwards = Twist::new(-0.3, 0.0, 0.0);
        assert_eq!(m.check(&turned, &backwards).1, Verdict::Stopped);
        m.add_scan(2.0, &turned, &LaserScan { ranges: vec![f32::INFINITY; 61], ..wall_scan(1.0) });
        assert_eq!(m.check(&turned, &backwards).1, Verdict::Pass, "forgotten after `memory`");
    }
}
