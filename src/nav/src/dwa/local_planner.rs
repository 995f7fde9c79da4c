//! The local planner: follows a global plan, one velocity command per control period.
use crate::costmap::{Costmap, INSCRIBED_INFLATED_OBSTACLE, LETHAL_OBSTACLE, NO_INFORMATION};
use crate::dwa::distance_map::DistanceMap;
use crate::dwa::params::DwaParams;
use crate::error::{Error, Result};
use crate::geometry::{angle_diff, integrate, Pose2D, Twist};

#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub vel: Twist,
    pub poses: Vec<Pose2D>,
    pub cost: f64,
}

/// What DWA shows of its search when asked (its publish_traj_pc, publish_cost_grid_pc).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SearchClouds {
    /// record `trajectories`
    pub record_trajectories: bool,
    /// record `cost_grid`
    pub record_cost_grid: bool,
    /// every pose of every scored trajectory of the last cycle: x, y, theta, cost
    pub trajectories: Vec<[f64; 4]>,
    /// every reachable cell of the last cycle's window: x, y, path, goal, occupancy and
    /// total cost
    pub cost_grid: Vec<[f64; 6]>,
}

pub struct LocalPlanner {
    params: DwaParams,
    clouds: SearchClouds,
    plan: Vec<Pose2D>,
    /// index of the plan pose closest to the robot
    progress: usize,
    /// within xy_goal_tolerance once: only turning to the goal heading is left
    latched: bool,
    best: Option<Trajectory>,
    /// every allowed velocity of the last cycle with its cost (the fall-backs when the
    /// collision monitor vetoes the best)
    ranked: Vec<(f64, Twist)>,
}

impl LocalPlanner {
    pub fn new(params: DwaParams) -> Self {
        LocalPlanner {
            params,
            clouds: SearchClouds::default(),
            plan: vec![],
            progress: 0,
            latched: false,
            best: None,
            ranked: vec![],
        }
    }

    /// Record the search's clouds (costs CPU; off by default, as DWA's).
    pub fn record_clouds(&mut self, trajectories: bool, cost_grid: bool) {
        self.clouds.record_trajectories = trajectories;
        self.clouds.record_cost_grid = cost_grid;
        if !trajectories {
            self.clouds.trajectories.clear();
        }
        if !cost_grid {
            self.clouds.cost_grid.clear();
        }
    }

    pub fn clouds(&self) -> &SearchClouds {
        &self.clouds
    }

    pub fn params(&self) -> &DwaParams {
        &self.params
    }

    /// Follow a new global plan (resets the goal latch when the goal moved by more than
    /// the tolerances; replanning to the same goal keeps it).
    pub fn set_plan(&mut self, plan: Vec<Pose2D>) {
        let p = &self.params;
        let same_goal = matches!((self.plan.last(), plan.last()), (Some(a), Some(b)) if a.distance(b) <= p.xy_goal_tolerance && angle_diff(a.theta, b.theta).abs() <= p.yaw_goal_tolerance);
        if !same_goal {
            self.latched = false;
        }
        self.plan = plan;
        self.progress = 0;
        self.best = None;
        self.ranked.clear();
    }

    pub fn plan(&self) -> &[Pose2D] {
        &self.plan
    }

    /// The chosen trajectory of the last cycle (the local plan rviz shows).
    pub fn local_plan(&self) -> Option<&Trajectory> {
        self.best.as_ref()
    }

    /// The last cycle's other allowed velocities, cheapest first (empty after a cycle that
    /// only turned to the goal heading).
    pub fn alternatives(&self) -> Vec<Twist> {
        let mut r = self.ranked.clone();
        r.sort_by(|a, b| a.0.total_cmp(&b.0));
        r.into_iter().skip(1).map(|(_, v)| v).collect()
    }

    /// At the goal position and heading, and stopped.
    pub fn is_goal_reached(&self, pose: &Pose2D, vel: &Twist) -> bool {
        let Some(goal) = self.plan.last() else { return false };
        let p = &self.params;
        (self.latched || pose.distance(goal) <= p.xy_goal_tolerance)
            && angle_diff(goal.theta, pose.theta).abs() <= p.yaw_goal_tolerance
            && vel.speed() <= p.trans_stopped_vel
            && vel.wz.abs() <= p.theta_stopped_vel
    }

