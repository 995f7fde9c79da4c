//! The map being built: per cell the log-odds of being occupied, on a grid that grows as scans
//! reach past its edge. A beam lowers the odds of every cell it crosses and raises the one it
//! ends in; a beam with no return clears up to the usable range.

use considerate_map::raycast::GridRay;
use considerate_map::OccupancyGrid;

use crate::geometry::Pose2D;
use crate::scan::{Beam, LaserScan};

/// log-odds added where a beam ends (p = 0.7) and where it passes (p = 0.4)
const HIT: f32 = 0.85;
const MISS: f32 = -0.4;
/// clamped so a cell can change its mind after a few scans (p 0.12 .. 0.97)
const MIN: f32 = -2.0;
const MAX: f32 = 3.5;
/// p > 0.65 occupied (map_server's threshold), p < 0.35 free: two beams through a cell make
/// it free, one ending in it occupied; in between it is unknown
const OCCUPIED: f32 = 0.619;
const FREE: f32 = -0.619;

#[derive(Debug, Clone)]
pub struct LogOddsGrid {
    resolution: f64,
    /// world position of cell (0, 0)'s lower-left corner
    origin: (f64, f64),
    width: usize,
    height: usize,
    odds: Vec<f32>,
    /// cells some beam touched (unknown otherwise)
    seen: Vec<bool>,
    /// per cell, the sum of the endpoints that fell in it (x, y, world) and their count: the
    /// mean puts the surface within the cell, finer than the cell (for the matcher)
    hits: Vec<(f64, f64, u32)>,
}

impl LogOddsGrid {
    /// An empty grid covering [xmin, xmax] x [ymin, ymax] (metres) at `resolution`.
    pub fn new(resolution: f64, xmin: f64, ymin: f64, xmax: f64, ymax: f64) -> Self {
        let width = (((xmax - xmin) / resolution).ceil() as usize).max(1);
        let height = (((ymax - ymin) / resolution).ceil() as usize).max(1);
        LogOddsGrid {
            resolution,
            origin: (xmin, ymin),
            width,
            height,
            odds: vec![0.0; width * height],
            seen: vec![false; width * height],
            hits: vec![(0.0, 0.0, 0); width * height],
        }
    }

    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    pub fn origin(&self) -> (f64, f64) {
        self.origin
    }

    /// The cell holding world point (x, y), if inside.
    pub fn cell(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let cx = ((x - self.origin.0) / self.resolution).floor();
        let cy = ((y - self.origin.1) / self.resolution).floor();
        (cx >= 0.0 && cy >= 0.0 && (cx as usize) < self.width && (cy as usize) < self.height)
            .then_some((cx as usize, cy as usize))
    }

    /// Occupied by the odds (map_server's threshold).
    pub fn is_occupied(&self, x: usize, y: usize) -> bool {
        let i = y * self.width + x;
        self.seen[i] && self.odds[i] > OCCUPIED
    }

    /// Has some beam touched the cell holding world point (x, y)? (False outside the grid.)
    pub fn is_seen_at(&self, x: f64, y: f64) -> bool {
        self.cell(x, y).is_some_and(|(cx, cy)| self.seen[cy * self.width + cx])
    }

    /// Grow (in whole blocks of 2 m, so growth is rare) until it holds [x0, x1] x [y0, y1].
    /// Forget every scan, keeping the extent (the map is then rebuilt from moved scans,
    /// without allocating a second grid).
    pub fn clear(&mut self) {
        self.odds.fill(0.0);
        self.seen.fill(false);
        self.hits.fill((0.0, 0.0, 0));
    }

