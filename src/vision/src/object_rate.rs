//! When the object detector must run again. With a people model that needs no detector
//! (MultiPose), objects (cups, books, the TV: what activity recognition reasons about) are
//! looked for at a lower rate: on a frame that differs from the one they were last found on,
//! or once `every` frames have passed since. A still scene keeps its objects; people are
//! seen on every frame regardless.

use crate::image::RgbImage;

/// The frame reduced to this many cells a side for the change test.
const THUMB: usize = 16;

#[derive(Debug, Clone, PartialEq)]
pub struct ObjectRate {
    /// at most this many frames between two object passes (1: every frame)
    pub every: usize,
    /// a mean change of the thumbnail's grey levels above this (0..255) is a new scene
    pub change: f32,
    since: usize,
    last: Option<Vec<f32>>,
}

impl ObjectRate {
    pub fn new(every: usize, change: f32) -> Self {
        ObjectRate { every: every.max(1), change, since: 0, last: None }
    }

    /// Whether `img` needs an object pass; counts the frame.
    pub fn due(&mut self, img: &RgbImage) -> bool {
        let thumb = thumbnail(img);
        let changed = self.last.as_ref().is_none_or(|last| {
            last.len() != thumb.len()
                || last.iter().zip(&thumb).map(|(a, b)| (a - b).abs()).sum::<f32>()
                    / thumb.len() as f32
                    > self.change
        });
        self.since += 1;
        if changed || self.since >= self.every {
            self.since = 0;
            self.last = Some(thumb);
            return true;
        }
        false
    }
}

/// Mean grey level of each of THUMB x THUMB cells.
fn thumbnail(img: &RgbImage) -> Vec<f32> {
    let mut sum = vec![0.0f32; THUMB * THUMB];
    let mut n = vec![0u32; THUMB * THUMB];
    for y in 0..img.height {
        let cy = y * THUMB / img.height.max(1);
        for x in (0..img.width).step_by(2) {
            let cx = x * THUMB / img.width.max(1);
            let p = img.pixel(x, y);
            sum[cy * THUMB + cx] += (p[0] as f32 + p[1] as f32 + p[2] as f32) / 3.0;
            n[cy * THUMB + cx] += 1;
        }
    }
    sum.iter().zip(&n).map(|(s, &k)| if k > 0 { s / k as f32 } else { 0.0 }).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey(v: u8) -> RgbImage {
        let mut img = RgbImage::new(64, 48);
        img.data.iter_mut().for_each(|p| *p = v);
        img
    }

    #[test]
    fn a_still_scene_is_looked_at_every_nth_frame() {
        let mut r = ObjectRate::new(4, 6.0);
        let img = grey(100);
        let due: Vec<bool> = (0..9).map(|_| r.due(&img)).collect();
        assert_eq!(due, [true, false, false, false, true, false, false, false, true]);
    }

    #[test]
    fn a_changed_scene_is_looked_at_at_once() {
        let mut r = ObjectRate::new(10, 6.0);
        assert!(r.due(&grey(100)));
        assert!(!r.due(&grey(103)), "noise-sized change");
        assert!(r.due(&grey(120)), "a new scene");
        assert!(!r.due(&grey(120)));
        let mut one_in_every = ObjectRate::new(1, 6.0);
        assert!(one_in_every.due(&grey(1)) && one_in_every.due(&grey(1)));
    }
}
