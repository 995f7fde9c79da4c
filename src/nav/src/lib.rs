//! Navigation for Considerate without ROS: what stage, amcl and move_base do for the
//! thesis, as plain structs stepped by the caller with explicit time (no threads, no wall
//! clock), so tests are deterministic and the ROS nodes in src/ros stay thin.
//!
//! * [`sim`]: Pepper's holonomic base on the occupancy grid, noisy odometry, a laser
//!   shaped like naoqi_driver's, movable obstacles, collisions.
//! * [`amcl`]: KLD-sampling Monte Carlo localization (omni motion model, likelihood
//!   field, augmented MCL recovery, global localization), parameters named as amcl's.
//! * [`costmap`]: costmap_2d-style layered costmap (static, obstacle, inflation).
//! * [`planner`]: A* global planner on the costmap (global_planner's cost model).
//! * [`dwa`]: DWA-style local planner for a holonomic base.
//! * [`navigator`]: move_base's state machine (planning, controlling, clearing,
//!   patience, recovery behaviours, oscillation detection).
//! * [`time`]: comparing stamps a period apart without rounding deciding the branch.
//! * [`closed_loop`]: simulator + localizer + navigator wired together, for tests and
//!   the `nav_bench` binary.
//!
//! The algorithms, their parameters (named as amcl's, costmap_2d's, global_planner's,
//! dwa_local_planner's and move_base's) and the API the ROS nodes wrap are described in
//! the crate's README.md.
//!
//! Frames: `map` (the occupancy grid's), `odom` (the simulator's odometry), and the robot
//! at base_footprint; the laser is reported in base_footprint like naoqi_driver does.

pub mod amcl;
pub mod closed_loop;
pub mod costmap;

pub mod dwa;
pub mod error;
pub mod explore;
pub mod footprint;
pub mod geometry;
pub mod navigator;
pub mod odom_history;
pub mod param_source;
pub mod pepper;
pub mod planner;
pub mod reconfigure;
pub mod rng;
pub mod scan;
pub mod sim;
pub mod slam;
pub mod teleop;
pub mod time;

pub use considerate_map::distance;
pub use error::{Error, Result};
pub use geometry::{Pose2D, Twist};
pub use scan::LaserScan;
