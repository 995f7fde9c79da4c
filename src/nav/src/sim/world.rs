//! The static part of the simulated world: which cells of the map are solid, and how far
//! every cell is from the nearest solid one. Built once, shared between runs.
use crate::distance::distance_field;
use considerate_map::raycast::GridRay;
use considerate_map::OccupancyGrid;

#[derive(Debug, Clone)]
pub struct StaticWorld {
    pub width: usize,
    pub height: usize,
    pub resolution: f64,
    /// x, y of the lower-left corner of cell (0, 0)
    pub origin: (f64, f64),
    /// every cell that is not known free (occupied, unknown, in-between) is solid: the
    /// household draws its closed front door as unknown, and a real robot cannot drive
    /// into the unknown either
    pub solid: Vec<bool>,
    /// metres from the cell centre to the nearest solid cell centre
    pub clearance: Vec<f32>,
}

impl StaticWorld {
    pub fn from_grid(grid: &OccupancyGrid) -> Self {
        let (width, height) = (grid.width as usize, grid.height as usize);
        let solid: Vec<bool> = grid.data.iter().map(|&v| v != 0).collect();
        let clearance = distance_field(&solid, width, height, grid.resolution);
        StaticWorld {
            width,
            height,
            resolution: grid.resolution,
            origin: (grid.origin[0], grid.origin[1]),
            solid,
            clearance,
        }
    }

    /// Cell containing (x, y), if inside the grid.
    pub fn cell(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let cx = ((x - self.origin.0) / self.resolution).floor();
        let cy = ((y - self.origin.1) / self.resolution).floor();
        if cx < 0.0 || cy < 0.0 || cx >= self.width as f64 || cy >= self.height as f64 {
            return None;
        }
        Some((cx as usize, cy as usize))
    }

    /// Distance from the point to the nearest solid cell's square, exact within
    /// `exact_within` metres and a lower bound beyond (0 outside the grid, which counts as
    /// solid).
    pub fn clearance_at(&self, x: f64, y: f64, exact_within: f64) -> f64 {
        let Some((cx, cy)) = self.cell(x, y) else { return 0.0 };
        let centre = self.clearance[cy * self.width + cx] as f64;
        // the point is within half a diagonal of its cell centre, and so is every square
        // from its own centre
        let lower = (centre - std::f64::consts::SQRT_2 * self.resolution).max(0.0);
        if lower > exact_within || !centre.is_finite() {
            return lower.min(centre);
        }
        let k = (centre / self.resolution).ceil() as i64 + 2;
        let mut best = f64::INFINITY;
        for sy in (cy as i64 - k).max(0)..=(cy as i64 + k).min(self.height as i64 - 1) {
            for sx in (cx as i64 - k).max(0)..=(cx as i64 + k).min(self.width as i64 - 1) {
                if self.solid[sy as usize * self.width + sx as usize] {
                    let x0 = self.origin.0 + sx as f64 * self.resolution;
                    let y0 = self.origin.1 + sy as f64 * self.resolution;
                    let dx = (x0 - x).max(0.0).max(x - (x0 + self.resolution));
                    let dy = (y0 - y).max(0.0).max(y - (y0 + self.resolution));
                    best = best.min(dx.hypot(dy));
                }
            }
        }
        best
    }

    /// Distance along the ray from (x, y) in direction `angle` to the first solid cell,
    /// or None within `max_range` (cells are walked exactly, Amanatides & Woo).
    pub fn raycast(&self, x: f64, y: f64, angle: f64, max_range: f64) -> Option<f64> {
        // grid units: t counts cells along the ray
        let gx = (x - self.origin.0) / self.resolution;
        let gy = (y - self.origin.1) / self.resolution;
        let max_t = max_range / self.resolution;
        let mut ray = GridRay::new(gx, gy, angle.cos(), angle.sin());
        let (mut cell, mut t) = (ray.cell(), 0.0);
        loop {
            let (cx, cy) = cell;
            if cx < 0 || cy < 0 || cx >= self.width as i64 || cy >= self.height as i64 {
                return None; // left the map: nothing more to hit
            }
            if self.solid[cy as usize * self.width + cx as usize] {
                return Some(t * self.resolution);
            }
            let next = ray.advance();
            (cell, t) = (next.cell, next.t);
            if t > max_t {
                return None;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn room() -> StaticWorld {
        // 4 m x 3 m at 0.1 m with a one-cell wall around, origin (-1, -1)
        let g = OccupancyGrid::walled(40, 30, 0.1, [-1.0, -1.0, 0.0], |_, _| false);
        StaticWorld::from_grid(&g)
    }

    #[test]
    fn rays_stop_at_walls() {
        let w = room();
        // from (0, 0) the right wall (cell 39) starts at x = 2.9
        let r = w.raycast(0.0, 0.0, 0.0, 10.0).unwrap();
        assert!((r - 2.9).abs() < 1e-9, "{r}");
        let r = w.raycast(0.0, 0.0, std::f64::consts::PI, 10.0).unwrap();
        assert!((r - 0.9).abs() < 1e-9, "{r}");
        let r = w.raycast(0.0, 0.0, std::f64::consts::FRAC_PI_2, 10.0).unwrap();
        assert!((r - 1.9).abs() < 1e-9, "{r}");
        assert!(w.raycast(0.0, 0.0, 0.0, 2.5).is_none());
        // diagonal: hits the bottom wall face y = -0.9 at 45 deg below x
        let r = w.raycast(0.0, 0.0, -std::f64::consts::FRAC_PI_4, 10.0).unwrap();
        assert!((r - 0.9 * 2f64.sqrt()).abs() < 1e-9, "{r}");
    }

    #[test]
    fn clearance_is_distance_to_wall_surface() {
        let w = room();
        // the left wall's face is x = -0.9, the bottom wall's y = -0.9
        let c = w.clearance_at(-0.7, 0.05, 1.0);
        assert!((c - 0.2).abs() < 1e-9, "{c}");
        let c = w.clearance_at(-0.77, -0.8, 1.0);
        assert!((c - 0.1).abs() < 1e-9, "{c}");
        // far from walls: a lower bound
        let c = w.clearance_at(0.05, 0.05, 0.3);
        assert!(c > 0.3 && c <= 0.95, "{c}");
        assert_eq!(w.clearance_at(-5.0, 0.0, 1.0), 0.0);
    }
}
