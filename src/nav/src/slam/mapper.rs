//! The SLAM front end: each scan with the odometry at its stamp. Between updates the pose
//! follows the odometry; once the robot has moved `linearUpdate` / turned `angularUpdate`
//! (or `temporalUpdate` passed) the scan is matched against the map so far with the
//! odometry's prediction as prior, and put into the map at the matched pose. The map frame is
//! the odometry frame at the first scan (as gmapping's), so `map -> odom` starts as identity.
//! Every half metre the pose also becomes a node of the pose graph; coming back near an old
//! node, the scan is matched against that visit's scans, and a tight match closes the loop:
//! the graph is optimised, every scan moved with its node, and the map rebuilt from them.

use crate::geometry::{normalize_angle, Pose2D};
use crate::param_source::ParamSource;
use crate::scan::{Beam, LaserScan};
use crate::time;

use super::log_odds::LogOddsGrid;
use super::loop_closure::{close_loop, LoopParams};
use super::matcher::{match_scan, MatchField, MatchParams, Prior};
use super::pose_graph::{Edge, PoseGraph};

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
    /// rotation from translation and from rotation (`stt` 0.1, the others 0.05: at 0.05 the
    /// matcher kept the odometry's heading error through a turn on the spot)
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
    /// loop closure with the pose graph (`loopClosure`; ours, gmapping has none)
    pub loop_closure: bool,
    pub loops: LoopParams,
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
            stt: 0.1,
            minimum_score: 0.0,
            sigma: 0.2,
            loop_closure: true,
            loops: LoopParams::default(),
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
            loop_closure: src.bool("loopClosure", d.loop_closure),
            loops: LoopParams {
                search_radius: positive("loopSearchRadius", d.loops.search_radius, 0.1),
                min_path: positive("loopMinPath", d.loops.min_path, 0.5),
                ..d.loops
            },
        }
    }
}

/// One loop closed: the old node, the new one, how well the scan fitted the old visit and
/// how far the match moved the new node (what the slam node logs, to find a bad edge).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopClosure {
    pub old: usize,
    pub new: usize,
    /// metres driven between the two visits
    pub path_between: f64,
    pub inliers: f64,
    /// the matched pose seen from the front end's estimate
    pub correction: Pose2D,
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
    /// each keyframe's scan, its graph node and its pose seen from that node
    scans: Vec<LaserScan>,
    kf_node: Vec<usize>,
    kf_offset: Vec<Pose2D>,
    graph: PoseGraph,
    /// per node: the keyframe it was made from and the path driven before it (m)
    node_kf: Vec<usize>,
    node_path: Vec<f64>,
    /// the front end's path so far (m), and the loops closed
    path: f64,
    loops: Vec<LoopClosure>,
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
            scans: Vec::new(),
            kf_node: Vec::new(),
            kf_offset: Vec::new(),
            graph: PoseGraph::default(),
            node_kf: Vec::new(),
            node_path: Vec::new(),
            path: 0.0,
            loops: Vec::new(),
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

    pub fn graph(&self) -> &PoseGraph {
        &self.graph
    }

    /// Loops closed so far (each one an edge of the graph).
    pub fn loops_closed(&self) -> usize {
        self.loops.len()
    }

    /// Every loop closed so far, oldest first.
    pub fn loops(&self) -> &[LoopClosure] {
        &self.loops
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
        let points = into_the_map(&self.grid, &self.pose, hits(scan, p.max_urange));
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
        if let Some(&(_, last)) = self.keyframes.last() {
            self.path += last.distance(&self.pose);
        }
        self.keyframes.push((t, self.pose));
        self.scans.push(scan.clone());
        self.travelled = (0.0, 0.0);
        if self.params.loop_closure {
            self.grow_graph();
        }
        Update { pose: self.pose, score }
    }

    /// The newest keyframe joins the graph: as a new node once far enough from the last one
    /// (and then loops are looked for), else fixed to the last node.
    fn grow_graph(&mut self) {
        let k = self.keyframes.len() - 1;
        let pose = self.keyframes[k].1;
        let Some(last) = self.graph.nodes().len().checked_sub(1) else {
            self.new_node(k, pose);
            return;
        };
        let rel = self.graph.nodes()[last].relative(&pose);
        let lp = &self.params.loops;
        let dist = rel.x.hypot(rel.y);
        if dist < lp.node_spacing && normalize_angle(rel.theta).abs() < lp.node_turn {
            self.kf_node.push(last);
            self.kf_offset.push(rel);
            return;
        }
        let j = self.new_node(k, pose);
        // the front end's matches: good to a centimetre or two per half metre
        let turn = normalize_angle(rel.theta).abs();
        self.graph.add_edge(Edge {
            from: last,
            to: j,
            measured: rel,
            sigma_xy: 0.01 + 0.02 * dist,
            sigma_theta: 0.005 + 0.02 * turn + 0.01 * dist,
        });
        self.try_loop(j);
    }

    fn new_node(&mut self, k: usize, pose: Pose2D) -> usize {
        let j = self.graph.add_node(pose);
        self.node_kf.push(k);
        self.node_path.push(self.path);
        self.kf_node.push(j);
        self.kf_offset.push(Pose2D::default());
        j
    }

    /// Is node `j` back near an old node? Match its scan against that visit's scans.
    fn try_loop(&mut self, j: usize) {
        let lp = self.params.loops;
        let nodes = self.graph.nodes();
        let pj = nodes[j];
        let Some(i) = (0..j)
            .filter(|&i| self.node_path[j] - self.node_path[i] >= lp.min_path)
            .filter(|&i| nodes[i].distance(&pj) <= lp.search_radius)
            .min_by(|&a, &b| nodes[a].distance(&pj).total_cmp(&nodes[b].distance(&pj)))
        else {
            return;
        };
        // the old visit: the keyframes of the nodes around i driven within a few metres of it
        let visit = |n: usize| (self.node_path[n] - self.node_path[i]).abs() <= lp.min_path / 2.0;
        let p = &self.params;
        let reach = p.max_urange + 1.0;
        let mut old =
            LogOddsGrid::new(p.delta, pj.x - reach, pj.y - reach, pj.x + reach, pj.y + reach);
        for (k, &(_, pose)) in self.keyframes.iter().enumerate() {
            // (j itself lies at least min_path beyond i: never part of the visit)
            if visit(self.kf_node[k]) {
                old.integrate(&pose, &self.scans[k], p.max_urange);
            }
        }
        let points = hits(&self.scans[self.node_kf[j]], p.max_urange);
        let Some(m) = close_loop(&old, &points, &pj, p.max_urange, p.sigma, &lp) else {
            return;
        };
        let pi = self.graph.nodes()[i];
        self.graph.add_edge(Edge {
            from: i,
            to: j,
            measured: pi.relative(&m.pose),
            sigma_xy: 0.03,
            sigma_theta: 0.01,
        });
        let off = pj.relative(&m.pose);
        self.loops.push(LoopClosure {
            old: i,
            new: j,
            path_between: self.node_path[j] - self.node_path[i],
            inliers: m.inliers,
            correction: off,
        });
        if off.x.hypot(off.y) > 0.02 || normalize_angle(off.theta).abs() > 0.005 {
            self.graph.optimize(10);
            self.apply_graph();
        }
    }

    /// Move every keyframe with its node and rebuild the map from the scans.
    fn apply_graph(&mut self) {
        let nodes = self.graph.nodes();
        for k in 0..self.keyframes.len() {
            self.keyframes[k].1 = nodes[self.kf_node[k]].compose(&self.kf_offset[k]);
        }
        self.grid.clear();
        for (k, &(_, pose)) in self.keyframes.iter().enumerate() {
            self.grid.integrate(&pose, &self.scans[k], self.params.max_urange);
        }
        if let Some(&(_, pose)) = self.keyframes.last() {
            self.pose = pose;
        }
    }
}

