//! SinglePose's second look at a person kept while the person's pixels stay as they were: a
//! camera watching a still scene (someone reading on the sofa) sends the same crop frame
//! after frame, and SinglePose on the same pixels gives the same keypoints. A crop is the same
//! when it is at about the same place and, over a square a little larger than the crop, no
//! cell's mean grey level (over every pixel of the cell) moved by more than `change`: a hand
//! moving inside the crop changes some cell by far more, while sensor noise averages out over
//! a cell's pixels. A result is reused for at most MAX_REUSE frames in a row, so a change too
//! small for the test is picked up soon anyway.

use crate::image::RgbImage;
use crate::pose::Crop;
use crate::skeleton::Skeleton;

/// Cells a side of the thumbnail of the square watched about a crop (1.5 x its side: a cell
/// is 1/12 of the crop's side).
const CELLS: usize = 18;
/// Frames in a row a second look may be reused before SinglePose runs again.
pub const MAX_REUSE: usize = 5;
/// Two crops are at the same place when their corners and sides differ by at most this
/// fraction of the side: MultiPose's box of a still person jitters with the sensor's noise.
/// The pixel test is what keeps a reused result right (a person who moved changes the pixels
/// of the old crop); the place only pairs a person with its last look.
const SAME_PLACE: f32 = 0.1;

#[derive(Debug, Clone)]
struct Look {
    crop: Crop,
    thumb: Vec<f32>,
    skeleton: Option<Skeleton>,
    /// frames it has been reused on since SinglePose made it
    reused: usize,
}

/// The second looks of the last frame, for reuse on the next.
#[derive(Debug, Clone)]
pub struct SecondLooks {
    /// largest change of a cell's mean grey level (0..255) that still counts as the same pixels
    pub change: f32,
    last: Vec<Look>,
    this: Vec<Look>,
}

impl SecondLooks {
    pub fn new(change: f32) -> Self {
        SecondLooks { change, last: Vec::new(), this: Vec::new() }
    }

    /// A new frame: what the last one looked at may be reused, nothing older.
    pub fn next_frame(&mut self) {
        self.last = std::mem::take(&mut self.this);
    }

    /// Forget everything (the next image is not the next frame of the same camera).
    pub fn forget(&mut self) {
        self.last.clear();
        self.this.clear();
    }

    /// SinglePose's skeleton on `crop` of `img`: the last frame's where its pixels are
    /// unchanged, otherwise `look` run now (and kept for the next frame).
    pub fn get<E>(
        &mut self,
        img: &RgbImage,
        crop: &Crop,
        look: impl FnOnce() -> Result<Option<Skeleton>, E>,
    ) -> Result<Option<Skeleton>, E> {
        let reuse = self.last.iter().position(|l| {
            l.reused < MAX_REUSE
                && same_place(&l.crop, crop)
                && thumbnail(img, &watched(&l.crop))
                    .iter()
                    .zip(&l.thumb)
                    .all(|(a, b)| (a - b).abs() <= self.change)
        });
        if let Some(i) = reuse {
            let mut l = self.last.swap_remove(i);
            l.reused += 1;
            let s = l.skeleton.clone();
            self.this.push(l);
            return Ok(s);
        }
        let skeleton = look()?;
        self.this.push(Look {
            crop: *crop,
            thumb: thumbnail(img, &watched(crop)),
            skeleton: skeleton.clone(),
            reused: 0,
        });
        Ok(skeleton)
    }
}

/// The square watched for changes about a crop: every crop at the same place lies inside it
/// (a change just outside the old crop may be inside the new one).
fn watched(c: &Crop) -> Crop {
    let g = 2.5 * SAME_PLACE * c.side;
    Crop { x0: c.x0 - g, y0: c.y0 - g, side: c.side + 2.0 * g }
}

fn same_place(a: &Crop, b: &Crop) -> bool {
    let tol = SAME_PLACE * a.side.max(b.side);
    (a.x0 - b.x0).abs() <= tol && (a.y0 - b.y0).abs() <= tol && (a.side - b.side).abs() <= tol
}

