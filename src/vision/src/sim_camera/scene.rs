//! The ray caster: walls of the occupancy grid, floor and ceiling planes, and people as
//! textured billboards with an elliptic body for depth; what the head cameras see.

use super::*;

use considerate_map::raycast::GridRay;
use considerate_map::OccupancyGrid;
use nalgebra::{Isometry3, Point3, Vector3};

use crate::image::{DepthImage, RgbImage};
use crate::localize::DepthView;
use crate::localize::Intrinsics;

pub struct Scene {
    pub grid: OccupancyGrid,
    pub wall_height: f64,
    /// The picture every person without an outfit wears; None draws them not.
    pub sprite: Option<Sprite>,
    /// Pictures people wear by index (`Person::outfit`): the same photo
    /// re-tinted per person (`Sprite::retint`), say.
    pub outfits: Vec<Sprite>,
    pub people: Vec<Person>,
    /// Gaussian depth noise (`depth_sigma`) and millimetre steps (16UC1) on
    /// the depth image; the noise differs per view (seeded by the pose and
    /// the people), a view rendered twice is the same.
    pub depth_noise: bool,
}

/// What the head cameras see from one pose.
#[derive(Debug, Clone)]
pub struct Views {
    pub top: RgbImage,
    pub bottom: RgbImage,
    pub depth: DepthImage,
    pub top_k: Intrinsics,
    pub bottom_k: Intrinsics,
    pub depth_k: Intrinsics,
    /// Optical frame -> map of each camera.
    pub top_to_map: Isometry3<f64>,
    pub bottom_to_map: Isometry3<f64>,
    pub depth_to_map: Isometry3<f64>,
}

impl Views {
    /// What `Perception::process` needs to locate people.
    pub fn depth_view(&self) -> DepthView<'_> {
        DepthView {
            depth: &self.depth,
            depth_k: self.depth_k,
            top_k: self.top_k,
            optical_to_map: self.depth_to_map,
            top_to_depth: self.depth_to_map.inverse() * self.top_to_map,
        }
    }
}

