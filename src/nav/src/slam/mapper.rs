//! The SLAM front end: each scan with the odometry at its stamp. Between updates the pose
//! follows the odometry; once the robot has moved `linearUpdate` / turned `angularUpdate`
//! (or `temporalUpdate` passed) the scan is matched against the map so far with the
//! odometry's prediction as prior, and put into the map at the matched pose. The map frame is
//! the odometry frame at the first scan (as gmapping's), so `map -> odom` starts as identity.

use crate::geometry::{normalize_angle, Pose2D};
use crate::param_source::ParamSource;
use crate::scan::{Beam, LaserScan};
use crate::time;

use super::log_odds::LogOddsGrid;
use super::matcher::{match_scan, MatchField, MatchParams, Prior};

/// What the mapper reads, by slam_gmapping's parameter names.
#[derive(Debug, Clone, PartialEq)]
pub struct SlamParams {
    /// map resolution, m
    pub delta: f64,
    /// readings up to this count as hits; beyond it (and no returns) clear up to it, m
    pub max_urange: f64,
    pub linear_update: f64,
    pub angular_update: f64,
    /// s between updates when standing still (negative: never)
    pub temporal_update: f64,
    /// s between map publications
    pub map_update_interval: f64,
    /// the initial map's extent about the start, m (it grows as needed)
    pub xmin: f64,
    pub ymin: f64,
    pub xmax: f64,
    pub ymax: f64,
    /// odometry error model (gmapping's): translation from translation and from rotation,
    /// rotation from translation and from rotation
    pub srr: f64,
    pub srt: f64,
    pub str: f64,
    pub stt: f64,
    /// below this score (gmapping's: sum over beams of exp(-d²/sigma)) the match is dropped
    /// and the odometry's prediction kept
    pub minimum_score: f64,
    /// a beam endpoint's standard deviation about the wall as the matcher weighs it, m: wider
    /// than the laser's noise (0.02 m), since the beams of one scan share the map's own error
    /// and are not independent (0.05, gmapping's, let the matches walk: 0.41 m mean pose
    /// error round the household against 0.08 m at 0.2)
    pub sigma: f64,
}

impl Default for SlamParams {
    fn default() -> Self {
        SlamParams {
            delta: 0.05,
            max_urange: 2.9,
            linear_update: 0.1,
            angular_update: 0.1,
            temporal_update: -1.0,
            map_update_interval: 2.0,
            xmin: -10.0,
            ymin: -10.0,
            xmax: 10.0,
            ymax: 10.0,
            srr: 0.05,
            srt: 0.05,
            str: 0.05,
            stt: 0.05,
            minimum_score: 0.0,
            sigma: 0.2,
        }
    }
}

impl SlamParams {
    /// From the node's parameters (slam_gmapping's names); nonsense is clamped to something
    /// that runs.
    pub fn read(src: &dyn ParamSource) -> Self {
        let d = SlamParams::default();
        let positive = |name: &str, def: f64, min: f64| {
            let v = src.f64(name, def);
            if v.is_finite() && v >= min {
                v
            } else {
                def
            }
        };
        let (xmin, xmax) = (src.f64("xmin", d.xmin), src.f64("xmax", d.xmax));
        let (ymin, ymax) = (src.f64("ymin", d.ymin), src.f64("ymax", d.ymax));
        let extent_ok =
            [xmin, xmax, ymin, ymax].iter().all(|v| v.is_finite()) && xmin < xmax && ymin < ymax;
        SlamParams {
            delta: positive("delta", d.delta, 0.005),
            max_urange: positive("maxUrange", d.max_urange, 0.1),
            linear_update: positive("linearUpdate", d.linear_update, 0.0),
            angular_update: positive("angularUpdate", d.angular_update, 0.0),
            temporal_update: src.f64("temporalUpdate", d.temporal_update),
            map_update_interval: positive("map_update_interval", d.map_update_interval, 0.01),
            xmin: if extent_ok { xmin } else { d.xmin },
            ymin: if extent_ok { ymin } else { d.ymin },
            xmax: if extent_ok { xmax } else { d.xmax },
            ymax: if extent_ok { ymax } else { d.ymax },
            srr: positive("srr", d.srr, 0.0),
            srt: positive("srt", d.srt, 0.0),
            str: positive("str", d.str, 0.0),
            stt: positive("stt", d.stt, 0.0),
            minimum_score: positive("minimumScore", d.minimum_score, 0.0),
            sigma: positive("sigma", d.sigma, 0.005),
        }
    }
}

