//! Skeletons in the OpenPose-18 (COCO-18) layout the thesis's algorithms index
//! (Fig. 3-4): 0 nose, 1 neck, 2-4 right shoulder/elbow/wrist, 5-7 left
//! shoulder/elbow/wrist, 8-10 right hip/knee/ankle, 11-13 left hip/knee/ankle,
//! 14/15 right/left eye, 16/17 right/left ear. MoveNet gives the 17 COCO
//! keypoints; the neck, which COCO lacks, is the shoulders' midpoint.

pub const NOSE: usize = 0;
pub const NECK: usize = 1;
pub const R_SHOULDER: usize = 2;
pub const R_ELBOW: usize = 3;
pub const R_WRIST: usize = 4;
pub const L_SHOULDER: usize = 5;
pub const L_ELBOW: usize = 6;
pub const L_WRIST: usize = 7;
pub const R_HIP: usize = 8;
pub const R_KNEE: usize = 9;
pub const R_ANKLE: usize = 10;
pub const L_HIP: usize = 11;
pub const L_KNEE: usize = 12;
pub const L_ANKLE: usize = 13;
pub const R_EYE: usize = 14;
pub const L_EYE: usize = 15;
pub const R_EAR: usize = 16;
pub const L_EAR: usize = 17;
pub const COUNT: usize = 18;

pub const NAMES: [&str; COUNT] = [
    "nose",
    "neck",
    "right_shoulder",
    "right_elbow",
    "right_wrist",
    "left_shoulder",
    "left_elbow",
    "left_wrist",
    "right_hip",
    "right_knee",
    "right_ankle",
    "left_hip",
    "left_knee",
    "left_ankle",
    "right_eye",
    "left_eye",
    "right_ear",
    "left_ear",
];

/// COCO-17 keypoint names in MoveNet's output order.
pub const COCO17: [&str; 17] = [
    "nose",
    "left_eye",
    "right_eye",
    "left_ear",
    "right_ear",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "left_wrist",
    "right_wrist",
    "left_hip",
    "right_hip",
    "left_knee",
    "right_knee",
    "left_ankle",
    "right_ankle",
];

/// OpenPose-18 index of each COCO-17 keypoint.
const COCO17_TO_OP18: [usize; 17] = [
    NOSE, L_EYE, R_EYE, L_EAR, R_EAR, L_SHOULDER, R_SHOULDER, L_ELBOW, R_ELBOW, L_WRIST, R_WRIST,
    L_HIP, R_HIP, L_KNEE, R_KNEE, L_ANKLE, R_ANKLE,
];

/// One joint: pixel position in the stitched image and the model's score.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Joint {
    pub x: f32,
    pub y: f32,
    pub score: f32,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Skeleton {
    pub joints: [Joint; COUNT],
    /// Joints scoring below this count as not found.
    pub min_score: f32,
}

impl Skeleton {
    pub fn empty(min_score: f32) -> Skeleton {
        Skeleton { joints: [Joint::default(); COUNT], min_score }
    }

    /// From COCO-17 keypoints; the neck is the shoulders' midpoint with the
    /// weaker shoulder's score.
    pub fn from_coco17(kp: &[Joint; 17], min_score: f32) -> Skeleton {
        let mut s = Skeleton::empty(min_score);
        for (i, j) in kp.iter().enumerate() {
            s.joints[COCO17_TO_OP18[i]] = *j;
        }
        s.set_neck();
        s
    }

    /// Two estimates of one person joined: each COCO keypoint from whichever scored it
    /// higher (the neck made again from the shoulders chosen); this skeleton's `min_score`.
    pub fn merge_surer(&self, other: &Skeleton) -> Skeleton {
        let mut s = self.clone();
        for &i in &COCO17_TO_OP18 {
            if other.joints[i].score > s.joints[i].score {
                s.joints[i] = other.joints[i];
            }
        }
        s.set_neck();
        s
    }

    fn set_neck(&mut self) {
        let (l, r) = (self.joints[L_SHOULDER], self.joints[R_SHOULDER]);
        self.joints[NECK] =
            Joint { x: (l.x + r.x) / 2.0, y: (l.y + r.y) / 2.0, score: l.score.min(r.score) };
    }

    /// The joint's position when it was found.
    pub fn get(&self, i: usize) -> Option<(f32, f32)> {
        let j = self.joints[i];
        (j.score >= self.min_score && j.x.is_finite() && j.y.is_finite()).then_some((j.x, j.y))
    }

    pub fn found(&self) -> usize {
        (0..COUNT).filter(|&i| self.get(i).is_some()).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merge_takes_the_surer_keypoint_and_remakes_the_neck() {
        let at = |x: f32, score: f32| Joint { x, y: x, score };
        let mut a = [at(0.0, 0.9); 17];
        let mut b = [at(100.0, 0.5); 17];
        a[5] = at(10.0, 0.2); // left shoulder: b is surer
        b[6] = at(60.0, 0.95); // right shoulder: b is surer
        a[9] = at(30.0, 0.1); // left wrist: neither is sure, b the less unsure
        b[9] = at(40.0, 0.15);
        let m = Skeleton::from_coco17(&a, 0.3).merge_surer(&Skeleton::from_coco17(&b, 0.25));
        assert_eq!(m.min_score, 0.3);
        assert_eq!(m.get(NOSE), Some((0.0, 0.0)));
        assert_eq!(m.joints[L_SHOULDER], at(100.0, 0.5));
        assert_eq!(m.joints[R_SHOULDER], at(60.0, 0.95));
        assert_eq!(m.joints[NECK], Joint { x: 80.0, y: 80.0, score: 0.5 });
        assert_eq!((m.joints[L_WRIST].x, m.get(L_WRIST)), (40.0, None));
    }

    #[test]
    fn coco_mapping_and_neck() {
        let mut kp = [Joint::default(); 17];
        for (i, j) in kp.iter_mut().enumerate() {
            *j = Joint { x: i as f32, y: 10.0 * i as f32, score: 0.9 };
        }
        kp[5].score = 0.6; // left shoulder
        let s = Skeleton::from_coco17(&kp, 0.3);
        assert_eq!(s.get(L_SHOULDER), Some((5.0, 50.0)));
        assert_eq!(s.get(R_SHOULDER), Some((6.0, 60.0)));
        assert_eq!(s.joints[NECK], Joint { x: 5.5, y: 55.0, score: 0.6 });
        assert_eq!(s.get(R_EAR), Some((4.0, 40.0)));
        assert_eq!(s.get(L_ANKLE), Some((15.0, 150.0)));
        for (i, name) in COCO17.iter().enumerate() {
            assert_eq!(NAMES[COCO17_TO_OP18[i]], *name);
        }
        let mut weak = kp;
        weak[0].score = 0.1;
        assert_eq!(Skeleton::from_coco17(&weak, 0.3).get(NOSE), None);
    }
}