    fn grow_to(&mut self, x0: f64, y0: f64, x1: f64, y1: f64) {
        let block = (2.0 / self.resolution).ceil() as usize;
        let r = self.resolution;
        let cells = |d: f64| ((d / r).ceil().max(0.0) as usize).div_ceil(block) * block;
        let left = cells(self.origin.0 - x0);
        let bottom = cells(self.origin.1 - y0);
        let right = cells(x1 - (self.origin.0 + self.width as f64 * r));
        let top = cells(y1 - (self.origin.1 + self.height as f64 * r));
        if left + bottom + right + top == 0 {
            return;
        }
        let (w, h) = (self.width + left + right, self.height + bottom + top);
        let mut odds = vec![0.0; w * h];
        let mut seen = vec![false; w * h];
        let mut hits = vec![(0.0, 0.0, 0); w * h];
        for y in 0..self.height {
            let (src, dst) = (y * self.width, (y + bottom) * w + left);
            let n = self.width;
            odds[dst..dst + n].copy_from_slice(&self.odds[src..src + n]);
            seen[dst..dst + n].copy_from_slice(&self.seen[src..src + n]);
            hits[dst..dst + n].copy_from_slice(&self.hits[src..src + n]);
        }
        self.origin = (self.origin.0 - left as f64 * r, self.origin.1 - bottom as f64 * r);
        (self.width, self.height, self.odds, self.seen, self.hits) = (w, h, odds, seen, hits);
    }

    fn add(&mut self, x: i64, y: i64, delta: f32) {
        if x < 0 || y < 0 || x as usize >= self.width || y as usize >= self.height {
            return;
        }
        let i = y as usize * self.width + x as usize;
        self.odds[i] = (self.odds[i] + delta).clamp(MIN, MAX);
        self.seen[i] = true;
    }

    fn add_hit(&mut self, cell: (i64, i64), x: f64, y: f64) {
        if cell.0 < 0
            || cell.1 < 0
            || cell.0 as usize >= self.width
            || cell.1 as usize >= self.height
        {
            return;
        }
        let h = &mut self.hits[cell.1 as usize * self.width + cell.0 as usize];
        (h.0, h.1, h.2) = (h.0 + x, h.1 + y, h.2 + 1);
    }

    /// The mean of the endpoints in an occupied cell (its centre if none were recorded).
    pub fn surface(&self, x: usize, y: usize) -> (f64, f64) {
        let (sx, sy, n) = self.hits[y * self.width + x];
        if n == 0 {
            let r = self.resolution;
            (self.origin.0 + (x as f64 + 0.5) * r, self.origin.1 + (y as f64 + 0.5) * r)
        } else {
            (sx / n as f64, sy / n as f64)
        }
    }

    /// Put one scan taken at `pose` (the laser at base_footprint) into the map: readings up
    /// to `max_urange` count, a hit beyond it or no return clears up to it; blanks are skipped.
    pub fn integrate(&mut self, pose: &Pose2D, scan: &LaserScan, max_urange: f64) {
        let reach = max_urange.min(scan.range_max);
        self.grow_to(pose.x - reach, pose.y - reach, pose.x + reach, pose.y + reach);
        let r = self.resolution;
        let (gx, gy) = ((pose.x - self.origin.0) / r, (pose.y - self.origin.1) / r);
        for (angle, beam) in scan.beams() {
            let (range, hit) = match beam {
                Beam::Hit(d) if d <= reach => (d, true),
                Beam::Hit(_) | Beam::NoReturn => (reach, false),
                Beam::Invalid => continue,
            };
            let a = pose.theta + angle;
            let (dx, dy) = (a.cos(), a.sin());
            let end = ((gx + dx * range / r).floor() as i64, (gy + dy * range / r).floor() as i64);
            let mut ray = GridRay::new(gx, gy, dx / r, dy / r);
            let mut cell = ray.cell();
            // every cell the beam crosses before its end is free
            while cell != end {
                self.add(cell.0, cell.1, MISS);
                let c = ray.advance();
                if c.t > range {
                    break;
                }
                cell = c.cell;
            }
            if hit {
                self.add(end.0, end.1, HIT);
                self.add_hit(end, pose.x + a.cos() * range, pose.y + a.sin() * range);
            }
        }
    }

