//! move_base's node without ROS: the action server's goals ([`GoalTracker`]) around the
//! [`Navigator`], the frames goals may come in, the robot's pose from map -> odom and the
//! odometry, and what to publish when: results (with a warning for a failed goal),
//! cmd_vel while a goal is active and one zero command when it ends, feedback, the global
//! plan when it changed, the local plan while driving, the status list at 5 Hz. The node
//! turns the outputs into messages, in order.
use crate::costmap::{costmap_grid, window_grid, GridDiff, GridSend};
use crate::error::{Error, Result};
use crate::geometry::{Pose2D, Twist};
use crate::navigator::goal_tracker::{code, GoalTracker, TrackedGoal};
use crate::navigator::{GoalStatus, NavParams, Navigator, Verdict};
use crate::odom_history::OdomHistory;
use crate::param_source::ParamSource;
use crate::scan::LaserScan;
use crate::time;
use considerate_map::OccupancyGrid;

/// actionlib's status_frequency (5 Hz) as a period, s.
pub const STATUS_PERIOD: f64 = 0.2;
/// How far from a scan's stamp its odometry may be, s.
pub const ODOM_TOLERANCE: f64 = 0.2;

/// The frames a goal may be given in: the costmap's global frame, or odom (turned into the
/// global one with the newest map -> odom).
#[derive(Debug, Clone, PartialEq)]
pub struct Frames {
    pub global: String,
    pub odom: String,
}

/// A goal as it arrived on move_base/goal.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalRequest {
    /// empty: the server names it
    pub id: String,
    /// the goal id's stamp, s
    pub stamp: f64,
    pub frame: String,
    /// None: NaN or an invalid quaternion
    pub pose: Option<Pose2D>,
}

/// Where a ~make_plan request starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlanStart {
    /// the robot's pose now (the request's start has no frame)
    Robot,
    /// the request's start (None: NaN or an invalid quaternion)
    Pose(Option<Pose2D>),
}

/// How often the costmaps and the footprint are published, and the size of the local
/// costmap (costmap_2d's `publish_frequency` of each, `local_costmap/width`). Our
/// navigator keeps one costmap; the local one is its rolling window about the robot.
#[derive(Debug, Clone, PartialEq)]
pub struct CostmapPublishing {
    /// Hz; 0: never
    pub global_hz: f64,
    /// Hz (the footprint too); 0: never
    pub local_hz: f64,
    /// side of the local window, m
    pub local_size: f64,
    /// what the published footprint is grown by (costmap_2d's footprint_padding), m
    pub footprint_padding: f64,
    /// DWA's trajectory cloud and cost grid cloud every control period
    /// (DWAPlannerROS/publish_traj_pc, publish_cost_grid_pc; off as upstream's)
    pub trajectory_cloud: bool,
    pub cost_cloud: bool,
}

impl Default for CostmapPublishing {
    /// What config/ros_nav gives upstream: 1 Hz, 2 Hz, 4 m.
    fn default() -> Self {
        CostmapPublishing {
            global_hz: 1.0,
            local_hz: 2.0,
            local_size: 4.0,
            footprint_padding: 0.0,
            trajectory_cloud: false,
            cost_cloud: false,
        }
    }
}

impl CostmapPublishing {
    pub fn read(src: &dyn ParamSource) -> Self {
        let d = CostmapPublishing::default();
        CostmapPublishing {
            global_hz: src.f64("global_costmap/publish_frequency", d.global_hz).max(0.0),
            local_hz: src.f64("local_costmap/publish_frequency", d.local_hz).max(0.0),
            local_size: src.f64("local_costmap/width", d.local_size).max(0.1),
            footprint_padding: src
                .f64("local_costmap/footprint_padding", d.footprint_padding)
                .max(0.0),
            trajectory_cloud: src.bool("DWAPlannerROS/publish_traj_pc", d.trajectory_cloud),
            cost_cloud: src.bool("DWAPlannerROS/publish_cost_grid_pc", d.cost_cloud),
        }
    }
}

/// A recovery behaviour that started (move_base_msgs/RecoveryStatus).
#[derive(Debug, Clone, PartialEq)]
pub struct RecoveryStarted {
    pub pose: Pose2D,
    /// 0-based, as move_base counts
    pub index: usize,
    pub total: usize,
    pub name: String,
}

