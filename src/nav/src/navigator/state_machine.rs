//! The navigation state machine.
use crate::costmap::Costmap;
use crate::dwa::{LocalPlanner, Trajectory};
use crate::error::{Error, Result};
use crate::geometry::{Pose2D, Twist};
use crate::navigator::params::NavParams;
use crate::navigator::recovery::{RecoveryBehavior, Rotation};
use crate::navigator::status::{GoalStatus, NavState, RecoveryTrigger};
use crate::navigator::{CollisionMonitor, Verdict};
use crate::planner::{make_plan, Plan};
use crate::scan::LaserScan;
use crate::time;
use considerate_map::OccupancyGrid;

/// What one step decided.
#[derive(Debug, Clone, PartialEq)]
pub struct NavOutput {
    pub cmd_vel: Twist,
    pub state: NavState,
    pub status: GoalStatus,
    /// a recovery behaviour started this step: its index in the list and what it is
    pub recovery_started: Option<(usize, RecoveryBehavior)>,
}

pub struct Navigator {
    params: NavParams,
    costmap: Costmap,
    local: LocalPlanner,
    behaviors: Vec<RecoveryBehavior>,
    goal: Option<Pose2D>,
    status: GoalStatus,
    state: NavState,
    plan: Option<Plan>,
    last_plan_error: Option<Error>,
    last_control_error: Option<Error>,
    last_valid_plan: f64,
    last_valid_control: f64,
    last_plan_time: f64,
    planning_retries: u32,
    oscillation_pose: Option<Pose2D>,
    last_oscillation_reset: f64,
    recovery_index: usize,
    recovery_trigger: RecoveryTrigger,
    rotation: Option<Rotation>,
    recoveries_run: Vec<&'static str>,
    /// the robot's smallest distance to the goal so far
    closest_to_goal: f64,
    monitor: CollisionMonitor,
    last_verdict: Verdict,
}

impl Navigator {
    pub fn new(params: NavParams, map: &OccupancyGrid) -> Self {
        let costmap = Costmap::new(map, params.costmap.clone());
        Self::with_costmap(params, costmap)
    }

    /// With a prepared costmap (its static layer is the expensive part to build).
    pub fn with_costmap(params: NavParams, costmap: Costmap) -> Self {
        let local = LocalPlanner::new(params.dwa.clone());
        let behaviors = params.recovery_behaviors();
        let monitor = CollisionMonitor::new(params.monitor.clone());
        Navigator {
            params,
            costmap,
            local,
            behaviors,
            goal: None,
            status: GoalStatus::Idle,
            state: NavState::Idle,
            plan: None,
            last_plan_error: None,
            last_control_error: None,
            last_valid_plan: 0.0,
            last_valid_control: 0.0,
            last_plan_time: 0.0,
            planning_retries: 0,
            oscillation_pose: None,
            last_oscillation_reset: 0.0,
            recovery_index: 0,
            recovery_trigger: RecoveryTrigger::Planning,
            rotation: None,
            recoveries_run: vec![],
            closest_to_goal: f64::INFINITY,
            monitor,
            last_verdict: Verdict::Pass,
        }
    }

    pub fn params(&self) -> &NavParams {
        &self.params
    }
    pub fn costmap(&self) -> &Costmap {
        &self.costmap
    }
    pub fn state(&self) -> NavState {
        self.state
    }
    pub fn status(&self) -> &GoalStatus {
        &self.status
    }
    pub fn goal(&self) -> Option<Pose2D> {
        self.goal
    }
    /// The current global plan (for rviz and tests).
    pub fn global_plan(&self) -> Option<&Plan> {
        self.plan.as_ref()
    }
    /// The local planner's chosen trajectory of the last step.
    pub fn local_plan(&self) -> Option<&Trajectory> {
        self.local.local_plan()
    }
    /// Names of the recovery behaviours run for the current goal, in order.
    /// Record DWA's search clouds (trajectories, cost grid) from the next cycle on.
    pub fn record_clouds(&mut self, trajectories: bool, cost_grid: bool) {
        self.local.record_clouds(trajectories, cost_grid);
    }

