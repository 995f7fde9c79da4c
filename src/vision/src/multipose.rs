//! MoveNet MultiPose Lightning: every person's box and 17 keypoints in one pass over the whole
//! frame (up to six people), instead of a detector pass plus one keypoint pass per person. The
//! image is scaled to fit INPUT x INPUT, placed at the top left on black, int32 NHWC RGB; the
//! graph decodes itself: output [1, 6, 56], per person 17 x (y, x, score), the box ymin, xmin,
//! ymax, xmax (all 0..1 of the input) and the person's score.

use crate::coco;
use crate::detector::Detection;
use crate::geometry::BBox;
use crate::image::RgbImage;
use crate::skeleton::{Joint, Skeleton};

pub const INPUT: usize = 256;
/// Values per person in the output.
pub const STRIDE: usize = 56;

/// A person shorter than this in the input (a quarter of its side) is too small for
/// MultiPose, which was made for people near the camera: in Pepper's stitched 320 x 480 frame
/// a box under 120 px: a standing adult more than about 4 m away.
pub const SMALL_PERSON: f32 = INPUT as f32 / 4.0;

/// Whether a person box (image pixels) is too small for MultiPose to be expected to find:
/// only such a person of the object detector's is added to MultiPose's own.
pub fn too_small(b: &BBox, img: (usize, usize)) -> bool {
    let scale = INPUT as f32 / img.0.max(img.1).max(1) as f32;
    b.height() * scale < SMALL_PERSON
}

/// The frame fitted into the input (the same scale both ways, top left), and that scale
/// (input pixels per image pixel).
pub fn input_tensor(img: &RgbImage) -> (Vec<i32>, f32) {
    img.fitted_nhwc(INPUT)
}

/// The people scoring at least `min_person`, as person detections in image pixels (clipped
/// to the image) with their skeletons (joints under `min_keypoint` count as not found).
pub fn decode(
    out: &[f32],
    scale: f32,
    img: (usize, usize),
    min_person: f32,
    min_keypoint: f32,
) -> Vec<(Detection, Skeleton)> {
    let to_px = INPUT as f32 / scale;
    let mut people = Vec::new();
    for p in out.chunks_exact(STRIDE) {
        let score = p[55];
        if !score.is_finite() || score < min_person {
            continue;
        }
        let b = BBox::new(p[52] * to_px, p[51] * to_px, p[54] * to_px, p[53] * to_px)
            .clip(img.0 as f32, img.1 as f32);
        if b.width() < 1.0 || b.height() < 1.0 {
            continue;
        }
        let mut kp = [Joint::default(); 17];
        for (i, j) in kp.iter_mut().enumerate() {
            let s = p[i * 3 + 2];
            *j = Joint {
                x: p[i * 3 + 1] * to_px,
                y: p[i * 3] * to_px,
                score: if s.is_finite() { s } else { 0.0 },
            };
        }
        let d = Detection { class_id: coco::PERSON, class: "person", confidence: score, bbox: b };
        people.push((d, Skeleton::from_coco17(&kp, min_keypoint)));
    }
    people
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::{NOSE, R_ANKLE};

    #[test]
    fn a_person_is_too_small_below_a_quarter_of_the_input() {
        // Pepper's stitched frame: 480 rows become 256, so 120 px is a quarter
        let frame = (320, 480);
        assert!(too_small(&BBox::new(10.0, 10.0, 40.0, 129.0), frame));
        assert!(!too_small(&BBox::new(10.0, 10.0, 40.0, 131.0), frame));
        // a wide video frame is scaled by its width
        assert!(too_small(&BBox::new(0.0, 0.0, 30.0, 150.0), (768, 576)));
    }

    #[test]
    fn the_frame_is_fitted_at_the_top_left() {
        let mut img = RgbImage::new(320, 480);
        img.set(319, 479, [255, 10, 20]);
        let (t, scale) = input_tensor(&img);
        assert_eq!(t.len(), INPUT * INPUT * 3);
        assert!((scale - 256.0 / 480.0).abs() < 1e-6);
        // 320 x 480 becomes 171 x 256: the columns right of it stay black
        let o = (10 * INPUT + 200) * 3;
        assert_eq!(&t[o..o + 3], &[0, 0, 0]);
        assert!(t.iter().all(|&v| (0..=255).contains(&v)));
    }

    #[test]
    fn people_come_back_in_image_pixels_above_the_score() {
        let scale = 0.5; // a 512 x 512 image
        let mut out = vec![0.0f32; 6 * STRIDE];
        let first = &mut out[..STRIDE];
        first[0..3].copy_from_slice(&[0.1, 0.5, 0.9]); // nose
        first[48..51].copy_from_slice(&[0.9, 0.45, 0.1]); // right ankle, weak
        first[51..56].copy_from_slice(&[0.05, 0.4, 0.95, 0.6, 0.7]);
        out[STRIDE + 55] = 0.1; // a second, below the threshold
        let people = decode(&out, scale, (512, 512), 0.2, 0.3);
        assert_eq!(people.len(), 1);
        let (d, s) = &people[0];
        assert_eq!((d.class_id, d.confidence), (coco::PERSON, 0.7));
        assert_eq!(d.bbox, BBox::new(204.8, 25.6, 307.2, 486.4));
        assert_eq!(s.get(NOSE), Some((256.0, 51.2)));
        assert_eq!(s.get(R_ANKLE), None);
        // a box beyond the image is clipped to it; one of no size is dropped
        let mut edge = vec![0.0f32; STRIDE];
        edge[51..56].copy_from_slice(&[0.5, 0.5, 1.2, 1.2, 0.9]);
        let p = decode(&edge, scale, (300, 300), 0.2, 0.3);
        assert_eq!(p[0].0.bbox, BBox::new(256.0, 256.0, 300.0, 300.0));
        edge[51..55].copy_from_slice(&[0.7, 0.7, 0.9, 0.9]);
        assert!(decode(&edge, scale, (300, 300), 0.2, 0.3).is_empty());
    }
}
