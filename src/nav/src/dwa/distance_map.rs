//! Distances through free space inside the local window, from a set of seed cells
//! (Dijkstra, 8-connected, lethal, inscribed and unknown cells blocked, so the distances
//! are those the robot's centre can actually travel): dwa's path and goal maps.
use crate::costmap::{Costmap, INSCRIBED_INFLATED_OBSTACLE};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

pub struct DistanceMap {
    x0: usize,
    y0: usize,
    w: usize,
    h: usize,
    resolution: f64,
    origin: (f64, f64),
    dist: Vec<f32>,
}

#[derive(PartialEq)]
struct Item(f32, usize);
impl Eq for Item {}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.partial_cmp(&self.0).unwrap_or(Ordering::Equal)
    }
}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl DistanceMap {
    /// Window of side `size` m centred on (cx, cy); `seeds` are map-frame points.
    pub fn new(costmap: &Costmap, cx: f64, cy: f64, size: f64, seeds: &[(f64, f64)]) -> Self {
        let half = (0.5 * size / costmap.resolution).ceil() as i64;
        let c = ((cx - costmap.origin.0) / costmap.resolution).floor() as i64;
        let r = ((cy - costmap.origin.1) / costmap.resolution).floor() as i64;
        let x0 = (c - half).clamp(0, costmap.width as i64) as usize;
        let y0 = (r - half).clamp(0, costmap.height as i64) as usize;
        let x1 = (c + half + 1).clamp(0, costmap.width as i64) as usize;
        let y1 = (r + half + 1).clamp(0, costmap.height as i64) as usize;
        let (w, h) = (x1 - x0, y1 - y0);
        let mut m = DistanceMap {
            x0,
            y0,
            w,
            h,
            resolution: costmap.resolution,
            origin: costmap.origin,
            dist: vec![f32::INFINITY; w * h],
        };
        let open_cell =
            |i: usize| costmap.cost(x0 + i % w, y0 + i / w) < INSCRIBED_INFLATED_OBSTACLE;
        let mut heap = BinaryHeap::new();
        for &(sx, sy) in seeds {
            if let Some(i) = m.local_index(sx, sy) {
                if open_cell(i) && m.dist[i] > 0.0 {
                    m.dist[i] = 0.0;
                    heap.push(Item(0.0, i));
                }
            }
        }
        let diag = std::f32::consts::SQRT_2;
        while let Some(Item(d, i)) = heap.pop() {
            if d > m.dist[i] {
                continue;
            }
            for (j, diagonal) in crate::geometry::neighbours8(i, w, h) {
                let nd = d + if diagonal { diag } else { 1.0 };
                if nd < m.dist[j] && open_cell(j) {
                    m.dist[j] = nd;
                    heap.push(Item(nd, j));
                }
            }
        }
        m
    }

    fn local_index(&self, x: f64, y: f64) -> Option<usize> {
        let cx = ((x - self.origin.0) / self.resolution).floor() as i64 - self.x0 as i64;
        let cy = ((y - self.origin.1) / self.resolution).floor() as i64 - self.y0 as i64;
        (cx >= 0 && cy >= 0 && cx < self.w as i64 && cy < self.h as i64)
            .then(|| cy as usize * self.w + cx as usize)
    }

    /// Every cell of the window: its centre and its distance as [`Self::at`] gives it.
    pub fn cells(&self) -> impl Iterator<Item = (f64, f64, Option<f64>)> + '_ {
        self.dist.iter().enumerate().map(|(i, d)| {
            let x = self.origin.0 + ((self.x0 + i % self.w) as f64 + 0.5) * self.resolution;
            let y = self.origin.1 + ((self.y0 + i / self.w) as f64 + 0.5) * self.resolution;
            (x, y, d.is_finite().then_some(*d as f64 * self.resolution))
        })
    }

    /// Distance in metres from the point's cell to the nearest seed; None outside the
    /// window or when unreachable.
    pub fn at(&self, x: f64, y: f64) -> Option<f64> {
        let i = self.local_index(x, y)?;
        let d = self.dist[i];
        d.is_finite().then_some(d as f64 * self.resolution)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::costmap::CostmapParams;
    use considerate_map::OccupancyGrid;

    #[test]
    fn distances_go_round_obstacles() {
        // 4 m x 4 m, a wall at x = 2 from y = 0 to 3
        let mut g = OccupancyGrid::new(80, 80, 0.05, [0.0, 0.0, 0.0], 0);
        for y in 0..60 {
            let i = g.index(40, y);
            g.data[i] = 100;
        }
        let c = Costmap::new(&g, CostmapParams::default());
        let m = DistanceMap::new(&c, 2.0, 2.0, 4.0, &[(1.0, 1.0)]);
        assert_eq!(m.at(1.0, 1.0), Some(0.0));
        let straight = m.at(1.0, 2.0).unwrap();
        assert!((straight - 1.0).abs() < 0.01, "{straight}");
        // across the wall: round its end at y = 3
        let round = m.at(3.0, 1.0).unwrap();
        assert!(round > 4.0, "{round}");
        assert_eq!(m.at(2.02, 1.0), None, "inside the wall");
        assert_eq!(m.at(1.8, 1.0), None, "inside the inscribed zone");
        assert_eq!(m.at(9.0, 1.0), None, "outside the window");
    }
}
