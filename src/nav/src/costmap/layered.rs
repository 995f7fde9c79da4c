//! The layered costmap itself. Inflation is kept as a distance per cell: the static
//! layer's distances are computed once (exact distance transform), the obstacle layer's
//! are stamped from its marked cells within a window around every update, and a cell's
//! cost follows from the smaller of the two. Obstacle-layer marks within two cells of a
//! wall of the static map are not inflated again: they are the mapped wall seen through
//! range noise and localization error, and would only narrow the doors. Keeping distances (not just costs) also lets
//! the local planner tell "moving out of" from "moving into" the inscribed zone.
use super::params::CostmapParams;
use super::raytrace::line;
use super::{FREE_SPACE, INSCRIBED_INFLATED_OBSTACLE, LETHAL_OBSTACLE, NO_INFORMATION};
use crate::distance::distance_field;
use crate::geometry::Pose2D;
use crate::scan::{Beam, LaserScan};
use considerate_map::OccupancyGrid;

#[derive(Debug, Clone)]
pub struct Costmap {
    pub width: usize,
    pub height: usize,
    pub resolution: f64,
    pub origin: (f64, f64),
    params: CostmapParams,
    static_layer: Vec<u8>,
    static_dist: Vec<f32>,
    obstacle_layer: Vec<bool>,
    obstacle_dist: Vec<f32>,
    master: Vec<u8>,
    /// cell offsets within the inflation radius and their distances, m
    kernel: Vec<(i32, i32, f32)>,
    reach: i64,
}

/// Cell bounds [x0, x1) x [y0, y1).
type Bounds = (i64, i64, i64, i64);

impl Costmap {
    pub fn new(grid: &OccupancyGrid, params: CostmapParams) -> Self {
        let (width, height) = (grid.width as usize, grid.height as usize);
        let static_layer: Vec<u8> = grid
            .data
            .iter()
            .map(|&v| {
                if !params.static_layer_enabled {
                    FREE_SPACE
                } else if v >= params.lethal_threshold {
                    LETHAL_OBSTACLE
                } else if v < 0 && params.track_unknown_space {
                    NO_INFORMATION
                } else {
                    FREE_SPACE
                }
            })
            .collect();
        let lethal: Vec<bool> = static_layer.iter().map(|&c| c == LETHAL_OBSTACLE).collect();
        let static_dist = distance_field(&lethal, width, height, grid.resolution);
        let reach = (params.inflation_radius / grid.resolution).ceil() as i64;
        let mut kernel = vec![];
        for dy in -reach..=reach {
            for dx in -reach..=reach {
                let d = ((dx * dx + dy * dy) as f64).sqrt() * grid.resolution;
                if d <= params.inflation_radius + 1e-9 {
                    kernel.push((dx as i32, dy as i32, d as f32));
                }
            }
        }
        let n = width * height;
        let mut c = Costmap {
            width,
            height,
            resolution: grid.resolution,
            origin: (grid.origin[0], grid.origin[1]),
            params,
            static_layer,
            static_dist,
            obstacle_layer: vec![false; n],
            obstacle_dist: vec![f32::INFINITY; n],
            master: vec![FREE_SPACE; n],
            kernel,
            reach,
        };
        c.recompute((0, 0, width as i64, height as i64));
        c
    }

    pub fn params(&self) -> &CostmapParams {
        &self.params
    }

    /// Costs, row-major, cell (0, 0) lower-left.
    pub fn data(&self) -> &[u8] {
        &self.master
    }

    pub fn world_to_map(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let cx = ((x - self.origin.0) / self.resolution).floor();
        let cy = ((y - self.origin.1) / self.resolution).floor();
        if cx < 0.0 || cy < 0.0 || cx >= self.width as f64 || cy >= self.height as f64 {
            return None;
        }
        Some((cx as usize, cy as usize))
    }

    pub fn map_to_world(&self, cx: usize, cy: usize) -> (f64, f64) {
        (
            self.origin.0 + (cx as f64 + 0.5) * self.resolution,
            self.origin.1 + (cy as f64 + 0.5) * self.resolution,
        )
    }

    pub fn cost(&self, cx: usize, cy: usize) -> u8 {
        self.master[cy * self.width + cx]
    }

    /// Cost at a map-frame point; off the map counts as lethal.
    pub fn cost_at(&self, x: f64, y: f64) -> u8 {
        self.world_to_map(x, y).map_or(LETHAL_OBSTACLE, |(cx, cy)| self.cost(cx, cy))
    }

    /// Is the cell lethal in the static layer (a wall of the map)?
    pub fn is_static_obstacle(&self, cx: usize, cy: usize) -> bool {
        self.static_layer[cy * self.width + cx] == LETHAL_OBSTACLE
    }

