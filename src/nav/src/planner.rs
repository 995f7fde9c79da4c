//! Global planner: A* over the costmap's cells (8-connected), with global_planner's cost
//! model: entering a cell of cost c costs `neutral_cost + cost_factor * c` per cell length,
//! cells at or above `lethal_cost` are impassable. The heuristic is neutral_cost times the
//! octile distance, a lower bound, so the path is optimal for that cost.
//!
//! A goal on a wall of the map is an error. A goal that cannot be reached itself (inside
//! an inflated zone, or behind an obstacle the laser found) gives a plan to the closest
//! reachable cell, if that is within `default_tolerance`.
use crate::costmap::{Costmap, INSCRIBED_INFLATED_OBSTACLE, LETHAL_OBSTACLE, NO_INFORMATION};
use crate::error::{Error, Result};
use crate::geometry::Pose2D;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

#[derive(Debug, Clone, PartialEq)]
pub struct PlannerParams {
    pub lethal_cost: u8,
    pub neutral_cost: f64,
    pub cost_factor: f64,
    /// how far from an unreachable goal the plan may end, m
    pub default_tolerance: f64,
    /// may the plan cross NO_INFORMATION cells?
    pub allow_unknown: bool,
    /// a robot inside the inscribed zone may plan out through inscribed cells this far or
    /// farther from every lethal cell (m: where its footprint still fits)
    pub escape_clearance: f64,
}

impl Default for PlannerParams {
    /// global_planner's defaults, except default_tolerance (0 there): half a metre, so a
    /// goal just inside an inflated zone is still approached.
    fn default() -> Self {
        PlannerParams {
            lethal_cost: 253,
            neutral_cost: 50.0,
            cost_factor: 3.0,
            default_tolerance: 0.5,
            allow_unknown: true,
            escape_clearance: crate::pepper::CIRCUMSCRIBED_RADIUS,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// from the robot's cell to the goal; headings point along the path, the last one is
    /// the goal's when the goal itself was reached
    pub poses: Vec<Pose2D>,
    /// false when the plan ends at the closest reachable point instead
    pub reaches_goal: bool,
}

impl Plan {
    pub fn length(&self) -> f64 {
        self.poses.windows(2).map(|w| w[0].distance(&w[1])).sum()
    }
}

#[derive(Copy, Clone, PartialEq)]
struct Open {
    f: f64,
    idx: usize,
}
impl Eq for Open {}
impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.partial_cmp(&self.f).unwrap_or(Ordering::Equal)
    }
}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// How far from the start the way out of the inscribed zone may lead (m).
const ESCAPE_REACH: f64 = 2.0;

/// The cells at or above `lethal_cost` but not lethal, `escape_clearance` or more from the
/// nearest lethal cell and within `ESCAPE_REACH` of the start cell `s`, connected (8-way) to
/// the inscribed cells within `square` cells of it: where a robot that is inside the
/// inscribed zone can drive to leave it (not into another narrow place beyond free floor).
fn escape_zone(
    costmap: &Costmap,
    params: &PlannerParams,
    s: (usize, usize),
    square: i64,
) -> Vec<bool> {
    let (w, h) = (costmap.width, costmap.height);
    let data = costmap.data();
    let reach = (ESCAPE_REACH / costmap.resolution).powi(2);
    let fits = |i: usize| {
        let (x, y) = costmap.map_to_world(i % w, i / w);
        let (dx, dy) = ((i % w) as f64 - s.0 as f64, (i / w) as f64 - s.1 as f64);
        data[i] >= params.lethal_cost
            && data[i] < LETHAL_OBSTACLE
            && dx * dx + dy * dy <= reach
            && costmap.obstacle_distance_at(x, y) >= params.escape_clearance
    };
    let mut zone = vec![false; w * h];
    // the start's square (passable anyway) seeds it: the robot itself may be too close
    let mut stack = vec![];
    for y in (s.1 as i64 - square).max(0)..=(s.1 as i64 + square).min(h as i64 - 1) {
        for x in (s.0 as i64 - square).max(0)..=(s.0 as i64 + square).min(w as i64 - 1) {
            let i = y as usize * w + x as usize;
            if data[i] >= params.lethal_cost && data[i] < LETHAL_OBSTACLE {
                zone[i] = true;
                stack.push(i);
            }
        }
    }
    while let Some(i) = stack.pop() {
        for (j, _) in crate::geometry::neighbours8(i, w, h) {
            if !zone[j] && fits(j) {
                zone[j] = true;
                stack.push(j);
            }
        }
    }
    zone
}

