//! Walking a ray through the cells of a grid, every cell it enters in order (Amanatides &
//! Woo's traversal). The simulated laser (considerate_nav) and the simulated depth camera
//! (considerate_vision) both walk the map with it; what stops a ray (a solid cell, the
//! range, the grid's edge) is theirs to decide.
//!
//! Positions are in grid units (cells from the grid's origin corner); the direction is in
//! cells per unit of the ray parameter `t`, so `t` is in whatever unit the caller scaled
//! the direction by (cells for a unit direction, metres for one divided by the resolution).
//! The arithmetic is fixed: the same inputs give the same crossings, bit for bit.

/// The ray entering a cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// the ray parameter where it enters the cell
    pub t: f64,
    pub cell: (i64, i64),
    /// it entered through a face normal to x (a vertical grid line), else one normal to y
    pub x_face: bool,
}

/// A ray's walk: the cell it is in and where it crosses into the next one.
#[derive(Debug, Clone)]
pub struct GridRay {
    cell: (i64, i64),
    step: (i64, i64),
    /// `t` at the next x and y grid line
    next: (f64, f64),
    /// `t` between two x and two y grid lines
    delta: (f64, f64),
}

/// One axis: the step direction, `t` between grid lines, `t` to the first grid line.
fn axis(g: f64, d: f64, cell: i64) -> (i64, f64, f64) {
    let step = if d > 0.0 { 1 } else { -1 };
    let delta = if d != 0.0 { 1.0 / d.abs() } else { f64::INFINITY };
    let first = if d > 0.0 {
        (cell as f64 + 1.0 - g) * delta
    } else if d < 0.0 {
        (g - cell as f64) * delta
    } else {
        f64::INFINITY
    };
    (step, delta, first)
}

impl GridRay {
    /// From (`gx`, `gy`) along (`dx`, `dy`), both in grid units (see the module).
    pub fn new(gx: f64, gy: f64, dx: f64, dy: f64) -> GridRay {
        let cell = (gx.floor() as i64, gy.floor() as i64);
        let (sx, ddx, tx) = axis(gx, dx, cell.0);
        let (sy, ddy, ty) = axis(gy, dy, cell.1);
        GridRay { cell, step: (sx, sy), next: (tx, ty), delta: (ddx, ddy) }
    }

    /// The cell the ray is in (at the start: the one holding its origin).
    pub fn cell(&self) -> (i64, i64) {
        self.cell
    }

    /// Into the next cell; a ray along neither axis (zero direction) moves along y to `t`
    /// infinity.
    pub fn advance(&mut self) -> Crossing {
        let x_face = self.next.0 < self.next.1;
        let t = if x_face {
            self.cell.0 += self.step.0;
            let t = self.next.0;
            self.next.0 += self.delta.0;
            t
        } else {
            self.cell.1 += self.step.1;
            let t = self.next.1;
            self.next.1 += self.delta.1;
            t
        };
        Crossing { t, cell: self.cell, x_face }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn walk(ray: &mut GridRay, n: usize) -> Vec<Crossing> {
        (0..n).map(|_| ray.advance()).collect()
    }

    #[test]
    fn along_an_axis_every_grid_line_is_one_cell() {
        let mut r = GridRay::new(0.5, 0.5, 1.0, 0.0);
        assert_eq!(r.cell(), (0, 0));
        let c = walk(&mut r, 3);
        assert_eq!(
            c.iter().map(|c| (c.t, c.cell, c.x_face)).collect::<Vec<_>>(),
            [(0.5, (1, 0), true), (1.5, (2, 0), true), (2.5, (3, 0), true)]
        );
        let mut r = GridRay::new(2.25, 3.75, 0.0, -2.0);
        let c = walk(&mut r, 2);
        assert_eq!((c[0].t, c[0].cell, c[0].x_face), (0.375, (2, 2), false));
        assert_eq!((c[1].t, c[1].cell), (0.875, (2, 1)));
    }

    #[test]
    fn a_diagonal_enters_every_cell_it_touches_with_t_in_the_directions_unit() {
        // from (0.2, 0.1) at 45 degrees, one unit of t per metre on a 0.5 m grid
        let (res, d) = (0.5, std::f64::consts::FRAC_1_SQRT_2);
        let mut r = GridRay::new(0.2 / res, 0.1 / res, d / res, d / res);
        let c = walk(&mut r, 4);
        let cells: Vec<(i64, i64)> = c.iter().map(|c| c.cell).collect();
        assert_eq!(cells, [(1, 0), (1, 1), (2, 1), (2, 2)]);
        // the x line at 0.5 m is 0.3 m away along x: 0.3 * sqrt(2) along the ray
        assert!((c[0].t - 0.3 * std::f64::consts::SQRT_2).abs() < 1e-12, "{c:?}");
        assert!(c.windows(2).all(|w| w[0].t <= w[1].t));
        // each step crosses one face, alternating on a 45 degree ray off the diagonal
        assert_eq!(c.iter().map(|c| c.x_face).collect::<Vec<_>>(), [true, false, true, false]);
    }

    #[test]
    fn negative_origins_and_directions_floor_the_cell() {
        let mut r = GridRay::new(-0.5, -1.25, -1.0, 0.0);
        assert_eq!(r.cell(), (-1, -2));
        let c = r.advance();
        assert_eq!((c.t, c.cell, c.x_face), (0.5, (-2, -2), true));
    }

    #[test]
    fn no_direction_never_crosses_a_line() {
        let mut r = GridRay::new(1.5, 1.5, 0.0, 0.0);
        assert_eq!(r.advance().t, f64::INFINITY);
    }
}
