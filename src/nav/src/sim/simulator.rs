//! The simulated robot: velocity commands in, ground truth, odometry and laser scans out.
use crate::error::{Error, Result};
use crate::footprint::Footprint;
use crate::geometry::{integrate, Pose2D, Twist};
use crate::param_source::ParamSource;
use crate::pepper;
use crate::rng::Rng;
use crate::scan::LaserScan;
use crate::sim::laser::{self, LaserParams};
use crate::sim::obstacles::{ObstacleId, Shape};
use crate::sim::world::StaticWorld;
use std::sync::Arc;

#[derive(Debug, Clone, PartialEq)]
pub struct SimParams {
    pub max_vel_x: f64,
    pub max_vel_y: f64,
    /// the combined speed sqrt(vx² + vy²) is clamped to this too
    pub max_vel_trans: f64,
    pub max_vel_theta: f64,
    pub acc_lim_x: f64,
    pub acc_lim_y: f64,
    pub acc_lim_theta: f64,
    /// the collision disc: radius and its centre's x in the base frame (the URDF's)
    pub footprint_radius: f64,
    pub footprint_offset_x: f64,
    /// odometry noise: stddev of the relative error of each translation component
    pub odom_noise_trans: f64,
    /// stddev of the yaw error per radian turned
    pub odom_noise_rot: f64,
    /// stddev of the yaw error per metre driven (wheel slip)
    pub odom_noise_rot_per_m: f64,
    pub laser: LaserParams,
    pub seed: u64,
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            max_vel_x: pepper::MAX_VEL_XY,
            max_vel_y: pepper::MAX_VEL_XY,
            max_vel_trans: pepper::MAX_VEL_XY,
            max_vel_theta: pepper::MAX_VEL_THETA,
            acc_lim_x: pepper::ACC_LIM_XY,
            acc_lim_y: pepper::ACC_LIM_XY,
            acc_lim_theta: pepper::ACC_LIM_THETA,
            footprint_radius: pepper::FOOTPRINT_RADIUS,
            footprint_offset_x: pepper::FOOTPRINT_OFFSET_X,
            odom_noise_trans: 0.03,
            odom_noise_rot: 0.03,
            odom_noise_rot_per_m: 0.02,
            laser: LaserParams::default(),
            seed: 1,
        }
    }
}

impl SimParams {
    /// The defaults with what `src` sets (pepper_sim's names); the footprint disc is
    /// `footprint`'s unless `footprint_radius` overrides its radius. `laser_beams` other
    /// than naoqi's 61 gives a dense laser of that many beams (at least 2).
    pub fn read(src: &dyn ParamSource, footprint: &Footprint) -> Self {
        let d = SimParams::default();
        let beams = src.i32("laser_beams", pepper::LASER_BEAMS as i32);
        let laser = if beams == pepper::LASER_BEAMS as i32 {
            LaserParams::default()
        } else {
            LaserParams::dense(beams.max(2) as usize)
        };
        SimParams {
            max_vel_x: src.f64("max_vel_x", d.max_vel_x),
            max_vel_y: src.f64("max_vel_y", d.max_vel_y),
            max_vel_trans: src.f64("max_vel_trans", d.max_vel_trans),
            max_vel_theta: src.f64("max_vel_theta", d.max_vel_theta),
            acc_lim_x: src.f64("acc_lim_x", d.acc_lim_x),
            acc_lim_y: src.f64("acc_lim_y", d.acc_lim_y),
            acc_lim_theta: src.f64("acc_lim_theta", d.acc_lim_theta),
            footprint_radius: src.f64("footprint_radius", footprint.radius),
            footprint_offset_x: footprint.offset_x,
            odom_noise_trans: src.f64("odom_noise_trans", d.odom_noise_trans),
            odom_noise_rot: src.f64("odom_noise_rot", d.odom_noise_rot),
            odom_noise_rot_per_m: src.f64("odom_noise_rot_per_m", d.odom_noise_rot_per_m),
            laser: LaserParams {
                range_noise: src.f64("laser_range_noise", LaserParams::default().range_noise),
                ..laser
            },
            seed: src.i32("seed", d.seed as i32) as u64,
        }
    }
}

