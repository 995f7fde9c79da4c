//! The robot's footprint read from its URDF (urdf-rs): the disc navigation keeps off every
//! obstacle.
//!
//! The footprint is the widest vertical collision cylinder of the robot's lower part (its
//! bottom below `BASE_HEIGHT` above the floor), placed by the joint chain at the zero pose
//! from the URDF's root link (base_footprint, on the floor). Pepper's is `base_collision`,
//! the bumper ring's disc: radius 0.245 m, centre 0.02 m behind base_footprint.
use crate::error::{Error, Result};
use crate::pepper;
use std::collections::HashMap;

// navigation plans farther off obstacles than the collision monitor lets it come
const _: () = assert!(crate::pepper::PLANNING_MARGIN > crate::pepper::SAFETY_MARGIN);

/// Collision shapes whose bottom is at most this high above the floor belong to the base, m.
pub const BASE_HEIGHT: f64 = 0.4;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    pub radius: f64,
    /// the disc centre in base_footprint, m
    pub offset_x: f64,
    pub offset_y: f64,
}

impl Default for Footprint {
    /// Pepper's (pepper::FOOTPRINT_*), equal to what `from_urdf` reads from urdf/pepper.urdf.
    fn default() -> Self {
        Footprint {
            radius: pepper::FOOTPRINT_RADIUS,
            offset_x: pepper::FOOTPRINT_OFFSET_X,
            offset_y: 0.0,
        }
    }
}

impl Footprint {
    /// The disc about base_footprint's origin that holds the footprint in every heading.
    pub fn circumscribed_radius(&self) -> f64 {
        self.offset_x.hypot(self.offset_y) + self.radius
    }

    /// The disc grown by `padding` as a polygon of `n` corners placed at `pose` (x, y, yaw)
    /// in its frame: what costmap_2d publishes on `footprint` (it makes 16 of a radius).
    pub fn polygon(&self, pose: (f64, f64, f64), padding: f64, n: usize) -> Vec<(f64, f64)> {
        let (c, s) = (pose.2.cos(), pose.2.sin());
        let (cx, cy) = (
            pose.0 + c * self.offset_x - s * self.offset_y,
            pose.1 + s * self.offset_x + c * self.offset_y,
        );
        let r = self.radius + padding;
        (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                (cx + r * a.cos(), cy + r * a.sin())
            })
            .collect()
    }
}

/// A pose as (x, y, z, yaw); roll and pitch of the chain are taken as zero (a base).
type Frame = (f64, f64, f64, f64);

fn compose(a: Frame, xyz: [f64; 3], yaw: f64) -> Frame {
    let (c, s) = (a.3.cos(), a.3.sin());
    (a.0 + c * xyz[0] - s * xyz[1], a.1 + s * xyz[0] + c * xyz[1], a.2 + xyz[2], a.3 + yaw)
}

/// The footprint of the URDF `text`.
pub fn from_urdf(text: &str) -> Result<Footprint> {
    let robot =
        urdf_rs::read_from_string(text).map_err(|e| Error::UrdfUnreadable(e.to_string()))?;
    let children: std::collections::HashSet<&str> =
        robot.joints.iter().map(|j| j.child.link.as_str()).collect();
    let root = robot
        .links
        .iter()
        .find(|l| !children.contains(l.name.as_str()))
        .ok_or(Error::NoBaseCylinder)?;
    // link frames at the zero pose, breadth first from the root
    let mut frames: HashMap<String, Frame> =
        HashMap::from([(root.name.clone(), (0.0, 0.0, 0.0, 0.0))]);
    let mut grew = true;
    while grew {
        grew = false;
        for j in &robot.joints {
            if frames.contains_key(&j.child.link) {
                continue;
            }
            if let Some(&parent) = frames.get(&j.parent.link) {
                frames.insert(
                    j.child.link.clone(),
                    compose(parent, j.origin.xyz.0, j.origin.rpy.0[2]),
                );
                grew = true;
            }
        }
    }
    let mut best: Option<(f64, Footprint)> = None;
    for link in &robot.links {
        let Some(&frame) = frames.get(&link.name) else { continue };
        for c in &link.collision {
            let urdf_rs::Geometry::Cylinder { radius, length } = c.geometry else { continue };
            let [roll, pitch, yaw] = c.origin.rpy.0;
            if roll.abs() > 1e-6 || pitch.abs() > 1e-6 {
                continue; // not vertical
            }
            let at = compose(frame, c.origin.xyz.0, yaw);
            if at.2 - 0.5 * length > BASE_HEIGHT {
                continue;
            }
            let fp = Footprint { radius, offset_x: at.0, offset_y: at.1 };
            let extent = fp.circumscribed_radius();
            if best.as_ref().is_none_or(|(e, _)| extent > *e) {
                best = Some((extent, fp));
            }
        }
    }
    best.map(|(_, fp)| fp).ok_or(Error::NoBaseCylinder)
}