/// A beam is matched only if the map already knows (some beam touched) the cell this far
/// short of its end, at the predicted pose, m.
const UNSEEN_MARGIN: f64 = 0.05;
/// With fewer beams left than this (a scan of an almost empty map), all are matched.
const MIN_MATCHED_BEAMS: usize = 10;

/// The hits (robot frame) whose ends lie where the map knows the space, seen from `pose`.
/// A beam ending in a part of the home the map does not hold yet (the edge of the view while
/// turning, a wall seen for the first time) can only be pulled onto the nearest wall seen so
/// far, which is the wrong one: through a turn on the spot those pulls biased the heading by
/// half a degree (the `spin_bias` example), and the bias stayed in the map.
fn into_the_map(grid: &LogOddsGrid, pose: &Pose2D, points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let (s, c) = pose.theta.sin_cos();
    let known: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|&(x, y)| {
            let d = x.hypot(y);
            let f = ((d - UNSEEN_MARGIN) / d).max(0.0);
            let (bx, by) = (x * f, y * f);
            grid.is_seen_at(pose.x + c * bx - s * by, pose.y + s * bx + c * by)
        })
        .collect();
    if known.len() >= MIN_MATCHED_BEAMS {
        known
    } else {
        points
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

#[cfg(test)]
mod tests {
    use super::*;

    /// 720 beams every half degree, all hits at `range` m.
    fn ring(range: f32) -> LaserScan {
        let inc = std::f64::consts::TAU / 720.0;
        LaserScan {
            angle_min: 0.0,
            angle_increment: inc,
            range_min: 0.1,
            range_max: 3.0,
            ranges: vec![range; 720],
        }
    }

    #[test]
    fn beams_into_space_the_map_does_not_hold_are_not_matched() {
        // the map knows a disc of 1.5 m about the origin
        let mut grid = LogOddsGrid::new(0.05, -3.0, -3.0, 3.0, 3.0);
        grid.integrate(&Pose2D::default(), &ring(1.5), 2.9);
        let pose = Pose2D::new(0.0, 0.0, 0.0);
        let inside: Vec<(f64, f64)> =
            (0..12).map(|i| (1.4 * (i as f64 * 0.5).cos(), 1.4 * (i as f64 * 0.5).sin())).collect();
        let beyond = vec![(2.5, 0.0), (0.0, -2.5)];
        let kept = into_the_map(&grid, &pose, [inside.clone(), beyond].concat());
        assert_eq!(kept, inside, "the two beams ending a metre past the known disc are left out");
        // seen from a pose turned by 90 degrees the same robot-frame points still land inside
        let turned = Pose2D::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        assert_eq!(into_the_map(&grid, &turned, inside.clone()), inside);
    }

    #[test]
    fn a_scan_of_an_almost_empty_map_keeps_every_beam() {
        let grid = LogOddsGrid::new(0.05, -3.0, -3.0, 3.0, 3.0);
        let points = vec![(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)];
        assert_eq!(into_the_map(&grid, &Pose2D::default(), points.clone()), points);
    }
}
