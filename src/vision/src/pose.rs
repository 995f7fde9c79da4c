//! MoveNet SinglePose Lightning on each detected person: a square crop around
//! the person's box (MoveNet expects one centred person), 192x192 int32 NHWC
//! RGB in, [1, 1, 17, 3] (y, x, score; 0..1 in the crop) out.

use crate::geometry::BBox;
use crate::image::RgbImage;
use crate::skeleton::{Joint, Skeleton};

pub const INPUT: usize = 192;

/// The crop's square in image pixels (may extend past the image: black there).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crop {
    pub x0: f32,
    pub y0: f32,
    pub side: f32,
}

/// Square around the box, 1.25 x its longer side, centred.
pub fn crop_for(b: &BBox) -> Crop {
    let side = (b.width().max(b.height()) * 1.25).max(8.0);
    let (cx, cy) = b.center();
    Crop { x0: cx - side / 2.0, y0: cy - side / 2.0, side }
}

/// The crop resampled (bilinear) to INPUT x INPUT, as int32 NHWC.
pub fn input_tensor(img: &RgbImage, c: &Crop) -> Vec<i32> {
    let mut t = vec![0i32; INPUT * INPUT * 3];
    let step = c.side / INPUT as f32;
    for j in 0..INPUT {
        let fy = c.y0 + (j as f32 + 0.5) * step - 0.5;
        for i in 0..INPUT {
            let fx = c.x0 + (i as f32 + 0.5) * step - 0.5;
            if fx < 0.0 || fy < 0.0 || fx > (img.width - 1) as f32 || fy > (img.height - 1) as f32 {
                continue;
            }
            let (x0, y0) = (fx as usize, fy as usize);
            let (x1, y1) = ((x0 + 1).min(img.width - 1), (y0 + 1).min(img.height - 1));
            let (tx, ty) = (fx - x0 as f32, fy - y0 as f32);
            let (a, b, cc, d) =
                (img.pixel(x0, y0), img.pixel(x1, y0), img.pixel(x0, y1), img.pixel(x1, y1));
            let o = (j * INPUT + i) * 3;
            for k in 0..3 {
                let top = a[k] as f32 * (1.0 - tx) + b[k] as f32 * tx;
                let bot = cc[k] as f32 * (1.0 - tx) + d[k] as f32 * tx;
                t[o + k] = (top * (1.0 - ty) + bot * ty).round() as i32;
            }
        }
    }
    t
}

/// MoveNet's 17 x (y, x, score) to an OpenPose-18 skeleton in image pixels.
pub fn decode(out: &[f32], c: &Crop, min_score: f32) -> Option<Skeleton> {
    if out.len() < 17 * 3 {
        return None;
    }
    let mut kp = [Joint::default(); 17];
    for (i, j) in kp.iter_mut().enumerate() {
        let (y, x, s) = (out[i * 3], out[i * 3 + 1], out[i * 3 + 2]);
        *j = Joint {
            x: c.x0 + x * c.side,
            y: c.y0 + y * c.side,
            score: if s.is_finite() { s } else { 0.0 },
        };
    }
    Some(Skeleton::from_coco17(&kp, min_score))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::{NOSE, R_ANKLE};

    #[test]
    fn crop_and_decode() {
        let b = BBox::new(100.0, 50.0, 140.0, 210.0);
        let c = crop_for(&b);
        assert_eq!(c, Crop { x0: 20.0, y0: 30.0, side: 200.0 });
        let mut img = RgbImage::new(320, 240);
        img.set(120, 130, [255, 255, 255]);
        let t = input_tensor(&img, &c);
        assert_eq!(t.len(), 192 * 192 * 3);
        assert!(t.iter().any(|&v| v > 0) && t.iter().all(|&v| (0..=255).contains(&v)));
        let mut out = vec![0.0f32; 51];
        out[0..3].copy_from_slice(&[0.1, 0.5, 0.9]); // nose
        out[16 * 3..16 * 3 + 3].copy_from_slice(&[0.95, 0.45, 0.2]); // right ankle, weak
        let s = decode(&out, &c, 0.3).unwrap();
        assert_eq!(s.get(NOSE), Some((120.0, 50.0)));
        assert_eq!(s.get(R_ANKLE), None);
        assert!(decode(&out[..10], &c, 0.3).is_none());
    }
}
