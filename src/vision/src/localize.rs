//! Where is the person (Section 3.2.2): the mean depth over a rectangle around
//! the box centre, adaptive to the box size, then the pinhole model of
//! Eq. (3-3)..(3-5) in the depth camera's optical frame.

use nalgebra::{Isometry3, Point3};

use crate::error::{Error, Result};
use crate::geometry::BBox;
use crate::image::DepthImage;

/// fx, fy, cx, cy of a camera (sensor_msgs/CameraInfo K), for its image size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intrinsics {
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    pub width: usize,
    pub height: usize,
}

impl Intrinsics {
    /// From a row-major 3x3 K; refuses a K that cannot project.
    pub fn from_k(k: &[f64], width: usize, height: usize) -> Result<Intrinsics> {
        if k.len() != 9 {
            return Err(Error::Calibration(format!("K has {} values, expected 9", k.len())));
        }
        let i = Intrinsics { fx: k[0], fy: k[4], cx: k[2], cy: k[5], width, height };
        if !(i.fx > 0.0
            && i.fy > 0.0
            && i.fx.is_finite()
            && i.fy.is_finite()
            && i.cx.is_finite()
            && i.cy.is_finite())
        {
            return Err(Error::Calibration(format!(
                "K has focal lengths fx={} fy={}: not a calibrated camera",
                i.fx, i.fy
            )));
        }
        if width == 0 || height == 0 {
            return Err(Error::Calibration("camera_info has a zero image size".into()));
        }
        Ok(i)
    }

    /// A pinhole camera with the given horizontal field of view (degrees).
    pub fn from_fov(width: usize, height: usize, hfov_deg: f64) -> Intrinsics {
        let f = width as f64 / 2.0 / (hfov_deg.to_radians() / 2.0).tan();
        Intrinsics { fx: f, fy: f, cx: width as f64 / 2.0, cy: height as f64 / 2.0, width, height }
    }

    /// Eq. (3-3)..(3-5): pixel (px, py) at depth d to a point in the optical frame
    /// (x right, y down, z forward).
    pub fn deproject(&self, px: f64, py: f64, d: f64) -> Point3<f64> {
        Point3::new((px - self.cx) / self.fx * d, (py - self.cy) / self.fy * d, d)
    }

    /// The inverse: a point in the optical frame to a pixel; None behind the camera.
    pub fn project(&self, p: &Point3<f64>) -> Option<(f64, f64)> {
        (p.z > 1e-6).then(|| (self.fx * p.x / p.z + self.cx, self.fy * p.y / p.z + self.cy))
    }

    /// The same viewing ray in another camera with a parallel optical axis.
    /// The cameras' offset is ignored: Pepper's depth camera sits 3.9 cm left
    /// of, 4.3 cm below and 3.5 cm behind the top colour camera (URDF), so a
    /// person 1.5 m away lands about 8 px right and 8 px higher in the depth
    /// image (320x240) than this mapping says, which keeps the depth window
    /// on the body, and the located point comes out up to 3.9 cm to the left
    /// (the simulated square walk, sim_localization: +2.4 cm on average).
    pub fn to_other(&self, px: f64, py: f64, other: &Intrinsics) -> (f64, f64) {
        // At z = 1 the projection needs no division (and cannot be behind the camera).
        let p = self.deproject(px, py, 1.0);
        (other.fx * p.x + other.cx, other.fy * p.y + other.cy)
    }
}

/// Readings outside this range are no readings (Pepper's depth camera: 0.4-4.5 m usable).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthWindow {
    /// Half-size of the rectangle as a fraction of the box's width and height.
    pub fraction: f64,
    /// Smallest half-size in pixels (tiny boxes still average a few readings).
    pub min_half: usize,
    pub min_range: f32,
    pub max_range: f32,
}

impl Default for DepthWindow {
    fn default() -> Self {
        DepthWindow { fraction: 0.15, min_half: 2, min_range: 0.3, max_range: 8.0 }
    }
}