    /// Cells -1 unknown, 0 free, 100 occupied (the thresholds above); cells seen but
    /// undecided are unknown.
    pub fn to_occupancy(&self) -> OccupancyGrid {
        let mut g = OccupancyGrid::new(
            self.width as u32,
            self.height as u32,
            self.resolution,
            [self.origin.0, self.origin.1, 0.0],
            -1,
        );
        for (i, (&o, &s)) in self.odds.iter().zip(&self.seen).enumerate() {
            if s && o > OCCUPIED {
                g.data[i] = 100;
            } else if s && o < FREE {
                g.data[i] = 0;
            }
        }
        g
    }

    /// The occupied cells (for the matcher's distance field).
    pub fn occupied_mask(&self) -> Vec<bool> {
        self.odds.iter().zip(&self.seen).map(|(&o, &s)| s && o > OCCUPIED).collect()
    }

    /// The sum over seen cells of each cell's binary entropy (bits): how much of the map is
    /// still undecided.
    pub fn entropy(&self) -> f64 {
        self.odds
            .iter()
            .zip(&self.seen)
            .filter(|(_, &s)| s)
            .map(|(&o, _)| {
                let p = 1.0 / (1.0 + (-(o as f64)).exp());
                if p <= 0.0 || p >= 1.0 {
                    0.0
                } else {
                    -(p * p.log2() + (1.0 - p) * (1.0 - p).log2())
                }
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scan(ranges: Vec<f32>, angle_min: f64, inc: f64) -> LaserScan {
        LaserScan { angle_min, angle_increment: inc, range_min: 0.1, range_max: 3.0, ranges }
    }

    #[test]
    fn a_hit_marks_its_cell_and_clears_the_way() {
        let mut g = LogOddsGrid::new(0.05, -1.0, -1.0, 1.0, 1.0);
        let pose = Pose2D::new(0.0, 0.0, 0.0);
        for _ in 0..3 {
            g.integrate(&pose, &scan(vec![2.0], 0.0, 0.1), 2.9);
        }
        let m = g.to_occupancy();
        let at = |x: f64, y: f64| {
            let (cx, cy) = g.cell(x, y).unwrap();
            m.data[cy * m.width as usize + cx]
        };
        assert_eq!(at(2.01, 0.01), 100, "the beam's end");
        assert_eq!(at(1.0, 0.01), 0, "on the way");
        assert_eq!(at(0.5, 0.5), -1, "not looked at");
        // the grid grew to hold the reach
        let (x0, y0) = g.origin();
        assert!(x0 <= -2.9 && y0 <= -2.9, "{x0} {y0}");
    }

    #[test]
    fn blanks_are_skipped_and_no_return_clears_to_the_usable_range() {
        let mut g = LogOddsGrid::new(0.05, -4.0, -4.0, 4.0, 4.0);
        let s = scan(vec![-1.0, f32::INFINITY], 0.0, std::f64::consts::FRAC_PI_2);
        for _ in 0..3 {
            g.integrate(&Pose2D::new(0.0, 0.0, 0.0), &s, 2.0);
        }
        let m = g.to_occupancy();
        let at = |x: f64, y: f64| {
            let (cx, cy) = g.cell(x, y).unwrap();
            m.data[cy * m.width as usize + cx]
        };
        assert_eq!(at(1.0, 0.01), -1, "a blank says nothing");
        assert_eq!(at(0.01, 1.9), 0, "no return: free up to maxUrange");
        assert_eq!(at(0.01, 2.2), -1, "and nothing beyond");
        assert_eq!(m.count(100), 0);
    }

    #[test]
    fn a_cell_changes_its_mind() {
        let mut g = LogOddsGrid::new(0.05, -1.0, -1.0, 3.0, 1.0);
        let p = Pose2D::new(0.0, 0.0, 0.0);
        for _ in 0..10 {
            g.integrate(&p, &scan(vec![1.0], 0.0, 0.1), 2.9);
        }
        let (cx, cy) = g.cell(1.01, 0.01).unwrap();
        assert!(g.is_occupied(cx, cy));
        // the obstacle left: beams now pass through to 2 m
        for _ in 0..10 {
            g.integrate(&p, &scan(vec![2.0], 0.0, 0.1), 2.9);
        }
        assert!(!g.is_occupied(cx, cy));
        assert!(g.entropy() > 0.0);
    }
}