/// What the node publishes or says, in this order.
#[derive(Debug, Clone, PartialEq)]
pub enum MoveBaseOutput {
    /// move_base/result of a goal that ended
    Result(TrackedGoal),
    Cmd(Twist),
    /// move_base/feedback: the active goal and the robot's pose in the global frame
    Feedback(TrackedGoal, Pose2D),
    GlobalPlan(Vec<Pose2D>),
    LocalPlan(Vec<Pose2D>),
    /// ~current_goal: a goal accepted, in the global frame
    CurrentGoal(Pose2D),
    /// ~recovery_status
    Recovery(RecoveryStarted),
    /// ~global_costmap/costmap or costmap_updates
    GlobalCostmap(GridSend),
    /// ~local_costmap/costmap or costmap_updates
    LocalCostmap(GridSend),
    /// ~{global,local}_costmap/footprint: the footprint polygon at the robot's pose
    Footprint(Vec<(f64, f64)>),
    /// ~DWAPlannerROS/trajectory_cloud: x, y, theta, cost of every scored pose
    TrajectoryCloud(Vec<[f64; 4]>),
    /// ~DWAPlannerROS/cost_cloud: x, y, path, goal, occupancy, total cost of every cell
    CostCloud(Vec<[f64; 6]>),
    /// move_base/status
    StatusList(Vec<TrackedGoal>),
    Info(String),
    Warn(String),
    /// a warning that repeats every control period while it lasts (the node rate-limits it)
    WarnRepeated(String),
    /// a control step ran (for tracing): the robot's pose, the map -> odom and odometry it
    /// came from, its velocity, the command
    Stepped {
        pose: Pose2D,
        map_to_odom: Pose2D,
        odom: Pose2D,
        vel: Twist,
        cmd: Twist,
    },
}

use MoveBaseOutput as Out;

pub struct MoveBaseNode {
    nav: Navigator,
    /// the static map the costmap is built on
    map: OccupancyGrid,
    goals: GoalTracker,
    odom: OdomHistory,
    frames: Frames,
    /// a goal was active at the last step: one zero command follows its end
    was_active: bool,
    /// the global plan last published: its length and end
    last_plan: (usize, Pose2D),
    last_status: f64,
    publishing: CostmapPublishing,
    global_costmap: GridDiff,
    local_costmap: GridDiff,
    last_global_costmap: f64,
    last_local_costmap: f64,
}

impl MoveBaseNode {
    pub fn new(params: NavParams, map: OccupancyGrid, frames: Frames) -> Self {
        MoveBaseNode {
            nav: Navigator::new(params, &map),
            map,
            goals: GoalTracker::new(),
            odom: OdomHistory::default(),
            frames,
            was_active: false,
            last_plan: (usize::MAX, Pose2D::new(f64::NAN, 0.0, 0.0)),
            last_status: f64::NEG_INFINITY,
            publishing: CostmapPublishing::default(),
            global_costmap: GridDiff::default(),
            local_costmap: GridDiff::default(),
            last_global_costmap: f64::NEG_INFINITY,
            last_local_costmap: f64::NEG_INFINITY,
        }
    }

    pub fn with_publishing(mut self, p: CostmapPublishing) -> Self {
        self.nav.record_clouds(p.trajectory_cloud, p.cost_cloud);
        self.publishing = p;
        self
    }

    /// The next costmaps go out whole (someone new subscribed).
    pub fn resend_costmaps(&mut self) {
        self.global_costmap.resend_full();
        self.local_costmap.resend_full();
    }

    pub fn navigator(&self) -> &Navigator {
        &self.nav
    }
    pub fn frames(&self) -> &Frames {
        &self.frames
    }

    /// The ~clear_costmaps service.
    pub fn clear_costmaps(&mut self) {
        self.nav.clear_costmaps();
    }

    /// A map on `map` (map_server's first one, a change_map, a SLAM update): a different
    /// one replaces the costmap's static map.
    pub fn map(&mut self, map: OccupancyGrid) -> Vec<Out> {
        if map == self.map {
            return vec![];
        }
        self.nav.set_map(&map);
        let text = format!(
            "new map: {}x{} cells at {} m/cell, origin ({:.2}, {:.2})",
            map.width, map.height, map.resolution, map.origin[0], map.origin[1]
        );
        self.map = map;
        vec![Out::Info(text)]
    }

