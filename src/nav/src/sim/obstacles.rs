//! Movable obstacles for tests: circles (people, bins) and boxes (boxes, chairs), in the
//! map frame. The laser sees them, the collision check respects them; the map does not
//! contain them, so the navigator only knows them from the laser.

/// Handle returned by [`crate::sim::Simulator::add_obstacle`].
pub type ObstacleId = u32;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    Circle {
        x: f64,
        y: f64,
        radius: f64,
    },
    /// a rectangle centred on (x, y), half sizes along its own axes, rotated by `yaw`
    Box {
        x: f64,
        y: f64,
        half_x: f64,
        half_y: f64,
        yaw: f64,
    },
}

impl Shape {
    pub fn is_valid(&self) -> bool {
        match *self {
            Shape::Circle { x, y, radius } => {
                x.is_finite() && y.is_finite() && radius.is_finite() && radius > 0.0
            }
            Shape::Box { x, y, half_x, half_y, yaw } => {
                [x, y, half_x, half_y, yaw].iter().all(|v| v.is_finite())
                    && half_x > 0.0
                    && half_y > 0.0
            }
        }
    }

    /// Distance from the point to the shape's boundary, 0 inside.
    pub fn distance(&self, px: f64, py: f64) -> f64 {
        match *self {
            Shape::Circle { x, y, radius } => ((px - x).hypot(py - y) - radius).max(0.0),
            Shape::Box { x, y, half_x, half_y, yaw } => {
                let (lx, ly) = to_local(px - x, py - y, yaw);
                let ex = (lx.abs() - half_x).max(0.0);
                let ey = (ly.abs() - half_y).max(0.0);
                ex.hypot(ey)
            }
        }
    }

    /// Distance along the ray from (ox, oy) with unit direction (dx, dy) to the shape, if hit
    /// in front (a ray starting inside hits at 0).
    pub fn ray(&self, ox: f64, oy: f64, dx: f64, dy: f64) -> Option<f64> {
        match *self {
            Shape::Circle { x, y, radius } => {
                let (fx, fy) = (ox - x, oy - y);
                let b = fx * dx + fy * dy;
                let c = fx * fx + fy * fy - radius * radius;
                if c <= 0.0 {
                    return Some(0.0);
                }
                let disc = b * b - c;
                if disc < 0.0 {
                    return None;
                }
                let t = -b - disc.sqrt();
                (t >= 0.0).then_some(t)
            }
            Shape::Box { x, y, half_x, half_y, yaw } => {
                let (lx, ly) = to_local(ox - x, oy - y, yaw);
                let (ldx, ldy) = to_local(dx, dy, yaw);
                // slab method
                let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
                for (o, d, h) in [(lx, ldx, half_x), (ly, ldy, half_y)] {
                    if d.abs() < 1e-12 {
                        if o.abs() > h {
                            return None;
                        }
                    } else {
                        let (a, b) = ((-h - o) / d, (h - o) / d);
                        t0 = t0.max(a.min(b));
                        t1 = t1.min(a.max(b));
                    }
                }
                (t0 <= t1).then_some(t0)
            }
        }
    }
}

fn to_local(x: f64, y: f64, yaw: f64) -> (f64, f64) {
    let (s, c) = yaw.sin_cos();
    (c * x + s * y, -s * x + c * y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_4;

    #[test]
    fn circle_queries() {
        let c = Shape::Circle { x: 2.0, y: 0.0, radius: 0.5 };
        assert!((c.ray(0.0, 0.0, 1.0, 0.0).unwrap() - 1.5).abs() < 1e-12);
        assert!(c.ray(0.0, 0.0, -1.0, 0.0).is_none());
        assert!(c.ray(0.0, 0.0, 0.0, 1.0).is_none());
        assert_eq!(c.ray(2.1, 0.0, 1.0, 0.0), Some(0.0));
        assert!((c.distance(0.0, 0.0) - 1.5).abs() < 1e-12);
        assert_eq!(c.distance(2.2, 0.1), 0.0);
    }

    #[test]
    fn rotated_box_queries() {
        let b = Shape::Box { x: 0.0, y: 0.0, half_x: 0.5, half_y: 0.5, yaw: FRAC_PI_4 };
        // a diamond: its corner is at x = 0.707
        let t = b.ray(-3.0, 0.0, 1.0, 0.0).unwrap();
        assert!((t - (3.0 - 0.5 * 2f64.sqrt())).abs() < 1e-9, "{t}");
        assert!(b.ray(-3.0, 1.0, 1.0, 0.0).is_none());
        assert!((b.distance(2.0, 0.0) - (2.0 - 0.5 * 2f64.sqrt())).abs() < 1e-9);
        assert!(b.is_valid());
        assert!(!Shape::Circle { x: f64::NAN, y: 0.0, radius: 1.0 }.is_valid());
    }
}
