//! What is the person doing (Section 3.2.4): objects near the hands and in the
//! eyesight (Algorithm 3-2), scored over an affordance table (Algorithm 3-3,
//! Eq. 3-11..3-13), with the posture fall-back when nothing is likely enough.
//!
//! Choices where the thesis is vague (docs/vision.md lists them):
//! * each object's P(a|o) row is normalised to sum to 1 (Eq. 3-14: a monitor
//!   gives work 1/2 and watch TV 1/2);
//! * each source's sum (Eq. 3-12, 3-13) is normalised over the activities, and
//!   Eq. 3-11's weights are divided by the sum of the weights of the sources
//!   that saw anything, so P(a) sums to 1 (Table 5-3: 0.7 and 1.0 give 0.85);
//! * "near the hands" measures from the wrist to the nearest point of the
//!   object's box, not its centre: a hand on a sofa or a table is near it;
//! * a person facing the camera (both ears seen, nose between them) is looking
//!   at the robot: no eyesight objects and no looking-at-hands event (Fig. 3-12a).

use std::collections::BTreeMap;

use serde::Deserialize;

use crate::coco;
use crate::error::{Error, Result};
use crate::files::{parse_yaml, read_text};
use crate::geometry::{angle_at, distance, BBox};
use crate::posture::{posture, Posture};
use crate::skeleton::*;

/// The thesis's categories (Section 3.2.4), in its order.
pub const ACTIVITIES: [&str; 12] = [
    "eat", "drink", "watch_tv", "chat", "call", "read", "work", "store", "sleep", "go_out", "wash",
    "others",
];

#[derive(Debug, Clone, PartialEq)]
pub struct SeenObject {
    pub class: String,
    pub confidence: f32,
    pub bbox: BBox,
}

impl From<&crate::detector::Detection> for SeenObject {
    fn from(d: &crate::detector::Detection) -> Self {
        SeenObject { class: d.class.to_string(), confidence: d.confidence, bbox: d.bbox }
    }
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Weights {
    pub hand: f64,
    pub eye: f64,
    pub looking_at_hands: f64,
}

#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectAffordance {
    #[serde(default)]
    pub hand: BTreeMap<String, f64>,
    #[serde(default)]
    pub eye: BTreeMap<String, f64>,
}

/// The affordance table and the parameters of Algorithms 3-2 and 3-3.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AffordanceTable {
    /// Algorithm 3-2's alpha_hand: "near" = within alpha x the longer forearm.
    pub alpha_hand: f64,
    /// Algorithm 3-2's delta_eye, degrees.
    pub delta_eye_deg: f64,
    /// Algorithm 3-3's P_th: below it, fall back to the posture.
    pub p_threshold: f64,
    pub weights: Weights,
    /// P_E(a | looking at hands).
    pub looking_at_hands: BTreeMap<String, f64>,
    /// COCO class name -> P_h(a|o), P_e(a|o).
    pub objects: BTreeMap<String, ObjectAffordance>,
}

impl AffordanceTable {
    pub fn from_yaml(origin: &str, text: &str) -> Result<AffordanceTable> {
        let mut t: AffordanceTable = parse_yaml(origin, text)?;
        t.validate().map_err(|reason| Error::invalid(origin, reason))?;
        t.normalise();
        Ok(t)
    }

    pub fn load(path: &std::path::Path) -> Result<AffordanceTable> {
        AffordanceTable::from_yaml(&path.display().to_string(), &read_text(path)?)
    }

