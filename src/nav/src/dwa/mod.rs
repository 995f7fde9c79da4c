//! DWA-style local planner for a holonomic base (dwa_local_planner's scheme): sample
//! (vx, vy, vtheta) inside the dynamic window reachable within one control period,
//! forward-simulate each for sim_time at constant velocity, drop trajectories that touch
//! lethal or inscribed cells, and pick the cheapest by
//!
//! ```text
//! path_distance_bias * d_path(end) + goal_distance_bias * d_goal(end)
//!   + occdist_scale * max cost along the trajectory
//!   + path_distance_bias * d_path(forward point) + goal_distance_bias * d_goal(forward point)
//! ```
//!
//! where the distances are in metres (dwa scales its per-cell biases by the costmap
//! resolution, which is the same thing), measured through the costmap around obstacles
//! from the global plan and from the local goal (the last plan point inside the local
//! window), and the forward point lies forward_point_distance ahead of the end pose, which
//! turns the robot to face along the path. Within xy_goal_tolerance of the goal the
//! planner latches, stops and turns in place to the goal's heading.

pub mod distance_map;
pub mod local_planner;
pub mod params;

pub use local_planner::{LocalPlanner, SearchClouds, Trajectory};
pub use params::DwaParams;