    pub fn search_clouds(&self) -> &crate::dwa::SearchClouds {
        self.local.clouds()
    }

    pub fn recoveries_run(&self) -> &[&'static str] {
        &self.recoveries_run
    }

    /// A new goal (move_base/goal or move_base_simple/goal); it preempts the active one.
    /// A goal with a non-finite value is rejected; a goal off the map or inside a wall of
    /// the map is aborted at once with the reason (`Error::GoalRefused`, whose status is the
    /// navigator's status from then on).
    pub fn set_goal(&mut self, goal: Pose2D, now: f64) -> Result<()> {
        let refuse = |nav: &mut Self, status: GoalStatus| {
            nav.status = status.clone();
            nav.state = NavState::Idle;
            nav.goal = None;
            nav.plan = None;
            Err(Error::GoalRefused(status))
        };
        if !goal.is_finite() || !now.is_finite() {
            return refuse(
                self,
                GoalStatus::Rejected(format!(
                    "goal ({}, {}, {}) has a non-finite value",
                    goal.x, goal.y, goal.theta
                )),
            );
        }
        match self.costmap.world_to_map(goal.x, goal.y) {
            None => {
                return refuse(
                    self,
                    GoalStatus::Aborted(Error::GoalOffMap { x: goal.x, y: goal.y }.to_string()),
                )
            }
            Some((cx, cy)) if self.costmap.is_static_obstacle(cx, cy) => {
                return refuse(
                    self,
                    GoalStatus::Aborted(Error::GoalInObstacle { x: goal.x, y: goal.y }.to_string()),
                )
            }
            Some(_) => {}
        }
        self.goal = Some(goal);
        self.status = GoalStatus::Active;
        self.state = NavState::Planning;
        self.plan = None;
        self.local.set_plan(vec![]);
        self.last_plan_error = None;
        self.last_control_error = None;
        self.last_valid_plan = now;
        self.last_valid_control = now;
        self.last_plan_time = now;
        self.planning_retries = 0;
        self.oscillation_pose = None;
        self.last_oscillation_reset = now;
        self.recovery_index = 0;
        self.rotation = None;
        self.recoveries_run.clear();
        self.closest_to_goal = f64::INFINITY;
        Ok(())
    }

    /// Cancel the active goal (status PREEMPTED).
    pub fn cancel(&mut self) {
        if self.status == GoalStatus::Active {
            self.status = GoalStatus::Preempted;
        }
        self.goal = None;
        self.state = NavState::Idle;
        self.rotation = None;
    }

    /// Feed a laser scan taken at time `stamp` at `pose` (map frame) to the costmap and the
    /// collision monitor.
    pub fn update_scan(&mut self, stamp: f64, pose: &Pose2D, scan: &LaserScan) {
        self.update_scan_with_odom(stamp, pose, pose, scan);
    }

    /// A scan taken at map pose `pose` and odometry pose `odom`: the costmap takes it in
    /// the map, the collision monitor in the odometry frame, which does not jump when the
    /// localization or SLAM corrects the map pose (points remembered in the map frame
    /// would jump with it, towards the robot). Use with [`Self::step_with_odom`].
    pub fn update_scan_with_odom(
        &mut self,
        stamp: f64,
        pose: &Pose2D,
        odom: &Pose2D,
        scan: &LaserScan,
    ) {
        if pose.is_finite() && odom.is_finite() && stamp.is_finite() {
            self.costmap.update_with_scan(pose, scan);
            self.monitor.add_scan(stamp, odom, scan);
        }
    }

    /// What the collision monitor did to the last command.
    pub fn monitor_verdict(&self) -> Verdict {
        self.last_verdict
    }

