//! A ray-caster shaped like Pepper's laser as naoqi_driver publishes it: 61 beams over
//! +-2.0944 rad with `angle_increment = (angle_max - angle_min) / beams` (naoqi's formula),
//! ranges 0.1-3.0 m, and two blocks of 8 blank beams (-1.0) between the right, front and
//! left lasers. More beams and no blanks give a denser laser for comparisons.
use crate::geometry::Pose2D;
use crate::pepper;
use crate::rng::Rng;
use crate::scan::LaserScan;
use crate::sim::obstacles::Shape;
use crate::sim::world::StaticWorld;

#[derive(Debug, Clone, PartialEq)]
pub struct LaserParams {
    pub beams: usize,
    pub angle_min: f64,
    pub angle_max: f64,
    pub range_min: f64,
    pub range_max: f64,
    /// blank naoqi's two gaps (only meaningful with 61 beams)
    pub naoqi_blanks: bool,
    /// Gaussian range noise, m
    pub range_noise: f64,
}

impl Default for LaserParams {
    fn default() -> Self {
        LaserParams {
            beams: pepper::LASER_BEAMS,
            angle_min: pepper::LASER_ANGLE_MIN,
            angle_max: pepper::LASER_ANGLE_MAX,
            range_min: pepper::LASER_RANGE_MIN,
            range_max: pepper::LASER_RANGE_MAX,
            naoqi_blanks: true,
            range_noise: 0.02,
        }
    }
}

impl LaserParams {
    /// A laser over the same field of view with `beams` beams and no blanks.
    pub fn dense(beams: usize) -> Self {
        LaserParams { beams, naoqi_blanks: false, ..Self::default() }
    }

    pub fn angle_increment(&self) -> f64 {
        (self.angle_max - self.angle_min) / self.beams as f64
    }

    fn is_blank(&self, i: usize) -> bool {
        self.naoqi_blanks
            && self.beams == pepper::LASER_BEAMS
            && pepper::LASER_BLANKS.iter().any(|r| r.contains(&i))
    }
}

/// Cast every beam from `pose` (the laser sits at base_footprint, as naoqi reports it).
pub fn cast(
    params: &LaserParams,
    world: &StaticWorld,
    obstacles: &[Shape],
    pose: &Pose2D,
    rng: &mut Rng,
) -> LaserScan {
    let inc = params.angle_increment();
    let ranges = (0..params.beams)
        .map(|i| {
            if params.is_blank(i) {
                return pepper::LASER_BLANK_VALUE;
            }
            let a = pose.theta + params.angle_min + i as f64 * inc;
            let (dx, dy) = (a.cos(), a.sin());
            let mut r = world.raycast(pose.x, pose.y, a, params.range_max).unwrap_or(f64::INFINITY);
            for o in obstacles {
                if let Some(t) = o.ray(pose.x, pose.y, dx, dy) {
                    r = r.min(t);
                }
            }
            if r.is_finite() {
                r += rng.gaussian(params.range_noise);
            }
            if r >= params.range_max {
                f32::INFINITY
            } else {
                r.max(params.range_min) as f32
            }
        })
        .collect();
    LaserScan {
        angle_min: params.angle_min,
        angle_increment: inc,
        range_min: params.range_min,
        range_max: params.range_max,
        ranges,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scan::Beam;
    use considerate_map::OccupancyGrid;

    #[test]
    fn pepper_shape_with_blanks() {
        let mut g = OccupancyGrid::new(100, 100, 0.05, [-2.5, -2.5, 0.0], 0);
        for y in 0..100 {
            let i = g.index(70, y); // wall at x = 1.0 .. 1.05
            g.data[i] = 100;
        }
        let w = StaticWorld::from_grid(&g);
        let p = LaserParams { range_noise: 0.0, ..LaserParams::default() };
        let s = cast(&p, &w, &[], &Pose2D::default(), &mut Rng::new(1));
        assert_eq!(s.ranges.len(), 61);
        assert!((s.angle_increment - 2.0 * 2.0944 / 61.0).abs() < 1e-12);
        let blanks: Vec<usize> = (0..61).filter(|&i| s.ranges[i] == -1.0).collect();
        assert_eq!(blanks, (15..23).chain(38..46).collect::<Vec<_>>());
        // the front beam (index 30, angle ~0.034 rad) sees the wall at ~1.0 m
        match s.beam(30) {
            Beam::Hit(r) => assert!((r - 1.0 / s.angle(30).cos()).abs() < 1e-6, "{r}"),
            b => panic!("{b:?}"),
        }
        // the rightmost beams look backwards: nothing within 3 m inside this grid
        assert_eq!(s.beam(0), Beam::NoReturn);
        // an obstacle in front shortens the front beams
        let o = [Shape::Circle { x: 0.5, y: 0.0, radius: 0.1 }];
        let s2 = cast(&p, &w, &o, &Pose2D::default(), &mut Rng::new(1));
        assert!(s2.ranges[30] < 0.45);
        let dense = cast(
            &LaserParams { range_noise: 0.0, ..LaserParams::dense(240) },
            &w,
            &[],
            &Pose2D::default(),
            &mut Rng::new(1),
        );
        assert_eq!(dense.ranges.len(), 240);
        assert!(dense.ranges.iter().all(|&r| r > 0.0));
    }
}