    /// The velocity command for this control period.
    pub fn compute_velocity(
        &mut self,
        costmap: &Costmap,
        pose: &Pose2D,
        vel: &Twist,
    ) -> Result<Twist> {
        let goal = *self.plan.last().ok_or(Error::NoPlan)?;
        let p = self.params.clone();
        self.ranked.clear();
        self.advance_progress(pose);
        if self.latched || pose.distance(&goal) <= p.xy_goal_tolerance {
            self.latched = true;
            return Ok(self.turn_to(goal.theta, pose, vel));
        }
        // the local part of the plan: from the closest pose while inside the window
        let half = 0.5 * p.local_window - 2.0 * costmap.resolution;
        let local: Vec<Pose2D> = self.plan[self.progress..]
            .iter()
            .take_while(|q| (q.x - pose.x).abs() < half && (q.y - pose.y).abs() < half)
            .copied()
            .collect();
        let free = |q: &&Pose2D| costmap.cost_at(q.x, q.y) < INSCRIBED_INFLATED_OBSTACLE;
        let seeds: Vec<(f64, f64)> = local.iter().filter(free).map(|q| (q.x, q.y)).collect();
        let local_goal = local.iter().rev().find(free).ok_or(Error::NoValidTrajectory)?;
        let path_map = DistanceMap::new(costmap, pose.x, pose.y, p.local_window, &seeds);
        let goal_map = DistanceMap::new(
            costmap,
            pose.x,
            pose.y,
            p.local_window,
            &[(local_goal.x, local_goal.y)],
        );
        // near the goal the forward point would reach the goal before the robot does and
        // make standing short of it as good as arriving: no alignment costs within one
        // trajectory length plus the forward point distance
        let align = pose.distance(&goal) > p.forward_point_distance + p.max_vel_trans * p.sim_time;
        let start_dist = costmap.interpolated_distance(pose.x, pose.y);
        let escaping = start_dist <= costmap.params().robot_radius;

        let window = |v: f64, acc: f64, lo: f64, hi: f64| {
            ((v - acc * p.sim_period).max(lo), (v + acc * p.sim_period).min(hi))
        };
        let (vx0, vx1) = window(vel.vx, p.acc_lim_x, p.min_vel_x, p.max_vel_x);
        let (vy0, vy1) = window(vel.vy, p.acc_lim_y, p.min_vel_y, p.max_vel_y);
        let (w0, w1) = window(vel.wz, p.acc_lim_theta, -p.max_vel_theta, p.max_vel_theta);
        self.clouds.trajectories.clear();
        self.clouds.cost_grid.clear();
        if self.clouds.record_cost_grid {
            let occ = |x: f64, y: f64| costmap.cost_at(x, y) as f64;
            let grid =
                path_map.cells().zip(goal_map.cells()).filter_map(|((x, y, dp), (_, _, dg))| {
                    let (dp, dg) = (dp?, dg?);
                    let o = occ(x, y);
                    let total =
                        p.path_distance_bias * dp + p.goal_distance_bias * dg + p.occdist_scale * o;
                    Some([x, y, dp, dg, o, total])
                });
            self.clouds.cost_grid.extend(grid);
        }
        let mut best: Option<Trajectory> = None;
        for vx in samples(vx0, vx1, p.vx_samples) {
            for vy in samples(vy0, vy1, p.vy_samples) {
                let trans = vx.hypot(vy);
                if trans > p.max_vel_trans + 1e-9 {
                    continue;
                }
                for wz in samples(w0, w1, p.vth_samples) {
                    if trans < p.min_vel_trans && wz.abs() < p.min_vel_theta {
                        continue;
                    }
                    let v = Twist::new(vx, vy, wz);
                    let Some((poses, occ)) = simulate(&p, costmap, pose, &v, escaping, start_dist)
                    else {
                        continue;
                    };
                    let end = poses.last().unwrap();
                    let (dp, dg) = match (path_map.at(end.x, end.y), goal_map.at(end.x, end.y)) {
                        (Some(dp), Some(dg)) => (dp, dg),
                        // the maps do not enter the inscribed zone; a robot leaving it
                        // measures straight lines until it is out
                        _ if escaping => (nearest(&seeds, end), end.distance(local_goal)),
                        _ => continue,
                    };
                    let mut cost = p.path_distance_bias * dp
                        + p.goal_distance_bias * dg
                        + p.occdist_scale * occ;
                    if align {
                        let (fx, fy) = (
                            end.x + p.forward_point_distance * end.theta.cos(),
                            end.y + p.forward_point_distance * end.theta.sin(),
                        );
                        let fp = path_map.at(fx, fy).unwrap_or(dp + p.forward_point_distance);
                        let fg = goal_map.at(fx, fy).unwrap_or(dg + p.forward_point_distance);
                        cost += p.path_distance_bias * fp + p.goal_distance_bias * fg;
                    }
                    if self.clouds.record_trajectories {
                        let points = poses.iter().map(|q| [q.x, q.y, q.theta, cost]);
                        self.clouds.trajectories.extend(points);
                    }
                    self.ranked.push((cost, v));
                    if best.as_ref().is_none_or(|b| cost < b.cost) {
                        best = Some(Trajectory { vel: v, poses, cost });
                    }
                }
            }
        }
        self.best = best;
        self.best.as_ref().map(|t| t.vel).ok_or(Error::NoValidTrajectory)
    }

