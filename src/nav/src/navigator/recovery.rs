//! Recovery behaviours: clearing the costmap's obstacle layer outside a square around the
//! robot (clear_costmap_recovery), and turning once in place so the laser sees all round
//! (rotate_recovery).
use crate::geometry::{angle_diff, Pose2D, Twist};

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RecoveryBehavior {
    /// forget obstacles outside the square of this side centred on the robot
    ClearCostmap { reset_distance: f64 },
    /// one full turn in place
    Rotate,
}

impl RecoveryBehavior {
    /// move_base's names for the default behaviours.
    pub fn name(&self, reset_distance_conservative: f64) -> &'static str {
        match self {
            RecoveryBehavior::ClearCostmap { reset_distance }
                if *reset_distance == reset_distance_conservative =>
            {
                "conservative_reset"
            }
            RecoveryBehavior::ClearCostmap { .. } => "aggressive_reset",
            RecoveryBehavior::Rotate => "rotate_recovery",
        }
    }
}

/// A rotation in progress: counts the yaw turned so far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    last_yaw: f64,
    turned: f64,
    /// when the rotation last turned by `STALL_ANGLE`, and how far it had turned then
    progress_at: f64,
    progress_turned: f64,
}

/// A rotation that turns less than this (rad) in `STALL_TIME` (s) is over: the base does
/// not turn (the collision monitor holds it where turning would bring the footprint, which
/// is not centred on base_footprint, closer to a wall), and move_base's rotate_recovery
/// also ends a turn it cannot make instead of waiting for it.
const STALL_ANGLE: f64 = 0.05;
const STALL_TIME: f64 = 3.0;

impl Rotation {
    pub fn start(pose: &Pose2D, now: f64) -> Self {
        Rotation { last_yaw: pose.theta, turned: 0.0, progress_at: now, progress_turned: 0.0 }
    }

    /// The command for this period at time `now` (s), or None once the full turn is done
    /// or the robot has stopped turning.
    pub fn step(
        &mut self,
        pose: &Pose2D,
        now: f64,
        max_vel_theta: f64,
        min_vel_theta: f64,
        acc_lim_theta: f64,
        tolerance: f64,
    ) -> Option<Twist> {
        self.turned += angle_diff(pose.theta, self.last_yaw).abs();
        self.last_yaw = pose.theta;
        let left = std::f64::consts::TAU - self.turned;
        if left <= tolerance {
            return None;
        }
        if self.turned - self.progress_turned >= STALL_ANGLE {
            (self.progress_at, self.progress_turned) = (now, self.turned);
        } else if crate::time::exceeded(now - self.progress_at, STALL_TIME) {
            return None;
        }
        // slow down in time to stop after one turn
        let w = (2.0 * acc_lim_theta * left).sqrt().min(max_vel_theta).max(min_vel_theta);
        Some(Twist::new(0.0, 0.0, w))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_ends_after_one_turn() {
        let mut r = Rotation::start(&Pose2D::new(0.0, 0.0, 3.0), 0.0);
        let mut yaw = 3.0;
        let mut steps = 0;
        while let Some(t) =
            r.step(&Pose2D::new(0.0, 0.0, yaw), steps as f64 * 0.1, 1.0, 0.4, 1.5, 0.1)
        {
            assert!(t.wz >= 0.4 && t.wz <= 1.0 && t.vx == 0.0);
            yaw = crate::geometry::normalize_angle(yaw + t.wz * 0.1);
            steps += 1;
            assert!(steps < 200);
        }
        assert!(steps > 62, "{steps}"); // at most 1 rad/s for 2 pi rad
    }

    #[test]
    fn a_rotation_the_base_does_not_make_ends() {
        let held = Pose2D::new(0.0, 0.0, 1.0);
        let mut r = Rotation::start(&held, 10.0);
        // turning slowly is turning: 0.05 rad every 2 s keeps it going
        let mut yaw = 1.0;
        for k in 1..=10 {
            yaw += 0.05;
            let t = 10.0 + 2.0 * k as f64;
            assert!(r.step(&Pose2D::new(0.0, 0.0, yaw), t, 1.0, 0.4, 1.5, 0.1).is_some());
        }
        // held still: over once 3 s have passed without turning
        let held = Pose2D::new(0.0, 0.0, yaw);
        assert!(r.step(&held, 32.0, 1.0, 0.4, 1.5, 0.1).is_some());
        assert!(r.step(&held, 33.5, 1.0, 0.4, 1.5, 0.1).is_none());
    }
}
