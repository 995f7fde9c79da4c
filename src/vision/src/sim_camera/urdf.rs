//! The camera frames of the robot description, read with urdf-rs (the one URDF reader of
//! the project: the navigation footprint and the joint-state publisher use it too).

use std::collections::HashMap;

use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use crate::error::{Error, Result};

/// One joint of a URDF: parent link, child link and its origin (the child
/// frame in the parent frame at joint position zero).
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub name: String,
    pub parent: String,
    pub child: String,
    pub origin: Isometry3<f64>,
}

/// Every joint of a URDF document.
pub fn urdf_joints(text: &str) -> Result<Vec<Joint>> {
    let robot = urdf_rs::read_from_string(text)?;
    Ok(robot
        .joints
        .iter()
        .map(|j| {
            let (xyz, rpy) = (j.origin.xyz.0, j.origin.rpy.0);
            // URDF rpy: fixed axes x, y, z, i.e. R = Rz(yaw) Ry(pitch) Rx(roll), as nalgebra's.
            let origin = Isometry3::from_parts(
                Translation3::new(xyz[0], xyz[1], xyz[2]),
                UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
            );
            Joint {
                name: j.name.clone(),
                parent: j.parent.link.clone(),
                child: j.child.link.clone(),
                origin,
            }
        })
        .collect())
}

/// Pose of `frame` in `root` with every joint at zero, from the URDF text.
pub fn frame_in(text: &str, root: &str, frame: &str) -> Result<Isometry3<f64>> {
    let joints = urdf_joints(text)?;
    let by_child: HashMap<&str, &Joint> = joints.iter().map(|j| (j.child.as_str(), j)).collect();
    let mut tf = Isometry3::identity();
    let mut f = frame;
    for _ in 0..joints.len() + 1 {
        if f == root {
            return Ok(tf);
        }
        let j = by_child.get(f).ok_or_else(|| Error::UrdfFrame {
            frame: frame.to_string(),
            root: root.to_string(),
            stopped_at: f.to_string(),
        })?;
        tf = j.origin * tf;
        f = &j.parent;
    }
    Err(Error::UrdfLoop(frame.to_string()))
}
