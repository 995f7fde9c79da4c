//! slam_gmapping's node without ROS: odometry (tf odom -> base_footprint) and scans in, the
//! map when it is due and map -> odom out. A scan waits until the odometry at its stamp has
//! arrived (gmapping's tf message filter): with the newest odometry instead, a scan taken while
//! turning would be put in the map rotated by the turn since.

use std::collections::VecDeque;

use considerate_map::OccupancyGrid;

use crate::geometry::{Pose2D, Twist};
use crate::odom_history::OdomHistory;
use crate::scan::LaserScan;
use crate::time;

use super::mapper::{LoopClosure, Mapper, SlamParams};

/// A scan waits this long (s, of stamps) for its odometry, then is dropped.
const ODOM_WAIT: f64 = 0.5;
/// The odometry used for a scan is the one within this of its stamp (s).
const ODOM_TOLERANCE: f64 = 0.03;

#[derive(Debug, Clone, PartialEq)]
pub enum SlamOutput {
    /// a scan was dropped: its odometry never came (the text says when)
    Warn(String),
    /// a loop was closed (the text says which and by how much)
    Info(String),
}

#[derive(Debug)]
pub struct SlamNode {
    mapper: Mapper,
    odom: OdomHistory,
    pending: VecDeque<(f64, LaserScan)>,
    /// stamp of the last map handed out, and whether the map changed since
    last_map: Option<f64>,
    changed: bool,
    expected_beams: Option<usize>,
}

impl SlamNode {
    pub fn new(params: SlamParams) -> Self {
        SlamNode {
            mapper: Mapper::new(params),
            odom: OdomHistory::default(),
            pending: VecDeque::new(),
            last_map: None,
            changed: false,
            expected_beams: None,
        }
    }

    pub fn mapper(&self) -> &Mapper {
        &self.mapper
    }

    /// The odometry pose of the base at `stamp`.
    pub fn odom(&mut self, stamp: f64, pose: Pose2D) -> Vec<SlamOutput> {
        self.odom.push(stamp, pose, Twist::ZERO);
        self.drain()
    }

    /// A scan stamped `stamp`, processed once its odometry is in.
    pub fn scan(&mut self, stamp: f64, scan: LaserScan) -> Vec<SlamOutput> {
        let got = scan.ranges.len();
        match self.expected_beams {
            None => self.expected_beams = Some(got),
            Some(expected) if expected != got => {
                return vec![SlamOutput::Warn(format!(
                    "slam: dropped a scan of {got} beams (the first had {expected}; gmapping \
                     also needs a fixed beam count)"
                ))]
            }
            Some(_) => {}
        }
        self.pending.push_back((stamp, scan));
        self.drain()
    }

    fn drain(&mut self) -> Vec<SlamOutput> {
        let mut out = vec![];
        let Some(newest) = self.odom.latest_stamp() else { return out };
        while let Some((stamp, _)) = self.pending.front() {
            let stamp = *stamp;
            if stamp > newest + 1e-9 {
                // its odometry may still come, unless it is far older than the newest scan
                let newest_scan = self.pending.back().map(|(t, _)| *t).unwrap_or(stamp);
                if newest_scan - stamp <= ODOM_WAIT {
                    break;
                }
            }
            let (stamp, scan) = self.pending.pop_front().expect("front exists");
            match self.odom.at(stamp, ODOM_TOLERANCE) {
                Some(odom) => {
                    let loops = self.mapper.loops_closed();
                    if self.mapper.add_scan(stamp, odom, &scan).is_some() {
                        self.changed = true;
                    }
                    for l in &self.mapper.loops()[loops..] {
                        out.push(SlamOutput::Info(describe(l)));
                    }
                }
                None => out.push(SlamOutput::Warn(format!(
                    "slam: dropped the scan stamped {stamp:.3}: no odometry within \
                     {ODOM_TOLERANCE} s of it (newest odometry {newest:.3})"
                ))),
            }
        }
        out
    }

    /// The map, if it changed and `map_update_interval` has passed since the last one (the
    /// first one as soon as there is one).
    pub fn map_due(&mut self, now: f64) -> Option<OccupancyGrid> {
        let interval = self.mapper.params().map_update_interval;
        let due = self.last_map.is_none_or(|t| time::reached(now, t + interval));
        if !(self.changed && due) {
            return None;
        }
        self.changed = false;
        self.last_map = Some(now);
        Some(self.mapper.grid().to_occupancy())
    }

    /// The map as it is now (dynamic_map), None before the first scan.
    pub fn map_now(&self) -> Option<OccupancyGrid> {
        (!self.mapper.keyframes().is_empty()).then(|| self.mapper.grid().to_occupancy())
    }

    pub fn map_to_odom(&self) -> Pose2D {
        self.mapper.map_to_odom()
    }

    /// ~entropy: the map's undecided share in bits (gmapping publishes its particles').
    pub fn entropy(&self) -> f64 {
        self.mapper.grid().entropy()
    }
}

/// One line per loop closed, for the log.
fn describe(l: &LoopClosure) -> String {
    let c = &l.correction;
    format!(
        "slam: loop closed: node {} back at node {} after {:.1} m, {:.0} % of the beams on \
         its walls, moved {:.3} m {:.2} deg",
        l.new,
        l.old,
        l.path_between,
        100.0 * l.inliers,
        c.x.hypot(c.y),
        c.theta.to_degrees()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scan() -> LaserScan {
        LaserScan {
            angle_min: -1.0,
            angle_increment: 0.1,
            range_min: 0.1,
            range_max: 3.0,
            ranges: vec![1.5; 21],
        }
    }

    #[test]
    fn a_loop_closure_is_logged_with_what_finds_a_bad_edge() {
        let l = LoopClosure {
            old: 3,
            new: 40,
            path_between: 12.34,
            inliers: 0.876,
            correction: Pose2D::new(0.03, -0.04, 0.5f64.to_radians()),
        };
        assert_eq!(
            describe(&l),
            "slam: loop closed: node 40 back at node 3 after 12.3 m, 88 % of the beams on its \
             walls, moved 0.050 m 0.50 deg"
        );
    }

    #[test]
    fn a_scan_waits_for_its_odometry() {
        let p = SlamParams { map_update_interval: 1.0, ..SlamParams::default() };
        let mut n = SlamNode::new(p);
        n.odom(0.95, Pose2D::new(0.0, 0.0, 0.0));
        assert!(n.scan(1.0, scan()).is_empty());
        assert!(n.map_now().is_none(), "its odometry is not in yet");
        n.odom(1.0, Pose2D::new(0.5, 0.0, 0.0));
        assert_eq!(n.mapper().keyframes().len(), 1);
        assert_eq!(n.mapper().pose(), Pose2D::new(0.5, 0.0, 0.0), "the odometry at the stamp");
        assert!(n.map_due(1.0).is_some());
        assert!(n.map_due(1.5).is_none(), "nothing changed");
    }

    #[test]
    fn a_scan_whose_odometry_never_comes_is_dropped_with_a_warning() {
        let mut n = SlamNode::new(SlamParams::default());
        n.odom(0.0, Pose2D::default());
        n.scan(1.0, scan());
        let out = n.scan(2.0, scan());
        assert!(matches!(&out[..], [SlamOutput::Warn(w)] if w.contains("1.000")), "{out:?}");
        let mut short = scan();
        short.ranges.pop();
        let out = n.scan(2.1, short);
        assert!(matches!(&out[..], [SlamOutput::Warn(w)] if w.contains("20 beams")), "{out:?}");
    }
}
