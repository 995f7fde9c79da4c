//! Frontier exploration without ROS: which goal to drive to next while a home is mapped
//! (nearest reachable frontier first), when a goal is no longer worth driving to, when
//! exploring is over, and the drive back to where it began. The explore node sends the
//! goals to move_base and reports their outcome here.
mod frontier;

pub use frontier::{driving_distances, frontiers, Frontier, Reach};

use crate::geometry::Pose2D;
use crate::time::exceeded;
use considerate_map::OccupancyGrid;

/// The explorer's parameters (the explore node's private parameters of the same names).
#[derive(Debug, Clone, PartialEq)]
pub struct ExploreParams {
    /// the robot's clearance from occupied cells (metres)
    pub robot_radius: f64,
    /// a frontier is looked at from at most this far (metres)
    pub approach: f64,
    /// a goal's clearance from occupied cells (metres): more than the robot needs to pass
    pub goal_clearance: f64,
    /// frontier clusters smaller than this (metres of frontier) are ignored
    pub min_frontier: f64,
    /// a goal within this distance of a failed or already reached one is not tried again
    /// (metres): what could be seen from there has been
    pub revisit_radius: f64,
    /// tries to get back to the start before giving up
    pub return_attempts: u32,
    /// turn on the spot first (three goals a third of a turn apart): a robot that has not
    /// moved has mapped only what its laser saw in one scan
    pub look_around: bool,
    /// exploring is over only when a map made after the last goal ended shows no frontier,
    /// or when no new map came for this long (s): the robot stopped, so did the map
    pub map_patience: f64,
    /// a goal the robot has come no closer to for this long (s) is given up, as if it had
    /// failed (explore_lite's name): move_base may keep trying a goal it cannot reach
    /// (a frontier seen through a gap too narrow to drive), and exploring must end
    pub progress_timeout: f64,
}

impl Default for ExploreParams {
    fn default() -> Self {
        ExploreParams {
            robot_radius: 0.335,
            approach: 0.6,
            goal_clearance: 0.45,
            min_frontier: 0.4,
            revisit_radius: 0.3,
            return_attempts: 3,
            look_around: true,
            map_patience: 10.0,
            progress_timeout: 30.0,
        }
    }
}

/// What the node should do now.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// drive here (replacing any goal being driven to)
    Goal(Pose2D),
    /// keep driving to the current goal
    Continue,
    /// stop driving to the current goal (given up, and no other goal replaces it yet)
    Cancel,
    /// exploring is over and the robot is back at the start (or gave up getting there)
    Finished(Summary),
}

/// How the exploration went.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub goals: usize,
    /// of the goals, second looks at a frontier still open after its first
    pub second_looks: usize,
    pub failed: usize,
    pub returned: bool,
}

#[derive(Debug, Clone, PartialEq)]
enum Phase {
    /// turning on the spot at the start: the turns still to do
    LookingAround {
        left: u32,
        active: bool,
    },
    Exploring {
        goal: Option<Pose2D>,
    },
    Returning {
        attempts: u32,
        active: bool,
    },
    Finished {
        returned: bool,
    },
}

/// The exploration's state; see the module comment.
#[derive(Debug, Clone)]
pub struct Explorer {
    params: ExploreParams,
    start: Option<Pose2D>,
    phase: Phase,
    /// goals reached: places looked from, never a goal again
    reached: Vec<Reached>,
    /// goals failed or given up: their frontiers are not tried again
    failed_at: Vec<(f64, f64)>,
    /// whether the current goal is a second look (which, reached, grants none itself)
    second_look: bool,
    second_looks: usize,
    goals: usize,
    failed: usize,
    /// when the last goal ended (s)
    last_goal_end: f64,
    /// the current goal's progress: the robot's nearest distance to it so far and when
    progress: Option<Progress>,
}

/// Closer than this counts as progress towards a goal (metres).
const PROGRESS_STEP: f64 = 0.1;

/// A goal reached, and the goal of the one second look at a frontier it left unresolved.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Reached {
    at: (f64, f64),
    second_look: Option<(f64, f64)>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Progress {
    nearest: f64,
    since: f64,
}