    /// The first value out of range, as "field: problem".
    fn validate(&self) -> std::result::Result<(), String> {
        let pos = |v: f64, what: &str| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("{what}: {v} must be a finite number >= 0"))
            }
        };
        pos(self.alpha_hand, "alpha_hand")?;
        if !(self.delta_eye_deg > 0.0 && self.delta_eye_deg <= 180.0) {
            return Err(format!("delta_eye_deg: {} must be in (0, 180]", self.delta_eye_deg));
        }
        if !(0.0..=1.0).contains(&self.p_threshold) {
            return Err(format!("p_threshold: {} must be in [0, 1]", self.p_threshold));
        }
        pos(self.weights.hand, "weights.hand")?;
        pos(self.weights.eye, "weights.eye")?;
        pos(self.weights.looking_at_hands, "weights.looking_at_hands")?;
        let row = |m: &BTreeMap<String, f64>, what: &str| -> std::result::Result<(), String> {
            for (a, v) in m {
                if !ACTIVITIES.contains(&a.as_str()) {
                    return Err(format!(
                        "{what}: unknown activity {a:?} (known: {})",
                        ACTIVITIES.join(", ")
                    ));
                }
                pos(*v, &format!("{what}.{a}"))?;
            }
            Ok(())
        };
        row(&self.looking_at_hands, "looking_at_hands")?;
        for (o, a) in &self.objects {
            if coco::class_id(o).is_none() {
                return Err(format!("objects: {o:?} is not a COCO class name"));
            }
            row(&a.hand, &format!("objects.{o}.hand"))?;
            row(&a.eye, &format!("objects.{o}.eye"))?;
        }
        Ok(())
    }

    fn normalise(&mut self) {
        fn norm(m: &mut BTreeMap<String, f64>) {
            let s: f64 = m.values().sum();
            if s > 0.0 {
                m.values_mut().for_each(|v| *v /= s);
            }
        }
        norm(&mut self.looking_at_hands);
        let objects = std::mem::take(&mut self.objects);
        for (name, mut a) in objects {
            norm(&mut a.hand);
            norm(&mut a.eye);
            self.objects.insert(coco::canonical(&name).to_string(), a);
        }
    }

    fn row(&self, class: &str, hand: bool) -> Option<&BTreeMap<String, f64>> {
        self.objects.get(coco::canonical(class)).map(|a| if hand { &a.hand } else { &a.eye })
    }
}

/// Algorithm 3-2's result: indices into the object list.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Relations {
    pub near_hands: Vec<usize>,
    pub in_sight: Vec<usize>,
    pub looking_at_hands: bool,
    pub facing_camera: bool,
}

fn box_distance(p: (f32, f32), b: &BBox) -> f32 {
    let dx = (b.xmin - p.0).max(0.0).max(p.0 - b.xmax);
    let dy = (b.ymin - p.1).max(0.0).max(p.1 - b.ymax);
    (dx * dx + dy * dy).sqrt()
}

/// Gaze rays: from each visible ear towards the nose (or an eye).
fn gaze_rays(s: &Skeleton) -> Vec<((f32, f32), (f32, f32))> {
    let mut rays = Vec::new();
    for ear in [R_EAR, L_EAR] {
        if let Some(e) = s.get(ear) {
            let toward =
                s.get(NOSE).or_else(|| if ear == R_EAR { s.get(R_EYE) } else { s.get(L_EYE) });
            if let Some(t) = toward {
                rays.push((e, t));
            }
        }
    }
    rays
}

/// Both ears visible and the nose between them: the face is towards the robot.
pub fn facing_camera(s: &Skeleton) -> bool {
    match (s.get(R_EAR), s.get(L_EAR), s.get(NOSE)) {
        (Some(r), Some(l), Some(n)) => {
            let (lo, hi) = if r.0 < l.0 { (r.0, l.0) } else { (l.0, r.0) };
            let margin = 0.15 * (hi - lo);
            n.0 > lo + margin && n.0 < hi - margin
        }
        _ => false,
    }
}

/// A second person box mostly inside this person's box is this person again
/// (a duplicate the NMS kept, or a part of the body): not someone to chat with.
fn same_body(own: &BBox, other: &BBox) -> bool {
    let w = (own.xmax.min(other.xmax) - own.xmin.max(other.xmin)).max(0.0);
    let h = (own.ymax.min(other.ymax) - own.ymin.max(other.ymin)).max(0.0);
    other.area() > 0.0 && w * h / other.area() > 0.6
}