/// The robot touched something; it was stopped at its last free pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Collision {
    pub time: f64,
    /// where it stopped (ground truth)
    pub pose: Pose2D,
    /// None: the static map; Some: that movable obstacle
    pub obstacle: Option<ObstacleId>,
}

pub struct Simulator {
    world: Arc<StaticWorld>,
    params: SimParams,
    rng: Rng,
    obstacles: Vec<(ObstacleId, Shape)>,
    next_id: ObstacleId,
    truth: Pose2D,
    odom: Pose2D,
    velocity: Twist,
    cmd: Twist,
    /// whole nanoseconds, so the clock reads the same at step k whatever came before
    time_ns: i64,
    collisions: Vec<Collision>,
    travelled: f64,
    min_clearance: f64,
    digest: u64,
}

/// FNV-1a over 64-bit words: the trajectory digest.
fn fnv(h: u64, word: u64) -> u64 {
    let mut h = h;
    for b in word.to_le_bytes() {
        h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
    }
    h
}
const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

impl Simulator {
    /// A robot standing still at `start` (ground truth); odometry starts at the origin.
    pub fn new(world: Arc<StaticWorld>, params: SimParams, start: Pose2D) -> Self {
        let rng = Rng::new(params.seed);
        Simulator {
            world,
            params,
            rng,
            obstacles: vec![],
            next_id: 1,
            truth: start,
            odom: Pose2D::default(),
            velocity: Twist::ZERO,
            cmd: Twist::ZERO,
            time_ns: 0,
            collisions: vec![],
            travelled: 0.0,
            min_clearance: f64::INFINITY,
            digest: FNV_OFFSET,
        }
    }

    pub fn params(&self) -> &SimParams {
        &self.params
    }
    pub fn world(&self) -> &Arc<StaticWorld> {
        &self.world
    }
    pub fn time(&self) -> f64 {
        self.time_ns as f64 * 1e-9
    }
    pub fn ground_truth(&self) -> Pose2D {
        self.truth
    }
    /// The odometry frame pose (what /odom and tf odom -> base_footprint carry).
    pub fn odom(&self) -> Pose2D {
        self.odom
    }
    /// Body-frame velocity the base actually has.
    pub fn velocity(&self) -> Twist {
        self.velocity
    }
    /// Every collision so far.
    pub fn collisions(&self) -> &[Collision] {
        &self.collisions
    }
    /// Ground-truth distance driven, m.
    pub fn travelled(&self) -> f64 {
        self.travelled
    }

    /// The footprint's distance to the nearest obstacle (map or movable) now, m (exact up to
    /// 0.3 m, a lower bound beyond).
    pub fn clearance(&self) -> f64 {
        self.clearance_of(&self.truth)
    }
    /// The smallest clearance since the start (over every pose the robot stood at).
    pub fn min_clearance(&self) -> f64 {
        self.min_clearance.min(self.clearance())
    }
    /// A hash of every ground-truth pose the robot moved to, in order (steps at rest leave
    /// it unchanged): equal digests, equal trajectories.
    pub fn trajectory_digest(&self) -> u64 {
        self.digest
    }

    /// Centre of the collision disc at `pose`.
    fn disc_centre(&self, pose: &Pose2D) -> (f64, f64) {
        let o = self.params.footprint_offset_x;
        (pose.x + o * pose.theta.cos(), pose.y + o * pose.theta.sin())
    }

    fn clearance_of(&self, pose: &Pose2D) -> f64 {
        let r = self.params.footprint_radius;
        let (cx, cy) = self.disc_centre(pose);
        let map = self.world.clearance_at(cx, cy, r + 0.3);
        let movable =
            self.obstacles.iter().map(|(_, s)| s.distance(cx, cy)).fold(f64::INFINITY, f64::min);
        map.min(movable) - r
    }

