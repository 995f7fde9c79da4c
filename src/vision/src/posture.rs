//! The hierarchical fall-back of Section 3.2.4: when no detailed activity is
//! likely enough, the skeleton alone says sitting, standing or lying.

use crate::skeleton::*;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Posture {
    Sitting,
    Standing,
    Lying,
}

impl Posture {
    pub fn name(self) -> &'static str {
        match self {
            Posture::Sitting => "sitting",
            Posture::Standing => "standing",
            Posture::Lying => "lying",
        }
    }
}

fn mid(a: Option<(f32, f32)>, b: Option<(f32, f32)>) -> Option<(f32, f32)> {
    match (a, b) {
        (Some(a), Some(b)) => Some(((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0)),
        (a, b) => a.or(b),
    }
}

/// Angle of a vector from the image's vertical, in degrees (0 = upright).
fn from_vertical(v: (f32, f32)) -> f32 {
    v.0.abs().atan2(v.1.abs()).to_degrees()
}

/// Posture from joint geometry: a torso (neck to hips) more than 55 degrees
/// from vertical is lying; an upright torso with thighs more than 50 degrees
/// from vertical (hip to knee) is sitting, with thighs near vertical standing.
/// None when the torso or the legs are not visible enough to tell.
pub fn posture(s: &Skeleton) -> Option<Posture> {
    let neck = s.get(NECK).or_else(|| mid(s.get(R_SHOULDER), s.get(L_SHOULDER)))?;
    let hip = mid(s.get(R_HIP), s.get(L_HIP))?;
    let torso = (hip.0 - neck.0, hip.1 - neck.1);
    let torso_len = (torso.0 * torso.0 + torso.1 * torso.1).sqrt();
    if torso_len < 1.0 {
        return None;
    }
    if from_vertical(torso) > 55.0 {
        return Some(Posture::Lying);
    }
    let knee = mid(s.get(R_KNEE), s.get(L_KNEE))?;
    let thigh = (knee.0 - hip.0, knee.1 - hip.1);
    let thigh_len = (thigh.0 * thigh.0 + thigh.1 * thigh.1).sqrt();
    // A thigh pointing at the camera is foreshortened: short and sitting.
    if thigh_len < 0.35 * torso_len || from_vertical(thigh) > 50.0 {
        Some(Posture::Sitting)
    } else {
        Some(Posture::Standing)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn person(points: &[(usize, f32, f32)]) -> Skeleton {
        let mut s = Skeleton::empty(0.3);
        for &(i, x, y) in points {
            s.joints[i] = Joint { x, y, score: 0.9 };
        }
        s
    }

    #[test]
    fn standing_sitting_lying() {
        let standing = person(&[
            (NECK, 50.0, 20.0),
            (R_HIP, 45.0, 60.0),
            (L_HIP, 55.0, 60.0),
            (R_KNEE, 45.0, 90.0),
            (L_KNEE, 55.0, 90.0),
        ]);
        assert_eq!(posture(&standing), Some(Posture::Standing));
        let sitting = person(&[
            (NECK, 50.0, 20.0),
            (R_HIP, 45.0, 60.0),
            (L_HIP, 55.0, 60.0),
            (R_KNEE, 80.0, 65.0),
            (L_KNEE, 85.0, 66.0),
        ]);
        assert_eq!(posture(&sitting), Some(Posture::Sitting));
        let facing_seated = person(&[
            (NECK, 50.0, 20.0),
            (R_HIP, 45.0, 60.0),
            (L_HIP, 55.0, 60.0),
            (R_KNEE, 45.0, 66.0),
        ]);
        assert_eq!(posture(&facing_seated), Some(Posture::Sitting));
        let lying = person(&[(NECK, 10.0, 50.0), (R_HIP, 50.0, 52.0), (L_HIP, 50.0, 58.0)]);
        assert_eq!(posture(&lying), Some(Posture::Lying));
        assert_eq!(posture(&person(&[(NECK, 10.0, 50.0)])), None);
        let no_legs = person(&[(NECK, 50.0, 20.0), (R_HIP, 45.0, 60.0)]);
        assert_eq!(posture(&no_legs), None);
    }
}