fn near(a: (f64, f64), b: (f64, f64), r: f64) -> bool {
    (a.0 - b.0).hypot(a.1 - b.1) <= r
}

impl Explorer {
    pub fn new(params: ExploreParams) -> Explorer {
        Explorer {
            start: None,
            phase: if params.look_around {
                Phase::LookingAround { left: 3, active: false }
            } else {
                Phase::Exploring { goal: None }
            },
            params,
            reached: vec![],
            failed_at: vec![],
            second_look: false,
            second_looks: 0,
            goals: 0,
            failed: 0,
            last_goal_end: f64::NEG_INFINITY,
            progress: None,
        }
    }

    /// Where exploring began (the robot's first pose), the return goal.
    pub fn start(&self) -> Option<Pose2D> {
        self.start
    }

    /// Whether the goal last commanded is a second look at a frontier still open after
    /// its first.
    pub fn is_second_look(&self) -> bool {
        matches!(self.phase, Phase::Exploring { goal: Some(_) }) && self.second_look
    }

    pub fn is_finished(&self) -> bool {
        matches!(self.phase, Phase::Finished { .. })
    }

    fn reach(&self, grid: &OccupancyGrid) -> Reach {
        Reach {
            radius: self.params.robot_radius,
            approach: self.params.approach,
            goal_clearance: self.params.goal_clearance,
            min_size: (self.params.min_frontier / grid.resolution).ceil().max(1.0) as usize,
        }
    }

    /// The frontiers not yet spent, nearest first. A frontier still open after the robot
    /// reached the place nearest to look at it from (seen at a slant through a door, or
    /// past furniture) is looked at once more, from the next nearest place; one whose goal
    /// failed is not tried again.
    fn open_frontiers(&self, grid: &OccupancyGrid, robot: Pose2D) -> Vec<Frontier> {
        let r = self.params.revisit_radius;
        let looked_from: Vec<(f64, f64)> = self.reached.iter().map(|p| p.at).collect();
        frontiers(grid, (robot.x, robot.y), &self.reach(grid), &looked_from, r)
            .into_iter()
            .filter(|f| !self.failed_at.iter().any(|&s| near(s, f.goal, r)))
            .filter(|f| {
                self.reached
                    .iter()
                    .filter(|p| near(p.at, f.nearest, r))
                    .all(|p| p.second_look.is_none_or(|g| near(g, f.goal, r)))
            })
            .collect()
    }

    /// Commanding `f`'s goal: when it is a second look, the places that looked first have
    /// had theirs.
    fn note_second_look(&mut self, f: &Frontier) {
        let r = self.params.revisit_radius;
        self.second_look = false;
        for p in self.reached.iter_mut().filter(|p| near(p.at, f.nearest, r)) {
            p.second_look.get_or_insert(f.goal);
            self.second_look = true;
        }
    }

    /// A frontier as a goal facing its centroid.
    fn goal_for(f: &Frontier, robot: Pose2D) -> Pose2D {
        let (dx, dy) = (f.centroid.0 - f.goal.0, f.centroid.1 - f.goal.1);
        let yaw = if dx.hypot(dy) > 1e-6 { dy.atan2(dx) } else { robot.theta };
        Pose2D::new(f.goal.0, f.goal.1, yaw)
    }