    /// Set the commanded velocity (held until the next command). A non-finite command
    /// stops the robot and is reported.
    pub fn set_cmd_vel(&mut self, cmd: Twist) -> Result<()> {
        if !cmd.is_finite() {
            self.cmd = Twist::ZERO;
            return Err(Error::NonFiniteCommand(cmd));
        }
        let p = &self.params;
        let mut c = Twist::new(
            cmd.vx.clamp(-p.max_vel_x, p.max_vel_x),
            cmd.vy.clamp(-p.max_vel_y, p.max_vel_y),
            cmd.wz.clamp(-p.max_vel_theta, p.max_vel_theta),
        );
        let s = c.speed();
        if s > p.max_vel_trans {
            c.vx *= p.max_vel_trans / s;
            c.vy *= p.max_vel_trans / s;
        }
        self.cmd = c;
        Ok(())
    }

    /// The command after clamping to the limits.
    pub fn cmd_vel(&self) -> Twist {
        self.cmd
    }

    /// Advance by `dt` seconds. Returns the collision if the robot hit something this step.
    pub fn step(&mut self, dt: f64) -> Option<Collision> {
        let p = &self.params;
        let ramp = |v: f64, target: f64, acc: f64| v + (target - v).clamp(-acc * dt, acc * dt);
        let v = Twist::new(
            ramp(self.velocity.vx, self.cmd.vx, p.acc_lim_x),
            ramp(self.velocity.vy, self.cmd.vy, p.acc_lim_y),
            ramp(self.velocity.wz, self.cmd.wz, p.acc_lim_theta),
        );
        self.time_ns += crate::time::to_nanos(dt);
        if v == Twist::ZERO {
            // at rest nothing moves and nothing is drawn from the noise generator, so how
            // long the robot waits (for a goal, say) never changes what happens after (the
            // pose algebra of a zero step is not exactly zero: test the twist, not the delta)
            self.velocity = v;
            return None;
        }
        let next = integrate(&self.truth, &v, dt);
        if let Some(obstacle) = self.collides(&next) {
            self.velocity = Twist::ZERO;
            self.cmd = Twist::ZERO;
            let c = Collision { time: self.time(), pose: self.truth, obstacle };
            self.collisions.push(c);
            return Some(c);
        }
        let delta = self.truth.relative(&next);
        self.velocity = v;
        self.travelled += delta.x.hypot(delta.y);
        self.truth = next;
        self.min_clearance = self.min_clearance.min(self.clearance_of(&next));
        for w in [next.x.to_bits(), next.y.to_bits(), next.theta.to_bits()] {
            self.digest = fnv(self.digest, w);
        }
        let measured = self.noisy(delta);
        self.odom = self.odom.compose(&measured);
        None
    }

    /// Odometry's view of a body-frame motion.
    fn noisy(&mut self, d: Pose2D) -> Pose2D {
        let p = self.params.clone();
        let dist = d.x.hypot(d.y);
        Pose2D::new(
            d.x * (1.0 + self.rng.gaussian(p.odom_noise_trans)),
            d.y * (1.0 + self.rng.gaussian(p.odom_noise_trans)),
            d.theta
                + self
                    .rng
                    .gaussian(p.odom_noise_rot * d.theta.abs() + p.odom_noise_rot_per_m * dist),
        )
    }

    /// Some(None): the map; Some(Some(id)): an obstacle; None: free.
    fn collides(&self, pose: &Pose2D) -> Option<Option<ObstacleId>> {
        let r = self.params.footprint_radius;
        let (cx, cy) = self.disc_centre(pose);
        if self.world.clearance_at(cx, cy, r) < r {
            return Some(None);
        }
        self.obstacles.iter().find(|(_, s)| s.distance(cx, cy) < r).map(|(id, _)| Some(*id))
    }

    /// Whether the footprint at `pose` touches the map or an obstacle.
    pub fn in_collision(&self, pose: &Pose2D) -> bool {
        self.collides(pose).is_some()
    }

