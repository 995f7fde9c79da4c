//! Frontiers of a growing map (Yamauchi 1997): known-free cells next to unknown ones,
//! grouped into 8-connected clusters, and for each cluster the place the robot can drive
//! to that is nearest along the drivable free space.
use considerate_map::distance::distance_field;
use considerate_map::grid::neighbours8;
use considerate_map::OccupancyGrid;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};

/// One cluster of frontier cells and where to look at it from.
#[derive(Debug, Clone, PartialEq)]
pub struct Frontier {
    /// cells in the cluster
    pub size: usize,
    /// mean of the cluster's cell centres (metres, map frame)
    pub centroid: (f64, f64),
    /// the drivable cell centre nearest to the robot from which a frontier cell is within
    /// the approach distance and which is not near a place already looked from (metres,
    /// map frame)
    pub goal: (f64, f64),
    /// the same, places already looked from included: `goal` differs when the cluster was
    /// looked at from its nearest place and is still a frontier (seen only at a slant, or
    /// past something), so it is looked at again from the next place
    pub nearest: (f64, f64),
    /// driving distance from the robot to `goal` (metres)
    pub distance: f64,
    /// the cluster's cell centres (metres, map frame)
    pub cells: Vec<(f64, f64)>,
}

/// What a frontier search needs to know about the robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// centre-to-obstacle clearance the robot needs (metres): occupied cells only, unknown
    /// space may still turn out to be free
    pub radius: f64,
    /// a frontier is looked at from at most this far (metres)
    pub approach: f64,
    /// clearance a goal needs (metres, at least `radius`): the robot drives through a gap
    /// that barely fits, but does not stop in one, where the growing map, one cell off,
    /// can leave it no way on that the planners accept
    pub goal_clearance: f64,
    /// smaller clusters (cells) are noise between laser beams, not openings
    pub min_size: usize,
}

/// free cells with a 4-neighbour that is unknown and not a hole in free space
fn frontier_cells(grid: &OccupancyGrid) -> Vec<bool> {
    let (w, h) = (grid.width as i64, grid.height as i64);
    let open = free_or_hole(grid);
    let mut out = vec![false; grid.data.len()];
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            if grid.data[i] == 0 {
                out[i] = [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|&(dx, dy)| {
                    let (nx, ny) = (x + dx, y + dy);
                    grid.get(nx, ny) == Some(-1) && !open[(ny * w + nx) as usize]
                });
            }
        }
    }
    out
}

/// Free for driving: known free, or an unknown hole in free space (at least 5 of its 8
/// neighbours known free). A growing map is speckled with such holes between the laser's
/// beams; the robot drives over them, and they are no frontier worth a goal.
fn free_or_hole(grid: &OccupancyGrid) -> Vec<bool> {
    let (w, h) = (grid.width as usize, grid.height as usize);
    (0..grid.data.len())
        .map(|i| match grid.data[i] {
            0 => true,
            -1 => neighbours8(w, h, i).filter(|&j| grid.data[j] == 0).count() >= 5,
            _ => false,
        })
        .collect()
}

/// Each cell's distance to the nearest occupied cell (metres), 0 where it is not free for
/// driving (free or a hole in free space); drivable is more than the robot's radius.
fn free_clearance(grid: &OccupancyGrid) -> Vec<f64> {
    let occupied: Vec<bool> = grid.data.iter().map(|&v| v > 0).collect();
    let clearance =
        distance_field(&occupied, grid.width as usize, grid.height as usize, grid.resolution);
    free_or_hole(grid)
        .iter()
        .zip(&clearance)
        .map(|(&f, &c)| if f { c as f64 } else { 0.0 })
        .collect()
}

/// Driving distances (metres) over `drivable` cells from `start`, 8-connected (Dijkstra).
pub fn driving_distances(grid: &OccupancyGrid, drivable: &[bool], start: usize) -> Vec<f64> {
    let (w, h) = (grid.width as usize, grid.height as usize);
    let mut dist = vec![f64::INFINITY; drivable.len()];
    if !drivable[start] {
        return dist;
    }
    dist[start] = 0.0;
    let mut heap = BinaryHeap::new();
    heap.push(Reverse((0u64, start)));
    let scale = 1e6; // integer keys: millimetre-ish precision keeps the heap ordered
    while let Some(Reverse((key, i))) = heap.pop() {
        let d = key as f64 / scale;
        if d > dist[i] + 1e-9 {
            continue;
        }
        for j in neighbours8(w, h, i) {
            if !drivable[j] {
                continue;
            }
            let diagonal = (j % w != i % w) && (j / w != i / w);
            let step = if diagonal { std::f64::consts::SQRT_2 } else { 1.0 } * grid.resolution;
            if d + step < dist[j] - 1e-9 {
                dist[j] = d + step;
                heap.push(Reverse(((dist[j] * scale) as u64, j)));
            }
        }
    }
    dist
}

