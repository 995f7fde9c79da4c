//! KLD-sampling (Fox 2003): particles are drawn until their number exceeds the bound that
//! keeps the Kullback-Leibler distance between the sample-based and the true posterior
//! below `kld_err` with confidence given by `kld_z`, for the number k of histogram bins
//! the samples so far occupy.
use crate::geometry::{normalize_angle, Pose2D};
use std::collections::HashSet;

/// amcl's histogram resolution: 0.5 m x 0.5 m x 10 degrees.
pub const BIN_XY: f64 = 0.5;
pub const BIN_THETA: f64 = 10.0 * std::f64::consts::PI / 180.0;

pub type Bin = (i32, i32, i32);

pub fn bin_of(p: &Pose2D) -> Bin {
    (
        (p.x / BIN_XY).floor() as i32,
        (p.y / BIN_XY).floor() as i32,
        (normalize_angle(p.theta) / BIN_THETA).floor() as i32,
    )
}

/// Number of particles needed for `k` occupied bins (Wilson-Hilferty approximation of
/// the chi-square quantile), clamped to [min, max].
pub fn sample_bound(k: usize, kld_err: f64, kld_z: f64, min: usize, max: usize) -> usize {
    if k <= 1 {
        return min.max(1).min(max);
    }
    let km1 = (k - 1) as f64;
    let b = 2.0 / (9.0 * km1);
    let x = 1.0 - b + b.sqrt() * kld_z;
    let n = (km1 / (2.0 * kld_err) * x * x * x).ceil();
    (n as usize).clamp(min, max)
}

/// Counts occupied bins while particles are added.
#[derive(Default)]
pub struct BinCounter {
    bins: HashSet<Bin>,
}

impl BinCounter {
    pub fn add(&mut self, p: &Pose2D) {
        self.bins.insert(bin_of(p));
    }
    pub fn count(&self) -> usize {
        self.bins.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bound_grows_with_bins_and_respects_limits() {
        assert_eq!(sample_bound(1, 0.01, 0.99, 100, 5000), 100);
        let a = sample_bound(10, 0.01, 0.99, 1, 100_000);
        let b = sample_bound(100, 0.01, 0.99, 1, 100_000);
        assert!(a < b && a > 400 && a < 700, "{a} {b}");
        // (k-1)/(2 eps) dominates for many bins
        assert!((b as f64 / (99.0 / 0.02) - 1.0).abs() < 0.15);
        assert_eq!(sample_bound(10_000, 0.01, 0.99, 100, 5000), 5000);
        let mut c = BinCounter::default();
        c.add(&Pose2D::new(0.1, 0.1, 0.0));
        c.add(&Pose2D::new(0.2, 0.4, 0.1));
        c.add(&Pose2D::new(0.6, 0.4, 0.1));
        assert_eq!(c.count(), 2);
    }
}
