//! Shortest free-space paths on a grid: 8-connected A* with the octile heuristic, then
//! line-of-sight shortcutting ("string pulling") so the length approximates the true
//! Euclidean shortest path instead of the 8-direction staircase.
use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::grid::OccupancyGrid;

pub type Cell = (u32, u32);

#[derive(Copy, Clone, PartialEq)]
struct Open {
    f: f64,
    g: f64,
    idx: usize,
}
impl Eq for Open {}
impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        // min-heap on f, ties broken towards larger g (deeper nodes)
        o.f.partial_cmp(&self.f)
            .unwrap_or(Ordering::Equal)
            .then(self.g.partial_cmp(&o.g).unwrap_or(Ordering::Equal))
    }
}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

fn octile(a: Cell, b: Cell) -> f64 {
    let dx = (a.0 as f64 - b.0 as f64).abs();
    let dy = (a.1 as f64 - b.1 as f64).abs();
    dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
}

/// 8-connected A* over `free` (row-major, `width` x `height`). Diagonal moves may not cut
/// an obstacle corner. Returns the cells from `start` to `goal`, or None.
pub fn astar(free: &[bool], width: u32, height: u32, start: Cell, goal: Cell) -> Option<Vec<Cell>> {
    let (w, h) = (width as i64, height as i64);
    let at = |x: i64, y: i64| -> bool {
        x >= 0 && y >= 0 && x < w && y < h && free[(y * w + x) as usize]
    };
    if !at(start.0 as i64, start.1 as i64) || !at(goal.0 as i64, goal.1 as i64) {
        return None;
    }
    let n = free.len();
    let mut g = vec![f64::INFINITY; n];
    let mut parent = vec![usize::MAX; n];
    let mut closed = vec![false; n];
    let idx = |c: Cell| c.1 as usize * width as usize + c.0 as usize;
    let s = idx(start);
    g[s] = 0.0;
    let mut open = BinaryHeap::new();
    open.push(Open { f: octile(start, goal), g: 0.0, idx: s });
    let goal_idx = idx(goal);
    while let Some(Open { idx: i, .. }) = open.pop() {
        if closed[i] {
            continue;
        }
        if i == goal_idx {
            let mut path = vec![];
            let mut k = i;
            while k != usize::MAX {
                path.push(((k % width as usize) as u32, (k / width as usize) as u32));
                k = parent[k];
            }
            path.reverse();
            return Some(path);
        }
        closed[i] = true;
        let (x, y) = ((i % width as usize) as i64, (i / width as usize) as i64);
        for dy in -1..=1i64 {
            for dx in -1..=1i64 {
                if (dx, dy) == (0, 0) || !at(x + dx, y + dy) {
                    continue;
                }
                if dx != 0 && dy != 0 && (!at(x + dx, y) || !at(x, y + dy)) {
                    continue;
                }
                let j = ((y + dy) * w + x + dx) as usize;
                if closed[j] {
                    continue;
                }
                let step = if dx != 0 && dy != 0 { std::f64::consts::SQRT_2 } else { 1.0 };
                let ng = g[i] + step;
                if ng < g[j] {
                    g[j] = ng;
                    parent[j] = i;
                    let c = ((x + dx) as u32, (y + dy) as u32);
                    open.push(Open { f: ng + octile(c, goal), g: ng, idx: j });
                }
            }
        }
    }
    None
}

