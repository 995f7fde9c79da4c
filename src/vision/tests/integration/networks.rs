//! The real networks on a real photo (Debian's darknet package ships
//! person.jpg: a woman, her dog and a horse). Needs the set-up's models; when
//! they are missing this fails with the fetch hint rather than skipping.

use considerate_vision::cv::read_image;
use considerate_vision::detector::Thresholds;
use considerate_vision::models;
use considerate_vision::runtime::{Networks, ObjectModel, Options, PeopleModel};
use considerate_vision::skeleton::*;

const PHOTO: &str = "/usr/share/darknet/data/person.jpg";

fn load(people: PeopleModel) -> Networks {
    Networks::load(&models::default_dir(), &Options { people, ..Options::default() })
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The skeleton lies within (a margin round) its box, head above shoulders above hips.
fn plausible(s: &Skeleton, b: &considerate_vision::geometry::BBox) {
    assert!(s.found() >= 8, "{s:?}");
    let (nose, neck) = (s.get(NOSE).expect("nose"), s.get(NECK).expect("neck"));
    let hip = s.get(R_HIP).or(s.get(L_HIP)).expect("a hip");
    assert!(nose.1 < neck.1 && neck.1 < hip.1, "head above shoulders above hips: {s:?}");
    for i in 0..COUNT {
        if let Some((x, y)) = s.get(i) {
            assert!(
                x > b.xmin - 20.0 && x < b.xmax + 20.0 && y > b.ymin - 20.0 && y < b.ymax + 20.0,
                "{} at ({x}, {y}) outside {b:?}",
                NAMES[i]
            );
        }
    }
}

#[test]
fn multipose_finds_the_one_person_of_person_jpg_and_her_pose() {
    let mut n = load(PeopleModel::MultiPose);
    let img = read_image(std::path::Path::new(PHOTO))
        .unwrap_or_else(|e| panic!("{e} (apt install darknet)"));
    let seen = n.see(&img, &Thresholds::default(), 0.2, 0.2, true, &|_| {}).unwrap();
    assert_eq!(seen.persons.len(), 1, "the woman, not the dog or the horse: {:?}", seen.persons);
    let (person, skeleton) = &seen.persons[0];
    let (cx, cy) = person.bbox.center();
    assert!((150.0..320.0).contains(&cx) && (150.0..330.0).contains(&cy), "{:?}", person.bbox);
    plausible(skeleton.as_ref().expect("a skeleton"), &person.bbox);
    // YOLO still finds the animals; it reports no person of its own alongside MultiPose's
    let objects = seen.objects.expect("objects were asked for");
    assert!(objects.iter().any(|d| d.class == "dog") && objects.iter().any(|d| d.class == "horse"));
    assert!(objects.iter().all(|d| d.class != "person"), "{objects:?}");
    let without = n.see(&img, &Thresholds::default(), 0.2, 0.2, false, &|_| {}).unwrap();
    assert!(without.objects.is_none() && without.detect_ms == 0.0);
    assert_eq!(without.persons.len(), 1);
}

#[test]
fn centernet_finds_the_dog_and_the_horse_once_each_one_class_per_object() {
    let o = Options {
        people: PeopleModel::MultiPose,
        objects: ObjectModel::CenterNet,
        ..Options::default()
    };
    let mut n = Networks::load(&models::default_dir(), &o).unwrap_or_else(|e| panic!("{e}"));
    let img = read_image(std::path::Path::new(PHOTO))
        .unwrap_or_else(|e| panic!("{e} (apt install darknet)"));
    let seen = n.see(&img, &Thresholds::default(), 0.2, 0.2, true, &|_| {}).unwrap();
    let objects = seen.objects.expect("objects were asked for");
    assert_eq!(objects.iter().filter(|d| d.class == "dog").count(), 1, "{objects:?}");
    // the horse (right half of the photo) is one object, whatever animal it is called (CenterNet
    // says cow here), not one box per class
    let right = objects.iter().filter(|d| d.bbox.center().0 > 400.0).count();
    assert_eq!(right, 1, "{objects:?}");
    for (i, a) in objects.iter().enumerate() {
        assert!(objects[i + 1..].iter().all(|b| a.bbox.iou(&b.bbox) < 0.7), "{objects:?}");
    }
    assert_eq!(seen.persons.len(), 1);
    assert!(n.detect(&img, &Thresholds::default()).is_err(), "YOLO is not loaded");
}

#[test]
fn yolo_and_movenet_on_person_jpg() {
    let mut n = load(PeopleModel::YoloMoveNet);
    let img = read_image(std::path::Path::new(PHOTO))
        .unwrap_or_else(|e| panic!("{e} (apt install darknet)"));
    let dets = n.detect(&img, &Thresholds::default()).unwrap();
    let best = |class: &str| {
        dets.iter().filter(|d| d.class == class).map(|d| d.confidence).fold(0.0f32, f32::max)
    };
    assert!(best("person") > 0.9, "{dets:?}");
    assert!(best("dog") > 0.5 && best("horse") > 0.5, "{dets:?}");
    assert_eq!(
        dets.iter().filter(|d| d.class == "person").count(),
        1,
        "NMS leaves one person: {dets:?}"
    );
    let person = dets.iter().find(|d| d.class == "person").unwrap();
    // The woman stands at the left-centre of the 640x424 photo.
    let (cx, cy) = person.bbox.center();
    assert!((150.0..320.0).contains(&cx) && (150.0..330.0).contains(&cy), "{:?}", person.bbox);

    let s = n.skeleton(&img, &person.bbox, 0.2).unwrap().expect("a skeleton");
    plausible(&s, &person.bbox);
}

#[test]
fn a_corrupt_model_is_refused_with_the_hint() {
    let dir = tempfile::tempdir().unwrap();
    for f in [
        models::ORT_LIBRARY,
        models::DETECTOR,
        models::KEYPOINTS,
        models::MULTIPOSE,
        models::CENTERNET,
        models::CLASS_NAMES,
    ] {
        std::fs::copy(models::default_dir().join(f), dir.path().join(f))
            .unwrap_or_else(|e| panic!("{f}: {e}; {}", models::FETCH_HINT));
    }
    let det = dir.path().join(models::DETECTOR);
    let len = std::fs::metadata(&det).unwrap().len();
    std::fs::OpenOptions::new().write(true).open(&det).unwrap().set_len(len / 2).unwrap();
    let e = Networks::load(dir.path(), &Options::default()).err().expect("refused");
    let e = e.to_string();
    assert!(e.contains("sha256") && e.contains("fetch_models.sh"), "{e}");
}

/// Darknet's kite.jpg: people on a beach, three of them too small for MultiPose's 256 x 256
/// view of the photo.
const KITE: &str = "/usr/share/darknet/data/kite.jpg";

#[test]
fn multipose_detector_adds_the_persons_multipose_missed_and_keeps_them_between_object_passes() {
    use considerate_vision::activity::AffordanceTable;
    use considerate_vision::pipeline::{Config, Perception};
    use considerate_vision::runtime::overlaps_any;

    let img = read_image(std::path::Path::new(KITE))
        .unwrap_or_else(|e| panic!("{e} (apt install darknet)"));
    let mut n = load(PeopleModel::MultiPoseDetector);
    let seen = n.see(&img, &Thresholds::default(), 0.2, 0.2, true, &|_| {}).unwrap();
    let far = seen.far_persons.expect("the detector ran");
    assert!(!far.is_empty(), "YOLO finds a kite flyer MultiPose does not: {:?}", seen.persons);
    let found: Vec<_> = seen.persons.iter().map(|(d, _)| d.bbox).collect();
    assert!(far.iter().all(|(d, _)| !overlaps_any(&d.bbox, &found)), "{far:?}");
    // without an object pass only MultiPose's people
    let again = n.see(&img, &Thresholds::default(), 0.2, 0.2, false, &|_| {}).unwrap();
    assert!(again.far_persons.is_none() && again.objects.is_none());
    assert_eq!(again.persons.len(), seen.persons.len());

    // the pipeline keeps the far persons while the scene stays the same (no object pass)
    let aff = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../catkin_ws/src/considerate/config/affordances.yaml");
    let table = AffordanceTable::load(&aff).unwrap_or_else(|e| panic!("{e}"));
    let mut p =
        Perception::new(load(PeopleModel::MultiPoseDetector), table, None, Config::default());
    let (w, h) = (img.width, img.height / 2 * 2);
    let (top, bottom) = (img.crop(0, 0, w, h / 2), img.crop(0, h / 2, w, h));
    let first = p.process(&top, &bottom, None, &[], &|_| None).unwrap();
    let second = p.process(&top, &bottom, None, &[], &|_| None).unwrap();
    assert!(first.times.detect_ms > 0.0 && second.times.detect_ms == 0.0, "one object pass");
    assert_eq!(first.people.len(), second.people.len());
}

#[test]
fn multipose_refined_keeps_multiposes_people_and_is_surer_of_every_keypoint() {
    let img = read_image(std::path::Path::new(KITE))
        .unwrap_or_else(|e| panic!("{e} (apt install darknet)"));
    let th = Thresholds::default();
    let plain = load(PeopleModel::MultiPoseDetector).see(&img, &th, 0.2, 0.2, true, &|_| {});
    let refined = load(PeopleModel::MultiPoseRefined).see(&img, &th, 0.2, 0.2, true, &|_| {});
    let (plain, refined) = (plain.unwrap(), refined.unwrap());
    assert!(!plain.persons.is_empty());
    assert_eq!(plain.persons.len(), refined.persons.len());
    let mut moved = 0;
    for ((d0, s0), (d1, s1)) in plain.persons.iter().zip(&refined.persons) {
        assert_eq!(d0.bbox, d1.bbox, "the same people");
        let (s0, s1) = (s0.as_ref().unwrap(), s1.as_ref().unwrap());
        for (j0, j1) in s0.joints.iter().zip(&s1.joints) {
            assert!(j1.score >= j0.score, "{j0:?} -> {j1:?}");
            moved += usize::from(j1 != j0);
        }
        assert!(s1.found() >= s0.found());
    }
    assert!(moved > 0, "SinglePose was surer of some keypoint");
    let far = |s: &considerate_vision::runtime::Seen| s.far_persons.as_ref().map(Vec::len);
    assert_eq!(far(&plain), far(&refined), "the small persons are the detector's, as before");
}
