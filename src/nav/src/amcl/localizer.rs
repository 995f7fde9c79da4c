//! The particle filter. Call [`Localizer::update`] with every scan and the odometry pose
//! at its time; the filter only runs when the robot moved update_min_d / update_min_a
//! since the last run (or an update was forced), then applies the motion model, weighs
//! the particles with the likelihood field, and every resample_interval runs resamples
//! with KLD-sampling. Augmented MCL: a short-term (alpha_fast) and a long-term
//! (alpha_slow) average of the measurement likelihood are kept; when the short one falls
//! below the long one, that share of the resampled particles is drawn uniformly from the
//! free space instead, so the filter can recover from a wrong convergence.
use crate::amcl::estimate::{estimate, PoseEstimate};
use crate::amcl::field::LikelihoodField;
use crate::amcl::kld::{sample_bound, BinCounter};
use crate::amcl::motion;
use crate::amcl::params::AmclParams;
use crate::error::{Error, Result};
use crate::geometry::{angle_diff, Pose2D};
use crate::rng::Rng;
use crate::scan::{Beam, LaserScan};
use std::sync::Arc;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particle {
    pub pose: Pose2D,
    pub weight: f64,
}

// Searching after global localization (tuned on kidnaps into every room of the household):
/// effective number of independent beams
const SEARCH_BEAMS: f64 = 5.0;
/// smallest laser_sigma_hit, m (amcl's default)
const SEARCH_SIGMA: f64 = 0.2;
/// roughening of the resampled particles, m and rad
const SEARCH_JITTER_XY: f64 = 0.05;
const SEARCH_JITTER_A: f64 = 0.05;
/// filter runs in a row with one tight cluster before the search ends
const SEARCH_HOLD: u32 = 5;

pub struct Localizer {
    params: AmclParams,
    field: Arc<LikelihoodField>,
    rng: Rng,
    particles: Vec<Particle>,
    /// odometry pose of the last filter run
    last_odom: Option<Pose2D>,
    force_update: bool,
    runs_since_resample: u32,
    w_slow: f64,
    w_fast: f64,
    /// share of uniformly drawn particles in the last resampling
    random_share: f64,
    estimate: PoseEstimate,
    map_to_odom: Pose2D,
    /// spread out by global localization and not yet converged: the beams are tempered
    searching: bool,
    tight_runs: u32,
}

impl Localizer {
    /// A filter around the initial pose of `params` (initial_pose_*, initial_cov_*).
    pub fn new(params: AmclParams, field: Arc<LikelihoodField>) -> Self {
        let rng = Rng::new(params.seed);
        let pose = Pose2D::new(params.initial_pose_x, params.initial_pose_y, params.initial_pose_a);
        let cov = [
            [params.initial_cov_xx, 0.0, 0.0],
            [0.0, params.initial_cov_yy, 0.0],
            [0.0, 0.0, params.initial_cov_aa],
        ];
        let estimate = PoseEstimate { pose, covariance: cov, weight: 1.0, clusters: 1 };
        let mut l = Localizer {
            params,
            field,
            rng,
            particles: vec![],
            last_odom: None,
            force_update: true,
            runs_since_resample: 0,
            w_slow: 0.0,
            w_fast: 0.0,
            random_share: 0.0,
            estimate,
            map_to_odom: Pose2D::default(),
            searching: false,
            tight_runs: 0,
        };
        l.seed_gaussian(pose, cov);
        l
    }

    pub fn params(&self) -> &AmclParams {
        &self.params
    }
    pub fn particles(&self) -> &[Particle] {
        &self.particles
    }
    pub fn estimate(&self) -> &PoseEstimate {
        &self.estimate
    }
    /// The map -> odom transform (what amcl broadcasts on tf).
    pub fn map_to_odom(&self) -> Pose2D {
        self.map_to_odom
    }
    /// The robot in the map frame for an odometry pose: map -> odom -> base.
    pub fn pose_in_map(&self, odom: &Pose2D) -> Pose2D {
        self.map_to_odom.compose(odom)
    }
    /// Still searching after global localization (not yet one tight cluster)?
    pub fn is_searching(&self) -> bool {
        self.searching
    }

