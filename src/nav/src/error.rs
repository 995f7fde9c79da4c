//! The crate's one error type. Every text says what was refused and why, with the numbers
//! involved; the ROS nodes log it or put it in a goal's status text as it is (the rostests
//! look for some of these words: "off the map", "inside an obstacle", "non-finite",
//! "invalid quaternion").
use crate::footprint::BASE_HEIGHT;
use crate::geometry::Twist;
use crate::navigator::GoalStatus;
use crate::sim::Shape;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    // the footprint (footprint::from_urdf)
    #[error("the URDF cannot be read: {0}")]
    UrdfUnreadable(String),
    #[error("the URDF has no vertical collision cylinder within {BASE_HEIGHT} m of the floor to take as the base's footprint")]
    NoBaseCylinder,

    // the simulator
    #[error("ignoring cmd_vel with a non-finite value ({0:?}); stopping")]
    NonFiniteCommand(Twist),
    #[error("ignoring obstacle with non-finite or non-positive size: {0:?}")]
    InvalidObstacle(Shape),

    // the localizer and amcl's node
    /// what had the non-finite value: "odometry", "initial pose"
    #[error("ignoring {0} with a non-finite value")]
    NonFinite(&'static str),
    #[error("ignoring initial pose ({x:.2}, {y:.2}): not on a free cell of the map")]
    InitialPoseOffMap { x: f64, y: f64 },
    #[error("ignoring initial pose in frame '{frame}'; it must be '{global}'")]
    InitialPoseFrame { frame: String, global: String },
    #[error("ignoring initial pose with NaN or an invalid quaternion")]
    InvalidInitialPose,
    #[error("ignoring initial pose with {0} covariance values")]
    InitialCovariance(usize),
    #[error("ignoring scan: {0}")]
    InvalidScan(String),
    #[error("no odometry within {0} s of the scan; scan ignored")]
    NoOdometryAtScan(f64),
    #[error("scan with {got} beams, the laser had {expected}; ignored (amcl needs a constant beam count)")]
    BeamCountChanged { got: usize, expected: usize },

    // the global planner
    #[error("start or goal has a non-finite coordinate")]
    NonFinitePlanRequest,
    #[error("the robot ({x:.2}, {y:.2}) is off the costmap")]
    StartOffMap { x: f64, y: f64 },
    #[error("the goal ({x:.2}, {y:.2}) is off the map")]
    GoalOffMap { x: f64, y: f64 },
    /// the goal is on a lethal cell of the static map (a wall, furniture)
    #[error("the goal ({x:.2}, {y:.2}) is inside an obstacle of the map")]
    GoalInObstacle { x: f64, y: f64 },
    /// nothing reachable within default_tolerance of the goal; `closest`: how far the
    /// closest reachable point is from it (infinite: nothing is reachable)
    #[error("{}", no_path_text(*closest))]
    NoPath { closest: f64 },

    // the local planner
    #[error("the local planner has no plan")]
    NoPlan,
    /// every sampled trajectory hits an obstacle or leaves the reachable window
    #[error("no valid trajectory: every sampled velocity hits an obstacle")]
    NoValidTrajectory,

    // move_base's goals and services
    /// the navigator did not take the goal; the status (REJECTED or ABORTED) says why
    #[error("{}", .0.text())]
    GoalRefused(GoalStatus),
    #[error(
        "Aborting on goal because it was sent with an invalid quaternion or a non-finite position"
    )]
    InvalidGoalPose,
    #[error("goal in frame '{odom}' but no transform {global} -> {odom} yet")]
    NoOdomTransform { global: String, odom: String },
    #[error("goal frame '{frame}' unknown: goals must be in '{global}' or '{odom}'")]
    UnknownGoalFrame { frame: String, global: String, odom: String },
    #[error("no robot pose yet (tf map -> odom and odom)")]
    NoRobotPose,
    /// which end of a plan request: "start", "goal"
    #[error("{0} has NaN or an invalid quaternion")]
    InvalidPlanPose(&'static str),
}

fn no_path_text(closest: f64) -> String {
    if closest.is_finite() {
        format!("no path to the goal: the closest reachable point is {closest:.2} m from it")
    } else {
        "no path to the goal: nothing is reachable from the robot".to_string()
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texts_name_what_and_why() {
        assert_eq!(
            Error::NoPath { closest: 0.456 }.to_string(),
            "no path to the goal: the closest reachable point is 0.46 m from it"
        );
        assert_eq!(
            Error::NoPath { closest: f64::INFINITY }.to_string(),
            "no path to the goal: nothing is reachable from the robot"
        );
        assert_eq!(
            Error::GoalOffMap { x: 40.0, y: 3.0 }.to_string(),
            "the goal (40.00, 3.00) is off the map"
        );
        let refused = Error::GoalRefused(GoalStatus::Rejected("goal (NaN, 0, 0)".into()));
        assert_eq!(refused.to_string(), "goal (NaN, 0, 0)");
        assert!(Error::NoBaseCylinder.to_string().contains("within 0.4 m of the floor"));
    }
}