/// Plan from `start` to `goal` (map frame).
pub fn make_plan(
    costmap: &Costmap,
    params: &PlannerParams,
    start: &Pose2D,
    goal: &Pose2D,
) -> Result<Plan> {
    if !start.is_finite() || !goal.is_finite() {
        return Err(Error::NonFinitePlanRequest);
    }
    let s = costmap
        .world_to_map(start.x, start.y)
        .ok_or(Error::StartOffMap { x: start.x, y: start.y })?;
    let g =
        costmap.world_to_map(goal.x, goal.y).ok_or(Error::GoalOffMap { x: goal.x, y: goal.y })?;
    if costmap.is_static_obstacle(g.0, g.1) {
        return Err(Error::GoalInObstacle { x: goal.x, y: goal.y });
    }
    let (w, h) = (costmap.width, costmap.height);
    let data = costmap.data();
    // a robot that ended up inside the inscribed zone may leave it: those cells are
    // passable within one robot radius of the start, and along the inscribed cells connected
    // to it where the footprint fits (a gap the map drew a cell narrower than the robot
    // drove into), as a way out, never as a destination
    let start_inscribed = data[s.1 * w + s.0] >= params.lethal_cost;
    let escape = if start_inscribed {
        (costmap.params().robot_radius / costmap.resolution).ceil() as i64 + 1
    } else {
        -1
    };
    let way_out = if start_inscribed { escape_zone(costmap, params, s, escape) } else { vec![] };
    let fits = |i: usize| {
        data[i] < params.lethal_cost || (data[i] == NO_INFORMATION && params.allow_unknown)
    };
    let passable_cost = |x: usize, y: usize| -> Option<f64> {
        let c = data[y * w + x];
        if c == NO_INFORMATION {
            return params.allow_unknown.then_some((INSCRIBED_INFLATED_OBSTACLE - 1) as f64);
        }
        if c < params.lethal_cost {
            return Some(c as f64);
        }
        let near_start =
            (x as i64 - s.0 as i64).abs() <= escape && (y as i64 - s.1 as i64).abs() <= escape;
        let out = near_start || way_out.get(y * w + x) == Some(&true);
        (c < LETHAL_OBSTACLE && out).then_some((INSCRIBED_INFLATED_OBSTACLE - 1) as f64)
    };
    let heuristic = |i: usize| -> f64 {
        let (dx, dy) = (((i % w) as f64 - g.0 as f64).abs(), ((i / w) as f64 - g.1 as f64).abs());
        params.neutral_cost * (dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy))
    };
    let n = w * h;
    let mut cost = vec![f64::INFINITY; n];
    let mut parent = vec![usize::MAX; n];
    let mut closed = vec![false; n];
    let (si, gi) = (s.1 * w + s.0, g.1 * w + g.0);
    cost[si] = 0.0;
    let mut open = BinaryHeap::new();
    open.push(Open { f: heuristic(si), idx: si });
    let mut found = false;
    while let Some(Open { idx: i, .. }) = open.pop() {
        if closed[i] {
            continue;
        }
        closed[i] = true;
        if i == gi && fits(i) {
            found = true;
            break;
        }
        for (j, diagonal) in crate::geometry::neighbours8(i, w, h) {
            if closed[j] {
                continue;
            }
            let Some(c) = passable_cost(j % w, j / w) else { continue };
            let len = if diagonal { std::f64::consts::SQRT_2 } else { 1.0 };
            let nc = cost[i] + (params.neutral_cost + params.cost_factor * c) * len;
            if nc < cost[j] {
                cost[j] = nc;
                parent[j] = i;
                open.push(Open { f: nc + heuristic(j), idx: j });
            }
        }
    }
    let end = if found {
        gi
    } else {
        // the reached cell closest to the goal (ties: the cheaper one), among those whose
        // neighbours were all reached too, so the robot can stop on it with some margin
        let reached = |x: i64, y: i64| {
            x >= 0
                && y >= 0
                && x < w as i64
                && y < h as i64
                && cost[y as usize * w + x as usize].is_finite()
        };
        let mut best = (f64::INFINITY, f64::INFINITY, usize::MAX);
        for (i, &c) in cost.iter().enumerate() {
            let (x, y) = ((i % w) as i64, (i / w) as i64);
            if c.is_finite()
                && fits(i)
                && [(1, 0), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .all(|&(dx, dy)| reached(x + dx, y + dy))
            {
                let d = (((i % w) as f64 - g.0 as f64).powi(2)
                    + ((i / w) as f64 - g.1 as f64).powi(2))
                .sqrt()
                    * costmap.resolution;
                if (d, c) < (best.0, best.1) {
                    best = (d, c, i);
                }
            }
        }
        if best.2 == usize::MAX || best.0 > params.default_tolerance {
            return Err(Error::NoPath { closest: best.0 });
        }
        best.2
    };
    let mut cells = vec![];
    let mut k = end;
    while k != usize::MAX {
        cells.push(k);
        k = parent[k];
    }
    cells.reverse();
    let mut poses: Vec<Pose2D> = cells
        .iter()
        .map(|&i| {
            let (x, y) = costmap.map_to_world(i % w, i / w);
            Pose2D::new(x, y, 0.0)
        })
        .collect();
    if found {
        // end exactly on the goal
        let last = poses.len() - 1;
        poses[last] = *goal;
    }
    for i in 0..poses.len().saturating_sub(1) {
        poses[i].theta = (poses[i + 1].y - poses[i].y).atan2(poses[i + 1].x - poses[i].x);
    }
    if !found {
        // stopping short of the goal, still face the way the goal asks
        let l = poses.len() - 1;
        poses[l].theta = goal.theta;
    }
    Ok(Plan { poses, reaches_goal: found })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::costmap::CostmapParams;
    use considerate_map::OccupancyGrid;

    /// 6 m x 4 m, a wall at x = 3 from y = 0 to 3 (a 1 m gap at the top), walls around.
    fn costmap() -> Costmap {
        let g = OccupancyGrid::walled(120, 80, 0.05, [0.0, 0.0, 0.0], |x, y| x == 60 && y < 60);
        Costmap::new(&g, CostmapParams::default())
    }

    #[test]
    fn goes_round_the_wall_through_the_gap() {
        let c = costmap();
        let p = make_plan(
            &c,
            &PlannerParams::default(),
            &Pose2D::new(1.5, 1.0, 0.0),
            &Pose2D::new(4.5, 1.0, 1.0),
        )
        .unwrap();
        assert!(p.reaches_goal);
        assert_eq!(*p.poses.last().unwrap(), Pose2D::new(4.5, 1.0, 1.0));
        assert!(p.poses.iter().all(|q| c.cost_at(q.x, q.y) < 253));
        assert!(p.poses.iter().any(|q| q.y > 3.0), "must pass the gap");
        // the straight-line detour through the gap is 2 * hypot(1.5, 2.5) = 5.83 m
        assert!(p.length() > 5.8 && p.length() < 7.0, "{}", p.length());
        // the heading of each pose points at the next
        let q = &p.poses[0];
        assert!((q.theta - (p.poses[1].y - q.y).atan2(p.poses[1].x - q.x)).abs() < 1e-12);
    }

    #[test]
    fn goals_in_walls_and_near_walls() {
        let c = costmap();
        let pp = PlannerParams::default();
        let start = Pose2D::new(1.5, 1.0, 0.0);
        let e = make_plan(&c, &pp, &start, &Pose2D::new(3.02, 1.0, 0.0)).unwrap_err();
        assert_eq!(e, Error::GoalInObstacle { x: 3.02, y: 1.0 });
        assert!(e.to_string().contains("inside an obstacle"));
        assert!(matches!(
            make_plan(&c, &pp, &start, &Pose2D::new(9.0, 1.0, 0.0)),
            Err(Error::GoalOffMap { .. })
        ));
        // 0.15 m from the wall: inside the inscribed zone, planned to the closest point
        let p = make_plan(&c, &pp, &start, &Pose2D::new(2.85, 1.0, 0.0)).unwrap();
        assert!(!p.reaches_goal);
        let end = p.poses.last().unwrap();
        assert!((end.x - 2.625).abs() < 0.06 && (end.y - 1.0).abs() < 0.06, "{end:?}");
        // with no tolerance it is an error
        let strict = PlannerParams { default_tolerance: 0.0, ..pp };
        assert!(matches!(
            make_plan(&c, &strict, &start, &Pose2D::new(2.85, 1.0, 0.0)),
            Err(Error::NoPath { .. })
        ));
        // a robot that slipped into the inscribed zone can still plan out of it
        assert!(make_plan(&c, &pp, &Pose2D::new(2.8, 1.0, 0.0), &start).is_ok());
        // ... but the inscribed zone is no destination, even right next to the robot
        let p =
            make_plan(&c, &pp, &Pose2D::new(2.6, 1.0, 0.0), &Pose2D::new(2.8, 1.0, 0.0)).unwrap();
        assert!(!p.reaches_goal);
    }
}
