//! A small tf tree: the latest transform of each child frame, and lookups that
//! compose the chain between two frames. (The node feeds it /tf and
//! /tf_static; the latest transform is used, which at Pepper's 4-10 fps and
//! walking speeds is within a few centimetres of interpolating at the stamp.)

use std::collections::HashMap;

use nalgebra::Isometry3;

#[derive(Debug, Clone)]
struct Edge {
    parent: String,
    /// child -> parent: a point in the child frame, expressed in the parent frame.
    tf: Isometry3<f64>,
    stamp: f64,
    is_static: bool,
}

#[derive(Debug, Clone, Default)]
pub struct FrameTree {
    edges: HashMap<String, Edge>,
}

fn clean(f: &str) -> &str {
    f.trim_start_matches('/')
}

impl FrameTree {
    pub fn set(&mut self, parent: &str, child: &str, tf: Isometry3<f64>, stamp: f64, is_static: bool) {
        self.edges.insert(clean(child).to_string(), Edge { parent: clean(parent).to_string(), tf, stamp, is_static });
    }

    /// The chain from `frame` up to its root: (frame -> root transform, oldest
    /// dynamic stamp on the way, root name).
    fn to_root(&self, frame: &str) -> Result<(Isometry3<f64>, Option<f64>, String), String> {
        let mut tf = Isometry3::identity();
        let mut oldest: Option<f64> = None;
        let mut f = clean(frame).to_string();
        for _ in 0..64 {
            match self.edges.get(&f) {
                Some(e) => {
                    tf = e.tf * tf;
                    if !e.is_static {
                        oldest = Some(oldest.map_or(e.stamp, |o: f64| o.min(e.stamp)));
                    }
                    f = e.parent.clone();
                }
                None => return Ok((tf, oldest, f)),
            }
        }
        Err(format!("tf: a loop above frame {frame:?}"))
    }

    /// Transform taking points in `source` to `target`, and the oldest dynamic
    /// stamp used (None if the chain is all static).
    pub fn lookup(&self, target: &str, source: &str) -> Result<(Isometry3<f64>, Option<f64>), String> {
        let (s, so, sr) = self.to_root(source)?;
        let (t, to, tr) = self.to_root(target)?;
        if sr != tr {
            return Err(format!("tf: {source:?} (tree rooted at {sr:?}) and {target:?} (rooted at {tr:?}) are not connected"));
        }
        let oldest = match (so, to) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        Ok((t.inverse() * s, oldest))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Point3, Translation3, UnitQuaternion};

    #[test]
    fn chains_compose() {
        let mut t = FrameTree::default();
        let yaw = UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        t.set("map", "odom", Isometry3::from_parts(Translation3::new(1.0, 0.0, 0.0), UnitQuaternion::identity()), 5.0, false);
        t.set("/odom", "base_footprint", Isometry3::from_parts(Translation3::new(0.0, 2.0, 0.0), yaw), 4.0, false);
        t.set("base_footprint", "cam", Isometry3::from_parts(Translation3::new(0.5, 0.0, 1.0), UnitQuaternion::identity()), 0.0, true);
        let (tf, oldest) = t.lookup("map", "cam").unwrap();
        let p = tf * Point3::new(1.0, 0.0, 0.0);
        // cam x=1 -> base (1.5, 0, 1) -> rotated 90 deg (0, 1.5, 1) + (0, 2) -> (1, 3.5, 1) in map after +1 in x.
        assert!((p - Point3::new(1.0, 3.5, 1.0)).norm() < 1e-9, "{p}");
        assert_eq!(oldest, Some(4.0));
        let (back, _) = t.lookup("cam", "map").unwrap();
        assert!((back * p - Point3::new(1.0, 0.0, 0.0)).norm() < 1e-9);
        t.set("world", "other", Isometry3::identity(), 0.0, true);
        assert!(t.lookup("map", "other").unwrap_err().contains("not connected"));
        assert!(t.lookup("map", "unknown").is_err());
    }
}
