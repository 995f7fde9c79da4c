//! Pepper's base, as far as navigation cares (see shared/reference/pepper.md).
//!
//! The velocity limits are those ALMotion.move accepts for Pepper's omnidirectional base
//! (about 0.35 m/s in x and y, about 1 rad/s in yaw). The acceleration limits are our
//! assumption for a 28 kg robot on three omni wheels that must not tip: gentle on purpose.

/// Max forward/backward and sideways speed, m/s.
pub const MAX_VEL_XY: f64 = 0.35;
/// Max yaw rate, rad/s.
pub const MAX_VEL_THETA: f64 = 1.0;
/// Translational acceleration limit per axis, m/s².
pub const ACC_LIM_XY: f64 = 0.6;
/// Yaw acceleration limit, rad/s².
pub const ACC_LIM_THETA: f64 = 1.5;
/// The base's collision disc (the URDF's bumper ring, `base_collision` of urdf/pepper.urdf:
/// Pepper is 0.48 m deep and 0.425 m wide): radius, m, and its centre's x in base_footprint.
/// `footprint::from_urdf` reads them from the URDF; a test keeps these equal to it.
pub const FOOTPRINT_RADIUS: f64 = 0.245;
pub const FOOTPRINT_OFFSET_X: f64 = -0.02;
/// The disc about base_footprint's origin that holds the footprint in every heading, m.
pub const CIRCUMSCRIBED_RADIUS: f64 = 0.265;
/// The clearance the robot always keeps between its footprint and any obstacle, m: the
/// collision monitor's floor.
pub const SAFETY_MARGIN: f64 = 0.05;
/// The clearance the planners keep, m: the safety margin plus 2 cm for what localization
/// error and the local planner's sampling take from it, so the monitor rarely has to act.
pub const PLANNING_MARGIN: f64 = 0.07;
/// The radius the household map and the costmap keep the robot's centre away from
/// obstacles, m: the circumscribed footprint plus the planning margin (considerate_map's
/// ROBOT_RADIUS; a test keeps them equal).
pub const INSCRIBED_RADIUS: f64 = CIRCUMSCRIBED_RADIUS + PLANNING_MARGIN;

/// naoqi_driver's laser: 61 ranges over +-2.0944 rad (240 deg), frame base_footprint.
pub const LASER_BEAMS: usize = 61;
pub const LASER_ANGLE_MIN: f64 = -2.0944;
pub const LASER_ANGLE_MAX: f64 = 2.0944;
pub const LASER_RANGE_MIN: f64 = 0.1;
pub const LASER_RANGE_MAX: f64 = 3.0;
/// 15 right + 8 blank + 15 front + 8 blank + 15 left: the blank index ranges.
pub const LASER_BLANKS: [std::ops::Range<usize>; 2] = [15..23, 38..46];
/// naoqi_driver's value for a blank beam.
pub const LASER_BLANK_VALUE: f32 = -1.0;
/// naoqi_driver publishes the laser at 10 Hz.
pub const LASER_RATE_HZ: f64 = 10.0;
