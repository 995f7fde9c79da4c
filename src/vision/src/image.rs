//! Plain image buffers: the heuristics work on these, so they need neither
//! OpenCV nor ROS. Row-major, top-left origin (ROS sensor_msgs/Image convention).

use crate::error::{Error, Result};

/// 8-bit RGB, 3 bytes per pixel.
#[derive(Debug, Clone, PartialEq)]
pub struct RgbImage {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

impl RgbImage {
    pub fn new(width: usize, height: usize) -> RgbImage {
        RgbImage { width, height, data: vec![0; width * height * 3] }
    }

    pub fn from_raw(width: usize, height: usize, data: Vec<u8>) -> Result<RgbImage> {
        if data.len() != width * height * 3 {
            return Err(Error::ImageSize {
                width,
                height,
                needed: width * height * 3,
                got: data.len(),
            });
        }
        Ok(RgbImage { width, height, data })
    }

    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        let i = (y * self.width + x) * 3;
        [self.data[i], self.data[i + 1], self.data[i + 2]]
    }

    pub fn set(&mut self, x: usize, y: usize, c: [u8; 3]) {
        let i = (y * self.width + x) * 3;
        self.data[i..i + 3].copy_from_slice(&c);
    }

    /// Mean colour of the (2r+1)^2 patch around (x, y), clipped to the image;
    /// None when (x, y) is outside. A patch, not one pixel: a single pixel on a
    /// 320x240 camera is mostly noise and seams.
    pub fn mean_patch(&self, x: f32, y: f32, r: i64) -> Option<[u8; 3]> {
        if !(x >= 0.0 && y >= 0.0 && (x as usize) < self.width && (y as usize) < self.height) {
            return None;
        }
        let (cx, cy) = (x as i64, y as i64);
        let mut sum = [0u64; 3];
        let mut n = 0u64;
        for yy in (cy - r).max(0)..=(cy + r).min(self.height as i64 - 1) {
            for xx in (cx - r).max(0)..=(cx + r).min(self.width as i64 - 1) {
                let p = self.pixel(xx as usize, yy as usize);
                for k in 0..3 {
                    sum[k] += p[k] as u64;
                }
                n += 1;
            }
        }
        Some([(sum[0] / n) as u8, (sum[1] / n) as u8, (sum[2] / n) as u8])
    }

    /// Copy of the rectangle [x0, x1) x [y0, y1), clipped to the image.
    pub fn crop(&self, x0: usize, y0: usize, x1: usize, y1: usize) -> RgbImage {
        let (x1, y1) = (x1.min(self.width), y1.min(self.height));
        let (w, h) = (x1.saturating_sub(x0), y1.saturating_sub(y0));
        let mut out = RgbImage::new(w, h);
        for y in 0..h {
            let src = ((y0 + y) * self.width + x0) * 3;
            out.data[y * w * 3..(y + 1) * w * 3].copy_from_slice(&self.data[src..src + w * 3]);
        }
        out
    }

    /// Scaled (keeping the aspect) to fit a `side` x `side` square, placed at its top left on
    /// black, as NHWC RGB 0..255 values (int32 for MultiPose, float for CenterNet); and the
    /// scale (new pixels per old pixel), which alone maps the networks' boxes back.
    pub fn fitted_nhwc<T: From<u8> + Copy + Default>(&self, side: usize) -> (Vec<T>, f32) {
        let scale =
            (side as f32 / self.width.max(1) as f32).min(side as f32 / self.height.max(1) as f32);
        let w = ((self.width as f32 * scale).round() as usize).clamp(1, side);
        let h = ((self.height as f32 * scale).round() as usize).clamp(1, side);
        let small = self.resize(w, h);
        let mut t = vec![T::default(); side * side * 3];
        for y in 0..h {
            for x in 0..w {
                let o = (y * side + x) * 3;
                for (k, v) in small.pixel(x, y).into_iter().enumerate() {
                    t[o + k] = T::from(v);
                }
            }
        }
        (t, scale)
    }

    /// Bilinear resize (used where OpenCV is not worth a copy: small crops).
    pub fn resize(&self, w: usize, h: usize) -> RgbImage {
        let mut out = RgbImage::new(w, h);
        if self.width == 0 || self.height == 0 {
            return out;
        }
        let sx = self.width as f32 / w as f32;
        let sy = self.height as f32 / h as f32;
        for y in 0..h {
            let fy = ((y as f32 + 0.5) * sy - 0.5).clamp(0.0, (self.height - 1) as f32);
            let (y0, ty) = (fy as usize, fy.fract());
            let y1 = (y0 + 1).min(self.height - 1);
            for x in 0..w {
                let fx = ((x as f32 + 0.5) * sx - 0.5).clamp(0.0, (self.width - 1) as f32);
                let (x0, tx) = (fx as usize, fx.fract());
                let x1 = (x0 + 1).min(self.width - 1);
                let (a, b, c, d) = (
                    self.pixel(x0, y0),
                    self.pixel(x1, y0),
                    self.pixel(x0, y1),
                    self.pixel(x1, y1),
                );
                let mut px = [0u8; 3];
                for k in 0..3 {
                    let top = a[k] as f32 * (1.0 - tx) + b[k] as f32 * tx;
                    let bot = c[k] as f32 * (1.0 - tx) + d[k] as f32 * tx;
                    px[k] = (top * (1.0 - ty) + bot * ty).round() as u8;
                }
                out.set(x, y, px);
            }
        }
        out
    }
}

/// Depth in metres, one f32 per pixel; 0 or non-finite means "no reading"
/// (what a 16UC1 zero or a 32FC1 NaN means in ROS depth images).
#[derive(Debug, Clone, PartialEq)]
pub struct DepthImage {
    pub width: usize,
    pub height: usize,
    pub data: Vec<f32>,
}

impl DepthImage {
    pub fn new(width: usize, height: usize) -> DepthImage {
        DepthImage { width, height, data: vec![0.0; width * height] }
    }

    pub fn at(&self, x: usize, y: usize) -> f32 {
        self.data[y * self.width + x]
    }

    /// 16UC1 millimetres (naoqi_driver, OpenNI) to metres.
    pub fn from_u16_mm(width: usize, height: usize, mm: &[u16]) -> DepthImage {
        DepthImage { width, height, data: mm.iter().map(|&v| v as f32 / 1000.0).collect() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patch_mean_and_crop() {
        let mut im = RgbImage::new(4, 3);
        im.set(1, 1, [90, 0, 9]);
        assert_eq!(im.mean_patch(1.2, 1.7, 0), Some([90, 0, 9]));
        assert_eq!(im.mean_patch(1.0, 1.0, 1), Some([10, 0, 1]));
        assert_eq!(im.mean_patch(-1.0, 0.0, 1), None);
        assert_eq!(im.mean_patch(0.0, 3.0, 1), None);
        let c = im.crop(1, 1, 9, 9);
        assert_eq!((c.width, c.height, c.pixel(0, 0)), (3, 2, [90, 0, 9]));
        assert!(RgbImage::from_raw(2, 2, vec![0; 11]).is_err());
    }

    #[test]
    fn resize_keeps_flat_colour() {
        let mut im = RgbImage::new(5, 7);
        for y in 0..7 {
            for x in 0..5 {
                im.set(x, y, [40, 50, 60]);
            }
        }
        let r = im.resize(13, 3);
        assert!(r.data.chunks(3).all(|p| p == [40, 50, 60]));
    }
}
