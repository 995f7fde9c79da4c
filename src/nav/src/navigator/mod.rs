//! move_base's behaviour as a struct stepped by the caller: one [`Navigator::step`] per
//! control period with the robot's map-frame pose and velocity, one
//! [`Navigator::update_scan`] per laser scan.
//!
//! States as move_base's: PLANNING (make a global plan; failing longer than
//! planner_patience goes to CLEARING), CONTROLLING (follow the plan with the local
//! planner; no valid command goes back to PLANNING, and no valid command for longer than
//! controller_patience, or no progress of oscillation_distance within
//! oscillation_timeout, goes to CLEARING), CLEARING (run the next recovery behaviour, then
//! PLANNING; with none left, abort with move_base's reason text).
//!
//! [`MoveBaseNode`] is move_base's node around it: the action server's goals
//! ([`GoalTracker`]), goal frames, and what to publish when.

pub mod collision_monitor;
pub mod goal_tracker;
pub mod move_base_node;
pub mod params;
pub mod recovery;
pub mod state_machine;
pub mod status;

pub use collision_monitor::{CollisionMonitor, MonitorParams, Verdict};
pub use goal_tracker::{GoalTracker, TrackedGoal};
pub use move_base_node::{
    CostmapPublishing, Frames, GoalRequest, MoveBaseNode, MoveBaseOutput, PlanStart,
    RecoveryStarted,
};
pub use params::NavParams;
pub use recovery::RecoveryBehavior;
pub use state_machine::{NavOutput, Navigator};
pub use status::{GoalStatus, NavState, RecoveryTrigger};
