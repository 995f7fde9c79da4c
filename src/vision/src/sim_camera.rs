//! A simulated Pepper head: the top and bottom colour cameras (320x240 RGB)
//! and the depth camera (320x240, metres) looking at the household map, for
//! testing the perception pipeline end to end without a robot or ROS.
//!
//! Geometry comes from the project's URDF (`catkin_ws/src/considerate/urdf/
//! pepper.urdf`, compiled in and parsed here): every camera's optical frame
//! in base_footprint at zero joint angles, which puts the top camera 1.15 m
//! above the floor looking ahead, the bottom one 1.05 m pitched 40 degrees
//! down and the depth camera 1.11 m, 3.9 cm to the left of the others.
//! Fields of view are Pepper's: 57.2 x 44.3 degrees (colour), 58 x 45 (depth).
//!
//! Rendering is a ray cast per pixel through its centre: occupied (and
//! unknown) cells of the occupancy grid are walls from the floor to
//! `wall_height`, walked with a 2-D DDA; the floor (wooden planks) and the
//! ceiling are planes. People are upright billboards facing the camera,
//! textured with a masked photo crop of a real person scaled to the person's
//! height, feet on the floor (each person may wear an outfit of their own: the
//! same photo with the garment re-tinted, `Sprite::retint`); their depth is
//! the front of an elliptic cylinder around the body centre (a body is not
//! flat: the depth camera sees the chest, some centimetres in front of the
//! centre the ground truth means). The nearest hit wins, so walls hide people behind them. Depth
//! pixels are the z coordinate in the depth optical frame, 0 (no reading)
//! outside the sensor's range. Everything is deterministic: the texture
//! and the sensor noise come from integer hashes.

use std::collections::HashMap;

use considerate_map::OccupancyGrid;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::geometry::BBox;
use crate::image::{DepthImage, RgbImage};
use crate::localize::DepthView;
use crate::localize::Intrinsics;

pub const WIDTH: usize = 320;
pub const HEIGHT: usize = 240;
/// Pepper's head colour cameras (OV5640 at kQVGA): field of view, degrees.
pub const COLOUR_FOV_DEG: (f64, f64) = (57.2, 44.3);
/// Pepper's depth camera (ASUS Xtion-like), degrees.
pub const DEPTH_FOV_DEG: (f64, f64) = (58.0, 45.0);
/// Readings nearer or farther than this are none (0), metres.
pub const DEPTH_RANGE: (f64, f64) = (0.4, 8.0);
pub const WALL_HEIGHT: f64 = 2.5;

/// Axial noise (one standard deviation, metres) of a structured-light depth
/// camera at depth z: 1.2 mm + 1.9 mm (z - 0.4 m)^2, the Kinect model of
/// Nguyen, Izadi and Lovell (3DIMPVT 2012); Pepper's camera is of that kind.
pub fn depth_sigma(z: f64) -> f64 {
    0.0012 + 0.0019 * (z - 0.4).powi(2)
}

/// The project's robot description, the source of the camera frames.
pub const URDF: &str = include_str!("../../../catkin_ws/src/considerate/urdf/pepper.urdf");

// ---------------------------------------------------------------- URDF ----

/// One joint of a URDF: parent link, child link and its origin (the child
/// frame in the parent frame at joint position zero).
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub name: String,
    pub parent: String,
    pub child: String,
    pub origin: Isometry3<f64>,
}

fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find("<!--") {
        out.push_str(&rest[..i]);
        rest = match rest[i..].find("-->") {
            Some(j) => &rest[i + j + 3..],
            None => "",
        };
    }
    out.push_str(rest);
    out
}

/// The value of attribute `name` in the text of one tag.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let mut from = 0;
    while let Some(i) = tag[from..].find(name) {
        let at = from + i;
        let before_ok = at == 0 || tag.as_bytes()[at - 1].is_ascii_whitespace();
        let rest = tag[at + name.len()..].trim_start();
        if before_ok {
            if let Some(rest) = rest.strip_prefix('=') {
                let rest = rest.trim_start();
                let q = rest.chars().next()?;
                if q == '"' || q == '\'' {
                    let end = rest[1..].find(q)?;
                    return Some(&rest[1..1 + end]);
                }
            }
        }
        from = at + name.len();
    }
    None
}

/// The first `<name .../>` or `<name ...>` tag in `body`, as its text.
fn tag<'a>(body: &'a str, name: &str) -> Option<&'a str> {
    let open = format!("<{name}");
    let mut from = 0;
    while let Some(i) = body[from..].find(&open) {
        let at = from + i + open.len();
        if body[at..].starts_with(|c: char| c.is_ascii_whitespace() || c == '/' || c == '>') {
            let end = body[at..].find('>')?;
            return Some(&body[at..at + end]);
        }
        from = at;
    }
    None
}

fn three(s: Option<&str>, what: &str, joint: &str) -> Result<[f64; 3], String> {
    let Some(s) = s else { return Ok([0.0; 3]) };
    let v: Vec<f64> = s
        .split_whitespace()
        .map(|x| x.parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("joint {joint}: {what}={s:?}: {e}"))?;
    match v[..] {
        [a, b, c] if v.iter().all(|x| x.is_finite()) => Ok([a, b, c]),
        _ => Err(format!("joint {joint}: {what}={s:?}: expected three numbers")),
    }
}

