//! Correlative scan matching against the map so far, with the odometry as a prior: the pose
//! that minimises the beams' squared distances to the nearest occupied cell (a likelihood
//! field) plus the odometry's Mahalanobis distance. Where the scan cannot tell poses apart (a
//! corridor longer than the laser's reach, a half-empty map) the prior decides, so the estimate
//! stays with the odometry instead of sliding; gmapping's hill climber has no prior and slides.

use crate::geometry::{normalize_angle, Pose2D};

use super::log_odds::LogOddsGrid;

/// Distances beyond this count as this (an outlier beam should not dominate), m.
const D_MAX: f64 = 0.3;

/// Around a pose, for every cell the surface point (an occupied cell's mean endpoint) nearest
/// to it within D_MAX: the distance of a beam's endpoint to the walls seen so far, finer than
/// the grid (a field of distances between cell centres is off by up to half a cell, and such
/// errors add up over the matches of a long drive).
#[derive(Debug, Clone)]
pub struct MatchField {
    origin: (f64, f64),
    resolution: f64,
    width: usize,
    height: usize,
    nearest: Vec<Option<(f64, f64)>>,
}

impl MatchField {
    /// The field over the square of half-size `half` (m) about (x, y), clipped to the grid.
    pub fn around(grid: &LogOddsGrid, x: f64, y: f64, half: f64) -> MatchField {
        let r = grid.resolution();
        let (gw, gh) = grid.size();
        let (ox, oy) = grid.origin();
        let lo = |v: f64, o: f64| (((v - half - o) / r).floor().max(0.0)) as usize;
        let hi = |v: f64, o: f64, n: usize| ((((v + half - o) / r).ceil()) as usize).min(n);
        let (x0, y0) = (lo(x, ox).min(gw), lo(y, oy).min(gh));
        let (x1, y1) = (hi(x, ox, gw).max(x0), hi(y, oy, gh).max(y0));
        let (w, h) = (x1 - x0, y1 - y0);
        let origin = (ox + x0 as f64 * r, oy + y0 as f64 * r);
        let centre = |i: usize| {
            (origin.0 + ((i % w) as f64 + 0.5) * r, origin.1 + ((i / w) as f64 + 0.5) * r)
        };
        // Dijkstra from every surface point, each cell keeping the nearest point that reached it
        let mut nearest: Vec<Option<(f64, f64)>> = vec![None; w * h];
        let mut best = vec![f64::INFINITY; w * h];
        let mut heap = std::collections::BinaryHeap::new();
        let key = |d: f64| std::cmp::Reverse((d * 1e6) as u64);
        for cy in 0..h {
            for cx in 0..w {
                if grid.is_occupied(x0 + cx, y0 + cy) {
                    let i = cy * w + cx;
                    let p = grid.surface(x0 + cx, y0 + cy);
                    let c = centre(i);
                    let d = (c.0 - p.0).hypot(c.1 - p.1);
                    best[i] = d;
                    nearest[i] = Some(p);
                    heap.push((key(d), i));
                }
            }
        }
        while let Some((std::cmp::Reverse(k), i)) = heap.pop() {
            if k > (best[i] * 1e6) as u64 {
                continue;
            }
            let p = nearest[i].expect("a cell on the heap has a point");
            let (cx, cy) = ((i % w) as i64, (i / w) as i64);
            for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
                let (nx, ny) = (cx + dx, cy + dy);
                if nx < 0 || ny < 0 || nx as usize >= w || ny as usize >= h {
                    continue;
                }
                let j = ny as usize * w + nx as usize;
                let c = centre(j);
                let d = (c.0 - p.0).hypot(c.1 - p.1);
                if d < best[j] && d <= D_MAX + r {
                    best[j] = d;
                    nearest[j] = Some(p);
                    heap.push((key(d), j));
                }
            }
        }
        MatchField { origin, resolution: r, width: w, height: h, nearest }
    }

    /// Distance (m, at most D_MAX) from world point (x, y) to the nearest surface point; D_MAX
    /// outside the field or far from every wall.
    pub fn distance(&self, x: f64, y: f64) -> f64 {
        let cx = ((x - self.origin.0) / self.resolution).floor();
        let cy = ((y - self.origin.1) / self.resolution).floor();
        if cx < 0.0 || cy < 0.0 || cx as usize >= self.width || cy as usize >= self.height {
            return D_MAX;
        }
        match self.nearest[cy as usize * self.width + cx as usize] {
            Some(p) => (x - p.0).hypot(y - p.1).min(D_MAX),
            None => D_MAX,
        }
    }
}

