//! Meeting people (Algorithm 3-1's Initialization): the robot greets a stranger (a person
//! recognised as nobody, shirt colours seen) at most once while strangers keep coming into
//! view, and `~enrol` gives the stranger seen last a name, within a few seconds of seeing
//! them. This is the bookkeeping and the checks; the node asks the Human database's owner to
//! store the record. Time is explicit seconds on a monotonic clock.

use crate::error::{Error, Result};
use crate::pipeline::FrameResult;

/// No greeting while a stranger was seen within this, seconds.
pub const GREET_QUIET_S: f64 = 60.0;
/// Enrolment takes a stranger seen within this, seconds.
pub const ENROL_WITHIN_S: f64 = 10.0;

/// The stranger seen last: shirt colours (chest, right and left shoulder, RGB flat) and when.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Strangers {
    last: Option<(Vec<u8>, f64)>,
}

/// A person to add to the Human database.
#[derive(Debug, Clone, PartialEq)]
pub struct Enrolee {
    pub name: String,
    pub device_address: String,
    pub gender: bool,
    /// Years (the Human database's int8).
    pub age: i8,
    pub shirt_color: Vec<u8>,
}

impl Strangers {
    /// A stranger in these shirt colours seen at `now`; true when the robot should greet
    /// (no stranger seen in the last GREET_QUIET_S).
    pub fn seen(&mut self, shirt_color: Vec<u8>, now: f64) -> bool {
        let greet = self.last.as_ref().is_none_or(|(_, t)| now - t > GREET_QUIET_S);
        self.last = Some((shirt_color, now));
        greet
    }

    /// The record for `name` at `now`: the name trimmed, the device address
    /// `enrolled:<name in lower case>` when none is given, the age at least 0, the shirt
    /// colours of the stranger seen last.
    pub fn enrol(
        &self,
        name: &str,
        device_address: &str,
        gender: bool,
        age: i8,
        now: f64,
    ) -> Result<Enrolee> {
        let name = name.trim();
        if name.is_empty() {
            return Err(Error::Enrolment("name is empty"));
        }
        let Some((shirt, _)) = self.last.as_ref().filter(|(_, t)| now - t < ENROL_WITHIN_S) else {
            return Err(Error::Enrolment(
                "no unknown person with visible shoulders and chest in the last 10 s",
            ));
        };
        let device_address = if device_address.is_empty() {
            format!("enrolled:{}", name.to_lowercase())
        } else {
            device_address.to_string()
        };
        Ok(Enrolee {
            name: name.to_string(),
            device_address,
            gender,
            age: age.max(0),
            shirt_color: shirt.clone(),
        })
    }
}

/// The shirt colours (flat) of the biggest person of a frame whom nobody was recognised as,
/// among those whose shirt colours were seen.
pub fn biggest_stranger(r: &FrameResult) -> Option<Vec<u8>> {
    r.people
        .iter()
        .filter(|p| p.identity.is_none())
        .filter_map(|p| Some((r.detections[p.detection].bbox.area(), p.shirt?)))
        .fold(None, |best: Option<(f32, [[u8; 3]; 3])>, (area, shirt)| match best {
            Some((a, _)) if area <= a => best,
            _ => Some((area, shirt)),
        })
        .map(|(_, s)| s.iter().flatten().copied().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn greet_once_while_strangers_keep_coming() {
        let mut s = Strangers::default();
        assert!(s.seen(vec![1; 9], 0.0));
        assert!(!s.seen(vec![2; 9], 30.0));
        assert!(!s.seen(vec![2; 9], 85.0), "seen 55 s ago: still quiet");
        assert!(s.seen(vec![3; 9], 146.0));
    }

    #[test]
    fn enrolment_names_the_stranger_seen_last() {
        let mut s = Strangers::default();
        let refused = |r: Result<Enrolee>| r.unwrap_err().to_string();
        assert_eq!(
            refused(s.enrol("Frida", "", false, 30, 0.0)),
            "no unknown person with visible shoulders and chest in the last 10 s"
        );
        s.seen(vec![7; 9], 100.0);
        assert_eq!(refused(s.enrol("  ", "", false, 30, 101.0)), "name is empty");
        let e = s.enrol(" Frida ", "", true, -3, 105.0).unwrap();
        assert_eq!(
            e,
            Enrolee {
                name: "Frida".into(),
                device_address: "enrolled:frida".into(),
                gender: true,
                age: 0,
                shirt_color: vec![7; 9],
            }
        );
        assert_eq!(
            s.enrol("Frida", "10.0.0.9", false, 30, 109.9).unwrap().device_address,
            "10.0.0.9"
        );
        assert!(s.enrol("Frida", "", false, 30, 110.0).is_err(), "10 s later: gone");
    }

    #[test]
    fn the_biggest_stranger_with_shirt_colours_is_the_one() {
        use crate::geometry::BBox;
        use crate::pipeline::testing::{frame, Seen};
        let seen = |side: f32, name, shirt: Option<u8>| Seen {
            bbox: BBox::new(0.0, 0.0, side, side),
            name,
            shirt: shirt.map(|c| [[c; 3]; 3]),
            node: None,
            activity: "standing",
        };
        let r = frame(&[
            seen(10.0, None, Some(1)),
            seen(90.0, Some("Alex"), Some(2)),
            seen(50.0, None, None),
            seen(30.0, None, Some(3)),
            seen(30.0, None, Some(4)),
        ]);
        assert_eq!(biggest_stranger(&r), Some(vec![3; 9]), "the first of the biggest");
        assert_eq!(biggest_stranger(&frame(&[seen(10.0, Some("Alex"), Some(2))])), None);
    }
}