/// How far a wrist of `s` is from `b` in reaches (the forearm times alpha_hand): below 1
/// is near the hands; None without a wrist or a forearm.
fn hand_distance(s: &Skeleton, b: &BBox, t: &AffordanceTable) -> Option<f32> {
    let forearm = [(R_ELBOW, R_WRIST), (L_ELBOW, L_WRIST)]
        .iter()
        .filter_map(|&(e, w)| Some(distance(s.get(e)?, s.get(w)?)))
        .fold(0.0f32, f32::max);
    let reach = t.alpha_hand as f32 * forearm;
    [R_WRIST, L_WRIST]
        .iter()
        .filter_map(|&i| s.get(i))
        .map(|w| box_distance(w, b) / reach)
        .filter(|d| reach > 0.0 && d.is_finite())
        .reduce(f32::min)
}

/// Algorithm 3-2. `own` is the index of this person's box in `objects`, skipped.
pub fn relations(
    s: &Skeleton,
    objects: &[SeenObject],
    own: Option<usize>,
    t: &AffordanceTable,
) -> Relations {
    let wrists: Vec<(f32, f32)> = [R_WRIST, L_WRIST].iter().filter_map(|&i| s.get(i)).collect();
    let delta = (t.delta_eye_deg as f32).to_radians();
    let facing = facing_camera(s);
    let rays = if facing { Vec::new() } else { gaze_rays(s) };
    let sight = |target: (f32, f32)| -> Option<f32> {
        rays.iter().filter_map(|&(ear, to)| angle_at(ear, to, target)).reduce(f32::min)
    };
    let mut r = Relations { facing_camera: facing, ..Relations::default() };
    r.looking_at_hands = wrists.iter().filter_map(|&w| sight(w)).any(|a| a < delta);
    let own_box = own.and_then(|i| objects.get(i)).map(|o| o.bbox);
    for (i, o) in objects.iter().enumerate() {
        if Some(i) == own
            || own_box
                .is_some_and(|b| coco::canonical(&o.class) == "person" && same_body(&b, &o.bbox))
        {
            continue;
        }
        if hand_distance(s, &o.bbox, t).is_some_and(|d| d < 1.0) {
            r.near_hands.push(i);
        }
        if sight(o.bbox.center()).is_some_and(|a| a < delta) {
            r.in_sight.push(i);
        }
    }
    r
}

#[derive(Debug, Clone, PartialEq)]
pub struct ActivityEstimate {
    /// The detailed activity, or the posture's name, or "others".
    pub label: String,
    /// P(a) over ACTIVITIES (Eq. 3-11, normalised).
    pub probabilities: [f64; 12],
    pub p_hand: [f64; 12],
    pub p_eye: [f64; 12],
    /// True when `label` is a detailed activity (P above the threshold).
    pub detailed: bool,
    pub posture: Option<Posture>,
    pub relations: Relations,
}

fn source(
    indices: &[usize],
    objects: &[SeenObject],
    t: &AffordanceTable,
    hand: bool,
) -> Option<[f64; 12]> {
    let mut p = [0.0; 12];
    for &i in indices {
        if let Some(row) = t.row(&objects[i].class, hand) {
            for (a, v) in row {
                let k = ACTIVITIES.iter().position(|x| x == a).expect("validated");
                p[k] += v * objects[i].confidence as f64; // Eq. (3-12), (3-13)
            }
        }
    }
    let s: f64 = p.iter().sum();
    (s > 0.0).then(|| p.map(|v| v / s))
}