/// Readings of one surface: sorted readings closer than this to their
/// neighbours belong together (a torso, an arm in front of it).
const SURFACE_GAP: f32 = 0.25;
/// The nearest surface counts as the person when it holds at least this
/// share of the window's readings: a person stands in front of what is
/// behind them, so when the window spills over a close, partly visible
/// person onto the wall behind, the wall may hold most readings but the
/// person is the nearer surface. Below the share a surface is taken as
/// speckle or something small in front (a cup, a chair's edge).
const NEAREST_SHARE: f64 = 0.25;

/// Mean depth over the rectangle around the box centre (box in depth-image
/// pixels), over the readings of the nearest surface that fills at least a
/// quarter of the rectangle (else of the largest one), keeping only those
/// within 0.5 m of that surface's median. The thesis averages the whole
/// rectangle; its corners, or most of it for a close, partly visible person,
/// can fall on the wall behind. None when fewer than 3 valid readings are found.
pub fn box_depth(depth: &DepthImage, bbox: &BBox, w: &DepthWindow) -> Option<(f64, usize)> {
    let (cx, cy) = bbox.center();
    let hx = ((bbox.width() as f64 * w.fraction) as usize).max(w.min_half) as i64;
    let hy = ((bbox.height() as f64 * w.fraction) as usize).max(w.min_half) as i64;
    let (cx, cy) = (cx as i64, cy as i64);
    let mut v = Vec::new();
    for y in (cy - hy).max(0)..=(cy + hy).min(depth.height as i64 - 1) {
        for x in (cx - hx).max(0)..=(cx + hx).min(depth.width as i64 - 1) {
            let d = depth.at(x as usize, y as usize);
            if d.is_finite() && d >= w.min_range && d <= w.max_range {
                v.push(d);
            }
        }
    }
    if v.len() < 3 {
        return None;
    }
    v.sort_by(f32::total_cmp);
    let surface = person_surface(&v);
    let median = surface[surface.len() / 2];
    let kept: Vec<f32> = surface.iter().copied().filter(|d| (d - median).abs() <= 0.5).collect();
    Some((kept.iter().map(|&d| d as f64).sum::<f64>() / kept.len() as f64, kept.len()))
}

/// The readings (sorted, at least 3) of the surface taken as the person:
/// the nearest one with NEAREST_SHARE of them, else the largest.
fn person_surface(sorted: &[f32]) -> &[f32] {
    let mut surfaces = Vec::new();
    let mut start = 0;
    for k in 1..=sorted.len() {
        if k == sorted.len() || sorted[k] - sorted[k - 1] > SURFACE_GAP {
            surfaces.push(&sorted[start..k]);
            start = k;
        }
    }
    let enough = (NEAREST_SHARE * sorted.len() as f64).ceil() as usize;
    surfaces
        .iter()
        .find(|s| s.len() >= enough.max(3))
        .or_else(|| surfaces.iter().max_by_key(|s| s.len()))
        .copied()
        .unwrap_or(sorted)
}

/// The depth camera and where it is: enough to turn a box into a map position.
pub struct DepthView<'a> {
    pub depth: &'a DepthImage,
    pub depth_k: Intrinsics,
    /// The top colour camera's intrinsics (the box is found in its pixels).
    pub top_k: Intrinsics,
    /// Depth optical frame -> map (tf at the image's stamp).
    pub optical_to_map: Isometry3<f64>,
    /// Top colour optical frame -> depth optical frame (Pepper: about 4 cm
    /// apart; identity when the two are taken as one camera).
    pub top_to_depth: Isometry3<f64>,
}

