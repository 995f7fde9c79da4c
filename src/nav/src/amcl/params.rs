//! The localizer's parameters: names as amcl's ROS parameters, defaults as amcl's.
use crate::param_source::ParamSource;

#[derive(Debug, Clone, PartialEq)]
pub struct AmclParams {
    pub min_particles: usize,
    pub max_particles: usize,
    /// maximum error between the true and the estimated distribution (KLD-sampling)
    pub kld_err: f64,
    /// upper standard normal quantile for (1 - p) (used as the z value itself, as amcl does)
    pub kld_z: f64,
    /// rotation noise from rotation
    pub odom_alpha1: f64,
    /// rotation noise from translation
    pub odom_alpha2: f64,
    /// translation noise from translation
    pub odom_alpha3: f64,
    /// translation noise from rotation
    pub odom_alpha4: f64,
    /// strafe (sideways) noise from translation, omni model only
    pub odom_alpha5: f64,
    pub laser_z_hit: f64,
    pub laser_z_rand: f64,
    pub laser_sigma_hit: f64,
    pub laser_likelihood_max_dist: f64,
    pub laser_max_beams: usize,
    /// <= 0: use the scan's range_min
    pub laser_min_range: f64,
    /// <= 0: use the scan's range_max
    pub laser_max_range: f64,
    /// translation that triggers a filter update, m
    pub update_min_d: f64,
    /// rotation that triggers a filter update, rad
    pub update_min_a: f64,
    /// filter updates between resamplings
    pub resample_interval: u32,
    /// decay of the slow average of the measurement likelihood (0 disables recovery)
    pub recovery_alpha_slow: f64,
    /// decay of the fast average
    pub recovery_alpha_fast: f64,
    pub initial_pose_x: f64,
    pub initial_pose_y: f64,
    pub initial_pose_a: f64,
    pub initial_cov_xx: f64,
    pub initial_cov_yy: f64,
    pub initial_cov_aa: f64,
    /// seed of the filter's random numbers (not an amcl parameter: runs are reproducible)
    pub seed: u64,
}

impl Default for AmclParams {
    fn default() -> Self {
        AmclParams {
            min_particles: 100,
            max_particles: 5000,
            kld_err: 0.01,
            kld_z: 0.99,
            odom_alpha1: 0.2,
            odom_alpha2: 0.2,
            odom_alpha3: 0.2,
            odom_alpha4: 0.2,
            odom_alpha5: 0.2,
            laser_z_hit: 0.95,
            laser_z_rand: 0.05,
            laser_sigma_hit: 0.2,
            laser_likelihood_max_dist: 2.0,
            laser_max_beams: 30,
            laser_min_range: -1.0,
            laser_max_range: -1.0,
            update_min_d: 0.2,
            update_min_a: std::f64::consts::PI / 6.0,
            resample_interval: 2,
            recovery_alpha_slow: 0.001,
            recovery_alpha_fast: 0.1,
            initial_pose_x: 0.0,
            initial_pose_y: 0.0,
            initial_pose_a: 0.0,
            initial_cov_xx: 0.5 * 0.5,
            initial_cov_yy: 0.5 * 0.5,
            initial_cov_aa: (std::f64::consts::PI / 12.0) * (std::f64::consts::PI / 12.0),
            seed: 42,
        }
    }
}

impl AmclParams {
    /// What Considerate runs on Pepper: odometry noise alphas matching the simulated base
    /// (amcl's 0.2 spreads the particles along corridors faster than Pepper's short laser
    /// can pull them back), a sharper likelihood field (laser_sigma_hit 0.1: the simulated
    /// laser's noise is 2 cm), and updates every 0.1 m / 0.2 rad so the pose follows the
    /// robot closely through doors. No random particles (recovery_alpha_* 0, amcl's
    /// documented default): an unmapped obstacle filling Pepper's 3 m view drops the
    /// short-term likelihood as a kidnap would, and the injected particles have pulled the
    /// estimate into the wrong room; a real kidnap is handled by the global_localization
    /// service.
    pub fn pepper() -> Self {
        AmclParams {
            odom_alpha1: 0.05,
            odom_alpha2: 0.05,
            odom_alpha3: 0.05,
            odom_alpha4: 0.05,
            odom_alpha5: 0.05,
            laser_sigma_hit: 0.1,
            update_min_d: 0.1,
            update_min_a: 0.2,
            recovery_alpha_slow: 0.0,
            recovery_alpha_fast: 0.0,
            ..AmclParams::default()
        }
    }

    /// Pepper's parameters (`pepper`) with what `src` sets, by amcl's names. Particle and
    /// beam counts and the resample interval are at least 1.
    pub fn read(src: &dyn ParamSource) -> Self {
        let d = AmclParams::pepper();
        let f = |n: &str, v: f64| src.f64(n, v);
        AmclParams {
            min_particles: src.count("min_particles", d.min_particles),
            max_particles: src.count("max_particles", d.max_particles),
            kld_err: f("kld_err", d.kld_err),
            kld_z: f("kld_z", d.kld_z),
            odom_alpha1: f("odom_alpha1", d.odom_alpha1),
            odom_alpha2: f("odom_alpha2", d.odom_alpha2),
            odom_alpha3: f("odom_alpha3", d.odom_alpha3),
            odom_alpha4: f("odom_alpha4", d.odom_alpha4),
            odom_alpha5: f("odom_alpha5", d.odom_alpha5),
            laser_z_hit: f("laser_z_hit", d.laser_z_hit),
            laser_z_rand: f("laser_z_rand", d.laser_z_rand),
            laser_sigma_hit: f("laser_sigma_hit", d.laser_sigma_hit),
            laser_likelihood_max_dist: f("laser_likelihood_max_dist", d.laser_likelihood_max_dist),
            laser_max_beams: src.count("laser_max_beams", d.laser_max_beams),
            laser_min_range: f("laser_min_range", d.laser_min_range),
            laser_max_range: f("laser_max_range", d.laser_max_range),
            update_min_d: f("update_min_d", d.update_min_d),
            update_min_a: f("update_min_a", d.update_min_a),
            resample_interval: src.count("resample_interval", d.resample_interval as usize) as u32,
            recovery_alpha_slow: f("recovery_alpha_slow", d.recovery_alpha_slow),
            recovery_alpha_fast: f("recovery_alpha_fast", d.recovery_alpha_fast),
            initial_pose_x: f("initial_pose_x", d.initial_pose_x),
            initial_pose_y: f("initial_pose_y", d.initial_pose_y),
            initial_pose_a: f("initial_pose_a", d.initial_pose_a),
            initial_cov_xx: f("initial_cov_xx", d.initial_cov_xx),
            initial_cov_yy: f("initial_cov_yy", d.initial_cov_yy),
            initial_cov_aa: f("initial_cov_aa", d.initial_cov_aa),
            // an int parameter; a negative one wraps, as it always has
            seed: src.i32("seed", d.seed as i32) as u64,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::param_source::{Defaults, ParamList};

    #[test]
    fn read_takes_amcls_names_over_peppers_values() {
        assert_eq!(AmclParams::read(&Defaults), AmclParams::pepper());
        let src = ParamList::new(&[
            ("min_particles", 0.0),
            ("initial_pose_x", 4.6),
            ("laser_sigma_hit", 0.2),
            ("seed", 7.0),
        ]);
        let p = AmclParams::read(&src);
        assert_eq!(p.min_particles, 1);
        assert_eq!((p.initial_pose_x, p.laser_sigma_hit, p.seed), (4.6, 0.2, 7));
    }
}
