//! Keyboard remote control for mapping by hand (the `teleop_keyboard` node), without ROS:
//! which key means which motion of Pepper's omnidirectional base, and the speed steps.
//!
//! ```text
//!    u    i    o        forward-left, forward, forward-right (turning)
//!    j    k    l        turn left, stop, turn right
//!    m    ,    .        backward-left, backward, backward-right
//!    J         L        sideways left / right (holonomic)
//!    q / z              all speeds up / down by 10 %
//!    space or k         stop
//! ```
use crate::geometry::Twist;

/// The speeds a key press asks for at full scale (Pepper's limits are 0.35 m/s, 1 rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Teleop {
    pub linear: f64,
    pub angular: f64,
}

impl Default for Teleop {
    fn default() -> Self {
        Teleop { linear: 0.2, angular: 0.6 }
    }
}

/// What a key does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Key {
    /// drive with this command until the next key
    Drive(Twist),
    /// speeds scaled by this factor
    Scale(f64),
    /// not a key of the map
    Ignored,
}

impl Teleop {
    /// The meaning of key `c` at the current speeds.
    pub fn key(&self, c: char) -> Key {
        let (v, w) = (self.linear, self.angular);
        let drive = |x: f64, y: f64, z: f64| Key::Drive(Twist { vx: x * v, vy: y * v, wz: z * w });
        match c {
            'i' => drive(1.0, 0.0, 0.0),
            ',' => drive(-1.0, 0.0, 0.0),
            'j' => drive(0.0, 0.0, 1.0),
            'l' => drive(0.0, 0.0, -1.0),
            'u' => drive(1.0, 0.0, 1.0),
            'o' => drive(1.0, 0.0, -1.0),
            'm' => drive(-1.0, 0.0, -1.0),
            '.' => drive(-1.0, 0.0, 1.0),
            'J' => drive(0.0, 1.0, 0.0),
            'L' => drive(0.0, -1.0, 0.0),
            'k' | ' ' => drive(0.0, 0.0, 0.0),
            'q' => Key::Scale(1.1),
            'z' => Key::Scale(1.0 / 1.1),
            _ => Key::Ignored,
        }
    }

    /// Scale both speeds, kept within Pepper's limits.
    pub fn scale(&mut self, f: f64) {
        self.linear = (self.linear * f).clamp(0.02, crate::pepper::MAX_VEL_XY);
        self.angular = (self.angular * f).clamp(0.05, crate::pepper::MAX_VEL_THETA);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_drive_turn_strafe_and_scale_within_limits() {
        let mut t = Teleop::default();
        assert_eq!(t.key('i'), Key::Drive(Twist { vx: 0.2, vy: 0.0, wz: 0.0 }));
        assert_eq!(t.key('J'), Key::Drive(Twist { vx: 0.0, vy: 0.2, wz: 0.0 }));
        assert_eq!(t.key('l'), Key::Drive(Twist { vx: 0.0, vy: 0.0, wz: -0.6 }));
        assert_eq!(t.key(' '), Key::Drive(Twist { vx: 0.0, vy: 0.0, wz: 0.0 }));
        assert_eq!(t.key('x'), Key::Ignored);
        for _ in 0..50 {
            t.scale(1.1);
        }
        assert!(t.linear <= crate::pepper::MAX_VEL_XY && t.angular <= crate::pepper::MAX_VEL_THETA);
    }
}