/// Every joint of a URDF document (a small reader: joints, their parent,
/// child and origin; comments skipped).
pub fn urdf_joints(text: &str) -> Result<Vec<Joint>, String> {
    let text = strip_comments(text);
    let mut out = Vec::new();
    let mut rest = text.as_str();
    while let Some(i) = rest.find("<joint") {
        rest = &rest[i + 6..];
        if !rest.starts_with(|c: char| c.is_ascii_whitespace()) {
            continue;
        }
        let head_end = rest.find('>').ok_or("URDF: unterminated <joint> tag")?;
        let head = &rest[..head_end];
        let name = attr(head, "name").ok_or("URDF: a joint without a name")?.to_string();
        if head.ends_with('/') {
            return Err(format!("joint {name}: no parent and child"));
        }
        let close = rest.find("</joint>").ok_or_else(|| format!("joint {name}: no </joint>"))?;
        let body = &rest[head_end + 1..close];
        let link = |t: &str| {
            tag(body, t)
                .and_then(|t| attr(t, "link"))
                .map(str::to_string)
                .ok_or_else(|| format!("joint {name}: no <{t} link=...>"))
        };
        let (parent, child) = (link("parent")?, link("child")?);
        let origin = tag(body, "origin");
        let xyz = three(origin.and_then(|o| attr(o, "xyz")), "xyz", &name)?;
        let rpy = three(origin.and_then(|o| attr(o, "rpy")), "rpy", &name)?;
        // URDF rpy: fixed axes x, y, z, i.e. R = Rz(yaw) Ry(pitch) Rx(roll), as nalgebra's.
        let origin = Isometry3::from_parts(
            Translation3::new(xyz[0], xyz[1], xyz[2]),
            UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
        );
        out.push(Joint { name, parent, child, origin });
        rest = &rest[close..];
    }
    Ok(out)
}

/// Pose of `frame` in `root` with every joint at zero, from the URDF text.
pub fn frame_in(text: &str, root: &str, frame: &str) -> Result<Isometry3<f64>, String> {
    let joints = urdf_joints(text)?;
    let by_child: HashMap<&str, &Joint> = joints.iter().map(|j| (j.child.as_str(), j)).collect();
    let mut tf = Isometry3::identity();
    let mut f = frame;
    for _ in 0..joints.len() + 1 {
        if f == root {
            return Ok(tf);
        }
        let j = by_child.get(f).ok_or_else(|| {
            format!("URDF: frame {frame:?} is not below {root:?} (stopped at {f:?})")
        })?;
        tf = j.origin * tf;
        f = &j.parent;
    }
    Err(format!("URDF: a loop above {frame:?}"))
}

// ---------------------------------------------------------------- rig ----

/// A pinhole camera with the given horizontal and vertical fields of view (degrees).
pub fn intrinsics(width: usize, height: usize, fov_deg: (f64, f64)) -> Intrinsics {
    Intrinsics {
        fx: width as f64 / 2.0 / (fov_deg.0.to_radians() / 2.0).tan(),
        fy: height as f64 / 2.0 / (fov_deg.1.to_radians() / 2.0).tan(),
        cx: width as f64 / 2.0,
        cy: height as f64 / 2.0,
        width,
        height,
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub k: Intrinsics,
    /// Optical frame (x right, y down, z forward) -> base_footprint.
    pub optical_in_base: Isometry3<f64>,
}

/// Pepper's three head cameras.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rig {
    pub top: Camera,
    pub bottom: Camera,
    pub depth: Camera,
}

impl Rig {
    /// The camera frames of a URDF (CameraTop/CameraBottom/CameraDepth_optical_frame
    /// below base_footprint) with Pepper's fields of view at 320x240.
    pub fn from_urdf(text: &str) -> Result<Rig, String> {
        let cam = |frame: &str, fov| -> Result<Camera, String> {
            Ok(Camera {
                k: intrinsics(WIDTH, HEIGHT, fov),
                optical_in_base: frame_in(text, "base_footprint", frame)?,
            })
        };
        Ok(Rig {
            top: cam("CameraTop_optical_frame", COLOUR_FOV_DEG)?,
            bottom: cam("CameraBottom_optical_frame", COLOUR_FOV_DEG)?,
            depth: cam("CameraDepth_optical_frame", DEPTH_FOV_DEG)?,
        })
    }

    /// The rig of the project's URDF.
    pub fn pepper() -> Rig {
        Rig::from_urdf(URDF).expect("the compiled-in pepper.urdf has the three camera frames")
    }
}

/// The robot's base_footprint in the map: x, y (metres), yaw (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose2 {
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
}

impl Pose2 {
    pub fn new(x: f64, y: f64, yaw: f64) -> Pose2 {
        Pose2 { x, y, yaw }
    }

    /// base_footprint -> map.
    pub fn isometry(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(self.x, self.y, 0.0),
            UnitQuaternion::from_euler_angles(0.0, 0.0, self.yaw),
        )
    }

    /// A point given in the robot's frame (x ahead, y left) in the map.
    pub fn to_map(&self, ahead: f64, left: f64) -> (f64, f64) {
        let (s, c) = self.yaw.sin_cos();
        (self.x + c * ahead - s * left, self.y + s * ahead + c * left)
    }

    /// A map point in the robot's frame.
    pub fn from_map(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.yaw.sin_cos();
        let (dx, dy) = (x - self.x, y - self.y);
        (c * dx + s * dy, -s * dx + c * dy)
    }
}

