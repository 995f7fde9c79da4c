//! A small tf tree: a few seconds of history of each dynamic child frame (static ones keep
//! their one transform), and lookups that compose the chain between two frames at a given
//! stamp, interpolating each dynamic link between its two nearest samples (translation
//! linearly, rotation by slerp), as tf2 does. A stamp newer than a link's newest sample takes
//! the newest (the camera image often arrives before the matching odometry); one older than
//! the history is an error.

use std::collections::{HashMap, VecDeque};

use nalgebra::Isometry3;

use crate::error::{Error, Result};

/// Seconds of history kept per dynamic link (tf2's default buffer is 10 s).
pub const HISTORY_S: f64 = 10.0;

#[derive(Debug, Clone)]
struct Link {
    parent: String,
    /// (stamp, child -> parent: a point in the child frame expressed in the parent frame),
    /// oldest first. A static link holds one sample.
    samples: VecDeque<(f64, Isometry3<f64>)>,
    is_static: bool,
}

impl Link {
    fn newest(&self) -> (f64, Isometry3<f64>) {
        *self.samples.back().expect("a link has at least one sample")
    }

    /// The transform at `stamp` (None: the newest) and the stamp of the sample it rests on.
    fn at(&self, child: &str, stamp: Option<f64>) -> Result<(Isometry3<f64>, f64)> {
        let (newest_t, newest) = self.newest();
        let Some(t) = stamp.filter(|_| !self.is_static) else { return Ok((newest, newest_t)) };
        if t >= newest_t {
            return Ok((newest, newest_t));
        }
        let (oldest_t, _) = self.samples[0];
        if t < oldest_t {
            return Err(Error::TfTooOld {
                parent: self.parent.clone(),
                child: child.to_string(),
                stamp: t,
                oldest: oldest_t,
                newest: newest_t,
            });
        }
        // first sample at or after t; the one before it is at or before t
        let i = self.samples.partition_point(|(s, _)| *s < t);
        let (t1, b) = self.samples[i];
        if i == 0 || t1 == t {
            return Ok((b, t1));
        }
        let (t0, a) = self.samples[i - 1];
        let w = (t - t0) / (t1 - t0);
        Ok((a.lerp_slerp(&b, w), t))
    }
}

#[derive(Debug, Clone, Default)]
pub struct FrameTree {
    links: HashMap<String, Link>,
}

fn clean(f: &str) -> &str {
    f.trim_start_matches('/')
}

impl FrameTree {
    /// Add a transform of `child` in `parent`. A dynamic link keeps its samples in stamp
    /// order for `HISTORY_S`; a new parent, a static transform or time jumping back (a
    /// restarted bag or simulator) starts its history afresh.
    pub fn set(
        &mut self,
        parent: &str,
        child: &str,
        tf: Isometry3<f64>,
        stamp: f64,
        is_static: bool,
    ) {
        let (parent, child) = (clean(parent), clean(child));
        let link = self.links.entry(child.to_string()).or_insert_with(|| Link {
            parent: parent.to_string(),
            samples: VecDeque::new(),
            is_static,
        });
        let jumped_back = link.samples.back().is_some_and(|(t, _)| stamp < *t - HISTORY_S);
        if link.parent != parent || is_static || link.is_static || jumped_back {
            link.parent = parent.to_string();
            link.samples.clear();
        }
        link.is_static = is_static;
        let at = link.samples.partition_point(|(t, _)| *t <= stamp);
        if at > 0 && link.samples[at - 1].0 == stamp {
            link.samples[at - 1].1 = tf; // the same stamp again: the newer word wins
        } else {
            link.samples.insert(at, (stamp, tf));
        }
        let newest = link.newest().0;
        while link.samples.len() > 2 && link.samples[1].0 < newest - HISTORY_S {
            link.samples.pop_front();
        }
    }

    /// The chain from `frame` up to its root at `stamp`: (frame -> root transform, oldest
    /// dynamic sample stamp on the way, root name).
    fn to_root(
        &self,
        frame: &str,
        stamp: Option<f64>,
    ) -> Result<(Isometry3<f64>, Option<f64>, String)> {
        let mut tf = Isometry3::identity();
        let mut oldest: Option<f64> = None;
        let mut f = clean(frame).to_string();
        for _ in 0..64 {
            match self.links.get(&f) {
                Some(link) => {
                    let (x, t) = link.at(&f, stamp)?;
                    tf = x * tf;
                    if !link.is_static {
                        oldest = Some(oldest.map_or(t, |o: f64| o.min(t)));
                    }
                    f = link.parent.clone();
                }
                None => return Ok((tf, oldest, f)),
            }
        }
        Err(Error::TfLoop(frame.to_string()))
    }

    /// Transform taking points in `source` to `target` from the newest samples, and the
    /// oldest dynamic stamp used (None if the chain is all static).
    pub fn lookup(&self, target: &str, source: &str) -> Result<(Isometry3<f64>, Option<f64>)> {
        self.lookup_at(target, source, None)
    }