/// A person's position from a box in the top camera: the depth camera sees
/// the box centre's ray at another pixel (it sits a few centimetres away), so
/// the depth is read where the ray's point at the current depth estimate
/// projects, twice over (the second pass moves it by well under a pixel).
/// Returns the point in the depth optical frame, the body radius added.
pub fn locate_in_depth(
    top_box: &BBox,
    v: &DepthView,
    window: &DepthWindow,
    radius: f64,
) -> Option<Point3<f64>> {
    let (cx, cy) = top_box.center();
    let scale = (v.depth_k.fx / v.top_k.fx) as f32;
    let (w, h) = (top_box.width() * scale, top_box.height() * scale);
    let at = |u: f64, vv: f64| {
        BBox::new(u as f32 - w / 2.0, vv as f32 - h / 2.0, u as f32 + w / 2.0, vv as f32 + h / 2.0)
    };
    let ray = v.top_k.deproject(cx as f64, cy as f64, 1.0); // z = 1 in the top frame
    let (mut u, mut vv) = v.top_k.to_other(cx as f64, cy as f64, &v.depth_k);
    let mut d = box_depth(v.depth, &at(u, vv), window)?.0;
    for _ in 0..2 {
        // The depth camera's z is close to the top camera's z: put the point on
        // the top ray at that depth, then see where the depth camera has it.
        let p = v.top_to_depth * Point3::from(ray.coords * d);
        let (nu, nv) = v.depth_k.project(&p)?;
        u = nu;
        vv = nv;
        d = box_depth(v.depth, &at(u, vv), window)?.0;
    }
    let surface = v.depth_k.deproject(u, vv, d);
    Some(surface + surface.coords.normalize() * radius)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion, Vector3};

    #[test]
    fn pinhole_round_trip() {
        let k =
            Intrinsics::from_k(&[300.0, 0.0, 160.0, 0.0, 310.0, 120.0, 0.0, 0.0, 1.0], 320, 240)
                .unwrap();
        let p = k.deproject(220.0, 60.0, 2.0);
        assert!(
            (p.x - 0.4).abs() < 1e-12 && (p.y - (-60.0 / 310.0 * 2.0)).abs() < 1e-12 && p.z == 2.0
        );
        let (u, v) = k.project(&p).unwrap();
        assert!((u - 220.0).abs() < 1e-9 && (v - 60.0).abs() < 1e-9);
        assert!(Intrinsics::from_k(&[0.0; 9], 320, 240).is_err());
        assert!(Intrinsics::from_k(&[1.0; 4], 320, 240).is_err());
        let half =
            Intrinsics::from_k(&[150.0, 0.0, 80.0, 0.0, 155.0, 60.0, 0.0, 0.0, 1.0], 160, 120)
                .unwrap();
        let (u, v) = k.to_other(220.0, 60.0, &half);
        assert!((u - 110.0).abs() < 1e-9 && (v - 30.0).abs() < 1e-9);
    }

    #[test]
    fn box_depth_ignores_background_and_holes() {
        let mut d = DepthImage::new(40, 40);
        for y in 0..40 {
            for x in 0..40 {
                d.data[y * 40 + x] = if (15..25).contains(&x) { 2.0 } else { 4.5 };
            }
        }
        d.data[20 * 40 + 20] = 0.0; // a hole
        d.data[21 * 40 + 20] = f32::NAN;
        let b = BBox::new(14.0, 0.0, 26.0, 40.0);
        let w = DepthWindow { fraction: 0.4, ..DepthWindow::default() };
        let (m, n) = box_depth(&d, &b, &w).unwrap();
        assert_eq!(m, 2.0);
        assert!(n > 10);
        assert!(box_depth(&DepthImage::new(40, 40), &b, &w).is_none());
    }

    #[test]
    fn box_depth_takes_the_near_person_over_the_wall_behind() {
        // A close person, partly out of view, fills a third of the window; the
        // wall 2 m behind fills the rest; a few speckles float in front.
        let mut d = DepthImage::new(30, 30);
        for y in 0..30 {
            for x in 0..30 {
                d.data[y * 30 + x] = if x < 10 { 1.1 + 0.002 * y as f32 } else { 3.1 };
            }
        }
        for k in 0..6 {
            d.data[(3 + 4 * k) * 30 + 20] = 0.45;
        }
        let whole = BBox::new(0.0, 0.0, 30.0, 30.0);
        let w = DepthWindow { fraction: 0.5, ..DepthWindow::default() };
        let (m, n) = box_depth(&d, &whole, &w).unwrap();
        assert!((m - 1.129).abs() < 0.01, "the person at 1.1-1.16 m, not the wall: {m}");
        assert!(n >= 290, "{n}");
        // Under a quarter of the window: the person is taken as not there and the
        // largest surface wins.
        for y in 0..30 {
            for x in 0..30 {
                d.data[y * 30 + x] = if x < 5 { 1.1 } else { 3.1 };
            }
        }
        assert!((box_depth(&d, &whole, &w).unwrap().0 - 3.1).abs() < 1e-6);
    }

    #[test]
    fn locate_in_map_frame() {
        // Optical frame of a camera at (1, 2, 1.1) looking along map +x.
        let rot = UnitQuaternion::from_basis_unchecked(&[
            Vector3::new(0.0, -1.0, 0.0),
            Vector3::new(0.0, 0.0, -1.0),
            Vector3::new(1.0, 0.0, 0.0),
        ]);
        let tf = Isometry3::from_parts(Translation3::new(1.0, 2.0, 1.1), rot);
        let k = Intrinsics::from_fov(320, 240, 57.2);
        let mut d = DepthImage::new(320, 240);
        d.data.iter_mut().for_each(|v| *v = 2.5);
        let b = BBox::new(150.0, 60.0, 170.0, 180.0);
        let v = DepthView {
            depth: &d,
            depth_k: k,
            top_k: k,
            optical_to_map: tf,
            top_to_depth: Isometry3::identity(),
        };
        let p = tf * locate_in_depth(&b, &v, &DepthWindow::default(), 0.0).unwrap();
        assert!(
            (p.x - 3.5).abs() < 1e-9 && (p.y - 2.0).abs() < 1e-9 && (p.z - 1.1).abs() < 1e-9,
            "{p}"
        );
        let p = tf * locate_in_depth(&b, &v, &DepthWindow::default(), 0.15).unwrap();
        assert!((p.x - 3.65).abs() < 1e-9, "{p}");
    }

    #[test]
    fn the_depth_camera_offset_is_taken_into_account() {
        // A flat wall 2 m ahead with a person-sized patch at 1.5 m, seen by a
        // depth camera 5 cm to the right of the colour camera.
        let k = Intrinsics::from_fov(320, 240, 57.2);
        let top_to_depth =
            Isometry3::from_parts(Translation3::new(-0.05, 0.0, 0.0), Default::default());
        let mut depth = DepthImage::new(320, 240);
        for y in 0..240 {
            for x in 0..320 {
                depth.data[y * 320 + x] = 2.0;
            }
        }
        // The person's front at 1.5 m spans x in [-0.2, 0.2] of the colour camera.
        for y in 60..200 {
            for x in 0..320usize {
                let xc = (x as f64 + 0.5 - k.cx) / k.fx * 1.5 + 0.05; // depth pixel -> colour frame x
                if xc.abs() <= 0.2 {
                    depth.data[y * 320 + x] = 1.5;
                }
            }
        }
        let u = |x: f64| (k.fx * x / 1.5 + k.cx) as f32;
        let top_box = BBox::new(u(-0.2), 60.0, u(0.2), 200.0);
        let v = DepthView {
            depth: &depth,
            depth_k: k,
            top_k: k,
            optical_to_map: Isometry3::identity(),
            top_to_depth,
        };
        let p = locate_in_depth(&top_box, &v, &DepthWindow::default(), 0.0).unwrap();
        // In the depth frame the person's centre is 5 cm to the left (x = -0.05).
        assert!((p.z - 1.5).abs() < 1e-6 && (p.x + 0.05).abs() < 0.01, "{p}");
    }
}