    /// The footprint's clearance at `pose` (in the frame the scans were given in: the
    /// odometry's with [`Self::update_scan_with_odom`]) to the laser points the collision
    /// monitor remembers (m; infinite with none).
    pub fn monitor_clearance(&self, pose: &Pose2D) -> f64 {
        self.monitor.clearance(pose)
    }

    /// The ~make_plan service: a plan on the current costmap, without executing it.
    pub fn make_plan(&self, start: &Pose2D, goal: &Pose2D) -> Result<Plan> {
        make_plan(&self.costmap, &self.params.planner, start, goal)
    }

    /// The ~clear_costmaps service.
    pub fn clear_costmaps(&mut self) {
        self.costmap.reset_obstacles();
    }

    /// A new map (map_server's change_map, a SLAM update): the costmap is built on it and a
    /// goal being driven to is planned again, on the new map, at the next step.
    pub fn set_map(&mut self, map: &OccupancyGrid) {
        self.costmap = Costmap::new(map, self.params.costmap.clone());
        self.replan();
    }

    /// New parameters (dynamic_reconfigure), applied at once: the local planner, the
    /// recoveries and the collision monitor take theirs; changed costmap parameters rebuild
    /// the costmap on `map` (the laser's obstacles come back with the next scans). A goal
    /// being driven to is planned again.
    pub fn reconfigure(&mut self, params: NavParams, map: &OccupancyGrid) {
        if params.costmap != self.params.costmap {
            self.costmap = Costmap::new(map, params.costmap.clone());
        }
        if params.dwa != self.params.dwa {
            let c = self.local.clouds();
            let (t, g) = (c.record_trajectories, c.record_cost_grid);
            self.local = LocalPlanner::new(params.dwa.clone());
            self.local.record_clouds(t, g);
            if let Some(plan) = &self.plan {
                self.local.set_plan(plan.poses.clone());
            }
        }
        if params.monitor != self.params.monitor {
            self.monitor = CollisionMonitor::new(params.monitor.clone());
        }
        self.behaviors = params.recovery_behaviors();
        self.recovery_index = self.recovery_index.min(self.behaviors.len());
        self.params = params;
        self.replan();
    }

    fn replan(&mut self) {
        if self.state == NavState::Controlling {
            self.state = NavState::Planning;
        }
    }

    /// One control period at time `now` with the robot's map-frame pose and body velocity.
    pub fn step(&mut self, now: f64, pose: &Pose2D, vel: &Twist) -> NavOutput {
        self.step_with_odom(now, pose, pose, vel)
    }

    /// `step`, with the robot's odometry pose `odom` for the collision monitor (see
    /// [`Self::update_scan_with_odom`]).
    pub fn step_with_odom(
        &mut self,
        now: f64,
        pose: &Pose2D,
        odom: &Pose2D,
        vel: &Twist,
    ) -> NavOutput {
        let mut out = NavOutput {
            cmd_vel: Twist::ZERO,
            state: self.state,
            status: self.status.clone(),
            recovery_started: None,
        };
        let Some(goal) = self.goal else { return out };
        if self.status != GoalStatus::Active || !pose.is_finite() || !vel.is_finite() {
            return out;
        }
        // progress resets the oscillation clock
        match self.oscillation_pose {
            Some(o) if pose.distance(&o) < self.params.oscillation_distance => {}
            _ => {
                self.oscillation_pose = Some(*pose);
                self.last_oscillation_reset = now;
            }
        }
        // getting oscillation_distance closer to the goal than ever before is progress: the
        // recoveries start over (move_base restarts them on movement after an oscillation
        // and on every new plan after a planning failure, which lets a clear-then-see-again
        // cycle in front of a blocked door run forever)
        let to_goal = pose.distance(&goal);
        if to_goal < self.closest_to_goal - self.params.oscillation_distance {
            self.closest_to_goal = to_goal;
            self.recovery_index = 0;
        }
        match self.state {
            NavState::Idle => {}
            NavState::Planning => {
                // a plan found drives at once: a goal that replaces another while the robot
                // moves (a waypoint handed over) costs no stopped control cycle
                self.plan_step(now, pose, &goal);
                if self.state == NavState::Controlling {
                    out.cmd_vel = self.control_step(now, pose, vel, &goal);
                }
            }
            NavState::Controlling => out.cmd_vel = self.control_step(now, pose, vel, &goal),
            NavState::Clearing => {
                let (cmd, started) = self.clearing_step(now, pose);
                out.cmd_vel = cmd;
                out.recovery_started = started;
            }
        }
        // the last line: never a command whose stop would end inside the margin
        let (cmd, verdict) = self.vetted(odom, &out.cmd_vel);
        out.cmd_vel = cmd;
        self.last_verdict = verdict;
        out.state = self.state;
        out.status = self.status.clone();
        out
    }

