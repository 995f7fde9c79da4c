//! Simulator, localizer and navigator wired as the ROS nodes are (scan -> amcl -> costmap,
//! amcl pose + odometry -> move_base -> cmd_vel -> simulator), on one explicit clock.
//! Tests and the `nav_bench` binary drive the robot with it.
use crate::amcl::{AmclParams, LikelihoodField, Localizer};
use crate::costmap::{Costmap, CostmapParams};
use crate::geometry::Pose2D;
use crate::navigator::{GoalStatus, NavParams, Navigator};
use crate::scan::LaserScan;
use crate::sim::{Collision, SimParams, Simulator, StaticWorld};
use crate::time;
use considerate_map::OccupancyGrid;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// A tour of every room of the household, by graph node name, from the front door back
/// to it (the localization figures of the tests and of nav_bench).
pub const ROOM_TOUR: [&str; 10] = [
    "welcome_place",
    "caregiver_place",
    "kitchen",
    "dining_room",
    "living_room",
    "alley",
    "office",
    "bedroom",
    "charging_place",
    "welcome_place",
];

/// What every run on one map shares (built once: distance transforms are the costly part).
pub struct MapResources {
    pub grid: OccupancyGrid,
    pub world: Arc<StaticWorld>,
    pub field: Arc<LikelihoodField>,
    pub costmap: Costmap,
}

impl MapResources {
    pub fn new(grid: OccupancyGrid, costmap: &CostmapParams, amcl: &AmclParams) -> Self {
        MapResources {
            world: Arc::new(StaticWorld::from_grid(&grid)),
            field: Arc::new(LikelihoodField::new(&grid, amcl.laser_likelihood_max_dist)),
            costmap: Costmap::new(&grid, costmap.clone()),
            grid,
        }
    }
}

#[derive(Debug, Clone)]
pub struct LoopConfig {
    pub sim: SimParams,
    pub amcl: AmclParams,
    pub nav: NavParams,
    /// simulator step, s
    pub sim_dt: f64,
    /// laser period, s (naoqi's 10 Hz)
    pub scan_period: f64,
}

impl Default for LoopConfig {
    fn default() -> Self {
        // the runs start where the test put the robot, known to about 10 cm / 0.1 rad
        let amcl = AmclParams {
            initial_cov_xx: 0.01,
            initial_cov_yy: 0.01,
            initial_cov_aa: 0.01,
            ..AmclParams::pepper()
        };
        LoopConfig {
            sim: SimParams::default(),
            amcl,
            nav: NavParams::pepper(),
            sim_dt: 0.05,
            scan_period: 0.1,
        }
    }
}

/// Thread time spent in each component.
#[derive(Debug, Clone, Copy, Default)]
pub struct CpuTime {
    /// simulator steps and laser ray-casting
    pub simulator: Duration,
    pub localizer: Duration,
    /// costmap updates, planning, local planning
    pub navigator: Duration,
}

/// Localization error statistics, m (estimate vs ground truth at every scan).
#[derive(Debug, Clone, Copy, Default)]
pub struct ErrorStats {
    pub sum: f64,
    pub max: f64,
    /// where the largest error was seen (ground truth)
    pub max_at: Pose2D,
    pub count: usize,
}

impl ErrorStats {
    pub fn add(&mut self, e: f64, at: Pose2D) {
        self.sum += e;
        if e > self.max {
            self.max = e;
            self.max_at = at;
        }
        self.count += 1;
    }
    pub fn mean(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.sum / self.count as f64
        }
    }
}

/// How one goal went.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalRun {
    pub status: GoalStatus,
    /// simulated seconds from the goal to the end
    pub time: f64,
    /// ground-truth distance driven, m
    pub travelled: f64,
    /// ground truth at the end
    pub final_pose: Pose2D,
    pub collisions: Vec<Collision>,
}

pub struct ClosedLoop {
    pub sim: Simulator,
    pub localizer: Localizer,
    pub navigator: Navigator,
    config: LoopConfig,
    next_scan: f64,
    next_control: f64,
    pub cpu: CpuTime,
    pub localization_error: ErrorStats,
    nav_was_active: bool,
}

