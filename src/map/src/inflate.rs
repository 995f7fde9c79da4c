//! Obstacle inflation: which cells can the centre of a round robot occupy?
use crate::grid::OccupancyGrid;

/// `true` for cells whose value is 0 (free) and whose centre is farther than `radius`
/// metres from the centre of every non-free cell (occupied, unknown or in-between) and
/// from the grid border.
pub fn traversable(grid: &OccupancyGrid, radius: f64) -> Vec<bool> {
    let (w, h) = (grid.width as i64, grid.height as i64);
    // a tiny epsilon so that a cell exactly `radius` away counts as inside it
    let r = radius / grid.resolution + 1e-9;
    let reach = r.ceil() as i64;
    let offsets: Vec<(i64, i64)> = (-reach..=reach)
        .flat_map(|dy| (-reach..=reach).map(move |dx| (dx, dy)))
        .filter(|&(dx, dy)| ((dx * dx + dy * dy) as f64) <= r * r)
        .collect();
    let mut out = vec![true; grid.data.len()];
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            if grid.data[i] != 0 {
                out[i] = false;
                continue;
            }
            // a cell beyond the border counts as an obstacle
            out[i] = offsets.iter().all(|&(dx, dy)| grid.get(x + dx, y + dy) == Some(0));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inflates_by_radius() {
        let mut g = OccupancyGrid::new(21, 21, 0.1, [0.0; 3], 0);
        let c = g.index(10, 10);
        g.data[c] = 100;
        let t = traversable(&g, 0.3);
        assert!(!t[g.index(10, 10)]);
        assert!(!t[g.index(13, 10)]); // 0.3 m away: inside the radius
        assert!(t[g.index(14, 10)]);
        assert!(!t[g.index(12, 12)]); // 0.28 m
        assert!(t[g.index(13, 13)]); // 0.42 m
        assert!(!t[g.index(1, 10)]); // near the border
    }
}
