//! Pepper's three head cameras (intrinsics and optical frames) and the robot's pose.

use super::*;

use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use crate::error::Result;
use crate::localize::Intrinsics;

/// A pinhole camera with the given horizontal and vertical fields of view (degrees).
pub fn intrinsics(width: usize, height: usize, fov_deg: (f64, f64)) -> Intrinsics {
    Intrinsics {
        fx: width as f64 / 2.0 / (fov_deg.0.to_radians() / 2.0).tan(),
        fy: height as f64 / 2.0 / (fov_deg.1.to_radians() / 2.0).tan(),
        cx: width as f64 / 2.0,
        cy: height as f64 / 2.0,
        width,
        height,
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub k: Intrinsics,
    /// Optical frame (x right, y down, z forward) -> base_footprint.
    pub optical_in_base: Isometry3<f64>,
}

/// Pepper's three head cameras.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rig {
    pub top: Camera,
    pub bottom: Camera,
    pub depth: Camera,
}

impl Rig {
    /// The camera frames of a URDF (CameraTop/CameraBottom/CameraDepth_optical_frame
    /// below base_footprint) with Pepper's fields of view at 320x240.
    pub fn from_urdf(text: &str) -> Result<Rig> {
        let cam = |frame: &str, fov| -> Result<Camera> {
            Ok(Camera {
                k: intrinsics(WIDTH, HEIGHT, fov),
                optical_in_base: frame_in(text, "base_footprint", frame)?,
            })
        };
        Ok(Rig {
            top: cam("CameraTop_optical_frame", COLOUR_FOV_DEG)?,
            bottom: cam("CameraBottom_optical_frame", COLOUR_FOV_DEG)?,
            depth: cam("CameraDepth_optical_frame", DEPTH_FOV_DEG)?,
        })
    }

    /// The rig of the project's URDF.
    pub fn pepper() -> Rig {
        Rig::from_urdf(URDF).expect("the compiled-in pepper.urdf has the three camera frames")
    }
}

/// The robot's base_footprint in the map: x, y (metres), yaw (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose2 {
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
}

impl Pose2 {
    pub fn new(x: f64, y: f64, yaw: f64) -> Pose2 {
        Pose2 { x, y, yaw }
    }

    /// base_footprint -> map.
    pub fn isometry(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(self.x, self.y, 0.0),
            UnitQuaternion::from_euler_angles(0.0, 0.0, self.yaw),
        )
    }

    /// A point given in the robot's frame (x ahead, y left) in the map.
    pub fn to_map(&self, ahead: f64, left: f64) -> (f64, f64) {
        let (s, c) = self.yaw.sin_cos();
        (self.x + c * ahead - s * left, self.y + s * ahead + c * left)
    }

    /// A map point in the robot's frame.
    pub fn from_map(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.yaw.sin_cos();
        let (dx, dy) = (x - self.x, y - self.y);
        (c * dx + s * dy, -s * dx + c * dy)
    }
}