/// Algorithm 3-3 with the hierarchical fall-back.
pub fn score(
    rel: Relations,
    objects: &[SeenObject],
    s: &Skeleton,
    t: &AffordanceTable,
) -> ActivityEstimate {
    let ph = source(&rel.near_hands, objects, t, true);
    let pe = source(&rel.in_sight, objects, t, false);
    let pl = rel.looking_at_hands.then(|| {
        let mut p = [0.0; 12];
        for (a, v) in &t.looking_at_hands {
            p[ACTIVITIES.iter().position(|x| x == a).expect("validated")] = *v;
        }
        p
    });
    let mut total = [0.0; 12];
    let mut wsum = 0.0;
    for (p, w) in [(ph, t.weights.hand), (pe, t.weights.eye), (pl, t.weights.looking_at_hands)] {
        if let Some(p) = p.filter(|p| p.iter().sum::<f64>() > 0.0) {
            for k in 0..12 {
                total[k] += w * p[k]; // Eq. (3-11)
            }
            wsum += w;
        }
    }
    if wsum > 0.0 {
        total.iter_mut().for_each(|v| *v /= wsum);
    }
    let (best, pbest) =
        total
            .iter()
            .enumerate()
            .fold((11, 0.0), |acc, (k, &v)| if v > acc.1 { (k, v) } else { acc });
    let pose = posture(s);
    let detailed = pbest > 0.0 && pbest >= t.p_threshold && best != 11;
    let label = if detailed {
        ACTIVITIES[best].to_string()
    } else {
        pose.map(|p| p.name().to_string()).unwrap_or_else(|| "others".to_string())
    };
    ActivityEstimate {
        label,
        probabilities: total,
        p_hand: ph.unwrap_or([0.0; 12]),
        p_eye: pe.unwrap_or([0.0; 12]),
        detailed,
        posture: pose,
        relations: rel,
    }
}