    /// A scan from the current ground-truth pose. Its range noise is drawn from a generator
    /// seeded by the seed and the pose: scans taken standing still are identical, and how
    /// many were taken never changes later ones.
    pub fn scan(&mut self) -> LaserScan {
        let shapes: Vec<Shape> = self.obstacles.iter().map(|(_, s)| *s).collect();
        let t = &self.truth;
        let key = [t.x.to_bits(), t.y.to_bits(), t.theta.to_bits()]
            .into_iter()
            .fold(fnv(FNV_OFFSET, self.params.seed), fnv);
        let mut rng = Rng::new(key);
        laser::cast(&self.params.laser, &self.world, &shapes, &self.truth, &mut rng)
    }

    pub fn add_obstacle(&mut self, shape: Shape) -> Result<ObstacleId> {
        if !shape.is_valid() {
            return Err(Error::InvalidObstacle(shape));
        }
        let id = self.next_id;
        self.next_id += 1;
        self.obstacles.push((id, shape));
        Ok(id)
    }

    /// false if there was no such obstacle
    pub fn remove_obstacle(&mut self, id: ObstacleId) -> bool {
        let before = self.obstacles.len();
        self.obstacles.retain(|(i, _)| *i != id);
        self.obstacles.len() != before
    }

    pub fn obstacles(&self) -> &[(ObstacleId, Shape)] {
        &self.obstacles
    }

