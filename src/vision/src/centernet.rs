//! CenterNet (MobileNetV3 backbone, 80 COCO classes) as the object detector: the frame
//! scaled to fit INPUT x INPUT, placed at the top left on black, float NHWC RGB 0..255; the
//! graph decodes itself: `detections` [1, 100, 6], per row x1, y1, x2, y2 (input pixels),
//! score, class (0..79, COCO order as coco.names). Each heatmap peak is one row per class, so
//! one object can come back as several classes on the same box: only the strongest is kept.

use crate::coco;
use crate::detector::Detection;
use crate::geometry::BBox;
use crate::image::RgbImage;

pub const INPUT: usize = 512;
/// Values per row of the output.
pub const STRIDE: usize = 6;
/// A box this similar to a stronger one (of any class) is the same object.
pub const SAME_OBJECT_IOU: f32 = 0.7;

/// The frame fitted into the input, and the scale (input pixels per image pixel).
pub fn input_tensor(img: &RgbImage) -> (Vec<f32>, f32) {
    img.fitted_nhwc(INPUT)
}

/// The rows scoring at least `min_score`, in image pixels (clipped), one class per object.
pub fn decode(rows: &[f32], scale: f32, img: (usize, usize), min_score: f32) -> Vec<Detection> {
    let mut dets: Vec<Detection> = rows
        .chunks_exact(STRIDE)
        .filter(|r| r[4].is_finite() && r[4] >= min_score)
        .filter_map(|r| {
            let k = r[5];
            if !(k >= 0.0 && (k as usize) < coco::CLASSES.len()) {
                return None;
            }
            let k = k as usize;
            let bbox = BBox::new(r[0] / scale, r[1] / scale, r[2] / scale, r[3] / scale)
                .clip(img.0 as f32, img.1 as f32);
            (bbox.area() > 0.0).then(|| Detection {
                class_id: k,
                class: coco::CLASSES[k],
                confidence: r[4],
                bbox,
            })
        })
        .collect();
    dets.sort_by(|a, b| b.confidence.total_cmp(&a.confidence));
    let mut keep: Vec<Detection> = Vec::new();
    for d in dets {
        if !keep.iter().any(|k| k.bbox.iou(&d.bbox) >= SAME_OBJECT_IOU) {
            keep.push(d);
        }
    }
    keep
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_frame_is_fitted_at_the_top_left_in_0_to_255() {
        let mut img = RgbImage::new(320, 480);
        img.set(0, 0, [255, 128, 0]);
        let (t, scale) = input_tensor(&img);
        assert_eq!(t.len(), INPUT * INPUT * 3);
        assert!((scale - 512.0 / 480.0).abs() < 1e-6);
        assert!(t[0] > 100.0 && t.iter().all(|&v| (0.0..=255.0).contains(&v)));
    }

    #[test]
    fn one_class_per_object_in_image_pixels() {
        let rows = [
            [100.0, 50.0, 300.0, 450.0, 0.67, 0.0],   // person
            [54.0, 320.0, 162.0, 420.0, 0.45, 16.0],  // dog
            [318.0, 164.0, 482.0, 414.0, 0.30, 17.0], // horse
            [318.0, 164.0, 482.0, 414.0, 0.27, 18.0], // the horse again as a sheep
            [10.0, 10.0, 20.0, 20.0, 0.1, 3.0],       // too weak
            [10.0, 10.0, 20.0, 20.0, 0.9, 95.0],      // no such class
        ];
        let flat: Vec<f32> = rows.iter().flatten().copied().collect();
        let d = decode(&flat, 0.5, (1000, 1000), 0.25);
        let classes: Vec<&str> = d.iter().map(|d| d.class).collect();
        assert_eq!(classes, ["person", "dog", "horse"]);
        assert_eq!(d[0].bbox, BBox::new(200.0, 100.0, 600.0, 900.0));
        // clipped to the image
        let d = decode(&flat[..6], 0.5, (500, 500), 0.25);
        assert_eq!(d[0].bbox, BBox::new(200.0, 100.0, 500.0, 500.0));
    }
}
