//! pepper_sim's loop without ROS: the clock it runs (wall, simulated, lockstep), when a scan
//! is due, the commands from cmd_vel and from tests (movable obstacles by the ids tests give
//! them, teleports) applied between steps, the step itself, and what to report after it
//! (coming to rest, a new collision). The node publishes the state and the events.
use crate::geometry::{Pose2D, Twist};
use crate::param_source::ParamSource;
use crate::scan::LaserScan;
use crate::sim::{Governor, ObstacleId, Shape, SimParams, Simulator, StaticWorld};
use crate::time;
use std::collections::BTreeMap;
use std::sync::Arc;

/// pepper_sim's own parameters (the robot's are `SimParams`).
#[derive(Debug, Clone, PartialEq)]
pub struct SimLoopParams {
    /// simulated seconds per wall second: the cap in lockstep (<= 0: none), the target
    /// free-running
    pub speed_up: f64,
    pub start: Pose2D,
    /// the step, s (0.005..0.2)
    pub dt: f64,
    /// between scans, s (the laser at 0.1 Hz at least)
    pub scan_period: f64,
    /// the controller's command period the governor expects, s
    pub command_period: f64,
    /// how long the lockstep clock waits for its members to say hello, s
    pub join_timeout: f64,
}

impl SimLoopParams {
    pub fn read(src: &dyn ParamSource) -> Self {
        SimLoopParams {
            speed_up: src.f64("speed_up", 1.0),
            start: Pose2D::new(
                src.f64("initial_pose_x", 4.6),
                src.f64("initial_pose_y", 7.1),
                src.f64("initial_pose_a", std::f64::consts::PI),
            ),
            dt: src.f64("sim_dt", 0.05).clamp(0.005, 0.2),
            scan_period: 1.0 / src.f64("laser_frequency", 10.0).max(0.1),
            command_period: src.f64("command_period", 0.1),
            join_timeout: src.f64("lockstep_join_timeout", 60.0).max(0.0),
        }
    }
}

/// Who sets the pace of simulated time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SimClock {
    /// ROS time is the wall clock; the simulation starts at `start` (s) and runs at 1x
    Wall { start: f64 },
    /// the simulator publishes /clock, `speed_up` times the wall clock, slowed by the
    /// governor when commands fall behind
    FreeRunning,
    /// the simulator publishes /clock and steps when the loop's members have answered
    Lockstep,
}

impl SimClock {
    /// From `/use_sim_time` and `/lockstep`; lockstep without the simulated clock runs free,
    /// and the text says why. `wall_now`: ROS time now (used on the wall clock only).
    pub fn new(
        use_sim_time: bool,
        lockstep: bool,
        wall_now: f64,
    ) -> (SimClock, Option<&'static str>) {
        match (use_sim_time, lockstep) {
            (true, true) => (SimClock::Lockstep, None),
            (true, false) => (SimClock::FreeRunning, None),
            (false, l) => (
                SimClock::Wall { start: wall_now },
                l.then_some("/lockstep needs /use_sim_time true (the simulator must own the clock); running free"),
            ),
        }
    }

    /// Simulated time at the first step: 1 s on a fresh clock (0 means "no time yet" to ROS
    /// nodes), the start on the wall clock.
    pub fn t0(&self) -> f64 {
        match *self {
            SimClock::Wall { start } => start,
            _ => 1.0,
        }
    }

    pub fn publishes_clock(&self) -> bool {
        !matches!(self, SimClock::Wall { .. })
    }

    pub fn describe(&self, speed_up: f64) -> String {
        match self {
            SimClock::Wall { .. } => "wall clock".to_string(),
            SimClock::Lockstep => format!("lockstep clock (cap x{speed_up})"),
            SimClock::FreeRunning => format!("free-running clock x{speed_up}"),
        }
    }
}

/// A command from a subscriber, applied before the next step.
#[derive(Debug, Clone, PartialEq)]
pub enum SimCommand {
    Cmd(Twist),
    /// add (or replace) the obstacle a test calls `id`
    Add(i32, Shape),
    Delete(i32),
    DeleteAll,
    Teleport(Pose2D),
}