    /// Distance from a point's cell to the nearest lethal cell of either layer, m
    /// (capped just beyond the inflation radius; 0 off the map).
    pub fn obstacle_distance_at(&self, x: f64, y: f64) -> f64 {
        self.world_to_map(x, y).map_or(0.0, |(cx, cy)| {
            let i = cy * self.width + cx;
            self.static_dist[i]
                .min(self.obstacle_dist[i])
                .min((self.params.inflation_radius + self.resolution) as f32) as f64
        })
    }

    /// Distance to the nearest lethal cell centre at an arbitrary point: bilinear between
    /// the four surrounding cell centres, so checks are not blind to where in its cell a
    /// point lies (capped like [`Self::obstacle_distance_at`]; 0 off the map).
    pub fn interpolated_distance(&self, x: f64, y: f64) -> f64 {
        let gx = (x - self.origin.0) / self.resolution - 0.5;
        let gy = (y - self.origin.1) / self.resolution - 0.5;
        let (x0, y0) = (gx.floor(), gy.floor());
        let (fx, fy) = (gx - x0, gy - y0);
        let cap = (self.params.inflation_radius + self.resolution) as f32;
        let d = |cx: f64, cy: f64| -> f64 {
            match self.index(cx as i64, cy as i64) {
                Some(i) => self.static_dist[i].min(self.obstacle_dist[i]).min(cap) as f64,
                None => 0.0,
            }
        };
        let (a, b, c, e) = (d(x0, y0), d(x0 + 1.0, y0), d(x0, y0 + 1.0), d(x0 + 1.0, y0 + 1.0));
        (a * (1.0 - fx) + b * fx) * (1.0 - fy) + (c * (1.0 - fx) + e * fx) * fy
    }

    /// The inflation cost of a cell at distance `d` from the nearest lethal cell.
    pub fn inflation_cost(&self, d: f64) -> u8 {
        let r = self.params.robot_radius;
        if d <= 1e-6 {
            LETHAL_OBSTACLE
        } else if d <= r {
            INSCRIBED_INFLATED_OBSTACLE
        } else if d <= self.params.inflation_radius {
            let c = (INSCRIBED_INFLATED_OBSTACLE - 1) as f64
                * (-self.params.cost_scaling_factor * (d - r)).exp();
            c as u8
        } else {
            FREE_SPACE
        }
    }

    /// Mark and clear the obstacle layer from a scan taken at `pose` (map frame, laser at
    /// the robot's centre), then refresh the costs around it.
    pub fn update_with_scan(&mut self, pose: &Pose2D, scan: &LaserScan) {
        let Some(origin) = self.cell_i64(pose.x, pose.y) else { return };
        let p = self.params.clone();
        let mut marks = vec![];
        for (angle, beam) in scan.beams() {
            let a = pose.theta + angle;
            let (range, mark) = match beam {
                Beam::Hit(r) => (r, r <= p.obstacle_range),
                Beam::NoReturn => (scan.range_max, false),
                Beam::Invalid => continue,
            };
            let (ex, ey) = (pose.x + range * a.cos(), pose.y + range * a.sin());
            let clear_to = range.min(p.raytrace_range);
            let (cx, cy) = (pose.x + clear_to * a.cos(), pose.y + clear_to * a.sin());
            let end = self.cell_unclamped(cx, cy);
            let cells = line(origin, end);
            // the endpoint's own cell holds the obstacle: clear up to the one before it
            let n = if matches!(beam, Beam::Hit(_)) && clear_to >= range {
                cells.len() - 1
            } else {
                cells.len()
            };
            for &(x, y) in &cells[..n] {
                if let Some(i) = self.index(x, y) {
                    self.obstacle_layer[i] = false;
                }
            }
            if mark {
                if let Some(i) = self.cell_i64(ex, ey).and_then(|(x, y)| self.index(x, y)) {
                    marks.push(i);
                }
            }
        }
        for i in marks {
            self.obstacle_layer[i] = true;
        }
        if p.footprint_clearing_enabled {
            let r = (p.robot_radius / self.resolution).floor() as i64;
            for dy in -r..=r {
                for dx in -r..=r {
                    if dx * dx + dy * dy <= r * r {
                        if let Some(i) = self.index(origin.0 + dx, origin.1 + dy) {
                            self.obstacle_layer[i] = false;
                        }
                    }
                }
            }
        }
        let half = (p.raytrace_range.max(p.obstacle_range) / self.resolution).ceil() as i64 + 1;
        self.recompute((
            origin.0 - half,
            origin.1 - half,
            origin.0 + half + 1,
            origin.1 + half + 1,
        ));
    }

