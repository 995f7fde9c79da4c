//! The last seconds of odometry, to find the odometry pose at a scan's stamp (what a tf
//! lookup at the scan time gives): under load a scan is handled late, and the newest
//! odometry would smear it.
use crate::geometry::{Pose2D, Twist};
use std::collections::VecDeque;

/// How many odometry messages are kept (10 s at the simulator's 20 Hz).
const KEPT: usize = 200;

#[derive(Debug, Clone, Default)]
pub struct OdomHistory {
    buf: VecDeque<(f64, Pose2D, Twist)>,
}

impl OdomHistory {
    /// Odometry stamped `stamp` (s): the base's pose in the odom frame and its velocity.
    pub fn push(&mut self, stamp: f64, pose: Pose2D, vel: Twist) {
        self.buf.push_back((stamp, pose, vel));
        while self.buf.len() > KEPT {
            self.buf.pop_front();
        }
    }

    pub fn latest(&self) -> Option<(Pose2D, Twist)> {
        self.buf.back().map(|(_, p, v)| (*p, *v))
    }

    /// The newest odometry's stamp.
    pub fn latest_stamp(&self) -> Option<f64> {
        self.buf.back().map(|(t, _, _)| *t)
    }

    /// The odometry pose nearest to `stamp`, if one is within `tolerance` seconds (the
    /// first of two as near).
    pub fn at(&self, stamp: f64, tolerance: f64) -> Option<Pose2D> {
        self.buf
            .iter()
            .min_by(|a, b| (a.0 - stamp).abs().total_cmp(&(b.0 - stamp).abs()))
            .filter(|(t, _, _)| (t - stamp).abs() <= tolerance)
            .map(|(_, p, _)| *p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pose_nearest_the_stamp_within_the_tolerance() {
        let mut h = OdomHistory::default();
        assert!(h.latest().is_none() && h.at(1.0, 0.2).is_none());
        for k in 0..300 {
            let t = k as f64 * 0.05;
            h.push(t, Pose2D::new(t, 0.0, 0.0), Twist::new(1.0, 0.0, 0.0));
        }
        assert_eq!(h.latest().unwrap().0.x, 299.0 * 0.05);
        assert_eq!(h.at(10.01, 0.2).unwrap().x, 10.0);
        assert!(h.at(20.0, 0.2).is_none(), "beyond the newest by more than the tolerance");
        assert!(h.at(4.0, 0.2).is_none(), "older than what is kept");
    }
}
