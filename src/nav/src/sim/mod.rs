//! Simulator core: Pepper's holonomic base on an occupancy grid, stepped with explicit time.
//!
//! * [`world`]: the static map as the simulator sees it (solid cells + distance field).
//! * [`obstacles`]: movable circles and boxes, with ray and distance queries.
//! * [`laser`]: a ray-caster shaped like naoqi_driver's laser (or denser).
//! * [`simulator`]: velocity limits, acceleration limits, collisions, noisy odometry,
//!   clearance and a trajectory digest.
//! * [`lockstep`]: the step handshake's bookkeeping (docs/ros.md, "Lockstep").
//! * [`governor`]: the free-running clock's real-time factor, and pacing steps to it.
//! * [`sim_node`]: pepper_sim's loop without ROS (clock, scans due, commands, events).

pub mod governor;
pub mod laser;
pub mod lockstep;
pub mod obstacles;
pub mod sim_node;
pub mod simulator;
pub mod world;

pub use governor::{Governor, Pacer};
pub use laser::LaserParams;
pub use lockstep::{Coordinator, Counts, InputTracker, Turn, Wake};
pub use obstacles::{ObstacleId, Shape};
pub use sim_node::{SimClock, SimCommand, SimEvent, SimLoopParams, SimNode, StepState};
pub use simulator::{Collision, SimParams, Simulator};
pub use world::StaticWorld;
