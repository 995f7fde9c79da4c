//! Evaluation on the hand-labelled photos (catkin_ws/src/considerate/test/vision/
//! ground_truth.yaml): detection precision and recall at IoU 0.5 (PASCAL VOC's
//! rules: "difficult" boxes neither count nor are missed), keypoint PCK on the
//! people the detector found, activity accuracy on the labelled ones.

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::activity::ActivityEstimate;
use crate::coco;
use crate::detector::Detection;
use crate::geometry::BBox;
use crate::skeleton::{Skeleton, COCO17, NAMES};

#[derive(Debug, Clone, Deserialize)]
pub struct Person {
    #[serde(rename = "box")]
    pub bbox: [f32; 4],
    #[serde(default)]
    pub difficult: bool,
    #[serde(default)]
    pub truncated: bool,
    #[serde(default)]
    pub activity: Option<String>,
    #[serde(default)]
    pub keypoints: BTreeMap<String, [f32; 2]>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Object {
    pub class: String,
    #[serde(rename = "box")]
    pub bbox: [f32; 4],
    #[serde(default)]
    pub difficult: bool,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Image {
    pub file: String,
    pub sha256: String,
    /// `file` is a video and this its frame (from 0) that is labelled
    #[serde(default)]
    pub frame: Option<usize>,
    /// in the held-out part: never looked at while choosing models or tuning
    #[serde(default)]
    pub held_out: bool,
    pub width: usize,
    pub height: usize,
    #[serde(default)]
    pub people: Vec<Person>,
    #[serde(default)]
    pub objects: Vec<Object>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct GroundTruth {
    pub images: Vec<Image>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Case {
    pub image: String,
    #[serde(default)]
    pub person: Option<usize>,
    #[serde(default)]
    pub expect: Option<String>,
    #[serde(default)]
    pub expect_not: Vec<String>,
    #[serde(default)]
    pub expect_people: Option<usize>,
    #[serde(default)]
    pub why: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Cases {
    pub cases: Vec<Case>,
}

impl Image {
    /// The file, and the frame for a video's (`vtest.avi#300`): what reports and cases name.
    pub fn name(&self) -> String {
        match self.frame {
            Some(f) => format!("{}#{f}", self.file),
            None => self.file.clone(),
        }
    }
}

pub fn bbox(b: &[f32; 4]) -> BBox {
    BBox::new(b[0], b[1], b[2], b[3])
}

/// Counts of one class group.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Counts {
    pub tp: usize,
    pub fp: usize,
    pub fn_: usize,
}

impl Counts {
    pub fn precision(&self) -> f64 {
        self.tp as f64 / (self.tp + self.fp).max(1) as f64
    }
    pub fn recall(&self) -> f64 {
        self.tp as f64 / (self.tp + self.fn_).max(1) as f64
    }
    pub fn add(&mut self, o: Counts) {
        self.tp += o.tp;
        self.fp += o.fp;
        self.fn_ += o.fn_;
    }
}

/// Greedy matching by confidence (VOC): returns per-truth the matched
/// detection index, and the counts. `truth`: (box, class, difficult).
pub fn match_boxes(
    dets: &[&Detection],
    truth: &[(BBox, usize, bool)],
    iou: f32,
) -> (Vec<Option<usize>>, Counts) {
    let mut order: Vec<usize> = (0..dets.len()).collect();
    order.sort_by(|&a, &b| dets[b].confidence.total_cmp(&dets[a].confidence));
    let mut taken = vec![None; truth.len()];
    let mut c = Counts::default();
    for i in order {
        let d = dets[i];
        let best = truth
            .iter()
            .enumerate()
            .filter(|(_, t)| t.1 == d.class_id)
            .map(|(k, t)| (k, t.0.iou(&d.bbox)))
            .filter(|&(_, v)| v >= iou)
            .max_by(|a, b| a.1.total_cmp(&b.1));
        match best {
            Some((k, _)) if taken[k].is_none() => {
                taken[k] = Some(i);
                if !truth[k].2 {
                    c.tp += 1;
                }
            }
            Some((k, _)) if truth[k].2 => {} // a second hit on a difficult box: ignored
            _ => c.fp += 1,
        }
    }
    c.fn_ = truth.iter().zip(&taken).filter(|(t, m)| !t.2 && m.is_none()).count();
    (taken, c)
}

/// PCK of one skeleton against labelled COCO keypoints: (correct, labelled).
pub fn pck(
    s: &Skeleton,
    labels: &BTreeMap<String, [f32; 2]>,
    person_box: &BBox,
    alpha: f32,
) -> (usize, usize) {
    let thr = alpha * person_box.width().max(person_box.height());
    let mut ok = 0;
    let mut n = 0;
    for (name, at) in labels {
        if !COCO17.contains(&name.as_str()) {
            continue;
        }
        n += 1;
        let i = NAMES.iter().position(|x| x == name).expect("COCO names are OpenPose names");
        if let Some((x, y)) = s.get(i) {
            if ((x - at[0]).powi(2) + (y - at[1]).powi(2)).sqrt() <= thr {
                ok += 1;
            }
        }
    }
    (ok, n)
}

/// Does an estimate agree with a label? Poses: the same posture counts, with
/// "others" too (the label set's rule).
pub fn activity_agrees(e: &ActivityEstimate, label: &str) -> bool {
    if e.label == label {
        return true;
    }
    matches!(label, "standing" | "sitting" | "lying")
        && !e.detailed
        && e.posture.map(|p| p.name()) == Some(label)
}

pub fn truth_objects(img: &Image) -> Vec<(BBox, usize, bool)> {
    img.objects
        .iter()
        .filter_map(|o| Some((bbox(&o.bbox), coco::class_id(&o.class)?, o.difficult)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn det(class_id: usize, c: f32, b: [f32; 4]) -> Detection {
        Detection { class_id, class: coco::CLASSES[class_id], confidence: c, bbox: bbox(&b) }
    }

    #[test]
    fn voc_matching_with_difficult_boxes() {
        let truth = vec![
            (bbox(&[0.0, 0.0, 10.0, 10.0]), 0, false),
            (bbox(&[20.0, 0.0, 30.0, 10.0]), 0, true),
            (bbox(&[40.0, 0.0, 50.0, 10.0]), 0, false),
        ];
        let d = [
            det(0, 0.9, [0.0, 0.0, 10.0, 11.0]),
            det(0, 0.8, [0.5, 0.0, 10.0, 10.0]),
            det(0, 0.7, [20.0, 0.0, 30.0, 10.0]),
            det(56, 0.9, [40.0, 0.0, 50.0, 10.0]),
        ];
        let refs: Vec<&Detection> = d.iter().collect();
        let (m, c) = match_boxes(&refs, &truth, 0.5);
        assert_eq!(m, vec![Some(0), Some(2), None]);
        // 1 true positive, a duplicate and a wrong class are false positives, one miss.
        assert_eq!(c, Counts { tp: 1, fp: 2, fn_: 1 });
        assert!((c.precision() - 1.0 / 3.0).abs() < 1e-9 && (c.recall() - 0.5).abs() < 1e-9);
    }

    #[test]
    fn pck_counts_labelled_points() {
        let mut s = Skeleton::empty(0.2);
        s.joints[crate::skeleton::NOSE] = crate::skeleton::Joint { x: 10.0, y: 10.0, score: 0.9 };
        let labels: BTreeMap<String, [f32; 2]> =
            [("nose".to_string(), [12.0, 10.0]), ("left_knee".to_string(), [0.0, 0.0])]
                .into_iter()
                .collect();
        assert_eq!(pck(&s, &labels, &bbox(&[0.0, 0.0, 30.0, 100.0]), 0.1), (1, 2));
        assert_eq!(pck(&s, &labels, &bbox(&[0.0, 0.0, 10.0, 10.0]), 0.1), (0, 2));
    }
}