/// What one processed scan did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Update {
    /// the robot's pose in the map after the scan
    pub pose: Pose2D,
    /// the matcher's score (also when it was below minimumScore and the prediction kept);
    /// None for the first scan
    pub score: Option<f64>,
}

#[derive(Debug, Clone)]
pub struct Mapper {
    params: SlamParams,
    grid: LogOddsGrid,
    /// the robot in the map at the last scan, and the odometry then
    pose: Pose2D,
    odom: Option<Pose2D>,
    /// the odometry and time of the last scan put into the map
    last_update: Option<(Pose2D, f64)>,
    /// the poses the map was built from, with their scans' stamps
    keyframes: Vec<(f64, Pose2D)>,
    /// odometry motion since the last update (for the prior's width)
    travelled: (f64, f64),
}

impl Mapper {
    pub fn new(params: SlamParams) -> Self {
        let grid =
            LogOddsGrid::new(params.delta, params.xmin, params.ymin, params.xmax, params.ymax);
        Mapper {
            params,
            grid,
            pose: Pose2D::default(),
            odom: None,
            last_update: None,
            keyframes: Vec::new(),
            travelled: (0.0, 0.0),
        }
    }

    pub fn params(&self) -> &SlamParams {
        &self.params
    }

    /// The robot in the map at the last scan.
    pub fn pose(&self) -> Pose2D {
        self.pose
    }

    /// map -> odom: the correction to the odometry (identity before the first scan).
    pub fn map_to_odom(&self) -> Pose2D {
        match self.odom {
            Some(o) => self.pose.compose(&o.inverse()),
            None => Pose2D::default(),
        }
    }

    pub fn grid(&self) -> &LogOddsGrid {
        &self.grid
    }

    pub fn keyframes(&self) -> &[(f64, Pose2D)] {
        &self.keyframes
    }

    /// A scan stamped `t` with the odometry `odom` at that stamp. None: the robot has not moved
    /// enough since the last update (the pose follows the odometry).
    pub fn add_scan(&mut self, t: f64, odom: Pose2D, scan: &LaserScan) -> Option<Update> {
        let Some(prev) = self.odom.replace(odom) else {
            self.pose = odom;
            return Some(self.put(t, odom, scan, None));
        };
        let step = prev.relative(&odom);
        self.pose = self.pose.compose(&step);
        self.travelled.0 += step.x.hypot(step.y);
        self.travelled.1 += step.theta.abs();
        let (last_odom, last_t) = self.last_update.expect("set with the first scan");
        let moved = last_odom.relative(&odom);
        let p = &self.params;
        let due = moved.x.hypot(moved.y) >= p.linear_update
            || normalize_angle(moved.theta).abs() >= p.angular_update
            || (p.temporal_update >= 0.0 && time::reached(t, last_t + p.temporal_update));
        if !due {
            return None;
        }
        let points = hits(scan, p.max_urange);
        let (dist, turn) = self.travelled;
        let prior = Prior {
            sigma_xy: (p.srr * dist + p.srt * turn).max(0.01),
            sigma_theta: (p.stt * turn + p.str * dist).max(0.005),
        };
        let window = MatchParams {
            linear_window: (3.0 * prior.sigma_xy).clamp(0.05, 0.5),
            angular_window: (3.0 * prior.sigma_theta).clamp(0.02, 0.35),
            sigma: p.sigma,
        };
        let half = p.max_urange + window.linear_window + 0.5;
        let field = MatchField::around(&self.grid, self.pose.x, self.pose.y, half);
        let m = match_scan(&field, &points, &self.pose, &prior, &window);
        if m.score >= p.minimum_score {
            self.pose = m.pose;
        }
        Some(self.put(t, odom, scan, Some(m.score)))
    }

    /// Put the scan into the map at the current pose.
    fn put(&mut self, t: f64, odom: Pose2D, scan: &LaserScan, score: Option<f64>) -> Update {
        self.grid.integrate(&self.pose, scan, self.params.max_urange);
        self.last_update = Some((odom, t));
        self.keyframes.push((t, self.pose));
        self.travelled = (0.0, 0.0);
        Update { pose: self.pose, score }
    }
}

/// The scan's hits within the usable range, in the robot frame.
fn hits(scan: &LaserScan, max_urange: f64) -> Vec<(f64, f64)> {
    scan.beams()
        .filter_map(|(a, b)| match b {
            Beam::Hit(d) if d <= max_urange => Some((d * a.cos(), d * a.sin())),
            _ => None,
        })
        .collect()
}