// -------------------------------------------------------------- people ----

/// A person's picture: an RGB crop with a mask (true = person) and where the
/// person is in it (rows of the head top and the soles, column of the body axis).
#[derive(Debug, Clone, PartialEq)]
pub struct Sprite {
    pub image: RgbImage,
    pub mask: Vec<bool>,
    pub head_row: f64,
    pub foot_row: f64,
    pub centre_col: f64,
    /// The crop's top-left corner in the photo it was cut from (column, row);
    /// (0, 0) for a made-up sprite.
    pub origin: (usize, usize),
}

/// Where a garment is on a sprite, for dressing one photo's person in other
/// colours: the person's pixels inside `area` (pixels of the photo the sprite
/// was cut from) whose colour has the garment's hue, saturation and
/// brightness. The area leaves out most of what is not the garment (head,
/// legs); the colour test the rest (a hat, skin, gloves, the trousers' top).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Garment {
    pub area: BBox,
    /// HSV hue of the garment, degrees, and how far a pixel's hue may be from it.
    pub hue_deg: f64,
    pub hue_tolerance_deg: f64,
    /// HSV saturation and value (0..1) a garment pixel has at least.
    pub min_saturation: f64,
    pub min_value: f64,
}

/// HSV of an RGB colour: hue in degrees [0, 360), saturation and value in 0..1.
pub fn hsv(c: [u8; 3]) -> (f64, f64, f64) {
    let [r, g, b] = c.map(|v| v as f64 / 255.0);
    let (max, min) = (r.max(g).max(b), r.min(g).min(b));
    let delta = max - min;
    let hue = if delta <= 0.0 {
        0.0
    } else if max == r {
        60.0 * ((g - b) / delta).rem_euclid(6.0)
    } else if max == g {
        60.0 * ((b - r) / delta + 2.0)
    } else {
        60.0 * ((r - g) / delta + 4.0)
    };
    (hue, if max > 0.0 { delta / max } else { 0.0 }, max)
}

/// Rec. 601 luma of an RGB colour (0..255).
pub fn luma(c: [f64; 3]) -> f64 {
    0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]
}

impl Garment {
    /// Whether a colour is the garment's (hue, saturation, value).
    pub fn colour_matches(&self, c: [u8; 3]) -> bool {
        let (h, s, v) = hsv(c);
        let dh = (h - self.hue_deg).rem_euclid(360.0);
        dh.min(360.0 - dh) <= self.hue_tolerance_deg
            && s >= self.min_saturation
            && v >= self.min_value
    }
}

fn dist2(a: [u8; 3], b: [u8; 3]) -> i32 {
    (0..3).map(|k| (a[k] as i32 - b[k] as i32).pow(2)).sum()
}

impl Sprite {
    /// A plain rectangle of one colour (tests).
    pub fn solid(width: usize, height: usize, colour: [u8; 3]) -> Sprite {
        let mut image = RgbImage::new(width, height);
        image.data.chunks_mut(3).for_each(|p| p.copy_from_slice(&colour));
        Sprite {
            image,
            mask: vec![true; width * height],
            head_row: 0.0,
            foot_row: height as f64,
            centre_col: width as f64 / 2.0,
            origin: (0, 0),
        }
    }

