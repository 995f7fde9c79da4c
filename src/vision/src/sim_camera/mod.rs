//! A simulated Pepper head: the top and bottom colour cameras (320x240 RGB)
//! and the depth camera (320x240, metres) looking at the household map, for
//! testing the perception pipeline end to end without a robot or ROS.
//!
//! Geometry comes from the project's URDF (`catkin_ws/src/considerate/urdf/
//! pepper.urdf`, compiled in and read with urdf-rs): every camera's optical frame
//! in base_footprint at zero joint angles, which puts the top camera 1.15 m
//! above the floor looking ahead, the bottom one 1.05 m pitched 40 degrees
//! down and the depth camera 1.11 m, 3.9 cm to the left of the others.
//! Fields of view are Pepper's: 57.2 x 44.3 degrees (colour), 58 x 45 (depth).
//!
//! Rendering is a ray cast per pixel through its centre: occupied (and
//! unknown) cells of the occupancy grid are walls from the floor to
//! `wall_height`, walked with a 2-D DDA; the floor (wooden planks) and the
//! ceiling are planes. People are upright billboards facing the camera,
//! textured with a masked photo crop of a real person scaled to the person's
//! height, feet on the floor (each person may wear an outfit of their own: the
//! same photo with the garment re-tinted, `Sprite::retint`); their depth is
//! the front of an elliptic cylinder around the body centre (a body is not
//! flat: the depth camera sees the chest, some centimetres in front of the
//! centre the ground truth means). The nearest hit wins, so walls hide people behind them. Depth
//! pixels are the z coordinate in the depth optical frame, 0 (no reading)
//! outside the sensor's range. Everything is deterministic: the texture
//! and the sensor noise come from integer hashes.

//!
//! The parts: [`urdf`] (the camera frames of the robot description), [`rig`] (the three
//! cameras and the robot's pose), [`people`] (photo sprites, outfits, people in the room),
//! [`scene`] (the ray caster that renders them), [`shutter`] (when the cameras take a
//! frame, and which of them render it).

pub mod people;
pub mod rig;
pub mod scene;
pub mod shutter;
pub mod urdf;

pub use people::{hsv, luma, Garment, Person, Sprite};
pub use rig::{intrinsics, Camera, Pose2, Rig};
pub use scene::{depth_to_grey, Scene, Views};
pub use urdf::{frame_in, urdf_joints, Joint};

pub const WIDTH: usize = 320;
pub const HEIGHT: usize = 240;
/// Pepper's head colour cameras (OV5640 at kQVGA): field of view, degrees.
pub const COLOUR_FOV_DEG: (f64, f64) = (57.2, 44.3);
/// Pepper's depth camera (ASUS Xtion-like), degrees.
pub const DEPTH_FOV_DEG: (f64, f64) = (58.0, 45.0);
/// Readings nearer or farther than this are none (0), metres.
pub const DEPTH_RANGE: (f64, f64) = (0.4, 8.0);
pub const WALL_HEIGHT: f64 = 2.5;

/// Axial noise (one standard deviation, metres) of a structured-light depth
/// camera at depth z: 1.2 mm + 1.9 mm (z - 0.4 m)^2, the Kinect model of
/// Nguyen, Izadi and Lovell (3DIMPVT 2012); Pepper's camera is of that kind.
pub fn depth_sigma(z: f64) -> f64 {
    0.0012 + 0.0019 * (z - 0.4).powi(2)
}

/// The project's robot description, the source of the camera frames.
pub const URDF: &str = include_str!("../../../../catkin_ws/src/considerate/urdf/pepper.urdf");

#[cfg(test)]
mod tests;