    /// New parameters (dynamic_reconfigure), applied at once.
    pub fn reconfigure(&mut self, params: NavParams, publishing: CostmapPublishing) {
        self.nav.reconfigure(params, &self.map);
        self.nav.record_clouds(publishing.trajectory_cloud, publishing.cost_cloud);
        self.publishing = publishing;
    }

    pub fn publishing(&self) -> &CostmapPublishing {
        &self.publishing
    }

    /// Odometry stamped `stamp`.
    pub fn odom(&mut self, stamp: f64, pose: Pose2D, vel: Twist) {
        self.odom.push(stamp, pose, vel);
    }

    pub fn latest_odom(&self) -> Option<(Pose2D, Twist)> {
        self.odom.latest()
    }

    /// The robot in the global frame (`map_to_odom` composed with the newest odometry) and
    /// its velocity.
    pub fn robot(&self, map_to_odom: Option<Pose2D>) -> Option<(Pose2D, Twist)> {
        let (o, v) = self.odom.latest()?;
        Some((map_to_odom?.compose(&o), v))
    }

    /// A scan stamped `stamp`, placed where the robot was when it was taken.
    pub fn scan(&mut self, stamp: f64, scan: &LaserScan, map_to_odom: Option<Pose2D>) {
        if let (Some(o), Some(m)) = (self.odom.at(stamp, ODOM_TOLERANCE), map_to_odom) {
            self.nav.update_scan_with_odom(stamp, &m.compose(&o), &o, scan);
        }
    }

    /// A new goal at `now`: it preempts the active one; one in an unknown frame, with an
    /// unusable pose, off the map or in a wall is aborted (non-finite: rejected) with why.
    pub fn goal(&mut self, g: GoalRequest, map_to_odom: Option<Pose2D>, now: f64) -> Vec<Out> {
        let mut out = vec![];
        let (id, _, preempted) = self.goals.receive(&g.id, g.stamp, now);
        if let Some(old) = preempted {
            finished(old, &mut out);
        }
        match self.in_global_frame(&g, map_to_odom) {
            Err(e) => {
                self.nav.cancel();
                self.finish(&id, code::ABORTED, &e.to_string(), now, &mut out);
            }
            Ok(goal) => match self.nav.set_goal(goal, now) {
                Ok(()) => {
                    self.goals.activate(&id);
                    out.push(Out::CurrentGoal(goal));
                    let from =
                        self.robot(map_to_odom).map_or("no pose yet".to_string(), |(p, _)| {
                            format!("{:.6}, {:.6}, {:.6}", p.x, p.y, p.theta)
                        });
                    out.push(Out::Info(format!(
                        "goal ({:.2}, {:.2}, {:.2}) at t = {now:.2}, from ({from})",
                        goal.x, goal.y, goal.theta
                    )));
                }
                Err(_) => {
                    // refused: the navigator's status says how (move_base aborts what it
                    // cannot use and rejects what is not a number) and why
                    let st = self.nav.status().clone();
                    let c = if matches!(st, GoalStatus::Rejected(_)) {
                        code::REJECTED
                    } else {
                        code::ABORTED
                    };
                    self.finish(&id, c, st.text(), now, &mut out);
                }
            },
        }
        out
    }

    fn in_global_frame(&self, g: &GoalRequest, map_to_odom: Option<Pose2D>) -> Result<Pose2D> {
        let frame = g.frame.trim_start_matches('/');
        let f = &self.frames;
        match g.pose {
            None => Err(Error::InvalidGoalPose),
            Some(p) if frame == f.global => Ok(p),
            Some(p) if frame == f.odom => map_to_odom.map(|m| m.compose(&p)).ok_or_else(|| {
                Error::NoOdomTransform { global: f.global.clone(), odom: f.odom.clone() }
            }),
            Some(_) => Err(Error::UnknownGoalFrame {
                frame: frame.to_string(),
                global: f.global.clone(),
                odom: f.odom.clone(),
            }),
        }
    }

    /// A cancel request (actionlib's rules: by id, by stamp, or all) at `now`.
    pub fn cancel(&mut self, id: &str, stamp: f64, now: f64) -> Vec<Out> {
        let mut out = vec![];
        if let Some(g) = self.goals.cancel(id, stamp, now) {
            self.nav.cancel();
            let id = g.id.clone();
            finished(g, &mut out);
            out.push(Out::Cmd(Twist::ZERO));
            out.push(Out::Info(format!("goal {id} canceled")));
        }
        out
    }