#[cfg(test)]
mod tests {
    use super::*;

    const PEPPER: &str = include_str!("../../../catkin_ws/src/considerate/urdf/pepper.urdf");

    #[test]
    fn the_polygon_is_the_padded_disc_at_the_pose() {
        let f = Footprint { radius: 0.2, offset_x: -0.1, offset_y: 0.0 };
        let half_turn = std::f64::consts::PI;
        let poly = f.polygon((1.0, 2.0, half_turn), 0.05, 16);
        assert_eq!(poly.len(), 16);
        // turned around, the disc centre is 0.1 m ahead in x
        for (x, y) in poly {
            assert!(((x - 1.1).hypot(y - 2.0) - 0.25).abs() < 1e-9);
        }
    }

    #[test]
    fn pepper_footprint_is_the_urdf_bumper_and_the_constants_agree() {
        let fp = from_urdf(PEPPER).unwrap();
        // HipRoll sits 2e-05 m forward of the trunk
        assert!(
            (fp.radius - 0.245).abs() < 1e-12
                && (fp.offset_x + 0.02).abs() < 1e-4
                && fp.offset_y.abs() < 1e-9,
            "{fp:?}"
        );
        let d = Footprint::default();
        assert!((d.radius - fp.radius).abs() < 1e-12 && (d.offset_x - fp.offset_x).abs() < 1e-4);
        assert!((fp.circumscribed_radius() - pepper::CIRCUMSCRIBED_RADIUS).abs() < 1e-4);
        assert!(
            (pepper::INSCRIBED_RADIUS - pepper::CIRCUMSCRIBED_RADIUS - pepper::PLANNING_MARGIN)
                .abs()
                < 1e-12
        );
        assert_eq!(
            considerate_map::household::ROBOT_RADIUS,
            pepper::INSCRIBED_RADIUS,
            "the map generator inflates by what the costmap keeps"
        );
    }

    #[test]
    fn bad_urdfs_are_named() {
        assert!(matches!(from_urdf("<robot"), Err(Error::UrdfUnreadable(_))));
        let no_base = r#"<robot name="r"><link name="a"><collision><origin xyz="0 0 2"/><geometry><cylinder radius="0.3" length="0.1"/></geometry></collision></link></robot>"#;
        let e = from_urdf(no_base).unwrap_err();
        assert_eq!(e, Error::NoBaseCylinder);
        assert!(e.to_string().contains("no vertical collision cylinder"));
        let moved = r#"<robot name="r"><link name="f"/><link name="b"><collision><origin xyz="0.1 0 0"/><geometry><cylinder radius="0.2" length="0.3"/></geometry></collision></link>
            <joint name="j" type="fixed"><parent link="f"/><child link="b"/><origin xyz="0 0.05 0.1" rpy="0 0 1.5707963"/></joint></robot>"#;
        let fp = from_urdf(moved).unwrap();
        assert!((fp.offset_x - 0.0).abs() < 1e-6 && (fp.offset_y - 0.15).abs() < 1e-6, "{fp:?}");
    }
}