impl ClosedLoop {
    /// The robot at `start` (ground truth), the localizer told so with amcl's initial covariance.
    pub fn new(res: &MapResources, config: LoopConfig, start: Pose2D) -> Self {
        let sim = Simulator::new(res.world.clone(), config.sim.clone(), start);
        let amcl = AmclParams {
            initial_pose_x: start.x,
            initial_pose_y: start.y,
            initial_pose_a: start.theta,
            ..config.amcl.clone()
        };
        let localizer = Localizer::new(amcl, res.field.clone());
        let costmap = if res.costmap.params() == &config.nav.costmap {
            res.costmap.clone()
        } else {
            Costmap::new(&res.grid, config.nav.costmap.clone())
        };
        let navigator = Navigator::with_costmap(config.nav.clone(), costmap);
        ClosedLoop {
            sim,
            localizer,
            navigator,
            config,
            next_scan: 0.0,
            next_control: 0.0,
            cpu: CpuTime::default(),
            localization_error: ErrorStats::default(),
            nav_was_active: false,
        }
    }

    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// The localizer's view of the robot in the map frame.
    pub fn estimated_pose(&self) -> Pose2D {
        self.localizer.pose_in_map(&self.sim.odom())
    }

    /// One simulator step; scans and control periods fall due on the simulated clock.
    pub fn tick(&mut self) -> Option<Collision> {
        self.tick_observed(&mut |_, _, _| {})
    }

    /// `tick`, showing each scan with its stamp and the odometry then to `on_scan` (a SLAM
    /// node listening beside the localizer).
    pub fn tick_observed(
        &mut self,
        on_scan: &mut dyn FnMut(f64, Pose2D, &LaserScan),
    ) -> Option<Collision> {
        let t0 = Instant::now();
        let collision = self.sim.step(self.config.sim_dt);
        self.cpu.simulator += t0.elapsed();
        let now = self.sim.time();
        if time::reached(now, self.next_scan) {
            self.next_scan += self.config.scan_period;
            let t0 = Instant::now();
            let scan = self.sim.scan();
            self.cpu.simulator += t0.elapsed();
            let t0 = Instant::now();
            // a refused scan leaves the filter as it was, as amcl's warning does
            let _ = self.localizer.update(self.sim.odom(), &scan);
            on_scan(now, self.sim.odom(), &scan);
            self.cpu.localizer += t0.elapsed();
            let pose = self.estimated_pose();
            self.localization_error
                .add(pose.distance(&self.sim.ground_truth()), self.sim.ground_truth());
            let t0 = Instant::now();
            self.navigator.update_scan_with_odom(now, &pose, &self.sim.odom(), &scan);
            self.cpu.navigator += t0.elapsed();
        }
        if time::reached(now, self.next_control) {
            self.next_control += 1.0 / self.config.nav.controller_frequency;
            let t0 = Instant::now();
            let (pose, odom, vel) = (self.estimated_pose(), self.sim.odom(), self.sim.velocity());
            let out = self.navigator.step_with_odom(now, &pose, &odom, &vel);
            self.cpu.navigator += t0.elapsed();
            // like move_base: commands while a goal is active, one zero command when it
            // ends, and silence otherwise (so a test may drive the base itself)
            let active = out.status == GoalStatus::Active;
            if active || self.nav_was_active {
                let _ = self.sim.set_cmd_vel(out.cmd_vel);
            }
            self.nav_was_active = active;
        }
        collision
    }

    /// Run for `secs` simulated seconds.
    pub fn run_for(&mut self, secs: f64) {
        let end = self.time() + secs;
        while !time::reached(self.time(), end) {
            self.tick();
        }
    }

    /// Send a goal and run until it ends or `timeout` simulated seconds pass.
    pub fn drive_to(&mut self, goal: Pose2D, timeout: f64) -> GoalRun {
        self.drive_to_observed(goal, timeout, &mut |_, _, _| {})
    }

    /// `drive_to`, each scan shown to `on_scan` (see `tick_observed`).
    pub fn drive_to_observed(
        &mut self,
        goal: Pose2D,
        timeout: f64,
        on_scan: &mut dyn FnMut(f64, Pose2D, &LaserScan),
    ) -> GoalRun {
        let (t0, d0, c0) = (self.time(), self.sim.travelled(), self.sim.collisions().len());
        let status = match self.navigator.set_goal(goal, t0) {
            // refused: the navigator's status says how (rejected, aborted) and why
            Err(_) => self.navigator.status().clone(),
            Ok(()) => {
                while self.navigator.status() == &GoalStatus::Active && self.time() - t0 < timeout {
                    self.tick_observed(on_scan);
                }
                // let the last command settle so the robot stands still
                let _ = self.sim.set_cmd_vel(crate::geometry::Twist::ZERO);
                self.navigator.status().clone()
            }
        };
        GoalRun {
            status,
            time: self.time() - t0,
            travelled: self.sim.travelled() - d0,
            final_pose: self.sim.ground_truth(),
            collisions: self.sim.collisions()[c0..].to_vec(),
        }
    }
}