/// Something the node reports or publishes.
#[derive(Debug, Clone, PartialEq)]
pub enum SimEvent {
    Info(String),
    Warn(String),
    /// the movable obstacles changed: every one now, by the tests' ids
    Obstacles(Vec<(i32, Shape)>),
    /// the base stopped against something at `pose` (~collision), at simulated `time`
    Collision {
        pose: Pose2D,
        time: f64,
    },
}

/// The state of one step, before the clock moves on.
#[derive(Debug, Clone, PartialEq)]
pub struct StepState {
    /// simulated (ROS) time, s
    pub time: f64,
    pub odom: Pose2D,
    pub velocity: Twist,
    pub ground_truth: Pose2D,
    /// when one is due at this step
    pub scan: Option<LaserScan>,
}

pub struct SimNode {
    sim: Simulator,
    params: SimLoopParams,
    clock: SimClock,
    governor: Governor,
    next_scan: f64,
    /// tests' ids -> the simulator's handle and the shape
    obstacles: BTreeMap<i32, (ObstacleId, Shape)>,
    in_collision: bool,
    steps: u64,
}

impl SimNode {
    pub fn new(
        world: Arc<StaticWorld>,
        robot: SimParams,
        params: SimLoopParams,
        clock: SimClock,
    ) -> Self {
        let cap = if clock.publishes_clock() { params.speed_up } else { 1.0 };
        SimNode {
            sim: Simulator::new(world, robot, params.start),
            governor: Governor::new(cap, params.command_period),
            params,
            clock,
            next_scan: 0.0,
            obstacles: BTreeMap::new(),
            in_collision: false,
            steps: 0,
        }
    }

    pub fn sim(&self) -> &Simulator {
        &self.sim
    }
    pub fn params(&self) -> &SimLoopParams {
        &self.params
    }
    pub fn clock(&self) -> SimClock {
        self.clock
    }
    /// What runs: the map, the start, the step, the footprint, the clock.
    pub fn summary(&self) -> String {
        let (w, p, r) = (self.sim.world(), &self.params, self.sim.params());
        format!(
            "{}x{} map, start ({:.2}, {:.2}, {:.2}), dt {} s, footprint r {:.3} m at x {:.3}, {}",
            w.width,
            w.height,
            p.start.x,
            p.start.y,
            p.start.theta,
            p.dt,
            r.footprint_radius,
            r.footprint_offset_x,
            self.clock.describe(p.speed_up)
        )
    }

    /// Simulated (ROS) time now, s.
    pub fn now(&self) -> f64 {
        self.clock.t0() + self.sim.time()
    }
    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Steps at which the controller's command was overdue (free-running).
    pub fn late_commands(&self) -> u64 {
        self.governor.late_steps()
    }

    /// What this step publishes: odometry, ground truth, and a scan when one is due.
    pub fn state(&mut self) -> StepState {
        let scan_due = time::reached(self.sim.time(), self.next_scan);
        if scan_due {
            self.next_scan += self.params.scan_period;
        }
        StepState {
            time: self.now(),
            odom: self.sim.odom(),
            velocity: self.sim.velocity(),
            ground_truth: self.sim.ground_truth(),
            scan: scan_due.then(|| self.sim.scan()),
        }
    }

