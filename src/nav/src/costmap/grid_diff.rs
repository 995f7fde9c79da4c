//! What costmap_2d's publisher sends, without ROS: the whole grid on `costmap` when it is
//! first sent or its geometry changed (a rolling window that moved), otherwise only the
//! bounding box of the cells that changed since the last send on `costmap_updates`
//! (nothing when none did). Values are OccupancyGrid values (`occupancy_value`); the
//! grids are considerate_map's, so the node converts them as map_server's (`ros_grid`).
use crate::costmap::{occupancy_value, Costmap};
use considerate_map::OccupancyGrid;

/// The whole costmap as an occupancy grid.
pub fn costmap_grid(c: &Costmap) -> OccupancyGrid {
    let data = c.data().iter().map(|&v| occupancy_value(v)).collect();
    let (w, h) = (c.width as u32, c.height as u32);
    OccupancyGrid {
        width: w,
        height: h,
        resolution: c.resolution,
        origin: [c.origin.0, c.origin.1, 0.0],
        data,
    }
}

/// The square window of side `size` m about (x, y), clipped to the costmap.
pub fn window_grid(c: &Costmap, x: f64, y: f64, size: f64) -> OccupancyGrid {
    let (ox, oy, width, height, costs) = c.window(x, y, size);
    OccupancyGrid {
        width: width as u32,
        height: height as u32,
        resolution: c.resolution,
        origin: [ox, oy, 0.0],
        data: costs.iter().map(|&v| occupancy_value(v)).collect(),
    }
}

fn same_geometry(a: &OccupancyGrid, b: &OccupancyGrid) -> bool {
    (a.origin, a.resolution, a.width, a.height) == (b.origin, b.resolution, b.width, b.height)
}

/// One send: the whole grid, or the changed box (map_msgs/OccupancyGridUpdate: x, y of its
/// lower-left cell, its size, its values row-major).
#[derive(Debug, Clone, PartialEq)]
pub enum GridSend {
    Full(OccupancyGrid),
    Update { x: usize, y: usize, width: usize, height: usize, data: Vec<i8> },
}

/// The last grid sent, to send only what changed.
#[derive(Debug, Clone, Default)]
pub struct GridDiff {
    last: Option<OccupancyGrid>,
}

impl GridDiff {
    /// What to send for `grid`, None when nothing changed.
    pub fn send(&mut self, grid: OccupancyGrid) -> Option<GridSend> {
        let out = match &self.last {
            Some(last) if same_geometry(last, &grid) => changed_box(last, &grid),
            _ => Some(GridSend::Full(grid.clone())),
        };
        self.last = Some(grid);
        out
    }

    /// Send the whole grid next time (a new subscriber must get all of it).
    pub fn resend_full(&mut self) {
        self.last = None;
    }
}

fn changed_box(old: &OccupancyGrid, new: &OccupancyGrid) -> Option<GridSend> {
    let w = new.width as usize;
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for (i, (a, b)) in old.data.iter().zip(&new.data).enumerate() {
        if a != b {
            let (x, y) = (i % w, i / w);
            (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
        }
    }
    if x0 == usize::MAX {
        return None;
    }
    let (width, height) = (x1 - x0 + 1, y1 - y0 + 1);
    let mut data = Vec::with_capacity(width * height);
    for row in y0..=y1 {
        data.extend_from_slice(&new.data[row * w + x0..=row * w + x1]);
    }
    Some(GridSend::Update { x: x0, y: y0, width, height, data })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(origin: (f64, f64), data: Vec<i8>) -> OccupancyGrid {
        OccupancyGrid {
            origin: [origin.0, origin.1, 0.0],
            resolution: 0.1,
            width: 4,
            height: 3,
            data,
        }
    }

    #[test]
    fn first_the_whole_grid_then_only_the_box_that_changed() {
        let mut d = GridDiff::default();
        let g0 = grid((0.0, 0.0), vec![0; 12]);
        assert_eq!(d.send(g0.clone()), Some(GridSend::Full(g0.clone())));
        assert_eq!(d.send(g0.clone()), None, "nothing changed");
        let mut g1 = g0.clone();
        g1.data[4 + 1] = 100; // (1, 1)
        g1.data[2 * 4 + 2] = 50; // (2, 2)
        assert_eq!(
            d.send(g1.clone()),
            Some(GridSend::Update { x: 1, y: 1, width: 2, height: 2, data: vec![100, 0, 0, 50] })
        );
        // a moved window is sent whole
        let moved = grid((0.1, 0.0), g1.data.clone());
        assert!(matches!(d.send(moved.clone()), Some(GridSend::Full(g)) if g == moved));
        d.resend_full();
        assert!(matches!(d.send(moved), Some(GridSend::Full(_))), "for a new subscriber");
    }
}