    /// The garment's pixels (row-major, as `mask`).
    pub fn garment_mask(&self, g: &Garment) -> Vec<bool> {
        let (w, h) = (self.image.width, self.image.height);
        (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                let (px, py) = ((x + self.origin.0) as f32 + 0.5, (y + self.origin.1) as f32 + 0.5);
                self.mask[i]
                    && px >= g.area.xmin
                    && px < g.area.xmax
                    && py >= g.area.ymin
                    && py < g.area.ymax
                    && g.colour_matches(self.image.pixel(x, y))
            })
            .collect()
    }

    /// The same person with the garment re-tinted to `colour`, its shading
    /// kept: each garment pixel becomes `colour` scaled by the pixel's luma
    /// over the garment's mean luma (clipped to 255), so folds stay darker and
    /// highlights brighter, and the garment's mean is about `colour`. The mask
    /// and everything else are unchanged. Err when no pixel is the garment's.
    pub fn retint(&self, g: &Garment, colour: [u8; 3]) -> Result<Sprite, String> {
        let garment = self.garment_mask(g);
        let lumas: Vec<(usize, f64)> = (0..garment.len())
            .filter(|&i| garment[i])
            .map(|i| {
                let p = &self.image.data[3 * i..3 * i + 3];
                (i, luma([p[0] as f64, p[1] as f64, p[2] as f64]))
            })
            .collect();
        if lumas.is_empty() {
            return Err(format!("no pixel of the sprite is the garment's ({g:?})"));
        }
        let mean = lumas.iter().map(|(_, l)| l).sum::<f64>() / lumas.len() as f64;
        if !(mean > 0.0) {
            return Err("the garment is black: no shading to keep".into());
        }
        let mut out = self.clone();
        for (i, l) in lumas {
            for k in 0..3 {
                out.image.data[3 * i + k] =
                    (colour[k] as f64 * l / mean).round().clamp(0.0, 255.0) as u8;
            }
        }
        Ok(out)
    }

    /// The person in `person` (photo pixels, head top to soles) cut out of a
    /// photo: the box grown by `margin` pixels is cropped; a pixel is
    /// background when its colour is within `threshold` (RGB distance) of a
    /// colour at the crop's left or right edge a few rows around it, or when
    /// it lies in one of the `exclude` boxes (another object touching the
    /// person); holes are filled and the largest connected part kept. The
    /// height is the box's, the body axis the mask's mean column.
    pub fn from_photo(
        photo: &RgbImage,
        person: BBox,
        margin: usize,
        exclude: &[BBox],
        threshold: f64,
    ) -> Result<Sprite, String> {
        let m = margin as f32;
        let x0 = (person.xmin - m).max(0.0) as usize;
        let y0 = (person.ymin - m).max(0.0) as usize;
        let x1 = ((person.xmax + m).ceil() as usize).min(photo.width);
        let y1 = ((person.ymax + m).ceil() as usize).min(photo.height);
        if x1 <= x0 + 4 || y1 <= y0 + 4 {
            return Err(format!(
                "person box {person:?} is empty in a {}x{} photo",
                photo.width, photo.height
            ));
        }
        let image = photo.crop(x0, y0, x1, y1);
        let (w, h) = (image.width, image.height);
        let excluded = |x: usize, y: usize| {
            let (px, py) = ((x + x0) as f32 + 0.5, (y + y0) as f32 + 0.5);
            exclude.iter().any(|b| px >= b.xmin && px < b.xmax && py >= b.ymin && py < b.ymax)
        };
        // Each row's background: the colours at the crop's left and right edges
        // within a few rows (a meadow photo changes with the row: sky, far
        // grass, near grass).
        let t2 = (threshold * threshold) as i32;
        let mut like_border = vec![false; w * h];
        for y in 0..h {
            let mut palette: Vec<[u8; 3]> = Vec::new();
            for yy in y.saturating_sub(4)..(y + 5).min(h) {
                for x in (0..3).chain(w - 3..w) {
                    if !excluded(x, yy) {
                        let p = image.pixel(x, yy);
                        if !palette.iter().any(|q| dist2(*q, p) < 16) {
                            palette.push(p);
                        }
                    }
                }
            }
            for x in 0..w {
                like_border[y * w + x] =
                    excluded(x, y) || palette.iter().any(|q| dist2(*q, image.pixel(x, y)) <= t2);
            }
        }
        // Background: border-like pixels reachable from the border.
        let mut background = vec![false; w * h];
        let mut stack: Vec<usize> = (0..w * h)
            .filter(|&i| {
                (i % w == 0 || i / w == 0 || i % w == w - 1 || i / w == h - 1) && like_border[i]
            })
            .collect();
        stack.iter().for_each(|&i| background[i] = true);
        while let Some(i) = stack.pop() {
            let (x, y) = (i % w, i / w);
            let mut push = |j: usize| {
                if !background[j] && like_border[j] {
                    background[j] = true;
                    stack.push(j);
                }
            };
            if x > 0 {
                push(i - 1);
            }
            if x + 1 < w {
                push(i + 1);
            }
            if y > 0 {
                push(i - w);
            }
            if y + 1 < h {
                push(i + w);
            }
        }
        // The largest 4-connected foreground part.
        let mut label = vec![0u32; w * h];
        let mut best = (0u32, 0usize);
        let mut next = 0u32;
        for s in 0..w * h {
            if background[s] || excluded(s % w, s / w) || label[s] != 0 {
                continue;
            }
            next += 1;
            let mut n = 0usize;
            let mut stack = vec![s];
            label[s] = next;
            while let Some(i) = stack.pop() {
                n += 1;
                let (x, y) = (i % w, i / w);
                for (ok, j) in [
                    (x > 0, i.wrapping_sub(1)),
                    (x + 1 < w, i + 1),
                    (y > 0, i.wrapping_sub(w)),
                    (y + 1 < h, i + w),
                ] {
                    if ok && !background[j] && !excluded(j % w, j / w) && label[j] == 0 {
                        label[j] = next;
                        stack.push(j);
                    }
                }
            }
            if n > best.1 {
                best = (next, n);
            }
        }
        if best.1 < 100 {
            return Err(format!(
                "no person found in {person:?} (largest foreground part {} px)",
                best.1
            ));
        }
        let mask: Vec<bool> = label.iter().map(|&l| l == best.0).collect();
        let count = mask.iter().filter(|&&m| m).count();
        let cols_sum: usize = (0..w * h).filter(|&i| mask[i]).map(|i| i % w).sum();
        // Height from the box (a mask can miss a white hat against the sky);
        // the body axis from the mask (the box also holds a hand held out).
        let (head_row, foot_row) = (person.ymin as f64 - y0 as f64, person.ymax as f64 - y0 as f64);
        let centre_col = cols_sum as f64 / count as f64 + 0.5;
        Ok(Sprite { image, mask, head_row, foot_row, centre_col, origin: (x0, y0) })
    }

    /// Colour at continuous pixel coordinates if the mask says person there.
    fn sample(&self, col: f64, row: f64) -> Option<[f32; 3]> {
        let (w, h) = (self.image.width, self.image.height);
        if !(col >= 0.0 && row >= 0.0 && col < w as f64 && row < h as f64) {
            return None;
        }
        if !self.mask[row as usize * w + col as usize] {
            return None;
        }
        // Bilinear over the person's pixels only (no background fringe).
        let (fx, fy) = ((col - 0.5).max(0.0), (row - 0.5).max(0.0));
        let (x0, y0) = ((fx as usize).min(w - 1), (fy as usize).min(h - 1));
        let (tx, ty) = (fx - x0 as f64, fy - y0 as f64);
        let mut acc = [0.0f64; 3];
        let mut wsum = 0.0;
        for (dx, dy, wt) in [
            (0, 0, (1.0 - tx) * (1.0 - ty)),
            (1, 0, tx * (1.0 - ty)),
            (0, 1, (1.0 - tx) * ty),
            (1, 1, tx * ty),
        ] {
            let (x, y) = ((x0 + dx).min(w - 1), (y0 + dy).min(h - 1));
            if self.mask[y * w + x] && wt > 0.0 {
                let p = self.image.pixel(x, y);
                (0..3).for_each(|k| acc[k] += p[k] as f64 * wt);
                wsum += wt;
            }
        }
        if wsum <= 0.0 {
            let p = self.image.pixel(col as usize, row as usize);
            return Some([p[0] as f32, p[1] as f32, p[2] as f32]);
        }
        Some([(acc[0] / wsum) as f32, (acc[1] / wsum) as f32, (acc[2] / wsum) as f32])
    }
}

