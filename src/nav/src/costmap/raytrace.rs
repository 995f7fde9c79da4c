//! The cells a straight segment passes through (Bresenham between cell centres), as
//! costmap_2d's clearing raytrace walks them.

/// Cells from `a` to `b`, both included, in order.
pub fn line(a: (i64, i64), b: (i64, i64)) -> Vec<(i64, i64)> {
    let (dx, dy) = ((b.0 - a.0).abs(), -(b.1 - a.1).abs());
    let (sx, sy) = (if a.0 < b.0 { 1 } else { -1 }, if a.1 < b.1 { 1 } else { -1 });
    let (mut x, mut y) = a;
    let mut err = dx + dy;
    let mut out = Vec::with_capacity((dx - dy) as usize + 1);
    loop {
        out.push((x, y));
        if (x, y) == b {
            return out;
        }
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x += sx;
        }
        if e2 <= dx {
            err += dx;
            y += sy;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_are_connected_and_end_where_asked() {
        assert_eq!(line((0, 0), (3, 0)), vec![(0, 0), (1, 0), (2, 0), (3, 0)]);
        assert_eq!(line((0, 0), (-2, -2)), vec![(0, 0), (-1, -1), (-2, -2)]);
        let l = line((1, 2), (9, -3));
        assert_eq!(l.first(), Some(&(1, 2)));
        assert_eq!(l.last(), Some(&(9, -3)));
        assert_eq!(l.len(), 9);
        assert!(l.windows(2).all(|w| (w[1].0 - w[0].0).abs() <= 1 && (w[1].1 - w[0].1).abs() <= 1));
        assert_eq!(line((4, 4), (4, 4)), vec![(4, 4)]);
    }
}