    /// ClearCostmapRecovery: forget the obstacle layer outside the square of side `side`
    /// centred on (x, y).
    pub fn clear_obstacles_outside(&mut self, x: f64, y: f64, side: f64) {
        let h = 0.5 * side;
        for cy in 0..self.height {
            for cx in 0..self.width {
                let (wx, wy) = self.map_to_world(cx, cy);
                if (wx - x).abs() > h || (wy - y).abs() > h {
                    self.obstacle_layer[cy * self.width + cx] = false;
                }
            }
        }
        self.recompute((0, 0, self.width as i64, self.height as i64));
    }

    /// The clear_costmaps service: forget every obstacle seen.
    pub fn reset_obstacles(&mut self) {
        self.obstacle_layer.iter_mut().for_each(|o| *o = false);
        self.recompute((0, 0, self.width as i64, self.height as i64));
    }

    /// Number of cells marked by the obstacle layer.
    pub fn obstacle_cells(&self) -> usize {
        self.obstacle_layer.iter().filter(|&&o| o).count()
    }

    /// Costs of the square window of side `size` m centred on (x, y), clipped to the map:
    /// (origin x, origin y, width, height, costs) - the rolling local costmap.
    pub fn window(&self, x: f64, y: f64, size: f64) -> (f64, f64, usize, usize, Vec<u8>) {
        let half = (0.5 * size / self.resolution).round() as i64;
        let (cx, cy) = self.cell_unclamped(x, y);
        let x0 = (cx - half).clamp(0, self.width as i64) as usize;
        let y0 = (cy - half).clamp(0, self.height as i64) as usize;
        let x1 = (cx + half).clamp(0, self.width as i64) as usize;
        let y1 = (cy + half).clamp(0, self.height as i64) as usize;
        let mut data = Vec::with_capacity((x1 - x0) * (y1 - y0));
        for row in y0..y1 {
            data.extend_from_slice(&self.master[row * self.width + x0..row * self.width + x1]);
        }
        (
            self.origin.0 + x0 as f64 * self.resolution,
            self.origin.1 + y0 as f64 * self.resolution,
            x1 - x0,
            y1 - y0,
            data,
        )
    }

    fn cell_unclamped(&self, x: f64, y: f64) -> (i64, i64) {
        (
            ((x - self.origin.0) / self.resolution).floor() as i64,
            ((y - self.origin.1) / self.resolution).floor() as i64,
        )
    }

    fn cell_i64(&self, x: f64, y: f64) -> Option<(i64, i64)> {
        let c = self.cell_unclamped(x, y);
        self.index(c.0, c.1).map(|_| c)
    }

    fn index(&self, x: i64, y: i64) -> Option<usize> {
        (x >= 0 && y >= 0 && x < self.width as i64 && y < self.height as i64)
            .then(|| y as usize * self.width + x as usize)
    }

