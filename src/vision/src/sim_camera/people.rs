//! People in the simulated room: photo sprites (masked crops of real people), their
//! outfits (a garment re-tinted, its shading kept) and where they stand.

use crate::error::{Error, Result};
use crate::geometry::BBox;
use crate::image::RgbImage;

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
    pub fn retint(&self, g: &Garment, colour: [u8; 3]) -> Result<Sprite> {
        let garment = self.garment_mask(g);
        let lumas: Vec<(usize, f64)> = (0..garment.len())
            .filter(|&i| garment[i])
            .map(|i| {
                let p = &self.image.data[3 * i..3 * i + 3];
                (i, luma([p[0] as f64, p[1] as f64, p[2] as f64]))
            })
            .collect();
        if lumas.is_empty() {
            return Err(Error::Sprite(format!("no pixel of the sprite is the garment's ({g:?})")));
        }
        let mean = lumas.iter().map(|(_, l)| l).sum::<f64>() / lumas.len() as f64;
        if !(mean > 0.0) {
            return Err(Error::Sprite("the garment is black: no shading to keep".into()));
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
    ) -> Result<Sprite> {
        let m = margin as f32;
        let x0 = (person.xmin - m).max(0.0) as usize;
        let y0 = (person.ymin - m).max(0.0) as usize;
        let x1 = ((person.xmax + m).ceil() as usize).min(photo.width);
        let y1 = ((person.ymax + m).ceil() as usize).min(photo.height);
        if x1 <= x0 + 4 || y1 <= y0 + 4 {
            return Err(Error::Sprite(format!(
                "person box {person:?} is empty in a {}x{} photo",
                photo.width, photo.height
            )));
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
            return Err(Error::Sprite(format!(
                "no person found in {person:?} (largest foreground part {} px)",
                best.1
            )));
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
    pub(super) fn sample(&self, col: f64, row: f64) -> Option<[f32; 3]> {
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