/// Mean grey level of each of CELLS x CELLS cells of the square, over all of the cell's pixels
/// inside the image (a cell wholly outside it: 0).
fn thumbnail(img: &RgbImage, c: &Crop) -> Vec<f32> {
    let mut sum = vec![0.0f32; CELLS * CELLS];
    let mut n = vec![0u32; CELLS * CELLS];
    let span = |lo: f32, len: usize| {
        let a = lo.ceil().max(0.0) as usize;
        let b = ((lo + c.side).ceil().max(0.0) as usize).min(len);
        a..b.max(a)
    };
    let cell =
        |v: usize, lo: f32| (((v as f32 - lo) / c.side * CELLS as f32) as usize).min(CELLS - 1);
    for y in span(c.y0, img.height) {
        let row = cell(y, c.y0) * CELLS;
        for x in span(c.x0, img.width) {
            let p = img.pixel(x, y);
            let k = row + cell(x, c.x0);
            sum[k] += (p[0] as f32 + p[1] as f32 + p[2] as f32) / 3.0;
            n[k] += 1;
        }
    }
    sum.iter().zip(&n).map(|(s, &k)| if k > 0 { s / k as f32 } else { 0.0 }).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const CROP: Crop = Crop { x0: 10.0, y0: 5.0, side: 90.0 };

    fn scene(hand_at: usize) -> RgbImage {
        let mut img = RgbImage::new(120, 100);
        img.data.iter_mut().for_each(|p| *p = 90);
        for y in 40..50 {
            for x in hand_at..hand_at + 10 {
                img.set(x, y, [230, 200, 180]);
            }
        }
        img
    }

    fn a_skeleton() -> Option<Skeleton> {
        Some(Skeleton::empty(0.2))
    }

    /// The next frame's look at `crop` of `img`: whether SinglePose had to run.
    fn ran(looks: &mut SecondLooks, img: &RgbImage, crop: &Crop) -> bool {
        looks.next_frame();
        let mut ran = false;
        let got: Result<_, ()> = looks.get(img, crop, || {
            ran = true;
            Ok(a_skeleton())
        });
        assert_eq!(got, Ok(a_skeleton()), "the result, run or reused");
        ran
    }

    #[test]
    fn the_same_pixels_are_not_looked_at_twice() {
        let mut looks = SecondLooks::new(4.0);
        let runs: Vec<bool> = (0..3).map(|_| ran(&mut looks, &scene(40), &CROP)).collect();
        assert_eq!(runs, [true, false, false], "a still scene is looked at once");
    }

    #[test]
    fn a_moved_hand_or_a_moved_person_is_looked_at_again() {
        let mut looks = SecondLooks::new(4.0);
        let moved = Crop { x0: 30.0, ..CROP };
        assert!(ran(&mut looks, &scene(40), &CROP));
        assert!(ran(&mut looks, &scene(60), &CROP), "the hand moved inside the crop");
        assert!(ran(&mut looks, &scene(60), &moved), "the box moved");
        assert!(!ran(&mut looks, &scene(60), &moved), "still again: reused");
    }

    #[test]
    fn a_change_next_to_the_old_crop_that_the_new_one_takes_in_is_looked_at() {
        let mut looks = SecondLooks::new(4.0);
        assert!(ran(&mut looks, &scene(40), &CROP));
        // a hand comes in just right of the old crop (x 100..110), inside the new one
        let mut img = scene(40);
        for y in 60..70 {
            for x in 101..111 {
                img.set(x, y, [230, 200, 180]);
            }
        }
        assert!(ran(&mut looks, &img, &Crop { x0: 18.0, ..CROP }));
    }

    #[test]
    fn sensor_noise_is_no_change_but_a_result_is_not_reused_for_ever() {
        let mut looks = SecondLooks::new(4.0);
        let mut state = 12345u32;
        let runs = (0..2 * (MAX_REUSE + 1))
            .filter(|_| {
                // the same scene with every pixel off by up to +-8 grey levels, new each frame
                let mut img = scene(40);
                for v in img.data.iter_mut() {
                    state = state.wrapping_mul(1664525).wrapping_add(1013904223);
                    *v = (*v as i32 + (state >> 24) as i32 % 17 - 8).clamp(0, 255) as u8;
                }
                ran(&mut looks, &img, &CROP)
            })
            .count();
        assert_eq!(runs, 2, "looked at once, then again after {MAX_REUSE} reuses");
    }

    #[test]
    fn only_the_last_frame_counts_and_forget_forgets() {
        let mut looks = SecondLooks::new(4.0);
        assert!(ran(&mut looks, &scene(40), &CROP));
        looks.next_frame(); // a frame without this person
        assert!(ran(&mut looks, &scene(40), &CROP), "two frames ago is too old");
        looks.forget();
        assert!(ran(&mut looks, &scene(40), &CROP), "forgotten");
    }
}
