//! SLAM with slam_gmapping's interface, for the project's own backend: a log-odds occupancy
//! grid that grows with the scans ([`log_odds`]), correlative scan matching against it with
//! the odometry as prior ([`matcher`]), and the front end that decides when a scan is matched
//! and put into the map ([`mapper`]), the pose graph with loop closure behind it
//! ([`pose_graph`], [`loop_closure`]), and the node's timing without ROS ([`slam_node`]). Parameters by gmapping's names (`mapper::SlamParams`).

pub mod log_odds;
pub mod loop_closure;
pub mod mapper;
pub mod matcher;
pub mod pose_graph;
pub mod slam_node;

pub use log_odds::LogOddsGrid;
pub use mapper::{LoopClosure, Mapper, SlamParams, Update};
pub use slam_node::{SlamNode, SlamOutput};
