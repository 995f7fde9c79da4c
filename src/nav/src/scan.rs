//! A planar laser scan laid out like sensor_msgs/LaserScan, in the robot's base frame.

#[derive(Debug, Clone, PartialEq)]
pub struct LaserScan {
    pub angle_min: f64,
    pub angle_increment: f64,
    pub range_min: f64,
    pub range_max: f64,
    /// metres; +inf: nothing within range (REP 117); negative or NaN: no reading (naoqi's
    /// blanks are -1.0)
    pub ranges: Vec<f32>,
}

/// What one beam says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Beam {
    /// an obstacle at this range
    Hit(f64),
    /// free up to at least range_max
    NoReturn,
    /// no information (blank, NaN, below range_min)
    Invalid,
}

impl LaserScan {
    pub fn angle(&self, i: usize) -> f64 {
        self.angle_min + i as f64 * self.angle_increment
    }

    pub fn beam(&self, i: usize) -> Beam {
        let r = self.ranges[i];
        if r.is_nan() || r < 0.0 || (r as f64) < self.range_min {
            Beam::Invalid
        } else if r.is_infinite() || r as f64 >= self.range_max {
            Beam::NoReturn
        } else {
            Beam::Hit(r as f64)
        }
    }

    /// Angles and readings of every beam.
    pub fn beams(&self) -> impl Iterator<Item = (f64, Beam)> + '_ {
        (0..self.ranges.len()).map(|i| (self.angle(i), self.beam(i)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classifies_beams() {
        let s = LaserScan {
            angle_min: -1.0,
            angle_increment: 0.5,
            range_min: 0.1,
            range_max: 3.0,
            ranges: vec![1.0, -1.0, f32::INFINITY, 0.05, f32::NAN, 3.0],
        };
        let b: Vec<Beam> = s.beams().map(|(_, b)| b).collect();
        assert_eq!(
            b,
            [
                Beam::Hit(1.0),
                Beam::Invalid,
                Beam::NoReturn,
                Beam::Invalid,
                Beam::Invalid,
                Beam::NoReturn
            ]
        );
        assert_eq!(s.angle(4), 1.0);
    }
}