/// How far the odometry's prediction may be off (one standard deviation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prior {
    pub sigma_xy: f64,
    pub sigma_theta: f64,
}

/// The search window about the prediction and the endpoint noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatchParams {
    /// translation searched either side, m
    pub linear_window: f64,
    /// rotation searched either side, rad
    pub angular_window: f64,
    /// standard deviation of a beam's endpoint about the wall (map blur included), m
    pub sigma: f64,
}

impl Default for MatchParams {
    fn default() -> Self {
        MatchParams { linear_window: 0.25, angular_window: 0.2, sigma: 0.05 }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Match {
    pub pose: Pose2D,
    /// the minimised cost (beams + prior)
    pub cost: f64,
    /// gmapping's score of the pose: the sum over beams of exp(-d²/sigma), at most one per
    /// beam (what `minimumScore` is compared with)
    pub score: f64,
}

/// The pose near `predicted` that best explains the endpoints `points` (robot frame, m).
pub fn match_scan(
    field: &MatchField,
    points: &[(f64, f64)],
    predicted: &Pose2D,
    prior: &Prior,
    p: &MatchParams,
) -> Match {
    let inv2s2 = 1.0 / (2.0 * p.sigma * p.sigma);
    let cost = |pose: &Pose2D| {
        let (s, c) = pose.theta.sin_cos();
        let beams: f64 = points
            .iter()
            .map(|&(x, y)| {
                let d = field.distance(pose.x + c * x - s * y, pose.y + s * x + c * y);
                d * d * inv2s2
            })
            .sum();
        let (dx, dy) = (pose.x - predicted.x, pose.y - predicted.y);
        let dt = normalize_angle(pose.theta - predicted.theta);
        beams
            + 0.5 * (dx * dx + dy * dy) / (prior.sigma_xy * prior.sigma_xy)
            + 0.5 * dt * dt / (prior.sigma_theta * prior.sigma_theta)
    };
    // exhaustive over the window at the grid's resolution (and the rotation that moves the
    // farthest beam by about one cell), then a local refinement with halving steps
    let r = field.resolution;
    let reach = points.iter().map(|&(x, y)| x.hypot(y)).fold(1.0, f64::max);
    let a_step = (r / reach).min(p.angular_window.max(1e-3));
    let na = (p.angular_window / a_step).round() as i64;
    let nl = (p.linear_window / r).round() as i64;
    let mut best = (cost(predicted), *predicted);
    for ia in -na..=na {
        let theta = predicted.theta + ia as f64 * a_step;
        for ix in -nl..=nl {
            for iy in -nl..=nl {
                let pose = Pose2D::new(
                    predicted.x + ix as f64 * r,
                    predicted.y + iy as f64 * r,
                    normalize_angle(theta),
                );
                let c = cost(&pose);
                if c < best.0 {
                    best = (c, pose);
                }
            }
        }
    }
    let (mut step_l, mut step_a) = (r / 2.0, a_step / 2.0);
    for _ in 0..6 {
        let mut improved = true;
        while improved {
            improved = false;
            let b = best.1;
            for (dx, dy, da) in [
                (step_l, 0.0, 0.0),
                (-step_l, 0.0, 0.0),
                (0.0, step_l, 0.0),
                (0.0, -step_l, 0.0),
                (0.0, 0.0, step_a),
                (0.0, 0.0, -step_a),
            ] {
                let pose = Pose2D::new(b.x + dx, b.y + dy, normalize_angle(b.theta + da));
                let c = cost(&pose);
                if c < best.0 {
                    best = (c, pose);
                    improved = true;
                }
            }
        }
        step_l /= 2.0;
        step_a /= 2.0;
    }
    let pose = best.1;
    let (s, c) = pose.theta.sin_cos();
    let score = points
        .iter()
        .map(|&(x, y)| {
            let d = field.distance(pose.x + c * x - s * y, pose.y + s * x + c * y);
            (-d * d / p.sigma).exp()
        })
        .sum();
    Match { pose, cost: best.0, score }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scan::LaserScan;

    /// A room 4 m x 3 m (walls at x = 0, 4 and y = 0, 3), scanned from `at` with 180 beams.
    fn room_scan(at: &Pose2D) -> LaserScan {
        let n = 180;
        let inc = std::f64::consts::TAU / n as f64;
        let ranges = (0..n)
            .map(|i| {
                let a = at.theta + i as f64 * inc;
                let (dx, dy) = (a.cos(), a.sin());
                let tx = if dx > 0.0 { (4.0 - at.x) / dx } else { -at.x / dx };
                let ty = if dy > 0.0 { (3.0 - at.y) / dy } else { -at.y / dy };
                tx.min(ty) as f32
            })
            .collect();
        LaserScan { angle_min: 0.0, angle_increment: inc, range_min: 0.1, range_max: 6.0, ranges }
    }

    fn points(scan: &LaserScan) -> Vec<(f64, f64)> {
        scan.beams()
            .filter_map(|(a, b)| match b {
                crate::scan::Beam::Hit(d) => Some((d * a.cos(), d * a.sin())),
                _ => None,
            })
            .collect()
    }

    fn room_map() -> LogOddsGrid {
        let mut g = LogOddsGrid::new(0.05, -1.0, -1.0, 5.0, 4.0);
        for at in
            [Pose2D::new(2.0, 1.5, 0.0), Pose2D::new(1.0, 1.0, 0.3), Pose2D::new(3.0, 2.0, -0.2)]
        {
            for _ in 0..3 {
                g.integrate(&at, &room_scan(&at), 6.0);
            }
        }
        g
    }

    #[test]
    fn finds_the_true_pose_from_an_offset_prediction() {
        let g = room_map();
        let truth = Pose2D::new(2.3, 1.2, 0.1);
        let field = MatchField::around(&g, truth.x, truth.y, 6.0);
        let predicted = Pose2D::new(2.45, 1.1, 0.17);
        let prior = Prior { sigma_xy: 0.2, sigma_theta: 0.2 };
        let m = match_scan(
            &field,
            &points(&room_scan(&truth)),
            &predicted,
            &prior,
            &MatchParams::default(),
        );
        assert!(m.pose.distance(&truth) < 0.03, "{:?}", m.pose);
        assert!((m.pose.theta - truth.theta).abs() < 0.02, "{:?}", m.pose);
        assert!(m.score > 150.0, "most of the 180 beams on a wall: {}", m.score);
    }

    #[test]
    fn keeps_the_prediction_where_the_scan_cannot_tell() {
        // an empty map: every pose is as good as any, so the prior decides
        let g = LogOddsGrid::new(0.05, -1.0, -1.0, 5.0, 4.0);
        let field = MatchField::around(&g, 2.0, 1.5, 6.0);
        let predicted = Pose2D::new(2.0, 1.5, 0.4);
        let prior = Prior { sigma_xy: 0.1, sigma_theta: 0.1 };
        let at = Pose2D::new(2.0, 1.5, 0.4);
        let m = match_scan(
            &field,
            &points(&room_scan(&at)),
            &predicted,
            &prior,
            &MatchParams::default(),
        );
        assert!(m.pose.distance(&predicted) < 1e-9 && (m.pose.theta - 0.4).abs() < 1e-9);
        assert!(m.score < 40.0, "no beam near a wall: {}", m.score);
    }
}
