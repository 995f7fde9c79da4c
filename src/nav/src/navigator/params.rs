//! Navigator parameters, named as move_base's; the costmap, global and local planner keep
//! their own parameter structs.
use crate::costmap::CostmapParams;
use crate::dwa::DwaParams;
use crate::navigator::recovery::RecoveryBehavior;
use crate::planner::PlannerParams;

#[derive(Debug, Clone, PartialEq)]
pub struct NavParams {
    /// global replanning rate while controlling, Hz; 0: plan only for a new goal or when
    /// the local planner fails
    pub planner_frequency: f64,
    /// the rate the caller steps the navigator at, Hz (sets the local planner's period)
    pub controller_frequency: f64,
    pub planner_patience: f64,
    pub controller_patience: f64,
    /// -1: retry until planner_patience
    pub max_planning_retries: i32,
    /// 0: no oscillation check
    pub oscillation_timeout: f64,
    pub oscillation_distance: f64,
    pub conservative_reset_dist: f64,
    pub clearing_rotation_allowed: bool,
    pub recovery_behavior_enabled: bool,
    /// the robot's circumscribed radius, m (the aggressive reset clears outside 4 times it)
    pub circumscribed_radius: f64,
    pub costmap: CostmapParams,
    pub planner: PlannerParams,
    pub dwa: DwaParams,
    /// the last-line check on every command (collision_monitor)
    pub monitor: crate::navigator::MonitorParams,
}

impl Default for NavParams {
    /// move_base's defaults.
    fn default() -> Self {
        NavParams {
            planner_frequency: 0.0,
            controller_frequency: 20.0,
            planner_patience: 5.0,
            controller_patience: 15.0,
            max_planning_retries: -1,
            oscillation_timeout: 0.0,
            oscillation_distance: 0.5,
            conservative_reset_dist: 3.0,
            clearing_rotation_allowed: true,
            recovery_behavior_enabled: true,
            circumscribed_radius: 0.46,
            costmap: CostmapParams::default(),
            planner: PlannerParams::default(),
            dwa: DwaParams { sim_period: 1.0 / 20.0, ..DwaParams::default() },
            monitor: crate::navigator::MonitorParams::default(),
        }
    }
}

impl NavParams {
    /// What Considerate runs on Pepper in the household: 10 Hz control (Pepper's laser
    /// rate), replanning at 1 Hz so obstacles the laser finds bend the global plan, a 10 s
    /// oscillation check, and costs tuned for its tight passages (the doors leave a few
    /// centimetres more than the footprint and its margin): inflation falls off twice as fast
    /// (cost_scaling_factor 20) and the global planner weighs it by 1 instead of 3, so
    /// plans take the narrow short cuts the household graph's edge lengths assume, while
    /// the local planner weighs clearance five times more (occdist_scale 0.05) to pass
    /// them in the middle.
    pub fn pepper() -> Self {
        let base = NavParams::default();
        NavParams {
            planner_frequency: 1.0,
            controller_frequency: 10.0,
            oscillation_timeout: 10.0,
            circumscribed_radius: 0.35,
            costmap: CostmapParams { cost_scaling_factor: 20.0, ..base.costmap.clone() },
            planner: PlannerParams { cost_factor: 1.0, ..base.planner.clone() },
            dwa: DwaParams { sim_period: 0.1, occdist_scale: 0.05, ..DwaParams::default() },
            ..base
        }
    }

    /// move_base's default recovery list: conservative reset, rotate, aggressive reset,
    /// rotate (the rotations only with clearing_rotation_allowed).
    pub fn recovery_behaviors(&self) -> Vec<RecoveryBehavior> {
        let mut v =
            vec![RecoveryBehavior::ClearCostmap { reset_distance: self.conservative_reset_dist }];
        if self.clearing_rotation_allowed {
            v.push(RecoveryBehavior::Rotate);
        }
        v.push(RecoveryBehavior::ClearCostmap { reset_distance: 4.0 * self.circumscribed_radius });
        if self.clearing_rotation_allowed {
            v.push(RecoveryBehavior::Rotate);
        }
        v
    }
}