    /// Move `progress` to the plan pose closest to the robot, looking a few metres ahead.
    fn advance_progress(&mut self, pose: &Pose2D) {
        let mut best = (f64::INFINITY, self.progress);
        let mut ahead = 0.0;
        for i in self.progress..self.plan.len() {
            if i > self.progress {
                ahead += self.plan[i - 1].distance(&self.plan[i]);
            }
            if ahead > 2.0 {
                break;
            }
            let d = self.plan[i].distance(pose);
            if d < best.0 {
                best = (d, i);
            }
        }
        self.progress = best.1;
    }

    /// Stop translating and turn in place towards `yaw`, decelerating in time.
    fn turn_to(&mut self, yaw: f64, pose: &Pose2D, vel: &Twist) -> Twist {
        let p = &self.params;
        let err = angle_diff(yaw, pose.theta);
        let wz = if err.abs() <= p.yaw_goal_tolerance {
            0.0
        } else {
            // the fastest rate that can still stop at the goal heading
            let stop = (2.0 * p.acc_lim_theta * err.abs()).sqrt();
            let w = stop.min(p.max_vel_theta).max(p.min_vel_theta) * err.signum();
            w.clamp(
                vel.wz - p.acc_lim_theta * p.sim_period,
                vel.wz + p.acc_lim_theta * p.sim_period,
            )
        };
        let t = Twist::new(0.0, 0.0, wz);
        self.best = Some(Trajectory { vel: t, poses: vec![*pose], cost: 0.0 });
        t
    }
}

fn nearest(points: &[(f64, f64)], p: &Pose2D) -> f64 {
    points.iter().map(|q| (q.0 - p.x).hypot(q.1 - p.y)).fold(f64::INFINITY, f64::min)
}

/// `n` evenly spaced values from lo to hi (the middle one for n = 1).
fn samples(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n.max(1)).map(move |i| {
        if n <= 1 {
            0.5 * (lo + hi)
        } else {
            lo + (hi - lo) * i as f64 / (n - 1) as f64
        }
    })
}

