//! Navigator parameters, named as move_base's; the costmap, global and local planner keep
//! their own parameter structs.
use crate::costmap::CostmapParams;
use crate::dwa::DwaParams;
use crate::footprint::Footprint;
use crate::navigator::recovery::RecoveryBehavior;
use crate::navigator::MonitorParams;
use crate::param_source::ParamSource;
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

    /// Pepper's parameters (`pepper`) with what `src` sets, by the names of move_base's
    /// node: move_base's own, costmap_2d's under `global_costmap/`, global_planner's under
    /// `GlobalPlanner/`, dwa_local_planner's under `DWAPlannerROS/`, the collision monitor's
    /// under `collision_monitor/`. The controller runs at 0.5 Hz at least; sample counts are
    /// at least 1; lethal_cost is 1..254.
    pub fn read(src: &dyn ParamSource, footprint: Footprint) -> Self {
        let d = NavParams::pepper();
        let (c, p, w) = (&d.costmap, &d.planner, &d.dwa);
        let gc = |n: &str, v: f64| src.f64(&format!("global_costmap/{n}"), v);
        let gcb = |n: &str, v: bool| src.bool(&format!("global_costmap/{n}"), v);
        // a layer's parameter under the layer (costmap_2d's plugins), else the costmap's
        // own (its pre-plugin names)
        let layer = |l: &str, n: &str, v: f64| gc(&format!("{l}/{n}"), gc(n, v));
        let layer_b = |l: &str, n: &str, v: bool| gcb(&format!("{l}/{n}"), gcb(n, v));
        let gp = |n: &str, v: f64| src.f64(&format!("GlobalPlanner/{n}"), v);
        let dw = |n: &str, v: f64| src.f64(&format!("DWAPlannerROS/{n}"), v);
        let du = |n: &str, v: usize| src.count(&format!("DWAPlannerROS/{n}"), v);
        NavParams {
            planner_frequency: src.f64("planner_frequency", d.planner_frequency),
            controller_frequency: src.f64("controller_frequency", d.controller_frequency).max(0.5),
            planner_patience: src.f64("planner_patience", d.planner_patience),
            controller_patience: src.f64("controller_patience", d.controller_patience),
            max_planning_retries: src.i32("max_planning_retries", d.max_planning_retries),
            oscillation_timeout: src.f64("oscillation_timeout", d.oscillation_timeout),
            oscillation_distance: src.f64("oscillation_distance", d.oscillation_distance),
            conservative_reset_dist: src.f64("conservative_reset_dist", d.conservative_reset_dist),
            clearing_rotation_allowed: src
                .bool("clearing_rotation_allowed", d.clearing_rotation_allowed),
            recovery_behavior_enabled: src
                .bool("recovery_behavior_enabled", d.recovery_behavior_enabled),
            circumscribed_radius: gc("circumscribed_radius", d.circumscribed_radius),
            monitor: MonitorParams {
                footprint,
                margin: src.f64("collision_monitor/margin", d.monitor.margin),
                reaction_time: src.f64("collision_monitor/reaction_time", d.monitor.reaction_time),
                ..d.monitor.clone()
            },
            costmap: CostmapParams {
                robot_radius: gc("robot_radius", c.robot_radius),
                inflation_radius: layer("inflation_layer", "inflation_radius", c.inflation_radius),
                cost_scaling_factor: layer(
                    "inflation_layer",
                    "cost_scaling_factor",
                    c.cost_scaling_factor,
                ),
                obstacle_range: layer("obstacle_layer", "obstacle_range", c.obstacle_range),
                raytrace_range: layer("obstacle_layer", "raytrace_range", c.raytrace_range),
                track_unknown_space: gcb("track_unknown_space", c.track_unknown_space),
                footprint_clearing_enabled: layer_b(
                    "obstacle_layer",
                    "footprint_clearing_enabled",
                    c.footprint_clearing_enabled,
                ),
                static_layer_enabled: gcb("static_layer/enabled", c.static_layer_enabled),
                ..c.clone()
            },
            planner: PlannerParams {
                lethal_cost: src
                    .i32("GlobalPlanner/lethal_cost", p.lethal_cost as i32)
                    .clamp(1, 254) as u8,
                neutral_cost: gp("neutral_cost", p.neutral_cost),
                cost_factor: gp("cost_factor", p.cost_factor),
                default_tolerance: gp("default_tolerance", p.default_tolerance),
                allow_unknown: src.bool("GlobalPlanner/allow_unknown", p.allow_unknown),
                escape_clearance: p.escape_clearance,
            },
            dwa: DwaParams {
                max_vel_x: dw("max_vel_x", w.max_vel_x),
                min_vel_x: dw("min_vel_x", w.min_vel_x),
                max_vel_y: dw("max_vel_y", w.max_vel_y),
                min_vel_y: dw("min_vel_y", w.min_vel_y),
                max_vel_trans: dw("max_vel_trans", w.max_vel_trans),
                min_vel_trans: dw("min_vel_trans", w.min_vel_trans),
                max_vel_theta: dw("max_vel_theta", w.max_vel_theta),
                min_vel_theta: dw("min_vel_theta", w.min_vel_theta),
                acc_lim_x: dw("acc_lim_x", w.acc_lim_x),
                acc_lim_y: dw("acc_lim_y", w.acc_lim_y),
                acc_lim_theta: dw("acc_lim_theta", w.acc_lim_theta),
                sim_time: dw("sim_time", w.sim_time),
                sim_granularity: dw("sim_granularity", w.sim_granularity),
                angular_sim_granularity: dw("angular_sim_granularity", w.angular_sim_granularity),
                vx_samples: du("vx_samples", w.vx_samples),
                vy_samples: du("vy_samples", w.vy_samples),
                vth_samples: du("vth_samples", w.vth_samples),
                path_distance_bias: dw("path_distance_bias", w.path_distance_bias),
                goal_distance_bias: dw("goal_distance_bias", w.goal_distance_bias),
                occdist_scale: dw("occdist_scale", w.occdist_scale),
                forward_point_distance: dw("forward_point_distance", w.forward_point_distance),
                xy_goal_tolerance: dw("xy_goal_tolerance", w.xy_goal_tolerance),
                yaw_goal_tolerance: dw("yaw_goal_tolerance", w.yaw_goal_tolerance),
                trans_stopped_vel: dw("trans_stopped_vel", w.trans_stopped_vel),
                theta_stopped_vel: dw("theta_stopped_vel", w.theta_stopped_vel),
                ..w.clone()
            },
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::param_source::{Defaults, ParamList};

    #[test]
    fn nothing_set_is_peppers_with_the_footprint_given() {
        let fp = Footprint { radius: 0.3, offset_x: 0.0, offset_y: 0.0 };
        let p = NavParams::read(&Defaults, fp);
        assert_eq!(p.monitor.footprint, fp);
        let pepper = NavParams::pepper();
        assert_eq!(NavParams { monitor: pepper.monitor.clone(), ..p }, pepper);
    }

    #[test]
    fn names_are_move_bases_and_values_are_clamped() {
        let src = ParamList::new(&[
            ("controller_frequency", 0.1),
            ("global_costmap/robot_radius", 0.3),
            ("global_costmap/track_unknown_space", 1.0),
            ("GlobalPlanner/lethal_cost", 999.0),
            ("DWAPlannerROS/vx_samples", 0.0),
            ("DWAPlannerROS/max_vel_x", 0.2),
            ("collision_monitor/margin", 0.08),
            ("max_planning_retries", 3.0),
        ]);
        let p = NavParams::read(&src, Footprint::default());
        assert_eq!(p.controller_frequency, 0.5);
        assert_eq!((p.costmap.robot_radius, p.costmap.track_unknown_space), (0.3, true));
        assert_eq!(p.planner.lethal_cost, 254);
        assert_eq!(p.dwa.vx_samples, 1);
        assert_eq!(p.dwa.max_vel_x, 0.2);
        assert_eq!(p.monitor.margin, 0.08);
        assert_eq!(p.max_planning_retries, 3);
        // what is not a parameter stays Pepper's
        assert_eq!(p.dwa.sim_period, NavParams::pepper().dwa.sim_period);
    }
}