/// The reachable frontier clusters, nearest first; `robot` in metres (map frame). A robot
/// standing on a cell it could not drive to (too close to a wall) starts from the nearest
/// drivable cell within `approach`. A goal is never within `radius` of a place in
/// `looked_from` (metres, map frame): what could be seen from there has been.
pub fn frontiers(
    grid: &OccupancyGrid,
    robot: (f64, f64),
    reach: &Reach,
    looked_from: &[(f64, f64)],
    radius: f64,
) -> Vec<Frontier> {
    let (w, h) = (grid.width as usize, grid.height as usize);
    let clearance = free_clearance(grid);
    let drivable: Vec<bool> = clearance.iter().map(|&c| c > reach.radius).collect();
    let goal_clearance = reach.goal_clearance.max(reach.radius);
    let Some(start) = grid.nearest_cell(&drivable, robot, reach.approach) else {
        return vec![];
    };
    let dist = driving_distances(grid, &drivable, start);
    let is_frontier = frontier_cells(grid);
    let mut seen = vec![false; is_frontier.len()];
    let r = (reach.approach / grid.resolution).ceil() as i64;
    let mut out = vec![];
    for s in 0..is_frontier.len() {
        if !is_frontier[s] || seen[s] {
            continue;
        }
        // the cluster by flood fill
        let mut cluster = vec![];
        let mut queue = VecDeque::from([s]);
        seen[s] = true;
        while let Some(i) = queue.pop_front() {
            cluster.push(i);
            for j in neighbours8(w, h, i) {
                if is_frontier[j] && !seen[j] {
                    seen[j] = true;
                    queue.push_back(j);
                }
            }
        }
        if cluster.len() < reach.min_size {
            continue;
        }
        // the nearest reached cell with the goal clearance within the approach distance of
        // any cluster cell, all of them and those not near a place looked from
        let mut nearest: Option<(f64, usize)> = None;
        let mut best: Option<(f64, usize)> = None;
        for &c in &cluster {
            let (cx, cy) = ((c % w) as i64, (c / w) as i64);
            for dy in -r..=r {
                for dx in -r..=r {
                    if dx * dx + dy * dy > r * r {
                        continue;
                    }
                    let (x, y) = (cx + dx, cy + dy);
                    if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                        continue;
                    }
                    let j = y as usize * w + x as usize;
                    // `nearest` is never farther than `best` (it has more cells to choose
                    // from), so a cell that improves neither is one that does not beat `best`
                    let candidate = dist[j].is_finite()
                        && clearance[j] > goal_clearance
                        && best.is_none_or(|(d, _)| dist[j] < d)
                        && clear_line(grid, (x, y), (cx, cy));
                    if !candidate {
                        continue;
                    }
                    if nearest.is_none_or(|(d, _)| dist[j] < d) {
                        nearest = Some((dist[j], j));
                    }
                    let at = grid.cell_to_world(x as u32, y as u32);
                    let looked =
                        looked_from.iter().any(|p| (p.0 - at.0).hypot(p.1 - at.1) <= radius);
                    if !looked && best.is_none_or(|(d, _)| dist[j] < d) {
                        best = Some((dist[j], j));
                    }
                }
            }
        }
        let (Some((distance, g)), Some((_, first))) = (best, nearest) else { continue };
        let n = cluster.len() as f64;
        let (sx, sy) = cluster.iter().fold((0.0, 0.0), |(sx, sy), &c| {
            let (x, y) = grid.cell_to_world((c % w) as u32, (c / w) as u32);
            (sx + x, sy + y)
        });
        let cells =
            cluster.iter().map(|&c| grid.cell_to_world((c % w) as u32, (c / w) as u32)).collect();
        out.push(Frontier {
            size: cluster.len(),
            centroid: (sx / n, sy / n),
            goal: grid.cell_to_world((g % w) as u32, (g / w) as u32),
            nearest: grid.cell_to_world((first % w) as u32, (first / w) as u32),
            distance,
            cells,
        });
    }
    out.sort_by(|a, b| a.distance.total_cmp(&b.distance));
    out
}