    /// `cmd` through the collision monitor. A command it stops is replaced by the next
    /// one it lets through: the costmap's next best trajectories while following the plan,
    /// the opposite turn while rotating. Map and laser can disagree by a few centimetres
    /// (a SLAM map a cell off in a gap barely wider than the robot); stopping the costmap's
    /// choice every cycle while another way is clear held the robot still for good.
    fn vetted(&self, pose: &Pose2D, cmd: &Twist) -> (Twist, Verdict) {
        let first = self.monitor.check(pose, cmd);
        if first.1 != Verdict::Stopped {
            return first;
        }
        let others = match self.state {
            NavState::Controlling => self.local.alternatives(),
            NavState::Clearing if self.rotation.is_some() => vec![Twist::new(0.0, 0.0, -cmd.wz)],
            _ => vec![],
        };
        others
            .iter()
            .map(|v| self.monitor.check(pose, v))
            .find(|(_, verdict)| *verdict != Verdict::Stopped)
            .unwrap_or(first)
    }

    fn plan_step(&mut self, now: f64, pose: &Pose2D, goal: &Pose2D) {
        self.last_plan_time = now;
        match make_plan(&self.costmap, &self.params.planner, pose, goal) {
            Ok(plan) => self.accept_plan(now, plan),
            Err(e @ Error::GoalInObstacle { .. }) => self.abort(e.to_string()),
            Err(e) => {
                self.last_plan_error = Some(e);
                self.planning_retries += 1;
                let retries_out = self.params.max_planning_retries >= 0
                    && self.planning_retries > self.params.max_planning_retries as u32;
                if time::exceeded(now - self.last_valid_plan, self.params.planner_patience)
                    || retries_out
                {
                    self.enter_clearing(RecoveryTrigger::Planning);
                }
            }
        }
    }

    fn accept_plan(&mut self, now: f64, plan: Plan) {
        self.local.set_plan(plan.poses.clone());
        self.plan = Some(plan);
        self.last_valid_plan = now;
        self.planning_retries = 0;
        self.last_plan_error = None;
        if self.state == NavState::Planning {
            self.state = NavState::Controlling;
        }
    }

    fn control_step(&mut self, now: f64, pose: &Pose2D, vel: &Twist, goal: &Pose2D) -> Twist {
        let f = self.params.planner_frequency;
        if f > 0.0 && time::reached(now - self.last_plan_time, 1.0 / f) {
            self.last_plan_time = now;
            match make_plan(&self.costmap, &self.params.planner, pose, goal) {
                Ok(plan) => self.accept_plan(now, plan),
                Err(e) => {
                    self.last_plan_error = Some(e);
                    if time::exceeded(now - self.last_valid_plan, self.params.planner_patience) {
                        self.enter_clearing(RecoveryTrigger::Planning);
                        return Twist::ZERO;
                    }
                }
            }
        }
        if self.local.is_goal_reached(pose, vel) {
            self.status = GoalStatus::Succeeded;
            self.state = NavState::Idle;
            self.goal = None;
            return Twist::ZERO;
        }
        if self.params.oscillation_timeout > 0.0
            && time::exceeded(now - self.last_oscillation_reset, self.params.oscillation_timeout)
        {
            self.enter_clearing(RecoveryTrigger::Oscillation);
            return Twist::ZERO;
        }
        match self.local.compute_velocity(&self.costmap, pose, vel) {
            Ok(cmd) => {
                self.last_valid_control = now;
                cmd
            }
            Err(e) => {
                self.last_control_error = Some(e);
                if time::exceeded(now - self.last_valid_control, self.params.controller_patience) {
                    self.enter_clearing(RecoveryTrigger::Controlling);
                } else {
                    // replan on the updated costmap, then try again
                    self.state = NavState::Planning;
                }
                Twist::ZERO
            }
        }
    }

