//! Omni-directional odometry motion model. The odometry displacement since the last
//! update is applied to every particle in the particle's own frame, with zero-mean
//! Gaussian noise whose standard deviation grows linearly with the motion, each alpha
//! meaning what amcl's odom_alpha documentation says.
use crate::amcl::params::AmclParams;
use crate::geometry::Pose2D;
use crate::rng::Rng;

/// Noise standard deviations of one odometry displacement `d` (body frame of the old pose).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionNoise {
    pub along: f64,
    pub strafe: f64,
    pub rot: f64,
}

pub fn noise(p: &AmclParams, d: &Pose2D) -> MotionNoise {
    let trans = d.x.hypot(d.y);
    let rot = d.theta.abs();
    MotionNoise {
        rot: p.odom_alpha1 * rot + p.odom_alpha2 * trans,
        along: p.odom_alpha3 * trans + p.odom_alpha4 * rot,
        strafe: p.odom_alpha5 * trans + p.odom_alpha4 * rot,
    }
}

/// A noisy version of the body-frame displacement `d`, to be composed onto a particle.
pub fn sample(n: &MotionNoise, d: &Pose2D, rng: &mut Rng) -> Pose2D {
    let bearing = d.y.atan2(d.x);
    let (s, c) = bearing.sin_cos();
    let along = d.x.hypot(d.y) + rng.gaussian(n.along);
    let strafe = rng.gaussian(n.strafe);
    Pose2D::new(along * c - strafe * s, along * s + strafe * c, d.theta + rng.gaussian(n.rot))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_grows_with_motion_and_mean_is_unbiased() {
        let p = AmclParams::default();
        let d = Pose2D::new(0.3, 0.1, 0.2);
        let n = noise(&p, &d);
        assert!((n.along - (0.2 * d.x.hypot(d.y) + 0.2 * 0.2)).abs() < 1e-12);
        let mut rng = Rng::new(9);
        let k = 20000;
        let (mut mx, mut my, mut mt, mut vx) = (0.0, 0.0, 0.0, 0.0);
        for _ in 0..k {
            let s = sample(&n, &d, &mut rng);
            mx += s.x;
            my += s.y;
            mt += s.theta;
            vx += (s.x - d.x).powi(2);
        }
        let kf = k as f64;
        assert!(
            (mx / kf - d.x).abs() < 0.005
                && (my / kf - d.y).abs() < 0.005
                && (mt / kf - d.theta).abs() < 0.005
        );
        assert!(vx / kf > 1e-4);
        let still = noise(&p, &Pose2D::default());
        let s = sample(&still, &Pose2D::default(), &mut rng);
        assert_eq!(s, Pose2D::default());
    }
}