    /// Apply a command that arrived since the last step.
    pub fn apply(&mut self, c: SimCommand) -> Vec<SimEvent> {
        let now = self.now();
        match c {
            SimCommand::Cmd(t) => {
                self.governor.command(now, t.speed() > 1e-6 || t.wz.abs() > 1e-6);
                return match self.sim.set_cmd_vel(t) {
                    Ok(()) => vec![],
                    Err(e) => vec![SimEvent::Warn(format!(
                        "cmd_vel ({}, {}, {}) refused ({e:?}); stopping",
                        t.vx, t.vy, t.wz
                    ))],
                };
            }
            SimCommand::Teleport(p) => {
                self.sim.teleport(p);
                let text = format!("teleported to ({:.2}, {:.2}, {:.2})", p.x, p.y, p.theta);
                return vec![SimEvent::Info(text)];
            }
            _ => {}
        }
        let mut events = vec![];
        match c {
            SimCommand::Add(id, s) => {
                self.remove(id);
                match self.sim.add_obstacle(s) {
                    Ok(h) => {
                        self.obstacles.insert(id, (h, s));
                    }
                    Err(e) => events.push(SimEvent::Warn(format!("obstacle {id} refused ({e:?})"))),
                }
            }
            SimCommand::Delete(id) => self.remove(id),
            SimCommand::DeleteAll => {
                for (h, _) in std::mem::take(&mut self.obstacles).into_values() {
                    self.sim.remove_obstacle(h);
                }
            }
            SimCommand::Cmd(_) | SimCommand::Teleport(_) => {}
        }
        events.push(SimEvent::Obstacles(
            self.obstacles.iter().map(|(id, (_, s))| (*id, *s)).collect(),
        ));
        events
    }

    fn remove(&mut self, id: i32) {
        if let Some((h, _)) = self.obstacles.remove(&id) {
            self.sim.remove_obstacle(h);
        }
    }

    /// One step of `dt`; reports coming to rest (with the trajectory digest) and the start
    /// of a collision.
    pub fn step(&mut self) -> Vec<SimEvent> {
        let mut events = vec![];
        let was_moving = self.sim.velocity() != Twist::ZERO;
        let collision = self.sim.step(self.params.dt);
        self.steps += 1;
        if was_moving && self.sim.velocity() == Twist::ZERO {
            let p = self.sim.ground_truth();
            events.push(SimEvent::Info(format!(
                "at rest at t = {:.2} at ({:.6}, {:.6}, {:.6}), trajectory {:016x}",
                self.now(),
                p.x,
                p.y,
                p.theta,
                self.sim.trajectory_digest()
            )));
        }
        match collision {
            Some(c) if !self.in_collision => {
                self.in_collision = true;
                events.push(SimEvent::Warn(format!(
                    "collision at ({:.2}, {:.2}){}; the base stopped",
                    c.pose.x,
                    c.pose.y,
                    c.obstacle.map(|_| " with a movable obstacle").unwrap_or("")
                )));
                events.push(SimEvent::Collision { pose: c.pose, time: self.now() });
            }
            Some(_) => {}
            None => self.in_collision = false,
        }
        events
    }