    /// What set off the recoveries, in words: the last planning or control error, or how
    /// little the robot moved (the abort text's detail, and what the node logs with each
    /// recovery).
    pub fn trigger_detail(&self) -> Option<String> {
        match self.recovery_trigger {
            RecoveryTrigger::Planning => self.last_plan_error.as_ref().map(|e| e.to_string()),
            RecoveryTrigger::Controlling => self.last_control_error.as_ref().map(|e| e.to_string()),
            RecoveryTrigger::Oscillation => Some(format!(
                "moved less than {} m in {} s",
                self.params.oscillation_distance, self.params.oscillation_timeout
            )),
        }
    }

    fn enter_clearing(&mut self, trigger: RecoveryTrigger) {
        self.state = NavState::Clearing;
        self.recovery_trigger = trigger;
    }

    fn clearing_step(
        &mut self,
        now: f64,
        pose: &Pose2D,
    ) -> (Twist, Option<(usize, RecoveryBehavior)>) {
        let d = &self.params.dwa;
        if let Some(rot) = self.rotation.as_mut() {
            if let Some(cmd) = turn(rot, d, pose, now) {
                return (cmd, None);
            }
            self.rotation = None;
            self.finish_recovery(now);
            return (Twist::ZERO, None);
        }
        if !self.params.recovery_behavior_enabled || self.recovery_index >= self.behaviors.len() {
            let mut reason = self.recovery_trigger.abort_text().to_string();
            if let Some(d) = self.trigger_detail() {
                reason.push_str(&format!(" ({d})"));
            }
            self.abort(reason);
            return (Twist::ZERO, None);
        }
        let index = self.recovery_index;
        let b = self.behaviors[index];
        self.recoveries_run.push(b.name(self.params.conservative_reset_dist));
        match b {
            RecoveryBehavior::ClearCostmap { reset_distance } => {
                self.costmap.clear_obstacles_outside(pose.x, pose.y, reset_distance);
                self.finish_recovery(now);
                (Twist::ZERO, Some((index, b)))
            }
            RecoveryBehavior::Rotate => {
                let mut rot = Rotation::start(pose, now);
                let cmd = turn(&mut rot, d, pose, now).unwrap_or(Twist::ZERO);
                self.rotation = Some(rot);
                (cmd, Some((index, b)))
            }
        }
    }

    fn finish_recovery(&mut self, now: f64) {
        self.recovery_index += 1;
        self.state = NavState::Planning;
        self.last_oscillation_reset = now;
        self.last_valid_control = now;
    }

    fn abort(&mut self, reason: String) {
        self.status = GoalStatus::Aborted(reason);
        self.state = NavState::Idle;
        self.goal = None;
        self.rotation = None;
    }
}

