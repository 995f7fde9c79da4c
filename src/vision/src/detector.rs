//! YOLOv3-tiny around ONNX Runtime: letterboxing in, confidence thresholds and
//! class-wise non-maximum suppression out. The ONNX graph (made by the set-up
//! from the Darknet weights) decodes its two heads itself: output
//! `detections` is [1, N, 85] = (cx, cy, w, h in input pixels, objectness,
//! 80 class probabilities).

use crate::coco;
use crate::geometry::BBox;
use crate::image::RgbImage;

pub const INPUT: usize = 416;

#[derive(Debug, Clone, PartialEq)]
pub struct Detection {
    pub class_id: usize,
    pub class: &'static str,
    pub confidence: f32,
    pub bbox: BBox,
}

/// How an image was placed into the square network input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Letterbox {
    pub scale: f32,
    pub pad_x: f32,
    pub pad_y: f32,
}

/// The image scaled to fit INPUT x INPUT keeping its aspect, centred on grey
/// (0.5): NCHW float RGB in 0..1.
pub fn letterbox(img: &RgbImage) -> (Vec<f32>, Letterbox) {
    let scale = (INPUT as f32 / img.width as f32).min(INPUT as f32 / img.height as f32);
    let (w, h) = (
        ((img.width as f32 * scale).round() as usize).max(1),
        ((img.height as f32 * scale).round() as usize).max(1),
    );
    let (px, py) = ((INPUT - w) / 2, (INPUT - h) / 2);
    let small = img.resize(w, h);
    let mut t = vec![0.5f32; 3 * INPUT * INPUT];
    let plane = INPUT * INPUT;
    for y in 0..h {
        for x in 0..w {
            let p = small.pixel(x, y);
            let o = (y + py) * INPUT + x + px;
            t[o] = p[0] as f32 / 255.0;
            t[plane + o] = p[1] as f32 / 255.0;
            t[2 * plane + o] = p[2] as f32 / 255.0;
        }
    }
    (t, Letterbox { scale, pad_x: px as f32, pad_y: py as f32 })
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thresholds {
    /// objectness x class probability below this is dropped.
    pub confidence: f32,
    /// boxes of one class overlapping more than this are one object.
    pub nms_iou: f32,
    /// CenterNet's score below this is dropped (with `~object_model:=centernet`)
    pub centernet: f32,
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds { confidence: 0.25, nms_iou: 0.45, centernet: 0.3 }
    }
}

/// Rows of the `detections` output to boxes in the original image's pixels.
pub fn decode(
    rows: &[f32],
    lb: &Letterbox,
    width: usize,
    height: usize,
    th: &Thresholds,
) -> Vec<Detection> {
    let stride = 5 + coco::CLASSES.len();
    let mut out = Vec::new();
    for r in rows.chunks_exact(stride) {
        let obj = r[4];
        if !(obj >= th.confidence) {
            continue;
        }
        let (k, p) = r[5..]
            .iter()
            .enumerate()
            .fold((0, 0.0f32), |a, (i, &v)| if v > a.1 { (i, v) } else { a });
        let conf = obj * p;
        if !(conf >= th.confidence) {
            continue;
        }
        let un = |v: f32, pad: f32| (v - pad) / lb.scale;
        let bbox = BBox::new(
            un(r[0] - r[2] / 2.0, lb.pad_x),
            un(r[1] - r[3] / 2.0, lb.pad_y),
            un(r[0] + r[2] / 2.0, lb.pad_x),
            un(r[1] + r[3] / 2.0, lb.pad_y),
        )
        .clip(width as f32, height as f32);
        if bbox.area() > 0.0 {
            out.push(Detection { class_id: k, class: coco::CLASSES[k], confidence: conf, bbox });
        }
    }
    nms(out, th.nms_iou)
}

/// Class-wise greedy NMS, highest confidence first.
pub fn nms(mut dets: Vec<Detection>, iou: f32) -> Vec<Detection> {
    dets.sort_by(|a, b| b.confidence.total_cmp(&a.confidence));
    let mut keep: Vec<Detection> = Vec::new();
    for d in dets {
        if !keep.iter().any(|k| k.class_id == d.class_id && k.bbox.iou(&d.bbox) > iou) {
            keep.push(d);
        }
    }
    keep
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(cx: f32, cy: f32, w: f32, h: f32, obj: f32, class: usize, p: f32) -> Vec<f32> {
        let mut r = vec![0.0; 85];
        r[..5].copy_from_slice(&[cx, cy, w, h, obj]);
        r[5 + class] = p;
        r
    }

    #[test]
    fn letterbox_and_decode_round_trip() {
        // A 320x480 stitched frame: scale 416/480, 69 px of grey each side.
        let img = RgbImage::new(320, 480);
        let (t, lb) = letterbox(&img);
        assert_eq!(t.len(), 3 * 416 * 416);
        assert!((lb.scale - 416.0 / 480.0).abs() < 1e-6 && lb.pad_x == 69.0 && lb.pad_y == 0.0);
        assert_eq!((t[0], t[69 + 1]), (0.5, 0.0));
        let s = lb.scale;
        let mut rows = row(69.0 + 100.0 * s, 200.0 * s, 40.0 * s, 120.0 * s, 0.9, 0, 0.95);
        rows.extend(row(69.0 + 102.0 * s, 203.0 * s, 40.0 * s, 120.0 * s, 0.8, 0, 0.9)); // duplicate
        rows.extend(row(69.0 + 104.0 * s, 203.0 * s, 20.0 * s, 20.0 * s, 0.8, 67, 0.9)); // phone inside
        rows.extend(row(10.0, 10.0, 5.0, 5.0, 0.1, 3, 0.9)); // too weak
        let d = decode(&rows, &lb, 320, 480, &Thresholds::default());
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!((d[0].class, d[1].class), ("person", "cell phone"));
        let b = d[0].bbox;
        assert!((b.xmin - 80.0).abs() < 1e-3 && (b.ymax - 260.0).abs() < 1e-3, "{b:?}");
        assert!((d[0].confidence - 0.855).abs() < 1e-6);
    }
}