    /// The real-time factor to pace the step just taken with: the cap in lockstep, the
    /// governor's free-running (<= 0: as fast as possible).
    pub fn pace_factor(&mut self) -> f64 {
        match self.clock {
            SimClock::Lockstep => self.params.speed_up,
            _ => {
                let now = self.now();
                self.governor.factor(now)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::footprint::Footprint;
    use crate::param_source::{Defaults, ParamList};
    use considerate_map::OccupancyGrid;

    fn room() -> Arc<StaticWorld> {
        let g = OccupancyGrid::walled(80, 60, 0.05, [0.0, 0.0, 0.0], |_, _| false);
        Arc::new(StaticWorld::from_grid(&g))
    }

    fn node(clock: SimClock) -> SimNode {
        let params =
            SimLoopParams { start: Pose2D::new(2.0, 1.5, 0.0), ..SimLoopParams::read(&Defaults) };
        SimNode::new(room(), SimParams::default(), params, clock)
    }

    #[test]
    fn parameters_are_pepper_sims_with_their_clamps() {
        let p = SimLoopParams::read(&ParamList::new(&[("sim_dt", 1.0), ("laser_frequency", 0.0)]));
        assert_eq!((p.dt, p.scan_period, p.speed_up), (0.2, 10.0, 1.0));
        assert_eq!(SimParams::read(&Defaults, &Footprint::default()), SimParams::default());
        let dense =
            SimParams::read(&ParamList::new(&[("laser_beams", 240.0)]), &Footprint::default());
        assert_eq!(dense.laser.beams, 240);
    }

    #[test]
    fn lockstep_needs_the_simulated_clock() {
        assert_eq!(SimClock::new(true, true, 5.0), (SimClock::Lockstep, None));
        let (c, why) = SimClock::new(false, true, 5.0);
        assert_eq!((c, c.t0()), (SimClock::Wall { start: 5.0 }, 5.0));
        assert!(why.unwrap().contains("/use_sim_time"));
        assert_eq!(SimClock::FreeRunning.t0(), 1.0);
        assert_eq!(SimClock::Lockstep.describe(0.0), "lockstep clock (cap x0)");
        assert_eq!(
            node(SimClock::FreeRunning).summary(),
            "80x60 map, start (2.00, 1.50, 0.00), dt 0.05 s, footprint r 0.245 m at x -0.020, \
             free-running clock x1"
        );
    }

    #[test]
    fn scans_fall_due_every_scan_period_from_the_first_step() {
        let mut n = node(SimClock::Lockstep);
        let mut due = vec![];
        for k in 0..6 {
            if n.state().scan.is_some() {
                due.push(k);
            }
            n.step();
        }
        assert_eq!(due, [0, 2, 4], "a 0.05 s step, a 0.1 s scan period");
        assert_eq!(n.steps(), 6);
        assert!((n.now() - 1.3).abs() < 1e-9, "the clock starts at 1 s");
    }

    #[test]
    fn obstacles_by_the_tests_ids_and_a_refused_command() {
        let mut n = node(SimClock::Lockstep);
        let disc = Shape::Circle { x: 3.0, y: 1.5, radius: 0.2 };
        let e = n.apply(SimCommand::Add(7, disc));
        assert_eq!(e, [SimEvent::Obstacles(vec![(7, disc)])]);
        let moved = Shape::Circle { x: 3.2, y: 1.5, radius: 0.2 };
        n.apply(SimCommand::Add(7, moved));
        assert_eq!(n.sim().obstacles().len(), 1, "the same id replaces");
        n.apply(SimCommand::Add(8, disc));
        assert_eq!(n.apply(SimCommand::Delete(7)), [SimEvent::Obstacles(vec![(8, disc)])]);
        assert_eq!(n.apply(SimCommand::DeleteAll), [SimEvent::Obstacles(vec![])]);
        assert!(n.sim().obstacles().is_empty());
        match &n.apply(SimCommand::Cmd(Twist::new(f64::NAN, 0.0, 0.0)))[..] {
            [SimEvent::Warn(w)] => {
                assert!(w.starts_with("cmd_vel (NaN, 0, 0) refused (NonFiniteCommand"), "{w}")
            }
            e => panic!("{e:?}"),
        }
    }

    #[test]
    fn a_collision_is_reported_once_and_coming_to_rest_with_the_digest() {
        let mut n = node(SimClock::Lockstep);
        n.apply(SimCommand::Teleport(Pose2D::new(3.4, 1.5, 0.0)));
        n.apply(SimCommand::Cmd(Twist::new(0.3, 0.0, 0.0)));
        let mut events = vec![];
        for _ in 0..60 {
            events.extend(n.step());
        }
        let collisions = events.iter().filter(|e| matches!(e, SimEvent::Collision { .. })).count();
        assert_eq!(collisions, 1, "{events:?}");
        let rest = events.iter().find_map(|e| match e {
            SimEvent::Info(t) if t.starts_with("at rest") => Some(t.clone()),
            _ => None,
        });
        assert!(rest.is_some_and(|t| t.contains("trajectory ")), "{events:?}");
    }

    #[test]
    fn free_running_paces_with_the_governor_and_lockstep_with_the_cap() {
        let mut free = node(SimClock::FreeRunning);
        assert_eq!(free.pace_factor(), 1.0);
        let mut wall = node(SimClock::Wall { start: 100.0 });
        assert_eq!(wall.now(), 100.0);
        assert_eq!(wall.pace_factor(), 1.0);
        let params = SimLoopParams { speed_up: 0.0, ..SimLoopParams::read(&Defaults) };
        let mut ls = SimNode::new(room(), SimParams::default(), params, SimClock::Lockstep);
        assert_eq!(ls.pace_factor(), 0.0);
    }
}