/// A standing person: body centre (the ground truth) on the floor, height,
/// and the body's horizontal cross-section as an ellipse (half width across
/// the view, half depth along it) for the depth reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Person {
    pub x: f64,
    pub y: f64,
    pub height: f64,
    pub half_width: f64,
    pub half_depth: f64,
    /// The picture this person wears: an index into `Scene::outfits`; None
    /// (or an index past its end): `Scene::sprite`.
    pub outfit: Option<usize>,
}

impl Person {
    /// An adult 1.70 m tall, 0.40 m across the shoulders, 0.24 m chest depth,
    /// wearing the scene's sprite.
    pub fn at(x: f64, y: f64) -> Person {
        Person { x, y, height: 1.70, half_width: 0.20, half_depth: 0.12, outfit: None }
    }
}

// --------------------------------------------------------------- scene ----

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
        let (dx, dy) = (d.x / g.resolution, d.y / g.resolution);
        let (mut ix, mut iy) = (gx.floor() as i64, gy.floor() as i64);
        if self.solid(ix, iy) {
            return Some((0.0, true));
        }
        let (sx, sy) = (if dx > 0.0 { 1 } else { -1 }, if dy > 0.0 { 1 } else { -1 });
        let inv = |v: f64| if v != 0.0 { 1.0 / v.abs() } else { f64::INFINITY };
        let (ddx, ddy) = (inv(dx), inv(dy));
        let mut tx = if dx > 0.0 {
            (ix as f64 + 1.0 - gx) * ddx
        } else if dx < 0.0 {
            (gx - ix as f64) * ddx
        } else {
            f64::INFINITY
        };
        let mut ty = if dy > 0.0 {
            (iy as f64 + 1.0 - gy) * ddy
        } else if dy < 0.0 {
            (gy - iy as f64) * ddy
        } else {
            f64::INFINITY
        };
        loop {
            let (t, x_face) = if tx < ty {
                ix += sx;
                let t = tx;
                tx += ddx;
                (t, true)
            } else {
                iy += sy;
                let t = ty;
                ty += ddy;
                (t, false)
            };
            if !(t <= t_max) {
                return None;
            }
            if self.solid(ix, iy) {
                return Some((t, x_face));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(r: f64) -> f64 {
        r.to_degrees()
    }

    /// Free 20 m x 20 m room, origin at (-10, -10), walls around.
    fn room() -> OccupancyGrid {
        let mut g = OccupancyGrid::new(400, 400, 0.05, [-10.0, -10.0, 0.0], 0);
        for i in 0..400 {
            for (x, y) in [(i, 0), (i, 399), (0, i), (399, i)] {
                let k = g.index(x, y);
                g.data[k] = 100;
            }
        }
        g
    }

    #[test]
    fn rig_is_the_urdf_and_pepper() {
        let r = Rig::pepper();
        let pos = |c: &Camera| c.optical_in_base.translation.vector;
        // Heights above the floor at zero joint angles.
        assert!((pos(&r.top).z - 1.15).abs() < 0.01, "{}", pos(&r.top));
        assert!((pos(&r.bottom).z - 1.05).abs() < 0.01, "{}", pos(&r.bottom));
        assert!((pos(&r.depth).z - 1.11).abs() < 0.01, "{}", pos(&r.depth));
        assert!((pos(&r.top).z - pos(&r.bottom).z - 0.1).abs() < 0.005);
        // Exactly the URDF's numbers: head at (-0.038, 0, 0.82 + 0.1699), camera joints below it.
        let head = Vector3::new(-0.038, 0.0, 0.82 + 0.1699);
        assert!((pos(&r.top) - head - Vector3::new(0.08601, 0.0, 0.16284)).norm() < 1e-9);
        assert!((pos(&r.bottom) - head - Vector3::new(0.09262, 0.0, 0.06177)).norm() < 1e-9);
        assert!((pos(&r.depth) - head - Vector3::new(0.05138, 0.039, 0.1194)).norm() < 1e-9);
        // Optical axes: z forward (top, depth level; bottom 40 degrees down), x right, y down.
        let axis = |c: &Camera, v: Vector3<f64>| c.optical_in_base.rotation * v;
        for c in [&r.top, &r.depth] {
            assert!((axis(c, Vector3::z()) - Vector3::x()).norm() < 1e-6);
            assert!((axis(c, Vector3::x()) + Vector3::y()).norm() < 1e-6);
            assert!((axis(c, Vector3::y()) + Vector3::z()).norm() < 1e-6);
        }
        let z = axis(&r.bottom, Vector3::z());
        assert!((deg((-z.z).atan2(z.x)) - 40.0).abs() < 0.01, "{z}");
        assert!((axis(&r.bottom, Vector3::x()) + Vector3::y()).norm() < 1e-6);
        // Fields of view.
        let fov =
            |k: &Intrinsics| (deg(2.0 * (k.cx / k.fx).atan()), deg(2.0 * (k.cy / k.fy).atan()));
        let (h, v) = fov(&r.top.k);
        assert!((h - 57.2).abs() < 1e-9 && (v - 44.3).abs() < 1e-9);
        let (h, v) = fov(&r.depth.k);
        assert!((h - 58.0).abs() < 1e-9 && (v - 45.0).abs() < 1e-9);
    }

    #[test]
    fn urdf_reader() {
        let text = r#"<robot><!-- <joint name="ghost"> -->
            <joint name="a" type="fixed"><parent link="root"/><child link="mid"/><origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/></joint>
            <joint name='b' type="revolute"><origin xyz="0 2 0"/><child link="leaf"/><parent link="mid"/></joint></robot>"#;
        let j = urdf_joints(text).unwrap();
        assert_eq!(j.len(), 2);
        let tf = frame_in(text, "root", "leaf").unwrap();
        // leaf at (0, 2) in mid, mid turned 90 degrees: (-2, 0) + (1, 0).
        assert!((tf.translation.vector - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-9, "{tf}");
        assert!(frame_in(text, "root", "nowhere").unwrap_err().contains("not below"));
        assert!(urdf_joints("<joint name=\"x\"><parent link=\"p\"/></joint>")
            .unwrap_err()
            .contains("child"));
        assert!(urdf_joints("<joint name=\"x\"><parent link=\"p\"/><child link=\"c\"/><origin xyz=\"1 2\"/></joint>").is_err());
    }

    #[test]
    fn point_ahead_projects_to_the_centre() {
        let r = Rig::pepper();
        let pose = Pose2::new(1.0, -2.0, 0.7);
        let base = pose.isometry();
        for cam in [&r.top, &r.depth] {
            let tf = base * cam.optical_in_base;
            let c = tf.translation.vector;
            // 2 m ahead of the camera (along the robot's heading) at camera height.
            let ahead = Point3::new(c.x + 2.0 * pose.yaw.cos(), c.y + 2.0 * pose.yaw.sin(), c.z);
            let (u, v) = cam.k.project(&(tf.inverse() * ahead)).unwrap();
            assert!((u - 160.0).abs() < 1e-4 && (v - 120.0).abs() < 1e-4, "({u}, {v})");
        }
        // The bottom camera's centre looks at the floor 1.05 / tan(40 deg) ahead of it.
        let tf = base * r.bottom.optical_in_base;
        let c = tf.translation.vector;
        let ahead = c.z / 40f64.to_radians().tan();
        let floor = Point3::new(c.x + ahead * pose.yaw.cos(), c.y + ahead * pose.yaw.sin(), 0.0);
        let (u, v) = r.bottom.k.project(&(tf.inverse() * floor)).unwrap();
        assert!((u - 160.0).abs() < 1e-4 && (v - 120.0).abs() < 1e-4, "({u}, {v})");
    }

    #[test]
    fn wall_depth_floor_and_ceiling() {
        let mut g = room();
        // A wall across x = 3.0 (cells from x index 260 on).
        for iy in 0..400 {
            for ix in 260..265 {
                let k = g.index(ix, iy);
                g.data[k] = 100;
            }
        }
        let mut scene = Scene::new(g);
        scene.depth_noise = false;
        let r = Rig::pepper();
        let views = scene.render(&r, &Pose2::new(0.0, 0.0, 0.0));
        // The wall face is perpendicular to the optical axis: every pixel on it
        // reads the same z, the wall's distance from the depth camera.
        let want = 3.0 - views.depth_to_map.translation.vector.x;
        let d = &views.depth;
        for (u, v) in [(160, 120), (0, 120), (319, 120), (160, 60), (40, 20)] {
            assert!(
                (d.at(u, v) as f64 - want).abs() < 1e-4,
                "({u}, {v}): {} vs {want}",
                d.at(u, v)
            );
        }
        // The lowest rows see the floor nearer than the wall; nothing beyond the range.
        assert!((d.at(160, 239) as f64) < want - 0.2 && d.at(160, 239) > 0.0);
        assert!(d
            .data
            .iter()
            .all(|&v| v == 0.0 || (DEPTH_RANGE.0 as f32..=DEPTH_RANGE.1 as f32).contains(&v)));
        assert!((scene.free_distance(0.0, 0.0, 0.0, 9.0) - 3.0).abs() < 1e-9);
        // Colour: the wall in the top camera's middle, the floor at the bottom
        // camera's centre, and the image is not flat.
        let (wall, floor) = (views.top.pixel(160, 120), views.bottom.pixel(160, 120));
        assert!(wall[0] > 120 && floor[0] < 220 && floor[0] > floor[2] + 40, "{wall:?} {floor:?}");
        let distinct: std::collections::HashSet<[u8; 3]> =
            views.bottom.data.chunks(3).map(|p| [p[0], p[1], p[2]]).collect();
        assert!(distinct.len() > 200);
        // Deterministic.
        assert_eq!(scene.render(&r, &Pose2::new(0.0, 0.0, 0.0)).top, views.top);
        // With the sensor's noise: millimetres, spread as depth_sigma, unbiased.
        scene.depth_noise = true;
        let noisy = scene.render(&r, &Pose2::new(0.0, 0.0, 0.0)).depth;
        assert_eq!(noisy, scene.render(&r, &Pose2::new(0.0, 0.0, 0.0)).depth);
        let row: Vec<f64> = (0..320).map(|u| noisy.at(u, 120) as f64).collect();
        assert!(row.iter().all(|z| ((z * 1000.0).round() - z * 1000.0).abs() < 1e-3));
        let mean = row.iter().sum::<f64>() / 320.0;
        let sd = (row.iter().map(|z| (z - mean).powi(2)).sum::<f64>() / 319.0).sqrt();
        assert!((mean - want).abs() < 0.002, "{mean} vs {want}");
        assert!(
            (sd / depth_sigma(want) - 1.0).abs() < 0.25,
            "sd {sd}, model {}",
            depth_sigma(want)
        );
    }

    #[test]
    fn person_billboard_size_depth_and_occlusion() {
        let r = Rig::pepper();
        let mut scene = Scene::new(room());
        scene.depth_noise = false;
        scene.sprite = Some(Sprite::solid(40, 170, [200, 30, 40]));
        let pose = Pose2::new(0.0, 0.0, 0.0);
        let top = (pose.isometry() * r.top.optical_in_base).translation.vector;
        let dist = 2.5;
        scene.people = vec![Person::at(top.x + dist, top.y)];
        let views = scene.render(&r, &pose);
        // Head top 0.55 m above the top camera: row cy - fy * 0.55 / 2.5.
        let p = &views.top;
        let red = |c: [u8; 3]| c[0] > 150 && c[1] < 80;
        let head = (0..240).find(|&v| red(p.pixel(160, v))).unwrap() as f64 + 0.5;
        let want = 120.0 - r.top.k.fy * (1.70 - top.z) / dist;
        assert!((head - want).abs() <= 1.0, "head at {head}, expected {want}");
        // 1.70 m / 170 px: 40 px wide is 0.40 m.
        let cols: Vec<usize> = (0..320).filter(|&u| red(p.pixel(u, 110))).collect();
        let width = (cols.len() as f64) * dist / r.top.k.fx;
        assert!((width - 0.40).abs() < 0.02, "{width}");
        // Feet on the floor: in the bottom camera the person's lowest row is
        // where the floor point under the body centre projects.
        let btf = views.bottom_to_map;
        let (_, foot_v) =
            r.bottom.k.project(&(btf.inverse() * Point3::new(top.x + dist, top.y, 0.0))).unwrap();
        let lowest =
            (0..240).rev().find(|&v| red(views.bottom.pixel(160, v))).unwrap() as f64 + 0.5;
        assert!((lowest - foot_v).abs() <= 1.5, "{lowest} vs {foot_v}");
        // Depth: the chest, half the body depth in front of the centre.
        let dz = views.depth.at(160, 100) as f64;
        let depth_cam = views.depth_to_map.translation.vector;
        let centre = top.x + dist - depth_cam.x;
        assert!((dz - (centre - 0.12)).abs() < 0.01, "{dz} vs {}", centre - 0.12);
        // A wall in between hides the person in colour and depth.
        let mut g = room();
        for iy in 190..210 {
            let k = g.index(230, iy);
            g.data[k] = 100;
        }
        scene.grid = g;
        let hidden = scene.render(&r, &pose);
        assert!(!red(hidden.top.pixel(160, 110)));
        assert!((hidden.depth.at(160, 100) as f64) < centre - 0.5);
    }

    #[test]
    fn retint_recolours_the_garment_and_keeps_its_shading() {
        // A 20x40 person: white hat (rows 0..6), a blue jacket with a dark
        // fold (column 10) and a bright highlight (column 4), black trousers
        // (rows 22..40); the mask leaves out column 0.
        let mut s = Sprite::solid(20, 40, [0, 0, 0]);
        s.origin = (100, 50);
        for y in 0..40 {
            for x in 0..20 {
                let c = match (x, y) {
                    (_, 0..=5) => [235, 235, 240],
                    (10, 6..=21) => [2, 40, 120],
                    (4, 6..=21) => [20, 130, 245],
                    (_, 6..=21) => [5, 86, 206],
                    _ => [10, 10, 18],
                };
                s.image.set(x, y, c);
            }
            s.mask[y * 20] = false;
        }
        // The torso rows 3..24 of the sprite, in photo pixels: the hat's lowest
        // rows and the trousers' top are in the area but not of the jacket's hue.
        let g = Garment {
            area: BBox::new(100.0, 53.0, 120.0, 74.0),
            hue_deg: 217.0,
            hue_tolerance_deg: 25.0,
            min_saturation: 0.5,
            min_value: 0.2,
        };
        let jacket = s.garment_mask(&g);
        assert_eq!(jacket.iter().filter(|&&j| j).count(), 19 * 16);
        let red = [200, 30, 40];
        let t = s.retint(&g, red).unwrap();
        assert_eq!(t.mask, s.mask);
        for y in 0..40 {
            for x in 0..20 {
                let (a, b) = (s.image.pixel(x, y), t.image.pixel(x, y));
                if jacket[y * 20 + x] {
                    // Red now, as bright relative to the jacket as before.
                    let (h, sat, _) = hsv(b);
                    assert!(!(10.0..=350.0).contains(&h) && sat > 0.7, "({x}, {y}): {b:?}");
                } else {
                    assert_eq!(a, b, "({x}, {y}) is not the jacket's and must not change");
                }
            }
        }
        let l = |c: [u8; 3]| luma([c[0] as f64, c[1] as f64, c[2] as f64]);
        let (plain, fold, light) =
            (t.image.pixel(7, 12), t.image.pixel(10, 12), t.image.pixel(4, 12));
        assert!(
            l(fold) < 0.6 * l(plain) && l(light) > 1.2 * l(plain),
            "{fold:?} {plain:?} {light:?}"
        );
        let ratio = |a: [u8; 3], b: [u8; 3]| l(a) / l(b);
        assert!(
            (ratio(fold, plain) - ratio(s.image.pixel(10, 12), s.image.pixel(7, 12))).abs() < 0.05
        );
        // The jacket's mean is the colour asked for.
        let n = jacket.iter().filter(|&&j| j).count() as f64;
        for k in 0..3 {
            let mean = (0..800)
                .filter(|&i| jacket[i])
                .map(|i| t.image.data[3 * i + k] as f64)
                .sum::<f64>()
                / n;
            assert!((mean - red[k] as f64).abs() < 3.0, "channel {k}: {mean}");
        }
        // No jacket in the area: an error, not a silent no-op.
        let elsewhere = Garment { area: BBox::new(0.0, 0.0, 50.0, 50.0), ..g };
        assert!(s.retint(&elsewhere, red).is_err());
        // hsv itself.
        assert_eq!(hsv([255, 0, 0]), (0.0, 1.0, 1.0));
        let (h, _, _) = hsv([0, 0, 255]);
        assert!((h - 240.0).abs() < 1e-9);
        let (h, s2, v) = hsv([0, 128, 0]);
        assert!(
            (h - 120.0).abs() < 1e-9 && (s2 - 1.0).abs() < 1e-9 && (v - 128.0 / 255.0).abs() < 1e-9
        );
    }

    #[test]
    fn people_wear_their_own_outfits() {
        let r = Rig::pepper();
        let mut scene = Scene::new(room());
        scene.sprite = Some(Sprite::solid(40, 170, [200, 30, 40]));
        scene.outfits = vec![Sprite::solid(40, 170, [30, 180, 50])];
        let pose = Pose2::new(0.0, 0.0, 0.0);
        let mut green = Person::at(2.5, 0.6);
        green.outfit = Some(0);
        let mut lost = Person::at(2.5, -0.6);
        lost.outfit = Some(7); // no such outfit: the scene's sprite
        scene.people = vec![green, lost];
        let top = scene.render(&r, &pose).top;
        let tf = pose.isometry() * r.top.optical_in_base;
        let at = |x: f64, y: f64| {
            let (u, v) = r.top.k.project(&(tf.inverse() * Point3::new(x, y, 1.2))).unwrap();
            top.pixel(u as usize, v as usize)
        };
        let (g, red) = (at(2.5, 0.6), at(2.5, -0.6));
        assert!(g[1] > 150 && g[0] < 60, "{g:?}");
        assert!(red[0] > 170 && red[1] < 60, "{red:?}");
    }

    #[test]
    fn sprite_from_photo_masks_the_background() {
        // A 60x100 grassy photo with a 10x40 blue person and a black "dog" touching it.
        let mut photo = RgbImage::new(60, 100);
        for y in 0..100 {
            for x in 0..60 {
                let g = (190 + (x * 7 + y * 3) % 20) as u8;
                photo.set(x, y, [g, g - 30, 110]);
            }
        }
        for y in 30..70 {
            for x in 25..35 {
                photo.set(x, y, [30, 90, 220]);
            }
        }
        for y in 60..70 {
            for x in 15..25 {
                photo.set(x, y, [10, 10, 10]);
            }
        }
        let s = Sprite::from_photo(
            &photo,
            BBox::new(22.0, 30.0, 38.0, 70.0),
            4,
            &[BBox::new(0.0, 55.0, 25.0, 80.0)],
            40.0,
        )
        .unwrap();
        assert_eq!((s.head_row, s.foot_row), (4.0, 44.0));
        assert!((s.centre_col - 12.0).abs() < 1e-9, "{}", s.centre_col);
        let fg = s.mask.iter().filter(|&&m| m).count();
        assert_eq!(fg, 400);
        assert!(Sprite::from_photo(&photo, BBox::new(0.0, 0.0, 2.0, 2.0), 0, &[], 40.0).is_err());
    }
}
