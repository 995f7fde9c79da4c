/// An occupancy grid laid out like nav_msgs/OccupancyGrid: row-major, cell (0,0) at the
/// lower-left corner (smallest x and y), row index growing with y.
/// Values: 0 free, 100 occupied, -1 unknown, 1..99 in scale mode, anything in raw mode.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    pub width: u32,
    pub height: u32,
    /// metres per cell
    pub resolution: f64,
    /// pose of the lower-left corner of cell (0,0) in the map frame: x, y, yaw
    pub origin: [f64; 3],
    pub data: Vec<i8>,
}

impl OccupancyGrid {
    pub fn new(width: u32, height: u32, resolution: f64, origin: [f64; 3], fill: i8) -> Self {
        OccupancyGrid {
            width,
            height,
            resolution,
            origin,
            data: vec![fill; width as usize * height as usize],
        }
    }

    /// What makes the grid unusable (a received one can be anything): None when its size
    /// matches its data and its resolution and origin are finite and positive / finite.
    pub fn defect(&self) -> Option<String> {
        let cells = self.width as usize * self.height as usize;
        if self.width == 0 || self.height == 0 {
            Some(format!("it is empty ({} x {} cells)", self.width, self.height))
        } else if self.data.len() != cells {
            Some(format!("{} x {} cells but {} values", self.width, self.height, self.data.len()))
        } else if !(self.resolution.is_finite() && self.resolution > 0.0) {
            Some(format!("resolution {} is not a positive number", self.resolution))
        } else if self.origin.iter().any(|v| !v.is_finite()) {
            Some(format!("origin {:?} is not finite", self.origin))
        } else {
            None
        }
    }

    /// A free room of `width` x `height` cells with a one-cell wall around it and the cells
    /// `inner(x, y)` says are solid as well (occupied: 100, free: 0). For tests and examples.
    pub fn walled(
        width: u32,
        height: u32,
        resolution: f64,
        origin: [f64; 3],
        inner: impl Fn(u32, u32) -> bool,
    ) -> Self {
        let mut g = OccupancyGrid::new(width, height, resolution, origin, 0);
        for y in 0..height {
            for x in 0..width {
                let border = x == 0 || y == 0 || x + 1 == width || y + 1 == height;
                if border || inner(x, y) {
                    let i = g.index(x, y);
                    g.data[i] = 100;
                }
            }
        }
        g
    }

    pub fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    pub fn get(&self, x: i64, y: i64) -> Option<i8> {
        if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 {
            return None;
        }
        Some(self.data[self.index(x as u32, y as u32)])
    }

    /// Cell containing the map-frame point (x, y) (origin yaw ignored, as in most of ROS).
    pub fn world_to_cell(&self, x: f64, y: f64) -> Option<(u32, u32)> {
        let cx = ((x - self.origin[0]) / self.resolution).floor();
        let cy = ((y - self.origin[1]) / self.resolution).floor();
        if cx < 0.0 || cy < 0.0 || cx >= self.width as f64 || cy >= self.height as f64 {
            return None;
        }
        Some((cx as u32, cy as u32))
    }

    /// Map-frame centre of cell (x, y).
    pub fn cell_to_world(&self, x: u32, y: u32) -> (f64, f64) {
        (
            self.origin[0] + (x as f64 + 0.5) * self.resolution,
            self.origin[1] + (y as f64 + 0.5) * self.resolution,
        )
    }

    pub fn count(&self, value: i8) -> usize {
        self.data.iter().filter(|&&v| v == value).count()
    }

    /// The cell of `mask` nearest to the map-frame point `p`, at most `within` metres away.
    pub fn nearest_cell(&self, mask: &[bool], p: (f64, f64), within: f64) -> Option<usize> {
        let (x0, y0) = self.world_to_cell(p.0, p.1)?;
        let r = (within / self.resolution).ceil() as i64;
        let mut best: Option<(i64, usize)> = None;
        for dy in -r..=r {
            for dx in -r..=r {
                let (x, y) = (x0 as i64 + dx, y0 as i64 + dy);
                let d2 = dx * dx + dy * dy;
                if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 || d2 > r * r
                {
                    continue;
                }
                let i = self.index(x as u32, y as u32);
                if mask[i] && best.is_none_or(|(b, _)| d2 < b) {
                    best = Some((d2, i));
                }
            }
        }
        best.map(|(_, i)| i)
    }
}

/// The 8 neighbours of cell `i` inside a `w` x `h` grid (row-major indices).
pub fn neighbours8(w: usize, h: usize, i: usize) -> impl Iterator<Item = usize> {
    let (x, y) = ((i % w) as i64, (i / w) as i64);
    (-1..=1i64)
        .flat_map(move |dy| (-1..=1i64).map(move |dx| (dx, dy)))
        .filter(|&d| d != (0, 0))
        .map(move |(dx, dy)| (x + dx, y + dy))
        .filter(move |&(nx, ny)| nx >= 0 && ny >= 0 && nx < w as i64 && ny < h as i64)
        .map(move |(nx, ny)| ny as usize * w + nx as usize)
}

#[cfg(test)]
mod tests {
    use super::OccupancyGrid;

    #[test]
    fn a_grid_says_what_makes_it_unusable() {
        let g = OccupancyGrid::new(3, 2, 0.05, [0.0, 0.0, 0.0], 0);
        assert_eq!(g.defect(), None);
        let short = OccupancyGrid { data: vec![0; 5], ..g.clone() };
        assert_eq!(short.defect().unwrap(), "3 x 2 cells but 5 values");
        let flat = OccupancyGrid { resolution: 0.0, ..g.clone() };
        assert!(flat.defect().unwrap().contains("resolution 0"));
        let empty = OccupancyGrid { width: 0, data: vec![], ..g };
        assert!(empty.defect().unwrap().contains("empty"));
    }

    #[test]
    fn a_walled_room_is_free_inside_its_border_and_inner_walls() {
        let g = OccupancyGrid::walled(5, 4, 0.1, [0.0, 0.0, 0.0], |x, y| x == 2 && y == 1);
        let solid: Vec<(u32, u32)> = (0..4)
            .flat_map(|y| (0..5).map(move |x| (x, y)))
            .filter(|&(x, y)| g.data[g.index(x, y)] == 100)
            .collect();
        assert_eq!(solid.len(), 14 + 1, "{solid:?}");
        assert!(solid.contains(&(2, 1)) && !solid.contains(&(1, 1)) && !solid.contains(&(3, 2)));
        assert!(g.data.iter().all(|&c| c == 0 || c == 100));
    }
}
