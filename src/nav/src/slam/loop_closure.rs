//! Finding loop closures: when the robot comes back near a pose of the graph it left a
//! while ago (by the path driven since), its scan is matched against a small map built only
//! from the scans taken around that old pose, over a wide window. A match that fits most
//! beams tightly becomes an edge of the pose graph; a doubtful one is ignored (a wrong loop
//! edge bends the whole map).

use crate::geometry::Pose2D;

use super::log_odds::LogOddsGrid;
use super::matcher::{match_scan, MatchField, MatchParams, Prior};

/// When and how loops are looked for (the SLAM's own parameters; gmapping has none).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopParams {
    /// a new graph node every this far (m) or this much turn (rad)
    pub node_spacing: f64,
    pub node_turn: f64,
    /// look for old nodes within this distance of the estimate (m) ...
    pub search_radius: f64,
    /// ... left at least this much driving ago (m)
    pub min_path: f64,
    /// the match's window about the estimate (m, rad)
    pub linear_window: f64,
    pub angular_window: f64,
    /// accept when at least this share of the beams ends within `tight` (m) of a wall of
    /// the old map, with at least `min_beams` beams
    pub inlier_share: f64,
    pub tight: f64,
    pub min_beams: usize,
}

impl Default for LoopParams {
    fn default() -> Self {
        LoopParams {
            node_spacing: 0.5,
            node_turn: 0.5,
            search_radius: 1.5,
            min_path: 5.0,
            linear_window: 0.4,
            angular_window: 0.25,
            inlier_share: 0.8,
            tight: 0.04,
            min_beams: 25,
        }
    }
}

/// A scan matched against an old map: where the robot is in it, and how well it fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopMatch {
    pub pose: Pose2D,
    /// the share of beams within `tight` of a wall
    pub inliers: f64,
}

/// Match `points` (robot frame) taken near `estimate` against `old` (a map of the old
/// visit's scans); Some only when the fit is tight enough to trust.
pub fn close_loop(
    old: &LogOddsGrid,
    points: &[(f64, f64)],
    estimate: &Pose2D,
    reach: f64,
    sigma: f64,
    p: &LoopParams,
) -> Option<LoopMatch> {
    if points.len() < p.min_beams {
        return None;
    }
    let field = MatchField::around(old, estimate.x, estimate.y, reach + p.linear_window + 0.5);
    // a weak prior: the estimate has drifted by an unknown amount within the window
    let prior = Prior { sigma_xy: p.linear_window, sigma_theta: p.angular_window };
    let window =
        MatchParams { linear_window: p.linear_window, angular_window: p.angular_window, sigma };
    let m = match_scan(&field, points, estimate, &prior, &window);
    let (s, c) = m.pose.theta.sin_cos();
    let tight = points
        .iter()
        .filter(|&&(x, y)| {
            field.distance(m.pose.x + c * x - s * y, m.pose.y + s * x + c * y) <= p.tight
        })
        .count();
    let inliers = tight as f64 / points.len() as f64;
    // a best pose on the window's edge may lie beyond it: not trusted
    let d = m.pose.relative(estimate);
    let inside = d.x.hypot(d.y) < 0.95 * p.linear_window
        && crate::geometry::normalize_angle(d.theta).abs() < 0.95 * p.angular_window;
    (inliers >= p.inlier_share && inside).then_some(LoopMatch { pose: m.pose, inliers })
}