    /// Share of particles drawn at random by the last resampling (augmented MCL).
    pub fn random_share(&self) -> f64 {
        self.random_share
    }

    /// /initialpose: restart the filter around `pose` with covariance `cov` (x, y, theta).
    pub fn set_initial_pose(&mut self, pose: Pose2D, cov: [[f64; 3]; 3]) -> Result<()> {
        if !pose.is_finite() || cov.iter().flatten().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite("initial pose"));
        }
        if !self.field.is_free(pose.x, pose.y) {
            return Err(Error::InitialPoseOffMap { x: pose.x, y: pose.y });
        }
        self.seed_gaussian(pose, cov);
        self.estimate = PoseEstimate { pose, covariance: cov, weight: 1.0, clusters: 1 };
        if let Some(o) = self.last_odom {
            self.map_to_odom = pose.compose(&o.inverse());
        }
        Ok(())
    }

    /// The set_map service: a new map (its likelihood field), and the filter restarted
    /// around `pose` on it. On an error (the pose is not free space there) nothing changes.
    pub fn set_map(
        &mut self,
        field: Arc<LikelihoodField>,
        pose: Pose2D,
        cov: [[f64; 3]; 3],
    ) -> Result<()> {
        let old = std::mem::replace(&mut self.field, field);
        let r = self.set_initial_pose(pose, cov);
        if r.is_err() {
            self.field = old;
        }
        r
    }

    /// New parameters (dynamic_reconfigure): the filter goes on with its particles (KLD
    /// sampling brings their number within the new bounds at the next resampling); `field`
    /// replaces the likelihood field when laser_likelihood_max_dist changed.
    pub fn reconfigure(&mut self, params: AmclParams, field: Option<Arc<LikelihoodField>>) {
        if let Some(f) = field {
            self.field = f;
        }
        self.params = params;
    }

    /// The likelihood field the filter weighs scans on.
    pub fn field(&self) -> &Arc<LikelihoodField> {
        &self.field
    }

    /// The global_localization service: particles spread uniformly over the free space.
    pub fn global_localization(&mut self) {
        let n = self.params.max_particles;
        self.particles =
            (0..n).map(|_| Particle { pose: self.random_pose(), weight: 1.0 / n as f64 }).collect();
        self.reset_averages();
        self.searching = true;
        self.tight_runs = 0;
    }

    /// The request_nomotion_update service: run the filter on the next scan even without motion.
    pub fn request_nomotion_update(&mut self) {
        self.force_update = true;
    }

    /// Feed a scan taken at odometry pose `odom`. Returns whether the filter ran.
    pub fn update(&mut self, odom: Pose2D, scan: &LaserScan) -> Result<bool> {
        if !odom.is_finite() {
            return Err(Error::NonFinite("odometry"));
        }
        if scan.ranges.is_empty()
            || !scan.angle_min.is_finite()
            || !scan.angle_increment.is_finite()
            || scan.range_max.is_nan()
            || scan.range_max <= 0.0
        {
            return Err(Error::InvalidScan(format!(
                "{} ranges, angle_min {}, increment {}, range_max {}",
                scan.ranges.len(),
                scan.angle_min,
                scan.angle_increment,
                scan.range_max
            )));
        }
        let last = match self.last_odom {
            Some(l) => l,
            None => {
                self.last_odom = Some(odom);
                self.force_update = true;
                odom
            }
        };
        let d = last.relative(&odom);
        let moved =
            d.x.hypot(d.y) >= self.params.update_min_d || d.theta.abs() >= self.params.update_min_a;
        if !moved && !self.force_update {
            return Ok(false);
        }
        self.force_update = false;
        self.apply_motion(&d);
        self.apply_scan(scan);
        self.runs_since_resample += 1;
        if self.runs_since_resample >= self.params.resample_interval.max(1) {
            self.resample();
            self.runs_since_resample = 0;
        }
        self.last_odom = Some(odom);
        let poses: Vec<Pose2D> = self.particles.iter().map(|p| p.pose).collect();
        let weights: Vec<f64> = self.particles.iter().map(|p| p.weight).collect();
        if let Some(e) = estimate(&poses, &weights) {
            self.estimate = e;
            if e.weight > 0.9 && e.position_stddev() < 0.2 {
                self.tight_runs += 1;
            } else {
                self.tight_runs = 0;
            }
            if self.tight_runs >= SEARCH_HOLD {
                self.searching = false;
            }
        }
        self.map_to_odom = self.estimate.pose.compose(&odom.inverse());
        Ok(true)
    }

    fn reset_averages(&mut self) {
        self.w_slow = 0.0;
        self.w_fast = 0.0;
        self.force_update = true;
        self.runs_since_resample = 0;
    }

    fn seed_gaussian(&mut self, pose: Pose2D, cov: [[f64; 3]; 3]) {
        let l = cholesky(&cov);
        let n = self.params.max_particles;
        self.particles = (0..n)
            .map(|_| {
                let z = [self.rng.normal(), self.rng.normal(), self.rng.normal()];
                let e: Vec<f64> = (0..3).map(|r| (0..=r).map(|c| l[r][c] * z[c]).sum()).collect();
                Particle {
                    pose: Pose2D::new(
                        pose.x + e[0],
                        pose.y + e[1],
                        crate::geometry::normalize_angle(pose.theta + e[2]),
                    ),
                    weight: 1.0 / n as f64,
                }
            })
            .collect();
        self.reset_averages();
    }

    fn random_pose(&mut self) -> Pose2D {
        let k = self.rng.below(self.field.free_cells.len());
        let (cx, cy) = self.field.free_cell_centre(k);
        let h = 0.5 * self.field.resolution;
        Pose2D::new(
            cx + self.rng.range(-h, h),
            cy + self.rng.range(-h, h),
            self.rng.range(-std::f64::consts::PI, std::f64::consts::PI),
        )
    }

    fn apply_motion(&mut self, d: &Pose2D) {
        let n = motion::noise(&self.params, d);
        for p in &mut self.particles {
            let step = motion::sample(&n, d, &mut self.rng);
            p.pose = p.pose.compose(&step);
        }
    }

    /// Likelihood-field weighting. Beams are subsampled to laser_max_beams; max-range and
    /// invalid readings carry no information and are skipped.
    fn apply_scan(&mut self, scan: &LaserScan) {
        let p = &self.params;
        let range_min = if p.laser_min_range > 0.0 { p.laser_min_range } else { scan.range_min };
        let range_max = if p.laser_max_range > 0.0 { p.laser_max_range } else { scan.range_max };
        let n = scan.ranges.len();
        let step =
            if p.laser_max_beams > 1 { ((n - 1) / (p.laser_max_beams - 1)).max(1) } else { n };
        let beams: Vec<(f64, f64)> = (0..n)
            .step_by(step)
            .filter_map(|i| match scan.beam(i) {
                Beam::Hit(r) if r >= range_min && r < range_max => Some((scan.angle(i), r)),
                _ => None,
            })
            .collect();
        if beams.is_empty() {
            return;
        }
        let nb = beams.len() as f64;
        let z_rand = p.laser_z_rand / range_max;
        let sigma =
            if self.searching { p.laser_sigma_hit.max(SEARCH_SIGMA) } else { p.laser_sigma_hit };
        let two_s2 = 2.0 * sigma * sigma;
        let far = self.field.max_dist;
        let log_l: Vec<f64> = self
            .particles
            .iter()
            .map(|pt| {
                let (s, c) = pt.pose.theta.sin_cos();
                beams
                    .iter()
                    .map(|&(a, r)| {
                        let (sa, ca) = a.sin_cos();
                        // beam direction = particle heading + beam angle
                        let (dx, dy) = (c * ca - s * sa, s * ca + c * sa);
                        let z = self
                            .field
                            .distance(pt.pose.x + r * dx, pt.pose.y + r * dy)
                            .unwrap_or(far);
                        (p.laser_z_hit * (-z * z / two_s2).exp() + z_rand).ln()
                    })
                    .sum()
            })
            .collect();
        // While searching the whole map, a particle a few centimetres and degrees from the
        // true pose scores as badly as a wrong room under the full product of beam
        // likelihoods (the beams are far from independent), and the set collapses onto the
        // wrong place within a few updates. Tempering the product to a few effective beams,
        // a wider sigma and roughening the resampled particles keep the near misses alive
        // until motion and resampling refine them; the search ends after SEARCH_HOLD runs
        // with one tight cluster.
        let log_l: Vec<f64> = if self.searching {
            log_l.iter().map(|l| l * SEARCH_BEAMS / nb).collect()
        } else {
            log_l
        };
        let max_l = log_l.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        // measurement likelihood per beam (geometric mean), weighted by the prior weights:
        // comparable between scans with different numbers of usable beams
        let w_avg: f64 =
            self.particles.iter().zip(&log_l).map(|(pt, l)| pt.weight * (l / nb).exp()).sum();
        let mut total = 0.0;
        for (pt, l) in self.particles.iter_mut().zip(&log_l) {
            pt.weight *= (l - max_l).exp();
            total += pt.weight;
        }
        if total > 0.0 && total.is_finite() {
            for pt in &mut self.particles {
                pt.weight /= total;
            }
        } else {
            let u = 1.0 / self.particles.len() as f64;
            self.particles.iter_mut().for_each(|pt| pt.weight = u);
        }
        if self.w_slow == 0.0 {
            self.w_slow = w_avg;
            self.w_fast = w_avg;
        } else {
            self.w_slow += p.recovery_alpha_slow * (w_avg - self.w_slow);
            self.w_fast += p.recovery_alpha_fast * (w_avg - self.w_fast);
        }
    }

    /// KLD-sampling resampling with augmented-MCL random particles.
    fn resample(&mut self) {
        let p = &self.params;
        let w_diff = if p.recovery_alpha_slow > 0.0 && self.w_slow > 0.0 {
            (1.0 - self.w_fast / self.w_slow).max(0.0)
        } else {
            0.0
        };
        let mut cumulative = Vec::with_capacity(self.particles.len());
        let mut acc = 0.0;
        for pt in &self.particles {
            acc += pt.weight;
            cumulative.push(acc);
        }
        let (min, max, err, z) =
            (p.min_particles.max(1), p.max_particles.max(1), p.kld_err, p.kld_z);
        let mut out: Vec<Particle> = Vec::with_capacity(max);
        let mut bins = BinCounter::default();
        let mut randoms = 0usize;
        while out.len() < max {
            let pose = if self.rng.uniform() < w_diff {
                randoms += 1;
                self.random_pose()
            } else {
                let u = self.rng.uniform() * acc;
                let i = cumulative.partition_point(|&c| c < u).min(self.particles.len() - 1);
                self.particles[i].pose
            };
            bins.add(&pose);
            out.push(Particle { pose, weight: 0.0 });
            if out.len() >= sample_bound(bins.count(), err, z, min, max) {
                break;
            }
        }
        let u = 1.0 / out.len() as f64;
        out.iter_mut().for_each(|pt| pt.weight = u);
        if self.searching {
            let (jx, ja) = (SEARCH_JITTER_XY, SEARCH_JITTER_A);
            for pt in &mut out {
                pt.pose.x += self.rng.gaussian(jx);
                pt.pose.y += self.rng.gaussian(jx);
                pt.pose.theta =
                    crate::geometry::normalize_angle(pt.pose.theta + self.rng.gaussian(ja));
            }
        }
        self.random_share = randoms as f64 / out.len() as f64;
        self.particles = out;
    }

    /// Distance of the estimate from a reference pose: (position error m, heading error rad).
    pub fn error_to(&self, truth: &Pose2D) -> (f64, f64) {
        (
            self.estimate.pose.distance(truth),
            angle_diff(self.estimate.pose.theta, truth.theta).abs(),
        )
    }
}