/// Is the straight segment between two cell centres inside `free`? Samples every quarter
/// cell, and both neighbours when passing exactly through a corner.
pub fn line_of_sight(free: &[bool], width: u32, height: u32, a: Cell, b: Cell) -> bool {
    let (ax, ay) = (a.0 as f64 + 0.5, a.1 as f64 + 0.5);
    let (bx, by) = (b.0 as f64 + 0.5, b.1 as f64 + 0.5);
    let len = ((bx - ax).powi(2) + (by - ay).powi(2)).sqrt();
    let steps = (len * 4.0).ceil().max(1.0) as usize;
    for k in 0..=steps {
        let t = k as f64 / steps as f64;
        let (x, y) = (ax + (bx - ax) * t, ay + (by - ay) * t);
        for (ox, oy) in [(0.0, 0.0), (1e-6, 1e-6), (-1e-6, -1e-6), (1e-6, -1e-6), (-1e-6, 1e-6)] {
            let (cx, cy) = ((x + ox).floor(), (y + oy).floor());
            if cx < 0.0 || cy < 0.0 || cx >= width as f64 || cy >= height as f64 {
                return false;
            }
            if !free[cy as usize * width as usize + cx as usize] {
                return false;
            }
        }
    }
    true
}

/// Shortcut a grid path: keep only the cells where the straight line of sight breaks.
pub fn shortcut(free: &[bool], width: u32, height: u32, path: &[Cell]) -> Vec<Cell> {
    if path.len() < 3 {
        return path.to_vec();
    }
    let mut out = vec![path[0]];
    let mut i = 0;
    while i < path.len() - 1 {
        let mut j = path.len() - 1;
        while j > i + 1 && !line_of_sight(free, width, height, path[i], path[j]) {
            j -= 1;
        }
        out.push(path[j]);
        i = j;
    }
    out
}

/// Length of a polyline of cell centres, in cells.
pub fn length_cells(path: &[Cell]) -> f64 {
    path.windows(2)
        .map(|p| {
            ((p[1].0 as f64 - p[0].0 as f64).powi(2) + (p[1].1 as f64 - p[0].1 as f64).powi(2))
                .sqrt()
        })
        .sum()
}

/// Shortest drivable path length between two map points, in metres.
pub fn path_length(
    grid: &OccupancyGrid,
    free: &[bool],
    a: (f64, f64),
    b: (f64, f64),
) -> Option<f64> {
    let ca = grid.world_to_cell(a.0, a.1)?;
    let cb = grid.world_to_cell(b.0, b.1)?;
    let path = astar(free, grid.width, grid.height, ca, cb)?;
    let short = shortcut(free, grid.width, grid.height, &path);
    // cell centres in metres, with the exact end points instead of their cells' centres
    let mut pts: Vec<(f64, f64)> = short.iter().map(|&(x, y)| grid.cell_to_world(x, y)).collect();
    let last = pts.len() - 1;
    pts[0] = a;
    pts[last] = b;
    Some(
        pts.windows(2)
            .map(|p| ((p[1].0 - p[0].0).powi(2) + (p[1].1 - p[0].1).powi(2)).sqrt())
            .sum(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_and_around_a_wall() {
        let (w, h) = (20u32, 10u32);
        let mut free = vec![true; (w * h) as usize];
        let p = astar(&free, w, h, (0, 0), (19, 0)).unwrap();
        assert_eq!(length_cells(&shortcut(&free, w, h, &p)), 19.0);
        // wall at x = 10 for y in 0..8: must go around the top
        for y in 0..8 {
            free[(y * w + 10) as usize] = false;
        }
        let p = astar(&free, w, h, (0, 0), (19, 0)).unwrap();
        assert!(p.iter().all(|&(x, y)| free[(y * w + x) as usize]));
        let l = length_cells(&shortcut(&free, w, h, &p));
        let ideal = 2.0 * (10.0f64.powi(2) + 8.0f64.powi(2)).sqrt();
        assert!(l >= ideal - 1.0 && l <= ideal + 1.5, "{l} vs {ideal}");
        assert!(l < length_cells(&p));
    }

    #[test]
    fn no_path_when_blocked() {
        let (w, h) = (5u32, 5u32);
        let mut free = vec![true; 25];
        for y in 0..5 {
            free[y * 5 + 2] = false;
        }
        assert!(astar(&free, w, h, (0, 0), (4, 4)).is_none());
    }
}
