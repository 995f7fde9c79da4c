//! Planar poses and velocities, in the conventions of ROS (x forward, y left, yaw
//! counter-clockwise, angles in radians).

/// A pose in the plane: position in metres, heading in radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose2D {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
}

impl Pose2D {
    pub const fn new(x: f64, y: f64, theta: f64) -> Self {
        Pose2D { x, y, theta }
    }

    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }

    /// `self * other`: `other` expressed in the frame of `self`, brought into `self`'s parent.
    pub fn compose(&self, other: &Pose2D) -> Pose2D {
        let (s, c) = self.theta.sin_cos();
        Pose2D {
            x: self.x + c * other.x - s * other.y,
            y: self.y + s * other.x + c * other.y,
            theta: normalize_angle(self.theta + other.theta),
        }
    }

    pub fn inverse(&self) -> Pose2D {
        let (s, c) = self.theta.sin_cos();
        Pose2D {
            x: -c * self.x - s * self.y,
            y: s * self.x - c * self.y,
            theta: normalize_angle(-self.theta),
        }
    }

    /// `self^-1 * other`: `other` seen from `self`.
    pub fn relative(&self, other: &Pose2D) -> Pose2D {
        self.inverse().compose(other)
    }

    pub fn distance(&self, other: &Pose2D) -> f64 {
        (self.x - other.x).hypot(self.y - other.y)
    }
}

/// A body-frame velocity command or measurement (geometry_msgs/Twist restricted to the plane).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist {
    /// forward, m/s
    pub vx: f64,
    /// left, m/s
    pub vy: f64,
    /// counter-clockwise, rad/s
    pub wz: f64,
}

impl Twist {
    pub const ZERO: Twist = Twist { vx: 0.0, vy: 0.0, wz: 0.0 };

    pub const fn new(vx: f64, vy: f64, wz: f64) -> Self {
        Twist { vx, vy, wz }
    }

    pub fn is_finite(&self) -> bool {
        self.vx.is_finite() && self.vy.is_finite() && self.wz.is_finite()
    }

    pub fn speed(&self) -> f64 {
        self.vx.hypot(self.vy)
    }
}

/// The yaw of quaternion (x, y, z, w) as move_base accepts one: finite, not of length
/// close to zero (squared length >= 1e-6), normalised (so a valid but non-unit quaternion
/// is fine), and turning the vertical axis by less than move_base's 1e-3 (a tilted one is
/// no planar heading). None otherwise.
pub fn planar_yaw(x: f64, y: f64, z: f64, w: f64) -> Option<f64> {
    let n2 = x * x + y * y + z * z + w * w;
    if !n2.is_finite() || n2 < 1e-6 {
        return None;
    }
    let n = n2.sqrt();
    let (x, y, z, w) = (x / n, y / n, z / n, w / n);
    // the z component of the rotated up vector is 1 - 2 (x^2 + y^2)
    if 2.0 * (x * x + y * y) > 1e-3 {
        return None;
    }
    Some((2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z)))
}

/// Angle wrapped into (-pi, pi].
pub fn normalize_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut r = a.rem_euclid(two_pi);
    if r > std::f64::consts::PI {
        r -= two_pi;
    }
    r
}

/// Signed smallest rotation from `b` to `a`.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    normalize_angle(a - b)
}

/// Move `pose` by the body-frame `twist` for `dt` seconds (exact for a constant twist).
pub fn integrate(pose: &Pose2D, twist: &Twist, dt: f64) -> Pose2D {
    let dth = twist.wz * dt;
    // body-frame displacement of a constant twist: straight when not turning, an arc otherwise
    let (dx, dy) = if dth.abs() < 1e-9 {
        (twist.vx * dt, twist.vy * dt)
    } else {
        let (s, c) = dth.sin_cos();
        let (a, b) = (s / twist.wz, (1.0 - c) / twist.wz);
        (twist.vx * a - twist.vy * b, twist.vx * b + twist.vy * a)
    };
    pose.compose(&Pose2D::new(dx, dy, dth))
}