/// Lower-triangular L with L Lᵀ = cov; falls back to the diagonal if cov is not positive definite.
fn cholesky(cov: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut l = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let d = cov[i][i] - s;
                if d <= 0.0 {
                    let mut diag = [[0.0; 3]; 3];
                    for k in 0..3 {
                        diag[k][k] = cov[k][k].max(0.0).sqrt();
                    }
                    return diag;
                }
                l[i][j] = d.sqrt();
            } else {
                l[i][j] = (cov[i][j] - s) / l[j][j];
            }
        }
    }
    l
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Twist;
    use crate::sim::{SimParams, Simulator, StaticWorld};
    use considerate_map::OccupancyGrid;

    /// A 5 m x 4 m room with an off-centre pillar and a shelf, so the pose is unambiguous.
    fn room() -> OccupancyGrid {
        let mut g = OccupancyGrid::new(100, 80, 0.05, [0.0, 0.0, 0.0], 0);
        for y in 0..80u32 {
            for x in 0..100u32 {
                let wall = x < 2 || y < 2 || x >= 98 || y >= 78;
                let pillar = (30..36).contains(&x) && (50..56).contains(&y);
                let shelf = (70..98).contains(&x) && (10..16).contains(&y);
                if wall || pillar || shelf {
                    let i = g.index(x, y);
                    g.data[i] = 100;
                }
            }
        }
        g
    }

    fn setup(start: Pose2D, init: Pose2D) -> (Simulator, Localizer) {
        let g = room();
        let sim = Simulator::new(Arc::new(StaticWorld::from_grid(&g)), SimParams::default(), start);
        let params = AmclParams {
            initial_pose_x: init.x,
            initial_pose_y: init.y,
            initial_pose_a: init.theta,
            ..AmclParams::default()
        };
        let loc = Localizer::new(params, Arc::new(LikelihoodField::new(&g, 2.0)));
        (sim, loc)
    }

    /// Turn in place for `secs` seconds, feeding the filter a scan every 0.1 s.
    fn turn(sim: &mut Simulator, loc: &mut Localizer, secs: f64) -> usize {
        sim.set_cmd_vel(Twist::new(0.0, 0.0, 0.8)).unwrap();
        let mut runs = 0;
        for _ in 0..(secs * 10.0) as usize {
            sim.step(0.05);
            sim.step(0.05);
            let s = sim.scan();
            runs += loc.update(sim.odom(), &s).unwrap() as usize;
        }
        runs
    }

    #[test]
    fn converges_from_an_offset_initial_pose_and_gates_updates() {
        let truth = Pose2D::new(2.0, 2.0, 0.5);
        let (mut sim, mut loc) = setup(truth, Pose2D::new(2.3, 1.8, 0.7));
        let s = sim.scan();
        assert!(loc.update(sim.odom(), &s).unwrap(), "the first scan always runs the filter");
        assert!(!loc.update(sim.odom(), &s).unwrap(), "no motion, no update");
        loc.request_nomotion_update();
        assert!(loc.update(sim.odom(), &s).unwrap());
        let runs = turn(&mut sim, &mut loc, 8.0);
        assert!((10..=16).contains(&runs), "update_min_a = pi/6 over ~6 rad: {runs}");
        let (e, a) = loc.error_to(&sim.ground_truth());
        // amcl's default parameters over ~16 updates in place: a few degrees of heading error
        assert!(e < 0.1 && a < 0.15, "error {e} m {a} rad");
        assert!(loc.particles().len() < 1000, "KLD shrinks the set: {}", loc.particles().len());
        assert!(loc.estimate().position_stddev() < 0.2);
        // pose_in_map follows odometry between updates
        let p = loc.pose_in_map(&sim.odom());
        assert!(p.distance(&sim.ground_truth()) < 0.15);
    }

    #[test]
    fn global_localization_finds_the_robot_and_recovery_injects_after_a_kidnap() {
        let truth = Pose2D::new(1.2, 3.0, -0.4);
        let (mut sim, mut loc) = setup(truth, Pose2D::new(4.0, 1.0, 0.0));
        loc.global_localization();
        assert_eq!(loc.particles().len(), 5000);
        turn(&mut sim, &mut loc, 16.0);
        let (e, _) = loc.error_to(&sim.ground_truth());
        assert!(e < 0.15, "global localization error {e}");
        // restart the averages while tracking well, then kidnap: the short-term likelihood
        // falls below the long-term one and augmented MCL draws random particles
        let cov = [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.01]];
        loc.set_initial_pose(sim.ground_truth(), cov).unwrap();
        turn(&mut sim, &mut loc, 4.0);
        assert_eq!(loc.random_share(), 0.0, "no injection while tracking");
        sim.teleport(Pose2D::new(3.8, 2.5, 2.0));
        let mut injected = 0.0f64;
        sim.set_cmd_vel(Twist::new(0.0, 0.0, 0.8)).unwrap();
        for _ in 0..200 {
            sim.step(0.05);
            sim.step(0.05);
            let s = sim.scan();
            loc.update(sim.odom(), &s).unwrap();
            injected = injected.max(loc.random_share());
        }
        assert!(injected > 0.05, "random share {injected}");
    }

    #[test]
    fn scans_may_change_their_beam_count() {
        let truth = Pose2D::new(2.0, 2.0, 0.5);
        let (mut sim, mut loc) = setup(truth, truth);
        let s = sim.scan();
        assert!(loc.update(sim.odom(), &s).unwrap());
        // a denser laser, then one without blanks and few beams: all weigh the particles
        for beams in [240, 7] {
            let dense = crate::sim::laser::cast(
                &crate::sim::LaserParams::dense(beams),
                sim.world(),
                &[],
                &sim.ground_truth(),
                &mut Rng::new(3),
            );
            loc.request_nomotion_update();
            assert!(loc.update(sim.odom(), &dense).unwrap());
            assert!(loc.error_to(&truth).0 < 0.1);
        }
        // all beams blank: the filter runs but has nothing to weigh with
        let blank = LaserScan { ranges: vec![-1.0; 61], ..s };
        loc.request_nomotion_update();
        assert!(loc.update(sim.odom(), &blank).unwrap());
    }

    #[test]
    fn bad_input_is_refused() {
        let (_, mut loc) = setup(Pose2D::new(1.0, 1.0, 0.0), Pose2D::new(1.0, 1.0, 0.0));
        let cov = [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]];
        assert_eq!(
            loc.set_initial_pose(Pose2D::new(-3.0, 1.0, 0.0), cov),
            Err(Error::InitialPoseOffMap { x: -3.0, y: 1.0 })
        );
        assert!(loc.set_initial_pose(Pose2D::new(0.02, 1.0, 0.0), cov).is_err(), "inside the wall");
        assert!(loc.set_initial_pose(Pose2D::new(f64::NAN, 1.0, 0.0), cov).is_err());
        assert!(loc.set_initial_pose(Pose2D::new(3.0, 2.0, 0.0), cov).is_ok());
        let scan = LaserScan {
            angle_min: 0.0,
            angle_increment: 0.1,
            range_min: 0.1,
            range_max: 3.0,
            ranges: vec![],
        };
        assert!(matches!(loc.update(Pose2D::default(), &scan), Err(Error::InvalidScan(_))));
        assert!(loc.update(Pose2D::new(f64::INFINITY, 0.0, 0.0), &scan).is_err());
    }
}
