//! The likelihood-field laser model's map: for every cell, how far it is from the nearest
//! obstacle (capped at laser_likelihood_max_dist), and the list of free cells for uniform
//! sampling. A beam endpoint d metres from an obstacle has likelihood
//! `z_hit * exp(-d² / (2 sigma_hit²)) + z_rand / range_max`; an endpoint off the map has
//! only the z_rand part.
use crate::distance::distance_field;
use considerate_map::OccupancyGrid;

#[derive(Debug, Clone)]
pub struct LikelihoodField {
    pub width: usize,
    pub height: usize,
    pub resolution: f64,
    pub origin: (f64, f64),
    /// metres to the nearest non-free cell, capped at `max_dist`
    pub dist: Vec<f32>,
    pub max_dist: f64,
    /// indices of the free cells (value 0)
    pub free_cells: Vec<u32>,
}

impl LikelihoodField {
    /// Obstacles are the cells that are not known free: occupied and unknown alike, so the
    /// household's closed door (drawn unknown) reflects the laser as it does in the
    /// simulator.
    pub fn new(grid: &OccupancyGrid, max_dist: f64) -> Self {
        let (width, height) = (grid.width as usize, grid.height as usize);
        let obstacle: Vec<bool> = grid.data.iter().map(|&v| v != 0).collect();
        let dist = distance_field(&obstacle, width, height, grid.resolution)
            .into_iter()
            .map(|d| d.min(max_dist as f32))
            .collect();
        let free_cells =
            grid.data.iter().enumerate().filter(|(_, &v)| v == 0).map(|(i, _)| i as u32).collect();
        LikelihoodField {
            width,
            height,
            resolution: grid.resolution,
            origin: (grid.origin[0], grid.origin[1]),
            dist,
            max_dist,
            free_cells,
        }
    }

    /// Distance to the nearest obstacle from the point, or None off the map.
    pub fn distance(&self, x: f64, y: f64) -> Option<f64> {
        let cx = ((x - self.origin.0) / self.resolution).floor();
        let cy = ((y - self.origin.1) / self.resolution).floor();
        if cx < 0.0 || cy < 0.0 || cx >= self.width as f64 || cy >= self.height as f64 {
            return None;
        }
        Some(self.dist[cy as usize * self.width + cx as usize] as f64)
    }

    /// Is the point on a free cell?
    pub fn is_free(&self, x: f64, y: f64) -> bool {
        // a free cell is at least one cell from any obstacle
        matches!(self.distance(x, y), Some(d) if d > 0.0)
    }

    /// Centre of free cell number `k` of `free_cells`.
    pub fn free_cell_centre(&self, k: usize) -> (f64, f64) {
        let i = self.free_cells[k] as usize;
        (
            self.origin.0 + ((i % self.width) as f64 + 0.5) * self.resolution,
            self.origin.1 + ((i / self.width) as f64 + 0.5) * self.resolution,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_and_free_cells() {
        let mut g = OccupancyGrid::new(10, 10, 0.1, [0.0, 0.0, 0.0], 0);
        let i = g.index(0, 0);
        g.data[i] = 100;
        let j = g.index(9, 9);
        g.data[j] = -1;
        let f = LikelihoodField::new(&g, 0.5);
        assert_eq!(f.free_cells.len(), 98);
        assert_eq!(f.distance(0.05, 0.05), Some(0.0));
        assert!((f.distance(0.35, 0.05).unwrap() - 0.3).abs() < 1e-6);
        assert_eq!(f.distance(0.55, 0.55), Some(0.5)); // capped
        assert_eq!(f.distance(0.95, 0.95), Some(0.0)); // unknown counts as obstacle
        assert_eq!(f.distance(-0.1, 0.5), None);
        assert!(f.is_free(0.5, 0.5) && !f.is_free(0.05, 0.05));
        let (x, y) = f.free_cell_centre(0);
        assert!((x - 0.15).abs() < 1e-12 && (y - 0.05).abs() < 1e-12);
    }
}