    /// One control period at `now`.
    pub fn step(&mut self, now: f64, map_to_odom: Option<Pose2D>) -> Vec<Out> {
        let mut out = vec![];
        if let Some(active) = self.goals.active().map(|g| g.id.clone()) {
            match (map_to_odom, self.odom.latest()) {
                (Some(m), Some((o, vel))) => self.control(now, &active, (m, o), vel, &mut out),
                _ => out.push(Out::WarnRepeated(format!(
                    "no robot pose (tf {} -> {} and odom); waiting",
                    self.frames.global, self.frames.odom
                ))),
            }
            self.was_active = true;
        } else if self.was_active {
            out.push(Out::Cmd(Twist::ZERO));
            self.was_active = false;
        }
        if let Some(plan) = self.nav.global_plan() {
            let end = *plan.poses.last().unwrap_or(&Pose2D::new(0.0, 0.0, 0.0));
            if (plan.poses.len(), end) != self.last_plan {
                self.last_plan = (plan.poses.len(), end);
                out.push(Out::GlobalPlan(plan.poses.clone()));
            }
        }
        if self.goals.active().is_some() {
            if let Some(local) = self.nav.local_plan() {
                out.push(Out::LocalPlan(local.poses.clone()));
            }
        }
        // a clock that went back (a restarted simulation) restarts the period
        if time::reached(now - self.last_status, STATUS_PERIOD) || now < self.last_status {
            self.last_status = now;
            out.push(Out::StatusList(self.goals.status_list(now).to_vec()));
        }
        self.publish_costmaps(now, map_to_odom, &mut out);
        out
    }

    /// The costmaps and footprint, each at its publish_frequency.
    fn publish_costmaps(&mut self, now: f64, map_to_odom: Option<Pose2D>, out: &mut Vec<Out>) {
        let p = &self.publishing;
        if due(now, &mut self.last_global_costmap, p.global_hz) {
            if let Some(g) = self.global_costmap.send(costmap_grid(self.nav.costmap())) {
                out.push(Out::GlobalCostmap(g));
            }
        }
        let Some((pose, _)) = self.robot(map_to_odom) else { return };
        if due(now, &mut self.last_local_costmap, p.local_hz) {
            let (size, pad) = (p.local_size, p.footprint_padding);
            let window = window_grid(self.nav.costmap(), pose.x, pose.y, size);
            if let Some(g) = self.local_costmap.send(window) {
                out.push(Out::LocalCostmap(g));
            }
            let footprint = self.nav.params().monitor.footprint;
            out.push(Out::Footprint(footprint.polygon((pose.x, pose.y, pose.theta), pad, 16)));
        }
    }

    /// A control step with the robot at `map_to_odom` composed with `odom`.
    fn control(
        &mut self,
        now: f64,
        active: &str,
        (map_to_odom, odom): (Pose2D, Pose2D),
        vel: Twist,
        out: &mut Vec<Out>,
    ) {
        let pose = map_to_odom.compose(&odom);
        let step = self.nav.step_with_odom(now, &pose, &odom, &vel);
        out.push(Out::Stepped { pose, map_to_odom, odom, vel, cmd: step.cmd_vel });
        match &step.status {
            GoalStatus::Active => {
                if self.nav.monitor_verdict() == Verdict::Stopped {
                    // a robot held still is the first thing to know when a goal stalls
                    out.push(Out::WarnRepeated(format!(
                        "the collision monitor stops the base at ({:.2}, {:.2}, {:.2}): {:.3} m \
                         from the nearest laser point, margin {} m",
                        pose.x,
                        pose.y,
                        pose.theta,
                        self.nav.monitor_clearance(&odom),
                        self.nav.params().monitor.margin
                    )));
                }
                out.push(Out::Cmd(step.cmd_vel));
                let clouds = self.nav.search_clouds();
                if self.publishing.trajectory_cloud {
                    out.push(Out::TrajectoryCloud(clouds.trajectories.clone()));
                }
                if self.publishing.cost_cloud {
                    out.push(Out::CostCloud(clouds.cost_grid.clone()));
                }
                if let Some(g) = self.goals.active() {
                    out.push(Out::Feedback(g.clone(), pose));
                }
                if let Some((i, r)) = step.recovery_started {
                    let name = r.name(self.nav.params().conservative_reset_dist);
                    let why =
                        self.nav.trigger_detail().map(|d| format!(": {d}")).unwrap_or_default();
                    out.push(Out::Warn(format!("recovery behaviour {i} ({name}){why}")));
                    let total = self.nav.params().recovery_behaviors().len();
                    let name = name.to_string();
                    out.push(Out::Recovery(RecoveryStarted { pose, index: i, total, name }));
                }
            }
            st => {
                out.push(Out::Cmd(Twist::ZERO));
                self.finish(active, st.code(), st.text(), now, out);
            }
        }
    }