fn hash(a: i64, b: i64, c: i64) -> u64 {
    let mut z = (a as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (b as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ (c as u64).wrapping_mul(0x1656_67B1_9E37_79F9);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn unit(h: u64) -> f64 {
    (h >> 11) as f64 / (1u64 << 53) as f64
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Surface {
    Floor,
    Ceiling,
    /// A wall face; `x_face`: its normal is along map x.
    Wall {
        x_face: bool,
    },
    Person([f32; 3]),
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Hit {
    /// Ray parameter: with the ray direction's optical z = 1 this is the
    /// depth along the optical axis.
    t: f64,
    surface: Surface,
}

impl Scene {
    pub fn new(grid: OccupancyGrid) -> Scene {
        Scene {
            grid,
            wall_height: WALL_HEIGHT,
            sprite: None,
            outfits: Vec::new(),
            people: Vec::new(),
            depth_noise: true,
        }
    }

    /// Occupied, unknown or outside the grid: something the camera cannot see through.
    pub fn solid(&self, ix: i64, iy: i64) -> bool {
        match self.grid.get(ix, iy) {
            Some(v) => !(0..50).contains(&v),
            None => true,
        }
    }

    /// Free distance from (x, y) along `yaw` through the grid (metres, up to `max`).
    pub fn free_distance(&self, x: f64, y: f64, yaw: f64, max: f64) -> f64 {
        let o = Point3::new(x, y, 1.0);
        let d = Vector3::new(yaw.cos(), yaw.sin(), 0.0);
        self.wall(&o, &d, max).map_or(max, |(t, _)| t)
    }

    /// First wall cell along the ray's horizontal projection before `t_max`.
    fn wall(&self, o: &Point3<f64>, d: &Vector3<f64>, t_max: f64) -> Option<(f64, bool)> {
        let g = &self.grid;
        let (gx, gy) = ((o.x - g.origin[0]) / g.resolution, (o.y - g.origin[1]) / g.resolution);
        let mut ray = GridRay::new(gx, gy, d.x / g.resolution, d.y / g.resolution);
        let (ix, iy) = ray.cell();
        if self.solid(ix, iy) {
            return Some((0.0, true));
        }
        loop {
            let c = ray.advance();
            if !(c.t <= t_max) {
                return None;
            }
            if self.solid(c.cell.0, c.cell.1) {
                return Some((c.t, c.x_face));
            }
        }
    }

    /// The person billboard (sprite on the vertical plane through the body
    /// centre, facing the camera at `o`) along the ray, and where the depth
    /// camera would read that body: the front of its elliptic cross-section.
    fn person(
        &self,
        p: &Person,
        sprite: &Sprite,
        o: &Point3<f64>,
        d: &Vector3<f64>,
    ) -> Option<(f64, [f32; 3])> {
        let (vx, vy) = (p.x - o.x, p.y - o.y);
        let range = vx.hypot(vy);
        if range < 1e-6 {
            return None;
        }
        let n = (vx / range, vy / range); // away from the camera
        let l = (-n.1, n.0); // the camera's left
        let dn = d.x * n.0 + d.y * n.1;
        if dn <= 1e-9 {
            return None;
        }
        let t_plane = range / dn;
        let hit = o + d * t_plane;
        if hit.z < 0.0 || hit.z > p.height {
            return None;
        }
        let s = (hit.x - p.x) * l.0 + (hit.y - p.y) * l.1;
        let scale = (sprite.foot_row - sprite.head_row) / p.height; // sprite px per metre
        let colour =
            sprite.sample(sprite.centre_col - s * scale, sprite.foot_row - hit.z * scale)?;
        // The ray against the ellipse (s/a)^2 + (q/b)^2 = 1, q along n from the centre.
        let (os, oq) =
            ((o.x - p.x) * l.0 + (o.y - p.y) * l.1, (o.x - p.x) * n.0 + (o.y - p.y) * n.1);
        let (ds, dq) = (d.x * l.0 + d.y * l.1, dn);
        let (a2, b2) = (p.half_width * p.half_width, p.half_depth * p.half_depth);
        let qa = ds * ds / a2 + dq * dq / b2;
        let qb = 2.0 * (os * ds / a2 + oq * dq / b2);
        let qc = os * os / a2 + oq * oq / b2 - 1.0;
        let disc = qb * qb - 4.0 * qa * qc;
        let t = if disc > 0.0 {
            let t0 = (-qb - disc.sqrt()) / (2.0 * qa);
            if t0 > 0.0 && t0 < t_plane {
                t0
            } else {
                t_plane
            }
        } else {
            t_plane // an arm or the hair beyond the ellipse: at the plane
        };
        Some((t, colour))
    }

    fn trace(&self, o: &Point3<f64>, d: &Vector3<f64>) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        if d.z < 0.0 {
            best = Some(Hit { t: -o.z / d.z, surface: Surface::Floor });
        } else if d.z > 0.0 {
            best = Some(Hit { t: (self.wall_height - o.z) / d.z, surface: Surface::Ceiling });
        }
        let t_max = best.map_or(1e3, |h| h.t);
        if let Some((t, x_face)) = self.wall(o, d, t_max) {
            best = Some(Hit { t, surface: Surface::Wall { x_face } });
        }
        for p in &self.people {
            let Some(sprite) = p.outfit.and_then(|i| self.outfits.get(i)).or(self.sprite.as_ref())
            else {
                continue;
            };
            if let Some((t, c)) = self.person(p, sprite, o, d) {
                if best.is_none_or(|b| t < b.t) {
                    best = Some(Hit { t, surface: Surface::Person(c) });
                }
            }
        }
        best
    }

    fn shade(&self, hit: &Hit, o: &Point3<f64>, d: &Vector3<f64>) -> [f32; 3] {
        let q = o + d * hit.t;
        let range = (d * hit.t).norm();
        let fade = 1.0 / (1.0 + 0.06 * range);
        let c: [f64; 3] = match hit.surface {
            Surface::Person(c) => return c,
            Surface::Floor => {
                // Planks 0.14 m wide along map x, 1.1 m long, staggered.
                let j = (q.y / 0.14).floor();
                let k = ((q.x + j * 0.37) / 1.1).floor();
                let shade = 0.8 + 0.35 * unit(hash(j as i64, k as i64, 1));
                let (fy, fx) = (q.y / 0.14 - j, (q.x + j * 0.37) / 1.1 - k);
                let seam = if fy < 0.06 || fx < 0.01 { 0.7 } else { 1.0 };
                let grain = 1.0 + 0.05 * (q.x * 23.0 + 3.0 * (q.y * 7.0).sin()).sin();
                let f = shade * seam * grain * (0.55 + 0.45 * fade);
                [165.0 * f, 118.0 * f, 78.0 * f]
            }
            Surface::Ceiling => {
                let f = 0.85 + 0.15 * fade;
                [238.0 * f, 236.0 * f, 230.0 * f]
            }
            Surface::Wall { x_face } => {
                if q.z < 0.09 {
                    let f = if x_face { 0.85 } else { 1.0 };
                    [120.0 * f, 92.0 * f, 70.0 * f]
                } else {
                    let along = if x_face { q.y } else { q.x };
                    let stripe = if (along / 0.25).rem_euclid(1.0) < 0.5 { 1.0 } else { 0.95 };
                    let f = (if x_face { 0.82 } else { 1.0 })
                        * stripe
                        * (0.88 + 0.12 * (q.z / self.wall_height))
                        * (0.6 + 0.4 * fade);
                    [228.0 * f, 218.0 * f, 196.0 * f]
                }
            }
        };
        [c[0] as f32, c[1] as f32, c[2] as f32]
    }

    /// The ray through the centre of pixel (u, v) of a camera at `tf`
    /// (optical -> map), scaled so that its optical z is 1.
    fn ray(k: &Intrinsics, tf: &Isometry3<f64>, u: usize, v: usize) -> (Point3<f64>, Vector3<f64>) {
        let dir = Vector3::new((u as f64 + 0.5 - k.cx) / k.fx, (v as f64 + 0.5 - k.cy) / k.fy, 1.0);
        (Point3::from(tf.translation.vector), tf.rotation * dir)
    }

    /// Colour image of a camera at `tf` (optical -> map); `seed` varies the sensor noise.
    pub fn render_colour(&self, k: &Intrinsics, tf: &Isometry3<f64>, seed: i64) -> RgbImage {
        let mut img = RgbImage::new(k.width, k.height);
        for v in 0..k.height {
            for u in 0..k.width {
                let (o, d) = Scene::ray(k, tf, u, v);
                let c = match self.trace(&o, &d) {
                    Some(h) => self.shade(&h, &o, &d),
                    None => [0.0; 3],
                };
                let h = hash(u as i64, v as i64, seed);
                let mut px = [0u8; 3];
                for (i, ch) in px.iter_mut().enumerate() {
                    let noise = (unit(h.rotate_left(17 * i as u32)) - 0.5) * 6.0;
                    *ch = (c[i] as f64 + noise).round().clamp(0.0, 255.0) as u8;
                }
                img.set(u, v, px);
            }
        }
        img
    }

    /// Depth image (z in the optical frame, metres; 0 outside DEPTH_RANGE).
    pub fn render_depth(&self, k: &Intrinsics, tf: &Isometry3<f64>, seed: i64) -> DepthImage {
        let mut img = DepthImage::new(k.width, k.height);
        for v in 0..k.height {
            for u in 0..k.width {
                let (o, d) = Scene::ray(k, tf, u, v);
                if let Some(h) = self.trace(&o, &d) {
                    let mut z = h.t;
                    if self.depth_noise {
                        // Box-Muller from two hashed uniforms, then millimetres.
                        let r = hash(u as i64, v as i64, seed);
                        let (a, b) = (unit(r).max(1e-12), unit(r.rotate_left(29)));
                        z += depth_sigma(z)
                            * (-2.0 * a.ln()).sqrt()
                            * (std::f64::consts::TAU * b).cos();
                        z = (z * 1000.0).round() / 1000.0;
                    }
                    if z >= DEPTH_RANGE.0 && z <= DEPTH_RANGE.1 {
                        img.data[v * k.width + u] = z as f32;
                    }
                }
            }
        }
        img
    }

    /// A number that differs between views (pose, people) for the noise.
    fn view_seed(&self, pose: &Pose2) -> i64 {
        let mut h =
            hash(pose.x.to_bits() as i64, pose.y.to_bits() as i64, pose.yaw.to_bits() as i64);
        for p in &self.people {
            h = hash(h as i64, p.x.to_bits() as i64, p.y.to_bits() as i64);
        }
        (h >> 8) as i64
    }

    /// The three head cameras with the robot's base_footprint at `pose`.
    pub fn render(&self, rig: &Rig, pose: &Pose2) -> Views {
        let base = pose.isometry();
        let (top_to_map, bottom_to_map, depth_to_map) = (
            base * rig.top.optical_in_base,
            base * rig.bottom.optical_in_base,
            base * rig.depth.optical_in_base,
        );
        let seed = self.view_seed(pose);
        Views {
            top: self.render_colour(&rig.top.k, &top_to_map, seed.wrapping_add(1)),
            bottom: self.render_colour(&rig.bottom.k, &bottom_to_map, seed.wrapping_add(2)),
            depth: self.render_depth(&rig.depth.k, &depth_to_map, seed.wrapping_add(3)),
            top_k: rig.top.k,
            bottom_k: rig.bottom.k,
            depth_k: rig.depth.k,
            top_to_map,
            bottom_to_map,
            depth_to_map,
        }
    }
}

/// The depth image as 8-bit grey (near bright, no reading black) for looking at.
pub fn depth_to_grey(d: &DepthImage, max: f32) -> RgbImage {
    let mut img = RgbImage::new(d.width, d.height);
    for (i, &v) in d.data.iter().enumerate() {
        let g = if v > 0.0 && v.is_finite() {
            (255.0 * (1.0 - (v / max).min(1.0)) + 20.0).min(255.0) as u8
        } else {
            0
        };
        img.data[i * 3..i * 3 + 3].copy_from_slice(&[g, g, g]);
    }
    img
}
