//! Local planner parameters, named as dwa_local_planner's.
use crate::pepper;

#[derive(Debug, Clone, PartialEq)]
pub struct DwaParams {
    pub max_vel_x: f64,
    pub min_vel_x: f64,
    pub max_vel_y: f64,
    pub min_vel_y: f64,
    pub max_vel_trans: f64,
    /// below this speed (and min_vel_theta) a sample counts as standing still and is skipped
    pub min_vel_trans: f64,
    pub max_vel_theta: f64,
    pub min_vel_theta: f64,
    pub acc_lim_x: f64,
    pub acc_lim_y: f64,
    pub acc_lim_theta: f64,
    pub sim_time: f64,
    pub sim_granularity: f64,
    pub angular_sim_granularity: f64,
    /// the control period the dynamic window is computed for (1 / controller_frequency)
    pub sim_period: f64,
    pub vx_samples: usize,
    pub vy_samples: usize,
    pub vth_samples: usize,
    pub path_distance_bias: f64,
    pub goal_distance_bias: f64,
    pub occdist_scale: f64,
    pub forward_point_distance: f64,
    pub xy_goal_tolerance: f64,
    pub yaw_goal_tolerance: f64,
    pub trans_stopped_vel: f64,
    pub theta_stopped_vel: f64,
    /// side of the square local window the distance maps cover, m (local costmap size)
    pub local_window: f64,
}

impl Default for DwaParams {
    /// dwa_local_planner's defaults for the weights, samples, simulation and tolerances;
    /// Pepper's limits for the velocities and accelerations.
    fn default() -> Self {
        DwaParams {
            max_vel_x: pepper::MAX_VEL_XY,
            min_vel_x: -0.1,
            max_vel_y: pepper::MAX_VEL_XY,
            min_vel_y: -pepper::MAX_VEL_XY,
            max_vel_trans: pepper::MAX_VEL_XY,
            min_vel_trans: 0.05,
            max_vel_theta: pepper::MAX_VEL_THETA,
            min_vel_theta: 0.1,
            acc_lim_x: pepper::ACC_LIM_XY,
            acc_lim_y: pepper::ACC_LIM_XY,
            acc_lim_theta: pepper::ACC_LIM_THETA,
            sim_time: 1.7,
            sim_granularity: 0.025,
            angular_sim_granularity: 0.1,
            sim_period: 0.1,
            vx_samples: 3,
            vy_samples: 10,
            vth_samples: 20,
            path_distance_bias: 32.0,
            goal_distance_bias: 24.0,
            occdist_scale: 0.01,
            forward_point_distance: 0.325,
            xy_goal_tolerance: 0.1,
            yaw_goal_tolerance: 0.1,
            trans_stopped_vel: 0.1,
            theta_stopped_vel: 0.1,
            local_window: 4.0,
        }
    }
}