    /// The same at `stamp` (None: the newest samples): each dynamic link interpolated there.
    pub fn lookup_at(
        &self,
        target: &str,
        source: &str,
        stamp: Option<f64>,
    ) -> Result<(Isometry3<f64>, Option<f64>)> {
        let (s, so, sr) = self.to_root(source, stamp)?;
        let (t, to, tr) = self.to_root(target, stamp)?;
        if sr != tr {
            return Err(Error::TfNotConnected {
                from: source.to_string(),
                from_root: sr,
                to: target.to_string(),
                to_root: tr,
            });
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

    fn at(x: f64, y: f64, yaw: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(x, y, 0.0),
            UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
        )
    }

    #[test]
    fn chains_compose() {
        let mut t = FrameTree::default();
        let yaw = UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        t.set(
            "map",
            "odom",
            Isometry3::from_parts(Translation3::new(1.0, 0.0, 0.0), UnitQuaternion::identity()),
            5.0,
            false,
        );
        t.set(
            "/odom",
            "base_footprint",
            Isometry3::from_parts(Translation3::new(0.0, 2.0, 0.0), yaw),
            4.0,
            false,
        );
        t.set(
            "base_footprint",
            "cam",
            Isometry3::from_parts(Translation3::new(0.5, 0.0, 1.0), UnitQuaternion::identity()),
            0.0,
            true,
        );
        let (tf, oldest) = t.lookup("map", "cam").unwrap();
        let p = tf * Point3::new(1.0, 0.0, 0.0);
        // cam x=1 -> base (1.5, 0, 1) -> rotated 90 deg (0, 1.5, 1) + (0, 2) -> (1, 3.5, 1) in map after +1 in x.
        assert!((p - Point3::new(1.0, 3.5, 1.0)).norm() < 1e-9, "{p}");
        assert_eq!(oldest, Some(4.0));
        let (back, _) = t.lookup("cam", "map").unwrap();
        assert!((back * p - Point3::new(1.0, 0.0, 0.0)).norm() < 1e-9);
        t.set("world", "other", Isometry3::identity(), 0.0, true);
        assert!(t.lookup("map", "other").unwrap_err().to_string().contains("not connected"));
        assert!(t.lookup("map", "unknown").is_err());
    }

    #[test]
    fn a_moving_robot_is_looked_up_where_it_was_at_the_stamp() {
        let mut t = FrameTree::default();
        t.set("map", "odom", Isometry3::identity(), 0.0, false);
        t.set("base_footprint", "cam", at(0.1, 0.0, 0.0), 0.0, true);
        // driving along x at 1 m/s while turning at 0.5 rad/s, samples every 0.1 s, out of order
        let mut stamps: Vec<f64> = (0..=20).map(|i| i as f64 * 0.1).collect();
        stamps.swap(3, 7);
        for s in stamps {
            t.set("odom", "base_footprint", at(s, 0.0, 0.5 * s), s, false);
        }
        let (x, oldest) = t.lookup_at("map", "cam", Some(1.25)).unwrap();
        let want = at(1.25, 0.0, 0.625) * at(0.1, 0.0, 0.0);
        assert!((x.translation.vector - want.translation.vector).norm() < 1e-9, "{x}");
        assert!(x.rotation.angle_to(&want.rotation) < 1e-9);
        assert_eq!(oldest, Some(0.0)); // map->odom rests on its one sample at 0
                                       // newer than the newest: the newest; the plain lookup is the newest too
        let (late, _) = t.lookup_at("map", "cam", Some(9.0)).unwrap();
        let (newest, _) = t.lookup("map", "cam").unwrap();
        assert!((late.translation.vector - newest.translation.vector).norm() < 1e-12);
        assert!((newest.translation.vector.x - (2.0 + 0.1 * 1f64.cos())).abs() < 1e-9);
        // older than the history: refused, naming the link
        assert!(t
            .lookup_at("map", "cam", Some(-1.0))
            .unwrap_err()
            .to_string()
            .contains("odom->base_footprint"));
    }

    #[test]
    fn history_is_bounded_and_restarts_when_time_jumps_back() {
        let mut t = FrameTree::default();
        for i in 0..1000 {
            t.set("odom", "base", at(i as f64, 0.0, 0.0), i as f64 * 0.05, false);
        }
        let link = &t.links["base"];
        assert!(link.samples.len() <= (HISTORY_S / 0.05) as usize + 2, "{}", link.samples.len());
        assert!(t.lookup_at("odom", "base", Some(49.95 - HISTORY_S - 1.0)).is_err());
        t.set("odom", "base", at(7.0, 0.0, 0.0), 1.0, false); // a bag played again
        let (x, _) = t.lookup_at("odom", "base", Some(1.0)).unwrap();
        assert_eq!(x.translation.vector.x, 7.0);
        assert_eq!(t.links["base"].samples.len(), 1);
    }
}
