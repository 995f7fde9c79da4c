//! From particles to one pose: particles are grouped into clusters of touching KLD bins
//! (as amcl does), and the cluster with the largest total weight gives the estimate: its
//! weighted mean (circular mean for the heading) and covariance.
use crate::amcl::kld::{bin_of, Bin};
use crate::geometry::{angle_diff, Pose2D};
use std::collections::BTreeMap;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseEstimate {
    pub pose: Pose2D,
    /// covariance of (x, y, theta), row-major
    pub covariance: [[f64; 3]; 3],
    /// share of the total weight in the chosen cluster
    pub weight: f64,
    /// number of clusters the particles formed
    pub clusters: usize,
}

impl PoseEstimate {
    /// The 6x6 row-major covariance of geometry_msgs/PoseWithCovariance (x y z roll pitch yaw).
    pub fn covariance_6x6(&self) -> [f64; 36] {
        let mut c = [0.0; 36];
        let idx = [0usize, 1, 5];
        for (i, &a) in idx.iter().enumerate() {
            for (j, &b) in idx.iter().enumerate() {
                c[a * 6 + b] = self.covariance[i][j];
            }
        }
        c
    }

    /// Standard deviation of the position, m (sqrt of the larger eigenvalue of the xy block).
    pub fn position_stddev(&self) -> f64 {
        let (a, b, d) = (self.covariance[0][0], self.covariance[0][1], self.covariance[1][1]);
        let tr = 0.5 * (a + d);
        let disc = (0.25 * (a - d).powi(2) + b * b).sqrt();
        (tr + disc).max(0.0).sqrt()
    }
}

/// Estimate from poses and normalised weights; None for an empty set.
pub fn estimate(poses: &[Pose2D], weights: &[f64]) -> Option<PoseEstimate> {
    if poses.is_empty() {
        return None;
    }
    // bins -> particle indices
    let mut bins: BTreeMap<Bin, Vec<usize>> = BTreeMap::new();
    for (i, p) in poses.iter().enumerate() {
        bins.entry(bin_of(p)).or_default().push(i);
    }
    // connected components of bins (26-neighbourhood, heading wraps around)
    let n_theta = (std::f64::consts::TAU / crate::amcl::kld::BIN_THETA).round() as i32;
    let mut label: BTreeMap<Bin, usize> = BTreeMap::new();
    let mut clusters: Vec<Vec<usize>> = vec![];
    for &start in bins.keys() {
        if label.contains_key(&start) {
            continue;
        }
        let id = clusters.len();
        let mut members = vec![];
        let mut stack = vec![start];
        label.insert(start, id);
        while let Some(b) = stack.pop() {
            members.extend_from_slice(&bins[&b]);
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dt in -1..=1 {
                        let t = (b.2 + dt + n_theta / 2).rem_euclid(n_theta) - n_theta / 2;
                        for nb in [(b.0 + dx, b.1 + dy, b.2 + dt), (b.0 + dx, b.1 + dy, t)] {
                            if bins.contains_key(&nb) && !label.contains_key(&nb) {
                                label.insert(nb, id);
                                stack.push(nb);
                            }
                        }
                    }
                }
            }
        }
        clusters.push(members);
    }
    let total: f64 = weights.iter().sum();
    let best = clusters
        .iter()
        .max_by(|a, b| {
            let wa: f64 = a.iter().map(|&i| weights[i]).sum();
            let wb: f64 = b.iter().map(|&i| weights[i]).sum();
            wa.partial_cmp(&wb).unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap();
    let (mut w, mut mx, mut my, mut sc, mut cc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &i in best {
        let wi = weights[i];
        w += wi;
        mx += wi * poses[i].x;
        my += wi * poses[i].y;
        sc += wi * poses[i].theta.sin();
        cc += wi * poses[i].theta.cos();
    }
    if w <= 0.0 {
        // all weights zero: treat the cluster as uniform
        return estimate(
            &best.iter().map(|&i| poses[i]).collect::<Vec<_>>(),
            &vec![1.0; best.len()],
        );
    }
    let mean = Pose2D::new(mx / w, my / w, sc.atan2(cc));
    let mut cov = [[0.0; 3]; 3];
    for &i in best {
        let e = [poses[i].x - mean.x, poses[i].y - mean.y, angle_diff(poses[i].theta, mean.theta)];
        for r in 0..3 {
            for c in 0..3 {
                cov[r][c] += weights[i] / w * e[r] * e[c];
            }
        }
    }
    Some(PoseEstimate {
        pose: mean,
        covariance: cov,
        weight: if total > 0.0 { w / total } else { 1.0 },
        clusters: clusters.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn heaviest_cluster_wins() {
        let mut rng = Rng::new(4);
        let mut poses = vec![];
        let mut w = vec![];
        for _ in 0..300 {
            poses.push(Pose2D::new(
                1.0 + rng.gaussian(0.1),
                2.0 + rng.gaussian(0.1),
                3.1 + rng.gaussian(0.05),
            ));
            w.push(2.0);
        }
        for _ in 0..300 {
            poses.push(Pose2D::new(8.0 + rng.gaussian(0.1), 2.0 + rng.gaussian(0.1), 0.0));
            w.push(1.0);
        }
        let e = estimate(&poses, &w).unwrap();
        assert_eq!(e.clusters, 2);
        assert!((e.pose.x - 1.0).abs() < 0.03 && (e.pose.y - 2.0).abs() < 0.03);
        // the heading straddles +-pi: the circular mean stays near 3.1
        assert!(angle_diff(e.pose.theta, 3.1).abs() < 0.02, "{}", e.pose.theta);
        assert!((e.covariance[0][0] - 0.01).abs() < 0.004, "{:?}", e.covariance);
        assert!((e.weight - 2.0 / 3.0).abs() < 1e-9);
        assert!((e.position_stddev() - 0.1).abs() < 0.02);
        let c6 = e.covariance_6x6();
        assert_eq!(c6[0], e.covariance[0][0]);
        assert_eq!(c6[35], e.covariance[2][2]);
        assert_eq!(c6[5], e.covariance[0][2]);
    }
}