/// No occupied cell on the straight line between two cells (a frontier behind a wall cannot
/// be looked at from the other side).
fn clear_line(grid: &OccupancyGrid, a: (i64, i64), b: (i64, i64)) -> bool {
    let n = (b.0 - a.0).abs().max((b.1 - a.1).abs());
    (0..=n).all(|k| {
        let t = if n == 0 { 0.0 } else { k as f64 / n as f64 };
        let x = (a.0 as f64 + t * (b.0 - a.0) as f64).round() as i64;
        let y = (a.1 as f64 + t * (b.1 - a.1) as f64).round() as i64;
        grid.get(x, y).is_none_or(|v| v <= 0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reach() -> Reach {
        Reach { radius: 0.3, approach: 0.5, goal_clearance: 0.3, min_size: 5 }
    }

    /// a 6 m x 3 m grid at 0.1 m: known free on the left, unknown on the right, walls around
    fn half_known() -> OccupancyGrid {
        let mut g = OccupancyGrid::new(60, 30, 0.1, [0.0; 3], -1);
        for y in 0..30 {
            for x in 0..30 {
                let wall = x == 0 || y == 0 || y == 29;
                g.data[y * 60 + x] = if wall { 100 } else { 0 };
            }
        }
        g
    }

    #[test]
    fn the_edge_of_the_known_is_one_frontier_reached_from_inside() {
        let g = half_known();
        let f = frontiers(&g, (1.0, 1.5), &reach(), &[], 0.3);
        assert_eq!(f.len(), 1, "{f:?}");
        let f = &f[0];
        assert!((f.centroid.0 - 2.95).abs() < 0.01, "{f:?}");
        // looked at from at most 0.5 m before it, reached along the free space
        assert!(f.goal.0 >= 2.95 - 0.5 - 1e-9 && f.goal.0 <= 2.95, "{f:?}");
        assert!((f.distance - (f.goal.0 - 1.05)).abs() < 0.2, "{f:?}");
    }

    #[test]
    fn a_frontier_looked_at_from_its_nearest_place_is_looked_at_next_from_elsewhere() {
        let g = half_known();
        let first = frontiers(&g, (1.0, 1.5), &reach(), &[], 0.3);
        let looked = frontiers(&g, (1.0, 1.5), &reach(), &[first[0].goal], 0.3);
        assert_eq!(looked.len(), 1, "{looked:?}");
        let (a, b) = (first[0].goal, looked[0].goal);
        assert_eq!(looked[0].nearest, a);
        assert!((a.0 - b.0).hypot(a.1 - b.1) > 0.3, "{a:?} then {b:?}");
        assert!(looked[0].distance > first[0].distance);
    }

    #[test]
    fn small_gaps_and_unreachable_frontiers_are_not_frontiers() {
        let mut g = half_known();
        // a wall closes the known part: nothing left to explore
        for y in 0..30 {
            g.data[y * 60 + 29] = 100;
        }
        // one-cell holes of unknown inside the room (between laser beams): no frontier
        g.data[15 * 60 + 10] = -1;
        g.data[20 * 60 + 20] = -1;
        g.data[20 * 60 + 21] = -1;
        assert!(frontiers(&g, (1.0, 1.5), &reach(), &[], 0.3).is_empty());
        // a pocket of unknown behind a wall the robot cannot pass
        let mut g = half_known();
        for y in 0..30 {
            g.data[y * 60 + 20] = 100;
        }
        assert!(frontiers(&g, (1.0, 1.5), &reach(), &[], 0.3).is_empty());
        // unknown right behind a thin wall, within the approach distance of the free side
        let mut g = half_known();
        for y in 0..30 {
            g.data[y * 60 + 29] = 100;
            g.data[y * 60 + 30] = 0;
        }
        let f = frontiers(&g, (1.0, 1.5), &Reach { approach: 1.0, ..reach() }, &[], 0.3);
        assert!(f.is_empty(), "{f:?}");
    }

    #[test]
    fn goals_are_not_put_in_a_gap_that_only_just_fits() {
        // a passage 0.7 m wide (clearance 0.4 m at its middle) from x = 1.5 m to the
        // frontier at its end (x = 2.95 m)
        let mut g = half_known();
        for x in 15..30 {
            for y in 1..29 {
                if !(12..=18).contains(&y) {
                    g.data[y * 60 + x] = 100;
                }
            }
        }
        let look = |goal_clearance| {
            let r = Reach { approach: 1.0, goal_clearance, ..reach() };
            frontiers(&g, (1.0, 1.5), &r, &[], 0.3)
        };
        let f = look(0.3);
        assert!(f.len() == 1 && f[0].goal.0 > 1.5, "inside the passage, it fits: {f:?}");
        // a goal needs more room than passing: none in the passage, none farther than the
        // approach distance from its end
        assert_eq!(look(0.45), vec![]);
    }

    #[test]
    fn nearest_first() {
        let mut g = half_known();
        // an opening to unknown in the bottom wall near the robot
        for x in 3..9 {
            g.data[x] = -1;
        }
        let f = frontiers(&g, (0.6, 0.6), &reach(), &[], 0.3);
        assert_eq!(f.len(), 2, "{f:?}");
        assert!(f[0].centroid.1 < 0.5 && f[1].centroid.0 > 2.5, "{f:?}");
        assert!(f[0].distance <= f[1].distance);
    }
}