    /// Re-inflate the obstacle layer and recompute the master costs inside `b`.
    fn recompute(&mut self, b: Bounds) {
        let (w, h) = (self.width as i64, self.height as i64);
        let (x0, y0, x1, y1) = (b.0.max(0), b.1.max(0), b.2.min(w), b.3.min(h));
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        for y in y0..y1 {
            for x in x0..x1 {
                self.obstacle_dist[(y * w + x) as usize] = f32::INFINITY;
            }
        }
        // sources up to one inflation radius outside the window still reach into it
        let r = self.reach;
        for sy in (y0 - r).max(0)..(y1 + r).min(h) {
            for sx in (x0 - r).max(0)..(x1 + r).min(w) {
                let s = (sy * w + sx) as usize;
                // marks on the map's walls, or next to them (range noise on a mapped wall),
                // add nothing but a narrower door
                if !self.obstacle_layer[s] || (self.static_dist[s] as f64) < 2.5 * self.resolution {
                    continue;
                }
                for &(dx, dy, d) in &self.kernel {
                    let (tx, ty) = (sx + dx as i64, sy + dy as i64);
                    if tx >= x0 && ty >= y0 && tx < x1 && ty < y1 {
                        let t = (ty * w + tx) as usize;
                        if d < self.obstacle_dist[t] {
                            self.obstacle_dist[t] = d;
                        }
                    }
                }
            }
        }
        for y in y0..y1 {
            for x in x0..x1 {
                let i = (y * w + x) as usize;
                let d = self.static_dist[i].min(self.obstacle_dist[i]) as f64;
                let inflated = self.inflation_cost(d);
                self.master[i] = if self.static_layer[i] == NO_INFORMATION
                    && inflated < INSCRIBED_INFLATED_OBSTACLE
                {
                    NO_INFORMATION
                } else {
                    inflated
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::costmap::occupancy_value;

    fn grid() -> OccupancyGrid {
        // 5 m x 5 m at 0.05 m, a wall along x = 4.0 .. 4.05
        let mut g = OccupancyGrid::new(100, 100, 0.05, [0.0, 0.0, 0.0], 0);
        for y in 0..100 {
            let i = g.index(80, y);
            g.data[i] = 100;
        }
        let u = g.index(5, 5);
        g.data[u] = -1;
        g
    }

    #[test]
    fn static_and_inflation_costs() {
        let c = Costmap::new(&grid(), CostmapParams::default());
        assert_eq!(c.cost_at(4.02, 2.0), LETHAL_OBSTACLE);
        assert_eq!(c.cost_at(3.80, 2.0), INSCRIBED_INFLATED_OBSTACLE); // 0.2 m
        let mid = c.cost_at(3.62, 2.0); // 0.4 m from the wall's cell centre
        let expect = (252.0 * (-10.0f64 * (0.40 - c.params().robot_radius)).exp()) as u8;
        assert_eq!(mid, expect);
        assert_eq!(c.cost_at(3.0, 2.0), FREE_SPACE);
        assert_eq!(c.cost_at(-1.0, 2.0), LETHAL_OBSTACLE);
        // untracked unknown is free; tracked it is NO_INFORMATION
        assert_eq!(c.cost_at(0.27, 0.27), FREE_SPACE);
        let t = Costmap::new(
            &grid(),
            CostmapParams { track_unknown_space: true, ..CostmapParams::default() },
        );
        assert_eq!(t.cost_at(0.27, 0.27), NO_INFORMATION);
        assert_eq!(occupancy_value(LETHAL_OBSTACLE), 100);
        assert_eq!(occupancy_value(NO_INFORMATION), -1);
        assert_eq!(occupancy_value(1), 1);
        assert_eq!(occupancy_value(252), 98);
    }

    fn scan_with(range: f32) -> LaserScan {
        LaserScan {
            angle_min: -0.1,
            angle_increment: 0.01,
            range_min: 0.1,
            range_max: 3.0,
            ranges: vec![range; 21],
        }
    }

    #[test]
    fn laser_marks_then_clears() {
        let mut c = Costmap::new(&grid(), CostmapParams::default());
        let pose = Pose2D::new(1.0, 2.0, 0.0);
        c.update_with_scan(&pose, &scan_with(1.5)); // an obstacle at x = 2.5
        assert_eq!(c.cost_at(2.52, 2.0), LETHAL_OBSTACLE);
        assert_eq!(c.cost_at(2.3, 2.0), INSCRIBED_INFLATED_OBSTACLE);
        assert!(c.obstacle_cells() > 0);
        // it went away: the longer rays clear it
        c.update_with_scan(&pose, &scan_with(2.4));
        assert!(c.cost_at(2.52, 2.0) < INSCRIBED_INFLATED_OBSTACLE, "{}", c.cost_at(2.52, 2.0));
        assert_eq!(c.cost_at(3.42, 2.0), LETHAL_OBSTACLE);
        // no return clears as far as raytrace_range; beyond obstacle_range nothing is marked
        c.update_with_scan(&pose, &scan_with(f32::INFINITY));
        assert_eq!(c.obstacle_cells(), 0);
        c.update_with_scan(&pose, &scan_with(2.8));
        assert_eq!(c.obstacle_cells(), 0);
        // the static wall stays whatever the rays say
        assert_eq!(c.cost_at(4.02, 2.0), LETHAL_OBSTACLE);
    }

    #[test]
    fn recovery_clearing_keeps_the_window() {
        let mut c = Costmap::new(&grid(), CostmapParams::default());
        c.update_with_scan(&Pose2D::new(1.0, 2.0, 0.0), &scan_with(1.0)); // at x = 2.0
        c.update_with_scan(&Pose2D::new(1.0, 4.0, std::f64::consts::PI), &scan_with(0.6)); // at x = 0.4
        c.clear_obstacles_outside(0.5, 4.0, 3.0);
        assert_eq!(c.cost_at(0.42, 4.0), LETHAL_OBSTACLE);
        assert!(c.cost_at(2.02, 2.0) < INSCRIBED_INFLATED_OBSTACLE);
        c.reset_obstacles();
        assert_eq!(c.obstacle_cells(), 0);
        let (ox, oy, w, h, data) = c.window(2.0, 2.0, 1.0);
        // between cell centres the distance blends: the wall (x = 4.0) cell centre is 4.025
        let d = c.interpolated_distance(3.6, 2.0);
        assert!((d - 0.425).abs() < 1e-6, "{d}");
        assert!((c.interpolated_distance(3.575, 2.0) - 0.45).abs() < 1e-6);
        assert_eq!((w, h, data.len()), (20, 20, 400));
        assert!((ox - 1.5).abs() < 1e-9 && (oy - 1.5).abs() < 1e-9);
    }
}