    fn finish(&mut self, id: &str, status: u8, text: &str, now: f64, out: &mut Vec<Out>) {
        if let Some(g) = self.goals.finish(id, status, text, now) {
            finished(g, out);
        }
    }

    /// The ~make_plan service. Err: a request it cannot use (the call fails with the
    /// text); a plan the planner cannot make is an empty plan, and why.
    pub fn make_plan(
        &self,
        start: PlanStart,
        goal: Option<Pose2D>,
        map_to_odom: Option<Pose2D>,
    ) -> Result<(Vec<Pose2D>, Option<Error>)> {
        let start = match start {
            PlanStart::Robot => {
                self.robot(map_to_odom).map(|(p, _)| p).ok_or(Error::NoRobotPose)?
            }
            PlanStart::Pose(p) => p.ok_or(Error::InvalidPlanPose("start"))?,
        };
        let goal = goal.ok_or(Error::InvalidPlanPose("goal"))?;
        Ok(match self.nav.make_plan(&start, &goal) {
            Ok(p) => (p.poses, None),
            Err(e) => (vec![], Some(e)),
        })
    }
}

/// Is a period of `hz` over since `*last` (then `*last` becomes `now`)? A clock that went
/// back restarts the period; 0 Hz is never.
fn due(now: f64, last: &mut f64, hz: f64) -> bool {
    if hz <= 0.0 {
        return false;
    }
    if time::reached(now - *last, 1.0 / hz) || now < *last {
        *last = now;
        return true;
    }
    false
}