    /// Move the robot without odometry noticing (a kidnap, or a test's set-up).
    pub fn teleport(&mut self, pose: Pose2D) {
        self.truth = pose;
        self.velocity = Twist::ZERO;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use considerate_map::OccupancyGrid;

    fn corridor() -> Arc<StaticWorld> {
        // 6 m x 2 m free, walls at the border; origin (0, 0), 0.05 m
        let g = OccupancyGrid::walled(120, 40, 0.05, [0.0, 0.0, 0.0], |_, _| false);
        Arc::new(StaticWorld::from_grid(&g))
    }

    fn exact() -> SimParams {
        SimParams {
            odom_noise_trans: 0.0,
            odom_noise_rot: 0.0,
            odom_noise_rot_per_m: 0.0,
            ..SimParams::default()
        }
    }

    #[test]
    fn clamps_speed_and_acceleration() {
        let mut s = Simulator::new(corridor(), exact(), Pose2D::new(1.0, 1.0, 0.0));
        s.set_cmd_vel(Twist::new(2.0, 2.0, 5.0)).unwrap();
        let c = s.cmd_vel();
        assert!((c.speed() - 0.35).abs() < 1e-12 && c.wz == 1.0);
        s.step(0.1);
        // 0.6 m/s² for 0.1 s
        assert!((s.velocity().vx - 0.06).abs() < 1e-12);
        for _ in 0..20 {
            s.step(0.1);
        }
        assert!((s.velocity().speed() - 0.35).abs() < 1e-9);
        assert!(s.set_cmd_vel(Twist::new(f64::NAN, 0.0, 0.0)).is_err());
        assert_eq!(s.cmd_vel(), Twist::ZERO);
    }

    #[test]
    fn exact_odometry_tracks_truth_and_noise_is_seeded() {
        let start = Pose2D::new(1.0, 1.0, 0.3);
        let mut s = Simulator::new(corridor(), exact(), start);
        s.set_cmd_vel(Twist::new(0.3, 0.05, 0.2)).unwrap();
        for _ in 0..50 {
            assert!(s.step(0.05).is_none());
        }
        let expect = start.compose(&s.odom());
        assert!(expect.distance(&s.ground_truth()) < 1e-9);
        let run = |seed| {
            let mut s =
                Simulator::new(corridor(), SimParams { seed, ..SimParams::default() }, start);
            s.set_cmd_vel(Twist::new(0.3, 0.0, 0.0)).unwrap();
            for _ in 0..100 {
                s.step(0.05);
            }
            s.odom()
        };
        assert_eq!(run(5), run(5));
        assert_ne!(run(5), run(6));
    }

    #[test]
    fn stops_at_walls_and_obstacles() {
        let mut s = Simulator::new(corridor(), exact(), Pose2D::new(1.0, 1.0, 0.0));
        let id = s.add_obstacle(Shape::Circle { x: 2.5, y: 1.0, radius: 0.2 }).unwrap();
        s.set_cmd_vel(Twist::new(0.35, 0.0, 0.0)).unwrap();
        let mut hit = None;
        for _ in 0..200 {
            if let Some(c) = s.step(0.05) {
                hit = Some(c);
                break;
            }
        }
        let c = hit.expect("must hit the obstacle");
        assert_eq!(c.obstacle, Some(id));
        // the disc (r 0.245, centre 0.02 m behind) meets the circle's surface at x = 2.3
        assert!(c.pose.x > 2.04 && c.pose.x <= 2.075, "{:?}", c.pose);
        assert_eq!(s.velocity(), Twist::ZERO);
        // the scan sees it in front
        assert!(s.scan().ranges[30] < 0.3);
        assert!(s.remove_obstacle(id) && !s.remove_obstacle(id));
        s.set_cmd_vel(Twist::new(0.0, -0.35, 0.0)).unwrap();
        let mut wall = None;
        for _ in 0..200 {
            if let Some(c) = s.step(0.05) {
                wall = Some(c);
                break;
            }
        }
        let c = wall.expect("must hit the wall");
        assert_eq!(c.obstacle, None);
        assert!(c.pose.y >= 0.295 && c.pose.y < 0.33, "{:?}", c.pose);
        assert!(s.add_obstacle(Shape::Circle { x: 0.0, y: 0.0, radius: -1.0 }).is_err());
    }

    #[test]
    fn waiting_changes_nothing_that_follows() {
        let run = |idle: usize| {
            // a heading whose zero step is not exactly zero in pose algebra
            let mut s =
                Simulator::new(corridor(), SimParams::default(), Pose2D::new(1.0, 1.0, 0.7));
            for _ in 0..idle {
                s.step(0.05);
                let _ = s.scan();
            }
            s.set_cmd_vel(Twist::new(0.3, 0.0, 0.1)).unwrap();
            let mut scans = vec![];
            for _ in 0..40 {
                s.step(0.05);
                scans.push(s.scan().ranges);
            }
            (s.odom(), s.ground_truth(), s.trajectory_digest(), scans)
        };
        let a = run(0);
        assert_eq!(a, run(57));
        let mut still =
            Simulator::new(corridor(), SimParams::default(), Pose2D::new(1.0, 1.0, 0.0));
        let d0 = still.trajectory_digest();
        still.step(0.05);
        assert_eq!(still.trajectory_digest(), d0, "standing still leaves the digest");
        assert_eq!(still.scan(), still.scan(), "two scans from one pose are one scan");
        assert_ne!(a.2, d0);
    }

    #[test]
    fn clearance_is_the_footprint_to_the_nearest_surface() {
        // wall cells y < 0.05; the disc centre is at the pose (heading along y, offset -0.02 in y)
        let mut s = Simulator::new(
            corridor(),
            exact(),
            Pose2D::new(3.0, 0.45, std::f64::consts::FRAC_PI_2),
        );
        assert!((s.clearance() - (0.43 - 0.05 - 0.245)).abs() < 1e-6, "{}", s.clearance());
        s.add_obstacle(Shape::Circle { x: 3.5, y: 0.43, radius: 0.2 }).unwrap();
        assert!((s.clearance() - (0.5 - 0.2 - 0.245)).abs() < 1e-6, "{}", s.clearance());
        // driving away (along +y): the smallest clearance stays the one at the start
        s.set_cmd_vel(Twist::new(0.2, 0.0, 0.0)).unwrap();
        for _ in 0..10 {
            assert!(s.step(0.05).is_none());
        }
        assert!(s.clearance() > s.min_clearance() + 1e-3, "{}", s.clearance());
        assert!((s.min_clearance() - 0.055).abs() < 1e-4, "{}", s.min_clearance());
    }
}
