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
}

impl Rotation {
    pub fn start(pose: &Pose2D) -> Self {
        Rotation { last_yaw: pose.theta, turned: 0.0 }
    }

    /// The command for this period, or None once the full turn is done.
    pub fn step(
        &mut self,
        pose: &Pose2D,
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
        let mut r = Rotation::start(&Pose2D::new(0.0, 0.0, 3.0));
        let mut yaw = 3.0;
        let mut steps = 0;
        while let Some(t) = r.step(&Pose2D::new(0.0, 0.0, yaw), 1.0, 0.4, 1.5, 0.1) {
            assert!(t.wz >= 0.4 && t.wz <= 1.0 && t.vx == 0.0);
            yaw = crate::geometry::normalize_angle(yaw + t.wz * 0.1);
            steps += 1;
            assert!(steps < 200);
        }
        assert!(steps > 62, "{steps}"); // at most 1 rad/s for 2 pi rad
    }
}