/// Poses of the constant-velocity trajectory and its largest cost, or None if it is not
/// allowed: it comes within the inscribed radius of a lethal cell (measured between cell
/// centres, interpolated at the exact point), unless the robot is already that close and
/// the trajectory does not get closer.
fn simulate(
    p: &DwaParams,
    costmap: &Costmap,
    start: &Pose2D,
    v: &Twist,
    escaping: bool,
    start_dist: f64,
) -> Option<(Vec<Pose2D>, f64)> {
    let steps = ((v.speed() * p.sim_time / p.sim_granularity)
        .max(v.wz.abs() * p.sim_time / p.angular_sim_granularity)
        .ceil() as usize)
        .max(1);
    let dt = p.sim_time / steps as f64;
    let inscribed = costmap.params().robot_radius;
    let mut poses = Vec::with_capacity(steps + 1);
    let mut pose = *start;
    let mut occ = 0.0f64;
    for _ in 0..steps {
        pose = integrate(&pose, v, dt);
        let c = costmap.cost_at(pose.x, pose.y);
        if c == NO_INFORMATION || c == LETHAL_OBSTACLE {
            return None;
        }
        let d = costmap.interpolated_distance(pose.x, pose.y);
        if d <= inscribed {
            if !(escaping && d >= start_dist - 1e-6) {
                return None;
            }
            occ = occ.max((INSCRIBED_INFLATED_OBSTACLE - 1) as f64);
        } else {
            occ = occ.max(costmap.inflation_cost(d) as f64);
        }
        poses.push(pose);
    }
    Some((poses, occ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::costmap::CostmapParams;
    use crate::pepper;
    use crate::planner::{make_plan, PlannerParams};
    use considerate_map::OccupancyGrid;

    fn open_room() -> Costmap {
        let g = OccupancyGrid::walled(120, 80, 0.05, [0.0, 0.0, 0.0], |x, y| x == 60 && y < 55);
        Costmap::new(&g, CostmapParams::default())
    }

    /// Drive with perfect control (the command becomes the velocity within acc limits).
    fn drive(
        c: &Costmap,
        lp: &mut LocalPlanner,
        mut pose: Pose2D,
        secs: f64,
    ) -> (Pose2D, bool, f64) {
        let mut vel = Twist::ZERO;
        let mut travelled = 0.0;
        for _ in 0..(secs * 10.0) as usize {
            if lp.is_goal_reached(&pose, &vel) {
                return (pose, true, travelled);
            }
            let cmd = lp.compute_velocity(c, &pose, &vel).expect("a valid command");
            let ramp = |v: f64, t: f64, a: f64| v + (t - v).clamp(-a * 0.1, a * 0.1);
            vel = Twist::new(
                ramp(vel.vx, cmd.vx, 0.6),
                ramp(vel.vy, cmd.vy, 0.6),
                ramp(vel.wz, cmd.wz, 1.5),
            );
            let next = integrate(&pose, &vel, 0.1);
            travelled += next.distance(&pose);
            pose = next;
            assert!(
                c.cost_at(pose.x, pose.y) < INSCRIBED_INFLATED_OBSTACLE,
                "entered the inscribed zone at {pose:?}"
            );
        }
        (pose, false, travelled)
    }

    #[test]
    fn follows_a_plan_round_a_wall_to_the_goal_pose() {
        let c = open_room();
        let start = Pose2D::new(1.5, 1.0, 0.0);
        let goal = Pose2D::new(4.5, 1.0, -1.5);
        let plan = make_plan(&c, &PlannerParams::default(), &start, &goal).unwrap();
        let mut lp = LocalPlanner::new(DwaParams::default());
        lp.set_plan(plan.poses.clone());
        let (end, reached, travelled) = drive(&c, &mut lp, start, 60.0);
        assert!(reached, "stopped at {end:?}");
        assert!(end.distance(&goal) <= 0.1 && angle_diff(end.theta, goal.theta).abs() <= 0.1);
        assert!(travelled < 1.2 * plan.length(), "{travelled} vs plan {}", plan.length());
    }

    #[test]
    fn no_plan_and_blocked_robot_are_errors() {
        let c = open_room();
        let mut lp = LocalPlanner::new(DwaParams::default());
        assert_eq!(
            lp.compute_velocity(&c, &Pose2D::new(1.0, 1.0, 0.0), &Twist::ZERO),
            Err(Error::NoPlan)
        );
        // a plan whose every pose is inside the inscribed zone of the wall
        lp.set_plan(vec![Pose2D::new(2.85, 1.0, 0.0), Pose2D::new(2.85, 1.5, 0.0)]);
        assert_eq!(
            lp.compute_velocity(&c, &Pose2D::new(1.0, 1.0, 0.0), &Twist::ZERO),
            Err(Error::NoValidTrajectory)
        );
    }

    #[test]
    fn a_robot_in_the_inscribed_zone_backs_out() {
        let c = open_room();
        let start = Pose2D::new(2.8, 1.0, 0.0); // 0.2 m from the wall: inscribed
        assert_eq!(c.cost_at(start.x, start.y), INSCRIBED_INFLATED_OBSTACLE);
        let goal = Pose2D::new(1.0, 1.0, 0.0);
        let plan = make_plan(&c, &PlannerParams::default(), &start, &goal).unwrap();
        let mut lp = LocalPlanner::new(DwaParams::default());
        lp.set_plan(plan.poses);
        let cmd = lp.compute_velocity(&c, &start, &Twist::ZERO).unwrap();
        assert!(cmd.vx < 0.0 || cmd.vy.abs() > 0.0 || cmd.wz.abs() > 0.0, "{cmd:?}");
        let t = lp.local_plan().unwrap();
        let end = t.poses.last().unwrap();
        assert!(c.interpolated_distance(end.x, end.y) >= c.interpolated_distance(start.x, start.y));
    }

    #[test]
    fn a_robot_in_a_door_narrower_than_its_disc_gets_out_along_it() {
        // a wall across the room with a 0.70 m door (14 free cells); the map, one cell off,
        // has put the robot 0.30 m from the door's left jamb, inside its 0.335 m disc, facing
        // 12 degrees off the door's axis (the new_home run that stood there for 200 s)
        let g = OccupancyGrid::walled(120, 80, 0.05, [0.0, 0.0, 0.0], |x, y| {
            y == 40 && !(53..67).contains(&x)
        });
        let c = Costmap::new(&g, CostmapParams::default());
        let start = Pose2D::new(2.625 + 0.30, 2.025, -std::f64::consts::FRAC_PI_2 + 0.21);
        let d0 = c.interpolated_distance(start.x, start.y);
        assert!(d0 < c.params().robot_radius, "{d0}");
        let goal = Pose2D::new(3.0, 3.2, std::f64::consts::FRAC_PI_2);
        let (reached, pose, closest) = plan_and_drive_out(&c, start, goal, 60.0);
        assert!(reached, "stopped at {pose:?}");
        assert!(closest >= d0 - 1e-6, "came closer to the jamb: {closest} < {d0}");
    }

    /// Plan from `start` to `goal` and follow the plan with perfect control for at most
    /// `secs`: reached?, where it ended, and its smallest distance to a lethal cell.
    fn plan_and_drive_out(
        c: &Costmap,
        start: Pose2D,
        goal: Pose2D,
        secs: f64,
    ) -> (bool, Pose2D, f64) {
        let plan = make_plan(c, &PlannerParams::default(), &start, &goal)
            .unwrap_or_else(|e| panic!("no way out to {goal:?}: {e}"));
        assert!(plan.reaches_goal, "{goal:?}");
        let mut lp = LocalPlanner::new(DwaParams::default());
        lp.set_plan(plan.poses);
        let (mut pose, mut vel) = (start, Twist::ZERO);
        let mut closest = c.interpolated_distance(start.x, start.y);
        for _ in 0..(secs * 10.0) as usize {
            if lp.is_goal_reached(&pose, &vel) {
                break;
            }
            let cmd = lp
                .compute_velocity(c, &pose, &vel)
                .unwrap_or_else(|e| panic!("stuck at {pose:?} on the way to {goal:?}: {e}"));
            vel = cmd;
            pose = integrate(&pose, &vel, 0.1);
            closest = closest.min(c.interpolated_distance(pose.x, pose.y));
        }
        (lp.is_goal_reached(&pose, &vel), pose, closest)
    }

    #[test]
    fn a_robot_in_a_long_gap_narrower_than_its_disc_drives_out_either_way() {
        // a 0.60 m gap, 1.6 m long, between a block and a box (the flat's sofa and coffee
        // table as a SLAM map drew them, a cell wider each): the whole gap is inside the
        // 0.335 m disc but wider than the footprint; the robot stands in its middle, farther
        // from either end than the planner's square round the start reaches
        let g = OccupancyGrid::walled(120, 100, 0.05, [0.0, 0.0, 0.0], |x, y| {
            (x < 40 && (20..80).contains(&y)) || ((52..70).contains(&x) && (32..64).contains(&y))
        });
        let c = Costmap::new(&g, CostmapParams::default());
        let start = Pose2D::new(2.30, 2.40, -1.36);
        let d0 = c.interpolated_distance(start.x, start.y);
        assert!(d0 < c.params().robot_radius, "{d0}");
        for goal in [Pose2D::new(2.3, 4.4, 1.57), Pose2D::new(2.3, 0.6, -1.57)] {
            let (reached, pose, closest) = plan_and_drive_out(&c, start, goal, 90.0);
            assert!(reached, "stopped at {pose:?} for {goal:?}");
            assert!(closest > pepper::CIRCUMSCRIBED_RADIUS, "touched: {closest}");
        }
    }
}