/// Algorithms 3-2 then 3-3 for everyone in one frame: `people` are each person's
/// skeleton and the index of their own box in `objects`. An object (not a person) near the
/// hands of several people is held by one of them, the one whose wrist is nearest in
/// reaches (ours, where Algorithm 3-2 relates it to every hand within reach: a cup on a
/// table between three people made all three drink).
pub fn recognise_all(
    people: &[(&Skeleton, Option<usize>)],
    objects: &[SeenObject],
    t: &AffordanceTable,
) -> Vec<ActivityEstimate> {
    let mut rels: Vec<Relations> =
        people.iter().map(|&(s, own)| relations(s, objects, own, t)).collect();
    for (i, o) in objects.iter().enumerate() {
        if coco::canonical(&o.class) == "person" {
            continue; // being near someone's hands is no one's alone
        }
        let holder = rels
            .iter()
            .zip(people)
            .enumerate()
            .filter(|(_, (r, _))| r.near_hands.contains(&i))
            .filter_map(|(k, (_, &(s, _)))| Some((k, hand_distance(s, &o.bbox, t)?)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(k, _)| k);
        for (k, r) in rels.iter_mut().enumerate() {
            if Some(k) != holder {
                r.near_hands.retain(|&j| j != i);
            }
        }
    }
    rels.into_iter().zip(people).map(|(rel, &(s, _))| score(rel, objects, s, t)).collect()
}

/// `recognise_all` for the persons a detector found: person i's box is `objects[i]` and its
/// skeleton `skeletons[i]` (one it has none for is recognised from no joints: its posture
/// and activity are "others").
pub fn recognise_detected(
    skeletons: &[Option<Skeleton>],
    objects: &[SeenObject],
    t: &AffordanceTable,
) -> Vec<ActivityEstimate> {
    let empty = Skeleton::empty(1.0);
    let people: Vec<(&Skeleton, Option<usize>)> = skeletons
        .iter()
        .enumerate()
        .map(|(i, s)| (s.as_ref().unwrap_or(&empty), Some(i)))
        .collect();
    recognise_all(&people, objects, t)
}

/// Algorithms 3-2 then 3-3 for one person.
pub fn recognise(
    s: &Skeleton,
    objects: &[SeenObject],
    own: Option<usize>,
    t: &AffordanceTable,
) -> ActivityEstimate {
    let rel = relations(s, objects, own, t);
    score(rel, objects, s, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> AffordanceTable {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../catkin_ws/src/considerate/config/affordances.yaml"
        );
        AffordanceTable::load(std::path::Path::new(path)).unwrap()
    }

    fn obj(class: &str, confidence: f32, bbox: BBox) -> SeenObject {
        SeenObject { class: class.into(), confidence, bbox }
    }

    fn p(e: &ActivityEstimate, a: &str) -> f64 {
        e.probabilities[ACTIVITIES.iter().position(|x| *x == a).unwrap()]
    }

    /// Eq. (3-14), (3-15): a mouse at the hand, a monitor in sight, not looking
    /// at the hands, equal weights: work 0.75, watch TV 0.25.
    #[test]
    fn eq_3_14_mouse_and_monitor() {
        let t = table();
        let objects = [
            obj("mouse", 0.9, BBox::new(0.0, 0.0, 1.0, 1.0)),
            obj("tvmonitor", 0.8, BBox::new(0.0, 0.0, 1.0, 1.0)),
        ];
        let rel = Relations { near_hands: vec![0], in_sight: vec![1], ..Default::default() };
        let e = score(rel, &objects, &Skeleton::empty(0.3), &t);
        assert!((p(&e, "work") - 0.75).abs() < 1e-9, "{:?}", e.probabilities);
        assert!((p(&e, "watch_tv") - 0.25).abs() < 1e-9);
        assert_eq!((e.label.as_str(), e.detailed), ("work", true));
    }

    /// Table 5-3: sofa and remote near the hands, chair, chair, sofa, remote in
    /// sight: p(a|O_h) TV 0.7 and 0.06 for chat, call, read, work, sleep;
    /// p(a|O_e) TV 1; p(a) TV 0.85, the others 0.03. (Detector confidences
    /// remote 0.80, sofa 0.45: the thesis does not print them; these give its
    /// rounded p(a|O_h) row.)
    #[test]
    fn table_5_3_watch_tv() {
        let t = table();
        let b = BBox::new(0.0, 0.0, 1.0, 1.0);
        let objects = [
            obj("sofa", 0.45, b),
            obj("remote", 0.80, b),
            obj("chair", 0.7, b),
            obj("chair", 0.6, b),
        ];
        let rel =
            Relations { near_hands: vec![0, 1], in_sight: vec![2, 3, 0, 1], ..Default::default() };
        let e = score(rel, &objects, &Skeleton::empty(0.3), &t);
        let close = |a: f64, b: f64| (a - b).abs() < 0.005;
        assert!(close(e.p_hand[2], 0.70), "{:?}", e.p_hand);
        for a in ["chat", "call", "read", "work", "sleep"] {
            let k = ACTIVITIES.iter().position(|x| *x == a).unwrap();
            assert!(
                close(e.p_hand[k], 0.06) && close(e.probabilities[k], 0.03),
                "{a}: {:?}",
                e.probabilities
            );
        }
        assert!(close(e.p_eye[2], 1.0));
        assert!(close(p(&e, "watch_tv"), 0.85));
        assert_eq!(e.label, "watch_tv");
    }

    fn reader() -> Skeleton {
        // Seen from the side, facing right: ear behind the nose, hands in front of the chest.
        let mut s = Skeleton::empty(0.3);
        for (i, x, y) in [
            (NOSE, 120.0, 62.0), // looking down at the book
            (R_EAR, 100.0, 48.0),
            (R_EYE, 115.0, 56.0),
            (NECK, 100.0, 70.0),
            (R_SHOULDER, 100.0, 72.0),
            (R_ELBOW, 105.0, 110.0),
            (R_WRIST, 135.0, 100.0),
            (R_HIP, 100.0, 150.0),
            (R_KNEE, 140.0, 152.0),
        ] {
            s.joints[i] = Joint { x, y, score: 0.9 };
        }
        s
    }

    #[test]
    fn algorithm_3_2_hands_and_eyesight() {
        let t = table();
        let s = reader();
        let objects = [
            obj("book", 0.8, BBox::new(130.0, 90.0, 150.0, 108.0)),
            obj("tvmonitor", 0.9, BBox::new(400.0, 10.0, 480.0, 60.0)),
            obj("cup", 0.7, BBox::new(20.0, 160.0, 30.0, 175.0)),
            obj("person", 0.9, BBox::new(90.0, 30.0, 160.0, 200.0)),
            obj("person", 0.3, BBox::new(95.0, 40.0, 150.0, 120.0)), // a duplicate of the same body
        ];
        let rel = relations(&s, &objects, Some(3), &t);
        assert_eq!(rel.near_hands, vec![0]);
        // The monitor is straight ahead, 37 degrees above the gaze: not in sight.
        assert_eq!(rel.in_sight, vec![0]);
        assert!(rel.looking_at_hands && !rel.facing_camera);
        let e = recognise(&s, &objects, Some(3), &t);
        assert_eq!(e.label, "read", "{:?}", e.probabilities);
        // Nothing around: the posture decides.
        let e = recognise(&s, &[], None, &t);
        assert_eq!((e.label.as_str(), e.detailed), ("sitting", false));
        // Only the looking-at-hands event: six activities at 1/6, under P_th.
        assert!((p(&e, "read") - 1.0 / 6.0).abs() < 1e-9 && p(&e, "watch_tv") == 0.0);
    }

    #[test]
    fn an_object_near_two_people_is_held_by_the_nearer_hand() {
        let t = table();
        let near = reader(); // right wrist at (135, 100), forearm 31.6 px: the reach
        let mut far = reader(); // the same body 25 px to the left
        for j in far.joints.iter_mut() {
            j.x -= 25.0;
        }
        // a cup 3 px from the reader's wrist and 28 px from the other's: within both reaches
        let objects = [
            obj("cup", 0.9, BBox::new(138.0, 95.0, 148.0, 105.0)),
            obj("person", 0.9, BBox::new(90.0, 30.0, 160.0, 200.0)),
            obj("person", 0.9, BBox::new(40.0, 30.0, 110.0, 200.0)),
        ];
        assert!(relations(&far, &objects, Some(2), &t).near_hands.contains(&0));
        let e = recognise_all(&[(&near, Some(1)), (&far, Some(2))], &objects, &t);
        assert!(e[0].relations.near_hands.contains(&0));
        assert!(!e[1].relations.near_hands.contains(&0), "{:?}", e[1].relations);
        // people stay near everyone's hands: the chat relation is not taken away
        assert!(e[1].relations.near_hands.contains(&1), "{:?}", e[1].relations);
        // alone, the farther person still has it
        let alone = recognise_all(&[(&far, Some(2))], &objects, &t);
        assert!(alone[0].relations.near_hands.contains(&0));
    }

    #[test]
    fn facing_the_robot_sees_no_objects() {
        let t = table();
        let mut s = Skeleton::empty(0.3);
        for (i, x, y) in [
            (NOSE, 50.0, 20.0),
            (R_EAR, 40.0, 20.0),
            (L_EAR, 60.0, 20.0),
            (R_ELBOW, 40.0, 60.0),
            (R_WRIST, 45.0, 80.0),
        ] {
            s.joints[i] = Joint { x, y, score: 0.9 };
        }
        let rel =
            relations(&s, &[obj("tvmonitor", 0.9, BBox::new(45.0, 0.0, 55.0, 5.0))], None, &t);
        assert!(rel.facing_camera && rel.in_sight.is_empty() && !rel.looking_at_hands);
    }

    #[test]
    fn bad_tables_are_refused() {
        let good = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../catkin_ws/src/considerate/config/affordances.yaml"
        ))
        .unwrap();
        assert!(AffordanceTable::from_yaml("t", &good).is_ok());
        let e = AffordanceTable::from_yaml("t", &good.replace("p_threshold:", "p_threshold: 2 #"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("p_threshold"), "{e}");
        let e =
            AffordanceTable::from_yaml("t", &format!("{good}\n  unicorn: {{hand: {{eat: 1}}}}\n"))
                .unwrap_err()
                .to_string();
        assert!(e.contains("unicorn"), "{e}");
        let e =
            AffordanceTable::from_yaml("t", &format!("{good}\n  cup: {{hand: {{dance: 1}}}}\n"))
                .unwrap_err()
                .to_string();
        assert!(e.contains("dance") || e.contains("duplicate"), "{e}");
    }
}