/// A goal ended: its result, and a warning when it failed.
fn finished(g: TrackedGoal, out: &mut Vec<Out>) {
    let how = match g.status {
        code::ABORTED => Some("aborted"),
        code::REJECTED => Some("rejected"),
        _ => None,
    };
    let warning = how.map(|how| Out::Warn(format!("goal {} {how}: {}", g.id, g.text)));
    out.push(Out::Result(g));
    out.extend(warning);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 6 m x 4 m, walled; the robot's odom frame is the map's shifted by (1, 0).
    fn node() -> MoveBaseNode {
        let g = OccupancyGrid::walled(120, 80, 0.05, [0.0, 0.0, 0.0], |_, _| false);
        let frames = Frames { global: "map".into(), odom: "odom".into() };
        let mut n = MoveBaseNode::new(NavParams::pepper(), g, frames);
        n.odom(0.0, Pose2D::new(0.0, 2.0, 0.0), Twist::ZERO);
        n
    }

    const M2O: Option<Pose2D> = Some(Pose2D { x: 1.0, y: 0.0, theta: 0.0 });

    fn goal(id: &str, frame: &str, pose: Option<Pose2D>) -> GoalRequest {
        GoalRequest { id: id.into(), stamp: 1.0, frame: frame.into(), pose }
    }

    fn results(out: &[Out]) -> Vec<(String, u8, String)> {
        out.iter()
            .filter_map(|o| match o {
                Out::Result(g) => Some((g.id.clone(), g.status, g.text.clone())),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_recovery_is_logged_with_what_set_it_off() {
        // the goal lies inside a closed box of walls: no plan, so the recoveries run
        let g = OccupancyGrid::walled(120, 80, 0.05, [0.0, 0.0, 0.0], |x, y| {
            ((x == 90 || x == 110) && (30..=50).contains(&y))
                || ((y == 30 || y == 50) && (90..=110).contains(&x))
        });
        let frames = Frames { global: "map".into(), odom: "odom".into() };
        let mut n = MoveBaseNode::new(NavParams::pepper(), g, frames);
        n.odom(0.0, Pose2D::new(0.0, 2.0, 0.0), Twist::ZERO);
        n.goal(goal("a", "map", Some(Pose2D::new(5.0, 2.0, 0.0))), M2O, 0.0);
        let mut warning = None;
        for k in 1..200 {
            for o in n.step(k as f64 * 0.1, M2O) {
                if let Out::Warn(w) = o {
                    if w.starts_with("recovery behaviour 0") && warning.is_none() {
                        warning = Some(w);
                    }
                }
            }
        }
        let w = warning.expect("a recovery ran");
        let (head, why) = w.split_once(": ").unwrap_or_else(|| panic!("no cause in {w:?}"));
        assert_eq!(head, "recovery behaviour 0 (conservative_reset)");
        assert!(why.starts_with("no path to the goal"), "{w:?}");
    }

    #[test]
    fn goals_in_other_frames_are_converted_or_aborted_with_why() {
        let mut n = node();
        let out = n.goal(goal("a", "/odom", Some(Pose2D::new(2.0, 2.0, 0.0))), M2O, 1.0);
        assert!(
            matches!(&out[..], [Out::CurrentGoal(g), Out::Info(t)] if *g == Pose2D::new(3.0, 2.0, 0.0) && t == "goal (3.00, 2.00, 0.00) at t = 1.00, from (1.000000, 2.000000, 0.000000)"),
            "{out:?}"
        );
        assert_eq!(n.navigator().goal(), Some(Pose2D::new(3.0, 2.0, 0.0)));
        let out = n.goal(goal("b", "kitchen_table", Some(Pose2D::new(2.0, 2.0, 0.0))), M2O, 2.0);
        let r = results(&out);
        assert_eq!((r[0].0.as_str(), r[0].1), ("a", code::PREEMPTED));
        assert_eq!((r[1].0.as_str(), r[1].1), ("b", code::ABORTED));
        assert!(r[1].2.contains("'kitchen_table' unknown"), "{r:?}");
        assert!(
            matches!(out.last(), Some(Out::Warn(w)) if w.starts_with("goal b aborted: goal frame"))
        );
        let out = n.goal(goal("c", "odom", Some(Pose2D::new(2.0, 2.0, 0.0))), None, 3.0);
        assert!(results(&out)[0].2.contains("no transform map -> odom yet"));
        let out = n.goal(goal("d", "map", None), M2O, 4.0);
        assert!(results(&out)[0].2.contains("invalid quaternion"));
        let out = n.goal(goal("e", "map", Some(Pose2D::new(f64::NAN, 2.0, 0.0))), M2O, 5.0);
        assert_eq!(results(&out)[0].1, code::REJECTED);
        assert!(
            matches!(out.last(), Some(Out::Warn(w)) if w.contains("rejected") && w.contains("non-finite"))
        );
        let out = n.goal(goal("f", "map", Some(Pose2D::new(40.0, 2.0, 0.0))), M2O, 6.0);
        assert!(results(&out)[0].2.contains("off the map"));
    }

    #[test]
    fn driving_commands_feedback_plans_and_a_zero_command_at_the_end() {
        let mut n = node();
        let first = n.step(0.0, M2O);
        assert!(matches!(&first[0], Out::StatusList(l) if l.is_empty()), "{first:?}");
        n.goal(goal("a", "map", Some(Pose2D::new(3.0, 2.0, 0.0))), M2O, 0.0);
        assert!(
            matches!(&n.step(0.1, None)[..], [Out::WarnRepeated(w)] if w.contains("tf map -> odom"))
        );
        let (mut plans, mut statuses, mut cmds) = (0, 0, 0);
        for k in 2..20 {
            for o in n.step(k as f64 * 0.1, M2O) {
                match o {
                    Out::GlobalPlan(_) => plans += 1,
                    Out::StatusList(_) => statuses += 1,
                    Out::Cmd(_) => cmds += 1,
                    _ => {}
                }
            }
        }
        assert_eq!(cmds, 18, "one command per control period while the goal is active");
        assert_eq!(plans, 1, "the robot stands still: the plan does not change");
        assert_eq!(statuses, 9, "every 0.2 s");
        let out = n.cancel("", 0.0, 2.0);
        assert_eq!(results(&out), [("a".to_string(), code::PREEMPTED, "canceled".to_string())]);
        assert_eq!(out[1], Out::Cmd(Twist::ZERO));
        assert_eq!(n.step(2.1, M2O).first(), Some(&Out::Cmd(Twist::ZERO)), "once after a goal");
        assert!(!n.step(2.2, M2O).iter().any(|o| matches!(o, Out::Cmd(_))));
    }

    #[test]
    fn costmaps_whole_then_changes_at_their_rates_and_the_footprint_with_the_local_one() {
        let mut n = node();
        let costmaps = |out: &[Out]| {
            out.iter()
                .filter_map(|o| match o {
                    Out::GlobalCostmap(g) => Some(("global", matches!(g, GridSend::Full(_)))),
                    Out::LocalCostmap(g) => Some(("local", matches!(g, GridSend::Full(_)))),
                    Out::Footprint(f) => Some(("footprint", f.len() == 16)),
                    _ => None,
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(
            costmaps(&n.step(0.0, M2O)),
            [("global", true), ("local", true), ("footprint", true)]
        );
        // 2 Hz: the window again at 0.5 s, unchanged (so no update), the footprint anyway
        assert_eq!(costmaps(&n.step(0.1, M2O)), []);
        assert_eq!(costmaps(&n.step(0.5, M2O)), [("footprint", true)]);
        // a wall seen in front: at the next periods, only the changed box
        let scan = LaserScan {
            angle_min: -0.1,
            angle_increment: 0.1,
            range_min: 0.1,
            range_max: 5.0,
            ranges: vec![1.0; 3],
        };
        n.odom(1.0, Pose2D::new(0.0, 2.0, 0.0), Twist::ZERO);
        n.scan(1.0, &scan, M2O);
        let out = n.step(1.0, M2O);
        assert!(out.iter().any(|o| matches!(o, Out::GlobalCostmap(GridSend::Update { .. }))));
        assert!(out.iter().any(|o| matches!(o, Out::LocalCostmap(GridSend::Update { .. }))));
        n.resend_costmaps();
        let out = costmaps(&n.step(2.0, M2O));
        assert_eq!(out, [("global", true), ("local", true), ("footprint", true)]);
    }

    #[test]
    fn dwa_search_clouds_only_when_asked() {
        let on =
            CostmapPublishing { trajectory_cloud: true, cost_cloud: true, ..Default::default() };
        for (publishing, expect) in [(CostmapPublishing::default(), false), (on, true)] {
            let mut n = node().with_publishing(publishing);
            n.goal(goal("a", "map", Some(Pose2D::new(4.0, 2.0, 0.0))), M2O, 0.0);
            let (mut traj, mut grid) = (0, 0);
            for k in 1..5 {
                for o in n.step(k as f64 * 0.1, M2O) {
                    match o {
                        Out::TrajectoryCloud(t) => traj += t.len(),
                        Out::CostCloud(g) => grid += g.len(),
                        _ => {}
                    }
                }
            }
            assert_eq!((traj > 100, grid > 100), (expect, expect), "{traj} {grid}");
        }
    }

    #[test]
    fn a_new_map_replaces_the_costmap_the_same_one_does_nothing() {
        let mut n = node();
        let same = n.map.clone();
        assert!(n.map(same).is_empty());
        // a wall across the middle: no plan through it any more
        let walled = OccupancyGrid::walled(120, 80, 0.05, [0.0, 0.0, 0.0], |x, _| x == 60);
        let out = n.map(walled);
        assert!(matches!(&out[..], [Out::Info(t)] if t.starts_with("new map: 120x80")));
        let to = Some(Pose2D::new(4.0, 2.0, 0.0));
        let (plan, _) = n.make_plan(PlanStart::Robot, to, M2O).unwrap();
        assert!(plan.is_empty());
    }

    #[test]
    fn make_plan_from_the_robot_or_a_given_start() {
        let n = node();
        let to = Some(Pose2D::new(4.0, 2.0, 0.0));
        let (plan, why) = n.make_plan(PlanStart::Robot, to, M2O).unwrap();
        assert!(plan.len() > 10 && why.is_none());
        assert_eq!(n.make_plan(PlanStart::Robot, to, None), Err(Error::NoRobotPose));
        let e = n.make_plan(PlanStart::Pose(None), to, M2O).unwrap_err();
        assert_eq!(e.to_string(), "start has NaN or an invalid quaternion");
        let (plan, why) = n
            .make_plan(
                PlanStart::Pose(Some(Pose2D::new(1.0, 2.0, 0.0))),
                Some(Pose2D::new(0.0, 2.0, 0.0)),
                M2O,
            )
            .unwrap();
        assert!(
            plan.is_empty() && why.is_some_and(|e| e.to_string().contains("inside an obstacle"))
        );
    }
}