    /// Decide with the newest map (made at `map_stamp`) and robot pose (map frame) at time
    /// `now` (s). Call it on every map update and after every `goal_done`.
    pub fn update(
        &mut self,
        grid: &OccupancyGrid,
        map_stamp: f64,
        robot: Pose2D,
        now: f64,
    ) -> Command {
        let start = *self.start.get_or_insert(robot);
        match self.phase.clone() {
            Phase::LookingAround { active: true, .. } => Command::Continue,
            Phase::LookingAround { left, active: false } => {
                if left == 0 {
                    self.phase = Phase::Exploring { goal: None };
                    return self.update(grid, map_stamp, robot, now);
                }
                self.phase = Phase::LookingAround { left: left - 1, active: true };
                let turn = std::f64::consts::TAU / 3.0 * (3 - left + 1) as f64;
                Command::Goal(Pose2D::new(start.x, start.y, start.theta + turn))
            }
            Phase::Exploring { goal } => {
                let open = self.open_frontiers(grid, robot);
                // the goal being driven to still looks at unmapped space: keep it (the nearest
                // frontier shifts as the robot moves; switching would stop it every time)
                let reach = self.params.approach + self.params.revisit_radius;
                let still_open = |g: &Pose2D| {
                    open.iter().any(|f| f.cells.iter().any(|&c| near(c, (g.x, g.y), reach)))
                };
                if let Some(g) = goal {
                    if self.stalled(g, robot, now) {
                        // given up like a failed goal; the next frontier's goal replaces it
                        return self.give_up(grid, map_stamp, robot, now);
                    }
                }
                let next = open.first().map(|f| Self::goal_for(f, robot));
                match (goal, next) {
                    (Some(g), Some(_)) if still_open(&g) => Command::Continue,
                    (_, Some(n)) => {
                        self.note_second_look(&open[0]);
                        self.goals += 1;
                        self.second_looks += usize::from(self.second_look);
                        self.phase = Phase::Exploring { goal: Some(n) };
                        self.drive_to(n, robot, now)
                    }
                    // a goal is still being driven to, or the map may not show yet what
                    // was seen at the end of the last one
                    (Some(_), None) => Command::Continue,
                    (None, None)
                        if map_stamp <= self.last_goal_end
                            && now - self.last_goal_end < self.params.map_patience =>
                    {
                        Command::Continue
                    }
                    (None, None) => {
                        self.phase = Phase::Returning { attempts: 1, active: true };
                        self.drive_to(start, robot, now)
                    }
                }
            }
            Phase::Returning { attempts, active } => {
                if active && self.stalled(start, robot, now) {
                    // an attempt that gets no closer counts as failed; the next one replaces it
                    return self.give_up(grid, map_stamp, robot, now);
                }
                if active {
                    Command::Continue
                } else if attempts < self.params.return_attempts {
                    self.phase = Phase::Returning { attempts: attempts + 1, active: true };
                    self.drive_to(start, robot, now)
                } else {
                    self.finish(false)
                }
            }
            Phase::Finished { returned } => Command::Finished(self.summary(returned)),
        }
    }

    /// Command `goal`; its progress is timed from now.
    fn drive_to(&mut self, goal: Pose2D, robot: Pose2D, now: f64) -> Command {
        self.progress = Some(Progress { nearest: goal.distance(&robot), since: now });
        Command::Goal(goal)
    }

    /// The current goal counted as failed; what to do instead.
    fn give_up(&mut self, grid: &OccupancyGrid, stamp: f64, robot: Pose2D, now: f64) -> Command {
        self.goal_done(false, now);
        match self.update(grid, stamp, robot, now) {
            Command::Continue => Command::Cancel,
            c => c,
        }
    }

    /// Whether the robot has come no closer to `goal` for `progress_timeout` by `now`.
    fn stalled(&mut self, goal: Pose2D, robot: Pose2D, now: f64) -> bool {
        let d = goal.distance(&robot);
        match self.progress {
            Some(p) if d > p.nearest - PROGRESS_STEP => {
                exceeded(now - p.since, self.params.progress_timeout)
            }
            _ => {
                self.progress = Some(Progress { nearest: d, since: now });
                false
            }
        }
    }

    /// The goal last commanded ended at `now` (s): reached (`true`) or not (aborted,
    /// rejected, lost, or given up for want of progress).
    pub fn goal_done(&mut self, reached: bool, now: f64) {
        self.last_goal_end = now;
        self.progress = None;
        match self.phase.clone() {
            Phase::LookingAround { left, .. } => {
                self.phase = Phase::LookingAround { left, active: false };
            }
            Phase::Exploring { goal: Some(g) } => {
                if reached {
                    // a second look's place grants no third: it would chain along a
                    // frontier no place resolves
                    let second_look = self.second_look.then_some((g.x, g.y));
                    self.reached.push(Reached { at: (g.x, g.y), second_look });
                } else {
                    self.failed_at.push((g.x, g.y));
                    self.failed += 1;
                }
                self.phase = Phase::Exploring { goal: None };
            }
            Phase::Returning { attempts, .. } => {
                if reached {
                    self.phase = Phase::Finished { returned: true };
                } else {
                    self.phase = Phase::Returning { attempts, active: false };
                }
            }
            _ => {}
        }
    }