/// The 8-connected neighbours of cell `i` in a row-major `w` x `h` grid,
/// each with whether the step is diagonal (grid searches share this).
pub fn neighbours8(i: usize, w: usize, h: usize) -> impl Iterator<Item = (usize, bool)> {
    let (x, y) = ((i % w) as i64, (i / w) as i64);
    [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)].into_iter().filter_map(
        move |(dx, dy): (i64, i64)| {
            let (nx, ny) = (x + dx, y + dy);
            (nx >= 0 && ny >= 0 && nx < w as i64 && ny < h as i64)
                .then(|| (ny as usize * w + nx as usize, dx != 0 && dy != 0))
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planar_yaw_normalises_and_refuses_what_move_base_refuses() {
        let (s, c) = (0.3f64.sin(), 0.3f64.cos());
        assert!((planar_yaw(0.0, 0.0, s, c).unwrap() - 0.6).abs() < 1e-12);
        // ten times too long: the same heading
        assert!((planar_yaw(0.0, 0.0, 10.0 * s, 10.0 * c).unwrap() - 0.6).abs() < 1e-12);
        assert_eq!(planar_yaw(0.0, 0.0, 0.0, 0.0), None, "zero length");
        assert_eq!(planar_yaw(f64::NAN, 0.0, 0.0, 1.0), None);
        assert_eq!(planar_yaw(0.0, 0.0, 0.0, f64::INFINITY), None);
        // rolled 90 degrees: the z axis is horizontal
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(planar_yaw(h, 0.0, 0.0, h), None);
        // a hair of tilt, as a rounded message has, is fine
        assert!(planar_yaw(1e-4, 0.0, 0.0, 1.0).is_some());
    }
    use std::f64::consts::PI;

    #[test]
    fn angles_wrap() {
        assert!((normalize_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-PI) - PI).abs() < 1e-12);
        assert!((angle_diff(0.1, -0.1) - 0.2).abs() < 1e-12);
        assert!((angle_diff(-3.1, 3.1) - (2.0 * PI - 6.2)).abs() < 1e-12);
    }

    #[test]
    fn compose_and_inverse_round_trip() {
        let a = Pose2D::new(1.0, 2.0, 0.7);
        let b = Pose2D::new(-0.3, 0.5, -2.0);
        let c = a.compose(&b);
        let back = a.relative(&c);
        assert!(
            (back.x - b.x).abs() < 1e-12
                && (back.y - b.y).abs() < 1e-12
                && angle_diff(back.theta, b.theta).abs() < 1e-12
        );
        let id = a.compose(&a.inverse());
        assert!(id.x.abs() < 1e-12 && id.y.abs() < 1e-12 && id.theta.abs() < 1e-12);
    }

    #[test]
    fn integration_of_arcs_and_strafing() {
        let p = integrate(&Pose2D::new(0.0, 0.0, PI / 2.0), &Twist::new(1.0, 0.0, 0.0), 2.0);
        assert!(p.x.abs() < 1e-12 && (p.y - 2.0).abs() < 1e-12);
        let p = integrate(&Pose2D::default(), &Twist::new(0.0, 0.5, 0.0), 2.0);
        assert!((p.y - 1.0).abs() < 1e-12);
        // a quarter circle of radius 1
        let p = integrate(&Pose2D::default(), &Twist::new(PI / 2.0, 0.0, PI / 2.0), 1.0);
        assert!(
            (p.x - 1.0).abs() < 1e-9
                && (p.y - 1.0).abs() < 1e-9
                && (p.theta - PI / 2.0).abs() < 1e-12
        );
        // many small steps agree with one big one
        let t = Twist::new(0.3, -0.1, 0.8);
        let mut q = Pose2D::default();
        for _ in 0..100 {
            q = integrate(&q, &t, 0.01);
        }
        let one = integrate(&Pose2D::default(), &t, 1.0);
        assert!(q.distance(&one) < 1e-9);
    }
}