/// The rotate recovery's command within the local planner's turn limits (never slower than
/// 0.4 rad/s), or None once the turn is over.
fn turn(rot: &mut Rotation, d: &crate::dwa::DwaParams, pose: &Pose2D, now: f64) -> Option<Twist> {
    let min_vel_theta = d.min_vel_theta.max(0.4);
    rot.step(pose, now, d.max_vel_theta, min_vel_theta, d.acc_lim_theta, d.yaw_goal_tolerance)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::navigator::RecoveryBehavior;

    /// 6 m x 4 m room; a closed box around (4.5, 2) that the robot at (1, 2) cannot reach.
    fn map() -> OccupancyGrid {
        OccupancyGrid::walled(120, 80, 0.05, [0.0, 0.0, 0.0], |x, y| {
            (70..=110).contains(&x)
                && (20..=60).contains(&y)
                && (x == 70 || x == 110 || y == 20 || y == 60)
        })
    }

    #[test]
    fn planner_patience_then_recoveries_then_abort() {
        let mut nav = Navigator::new(NavParams::pepper(), &map());
        let pose = Pose2D::new(1.0, 2.0, 0.0);
        nav.set_goal(Pose2D::new(4.5, 2.0, 0.0), 0.0).unwrap();
        let mut t = 0.0;
        let mut started = vec![];
        let mut yaw = 0.0;
        while nav.status() == &GoalStatus::Active && t < 100.0 {
            t += 0.1;
            // the robot turns as told, nothing else
            let out = nav.step(t, &Pose2D::new(pose.x, pose.y, yaw), &Twist::ZERO);
            yaw = crate::geometry::normalize_angle(yaw + out.cmd_vel.wz * 0.1);
            assert_eq!((out.cmd_vel.vx, out.cmd_vel.vy), (0.0, 0.0));
            if let Some((i, b)) = out.recovery_started {
                started.push((t, i, b));
            }
        }
        // planning fails until planner_patience (5 s) has passed
        assert!((started[0].0 - 5.1).abs() < 0.11, "{started:?}");
        assert_eq!(started.iter().map(|s| s.1).collect::<Vec<_>>(), [0, 1, 2, 3]);
        assert_eq!(started[1].2, RecoveryBehavior::Rotate);
        match nav.status() {
            GoalStatus::Aborted(w) => assert!(
                w.starts_with(RecoveryTrigger::Planning.abort_text()) && w.contains("no path"),
                "{w}"
            ),
            s => panic!("{s:?}"),
        }
    }

    #[test]
    fn a_command_the_monitor_stops_gives_way_to_the_next_one_it_lets_through() {
        // the map says the way ahead is free; the laser (a map a cell off) puts a wall 5 cm
        // beyond the footprint's front: the costmap's best, straight on, is stopped, and a
        // command that does not close in on the wall is sent instead of none
        let mut nav = Navigator::new(NavParams::pepper(), &map());
        let pose = Pose2D::new(1.0, 2.0, 0.0);
        nav.set_goal(Pose2D::new(3.0, 2.0, 0.0), 0.0).unwrap();
        let free = nav.step(0.1, &pose, &Twist::ZERO);
        assert!(free.cmd_vel.vx > 0.0, "{:?}", free.cmd_vel);
        // the disc's front is 0.225 m ahead of base_footprint
        let wall = crate::navigator::collision_monitor::wall_scan(0.225 + 0.05);
        nav.monitor.add_scan(0.1, &pose, &wall);
        assert_eq!(nav.monitor.check(&pose, &free.cmd_vel).1, Verdict::Stopped);
        let (cmd, verdict) = nav.vetted(&pose, &free.cmd_vel);
        assert_ne!(verdict, Verdict::Stopped);
        assert!(cmd.vx < free.cmd_vel.vx && (cmd.vx, cmd.vy, cmd.wz) != (0.0, 0.0, 0.0), "{cmd:?}");
        let (now, then) = (
            nav.monitor.clearance(&pose),
            nav.monitor.clearance(&crate::geometry::integrate(&pose, &cmd, 0.5)),
        );
        assert!(then >= now - 0.01, "{cmd:?}: {now} -> {then}");
    }

    #[test]
    fn a_robot_that_cannot_turn_still_gets_an_abort() {
        // the collision monitor (or a held base) keeps the robot from turning: the rotate
        // recoveries end anyway, and the goal is aborted instead of waiting for ever
        let mut nav = Navigator::new(NavParams::pepper(), &map());
        let pose = Pose2D::new(1.0, 2.0, 0.0);
        nav.set_goal(Pose2D::new(4.5, 2.0, 0.0), 0.0).unwrap();
        let mut t = 0.0;
        while nav.status() == &GoalStatus::Active && t < 100.0 {
            t += 0.1;
            nav.step(t, &pose, &Twist::ZERO);
        }
        assert!(matches!(nav.status(), GoalStatus::Aborted(_)), "{:?} at {t}", nav.status());
        assert_eq!(nav.recoveries_run().len(), 4);
        assert!(t < 20.0, "{t}");
    }

    #[test]
    fn controller_patience_then_abort_with_the_control_reason() {
        // a local planner allowed no motion at all: the plan is fine, no command is valid
        let mut params = NavParams { oscillation_timeout: 0.0, ..NavParams::pepper() };
        params.dwa = crate::dwa::DwaParams {
            max_vel_x: 0.0,
            min_vel_x: 0.0,
            max_vel_y: 0.0,
            min_vel_y: 0.0,
            max_vel_theta: 0.0,
            ..params.dwa
        };
        let mut nav = Navigator::new(params, &map());
        let mut pose = Pose2D::new(1.0, 2.0, 0.0);
        nav.set_goal(Pose2D::new(2.5, 2.0, 0.0), 0.0).unwrap();
        let (mut t, mut clearing_at) = (0.0, None);
        while nav.status() == &GoalStatus::Active && t < 200.0 {
            t += 0.1;
            let out = nav.step(t, &pose, &Twist::ZERO);
            pose.theta = crate::geometry::normalize_angle(pose.theta + out.cmd_vel.wz * 0.1);
            if clearing_at.is_none() && out.state == NavState::Clearing {
                clearing_at = Some(t);
            }
        }
        // planning and controlling alternate until controller_patience (15 s) runs out
        let c = clearing_at.unwrap();
        assert!(c > 15.0 && c < 15.3, "{c}");
        assert_eq!(nav.recoveries_run().len(), 4);
        match nav.status() {
            GoalStatus::Aborted(w) => assert!(
                w.starts_with(
                    "Failed to find a valid control. Even after executing recovery behaviors."
                ) && w.contains("no valid trajectory"),
                "{w}"
            ),
            s => panic!("{s:?}"),
        }
    }

    #[test]
    fn retries_and_disabled_recoveries() {
        let params = NavParams {
            max_planning_retries: 2,
            recovery_behavior_enabled: false,
            ..NavParams::pepper()
        };
        let mut nav = Navigator::new(params, &map());
        nav.set_goal(Pose2D::new(4.5, 2.0, 0.0), 0.0).unwrap();
        let pose = Pose2D::new(1.0, 2.0, 0.0);
        let mut steps = 0;
        while nav.status() == &GoalStatus::Active {
            steps += 1;
            nav.step(steps as f64 * 0.1, &pose, &Twist::ZERO);
        }
        // three failed attempts exceed two retries, the next step aborts
        assert_eq!(steps, 4);
        assert!(nav.recoveries_run().is_empty());
        assert!(matches!(nav.status(), GoalStatus::Aborted(_)));
        // a reachable goal plans at once and drives
        nav.set_goal(Pose2D::new(2.5, 2.0, 0.0), 1.0).unwrap();
        assert_eq!(nav.step(1.1, &pose, &Twist::ZERO).state, NavState::Controlling);
        let out = nav.step(1.2, &pose, &Twist::ZERO);
        assert!(out.cmd_vel.vx > 0.0, "{out:?}");
        assert!(nav.global_plan().unwrap().reaches_goal);
        assert!(nav.local_plan().is_some());
    }
}