    fn finish(&mut self, returned: bool) -> Command {
        self.phase = Phase::Finished { returned };
        Command::Finished(self.summary(returned))
    }

    fn summary(&self, returned: bool) -> Summary {
        Summary {
            goals: self.goals,
            second_looks: self.second_looks,
            failed: self.failed,
            returned,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// a corridor 6 m x 1.5 m at 0.1 m, known up to x = `known` metres
    fn corridor(known: f64) -> OccupancyGrid {
        let mut g = OccupancyGrid::new(62, 17, 0.1, [0.0; 3], -1);
        for y in 0..17 {
            for x in 0..62 {
                let (wx, _) = g.cell_to_world(x, y);
                if wx > known {
                    continue;
                }
                let wall = x == 0 || x == 61 || y == 0 || y == 16;
                let i = g.index(x, y);
                g.data[i] = if wall { 100 } else { 0 };
            }
        }
        g
    }

    fn params() -> ExploreParams {
        ExploreParams { robot_radius: 0.3, look_around: false, ..ExploreParams::default() }
    }

    #[test]
    fn looks_around_first() {
        let mut e = Explorer::new(ExploreParams { look_around: true, ..params() });
        let home = Pose2D::new(0.5, 0.8, 0.0);
        let map = corridor(2.0);
        for k in 1..=3 {
            let Command::Goal(g) = e.update(&map, 0.0, home, 0.0) else { panic!() };
            assert!((g.x, g.y) == (home.x, home.y), "{g:?}");
            assert!((g.theta - k as f64 * std::f64::consts::TAU / 3.0).abs() < 1e-9);
            assert_eq!(e.update(&map, 0.0, home, 0.0), Command::Continue);
            e.goal_done(true, 1.0);
        }
        let Command::Goal(g) = e.update(&map, 2.0, home, 2.0) else { panic!() };
        assert!(g.x > 1.3, "{g:?}");
    }

    #[test]
    fn explores_to_the_end_then_returns_to_the_start() {
        let mut e = Explorer::new(params());
        let home = Pose2D::new(0.5, 0.8, 0.0);
        let Command::Goal(g) = e.update(&corridor(2.0), 0.0, home, 0.0) else { panic!() };
        assert!(g.x > 1.3 && g.x < 2.0 && g.theta.abs() < 0.3, "{g:?}");
        // the map grows while driving: the goal is replaced by the new nearest frontier
        let Command::Goal(g2) = e.update(&corridor(4.0), 1.0, Pose2D::new(1.0, 0.8, 0.0), 1.0)
        else {
            panic!()
        };
        assert!(g2.x > 3.3, "{g2:?}");
        // unchanged map: keep going
        assert_eq!(
            e.update(&corridor(4.0), 2.0, Pose2D::new(2.0, 0.8, 0.0), 2.0),
            Command::Continue
        );
        e.goal_done(true, 3.0);
        // everything known, but on a map from before the goal ended: wait for a newer one
        let full = corridor(10.0);
        let at_end = Pose2D::new(3.8, 0.8, 0.0);
        assert_eq!(e.update(&full, 2.5, at_end, 3.0), Command::Continue);
        // then back to the start
        assert_eq!(e.update(&full, 4.0, at_end, 4.0), Command::Goal(home));
        assert_eq!(e.update(&full, 5.0, Pose2D::new(3.0, 0.8, 0.0), 5.0), Command::Continue);
        e.goal_done(true, 6.0);
        let Command::Finished(s) = e.update(&full, 6.0, home, 6.0) else { panic!() };
        assert_eq!(s, Summary { goals: 2, second_looks: 0, failed: 0, returned: true });
        assert!(e.is_finished());
    }

    #[test]
    fn a_failed_frontier_is_not_tried_again() {
        let mut e = Explorer::new(params());
        let home = Pose2D::new(0.5, 0.8, 0.0);
        let map = corridor(2.0);
        let Command::Goal(_) = e.update(&map, 0.0, home, 0.0) else { panic!() };
        e.goal_done(false, 1.0);
        // no new map for map_patience: that frontier is spent, nothing else is left, return
        assert_eq!(e.update(&map, 0.0, home, 5.0), Command::Continue);
        assert_eq!(e.update(&map, 0.0, home, 11.5), Command::Goal(home));
    }

    #[test]
    fn a_frontier_still_open_after_its_goal_is_looked_at_once_more_from_elsewhere() {
        let mut e = Explorer::new(params());
        let home = Pose2D::new(0.5, 0.8, 0.0);
        // the map never grows: what the robot looks at stays unknown
        let map = corridor(2.0);
        let Command::Goal(first) = e.update(&map, 0.0, home, 0.0) else { panic!() };
        e.goal_done(true, 1.0);
        let Command::Goal(second) = e.update(&map, 2.0, first, 2.0) else { panic!() };
        assert!(first.distance(&second) > 0.3, "{first:?} then {second:?}");
        // while driving there the second look stays the goal
        assert_eq!(e.update(&map, 2.5, first, 2.5), Command::Continue);
        e.goal_done(true, 3.0);
        // no third look: back to the start once the map has had its patience
        assert_eq!(e.update(&map, 4.0, second, 4.0), Command::Goal(home));
        e.goal_done(true, 5.0);
        let Command::Finished(s) = e.update(&map, 6.0, home, 6.0) else { panic!() };
        assert_eq!(s, Summary { goals: 2, second_looks: 1, failed: 0, returned: true });
    }

    #[test]
    fn a_goal_without_progress_is_given_up() {
        let mut e = Explorer::new(params());
        let home = Pose2D::new(0.5, 0.8, 0.0);
        let map = corridor(2.0);
        let Command::Goal(_) = e.update(&map, 0.0, home, 0.0) else { panic!() };
        // progress keeps it: 20 s to come 0.5 m closer, then 25 s more without
        let closer = Pose2D::new(home.x + 0.5, home.y, 0.0);
        assert_eq!(e.update(&map, 1.0, home, 1.0), Command::Continue);
        assert_eq!(e.update(&map, 2.0, closer, 21.0), Command::Continue);
        assert_eq!(e.update(&map, 3.0, closer, 46.0), Command::Continue);
        // 30 s without coming closer: given up (no other frontier, so move_base is stopped)
        assert_eq!(e.update(&map, 4.0, closer, 51.5), Command::Cancel);
        // the frontier is spent: back to the start once the map has had its patience
        assert_eq!(e.update(&map, 4.0, closer, 70.0), Command::Goal(home));
        // a return that never gets closer is retried, then given up
        assert_eq!(e.update(&map, 4.0, closer, 80.0), Command::Continue);
        assert_eq!(e.update(&map, 4.0, closer, 111.0), Command::Goal(home));
        assert_eq!(e.update(&map, 4.0, closer, 142.0), Command::Goal(home));
        let Command::Finished(s) = e.update(&map, 4.0, closer, 173.0) else { panic!() };
        assert_eq!(s, Summary { goals: 1, second_looks: 0, failed: 1, returned: false });
    }

    #[test]
    fn gives_up_returning_after_the_attempts() {
        let mut e = Explorer::new(ExploreParams { return_attempts: 2, ..params() });
        let full = corridor(10.0);
        let home = Pose2D::new(0.5, 0.8, 0.0);
        assert_eq!(e.update(&full, 0.0, home, 0.0), Command::Goal(home));
        e.goal_done(false, 1.0);
        assert_eq!(e.update(&full, 2.0, home, 2.0), Command::Goal(home));
        e.goal_done(false, 3.0);
        let Command::Finished(s) = e.update(&full, 4.0, home, 4.0) else { panic!() };
        assert!(!s.returned);
    }
}
