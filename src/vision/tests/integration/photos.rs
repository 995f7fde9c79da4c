//! Regression bounds on the labelled photos, for both people models (docs/eval/vision.md has
//! the figures vision_eval measured). The bounds sit a little under them, so a converter,
//! pre-processing or threshold change that costs accuracy fails here. Needs the set-up's
//! models and photos; fails with the fetch hint without them.

use std::path::Path;
use std::sync::OnceLock;

use considerate_vision::models;
use considerate_vision::photo_eval::{self, Report};
use considerate_vision::runtime::{Networks, ObjectModel, Options, PeopleModel};

/// multipose_detector's figures, evaluated once for the two tests that read them (the tests
/// of one binary run in threads of one process).
fn multipose_detector() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| evaluate(PeopleModel::MultiPoseDetector, ObjectModel::YoloV3Tiny))
}

fn evaluate(people: PeopleModel, objects: ObjectModel) -> Report {
    let o = Options { people, objects, ..Options::default() };
    let mut nets = Networks::load(&models::default_dir(), &o).unwrap_or_else(|e| panic!("{e}"));
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../catkin_ws/src/considerate");
    photo_eval::run(&mut nets, &root, &models::default_dir().join("eval_images"), None)
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn multipose_keeps_its_figures() {
    // measured: persons 0.97 / 0.83, PCK@0.1 0.95 / @0.05 0.84, cases 7 of 9, activity 0.30,
    // objects 0.67 / 0.45 (10 TP); held out: persons 0.96 / 0.50 (16 of 38 small, 6 of 6
    // others), PCK@0.1 1.00 (34 points)
    let r = evaluate(PeopleModel::MultiPose, ObjectModel::YoloV3Tiny);
    assert!(
        r.held_out.people.precision() >= 0.9 && r.held_out.people.recall() >= 0.35,
        "held-out persons: {:?}",
        r.held_out.people
    );
    assert!(r.held_out.pck10() >= 0.8, "held-out PCK {}", r.held_out.pck10());
    assert!(
        r.dev.people.precision() >= 0.9 && r.dev.people.recall() >= 0.75,
        "persons: {:?}",
        r.dev.people
    );
    assert!(
        r.dev.pck10() >= 0.9 && r.dev.pck05() >= 0.75,
        "PCK {} / {}",
        r.dev.pck10(),
        r.dev.pck05()
    );
    assert!(
        r.dev.objects.tp >= 8 && r.dev.objects.precision() >= 0.6,
        "objects: {:?}",
        r.dev.objects
    );
    assert!(
        r.cases_ok >= 6 && r.dev.activity() >= 0.25,
        "activity {} cases {}/{}",
        r.dev.activity(),
        r.cases_ok,
        r.cases
    );
}

#[test]
fn centernet_keeps_its_objects() {
    // measured: objects 0.50 / 0.45 (10 TP, 10 FP, 12 FN)
    let r = evaluate(PeopleModel::MultiPose, ObjectModel::CenterNet);
    assert!(
        r.dev.objects.precision() >= 0.45 && r.dev.objects.recall() >= 0.4,
        "objects: {:?}",
        r.dev.objects
    );
    assert!(
        r.dev.people.precision() >= 0.9 && r.dev.people.recall() >= 0.75,
        "persons: {:?}",
        r.dev.people
    );
}

#[test]
fn yolo_and_movenet_keep_their_figures() {
    // measured: persons 0.82 / 0.66, PCK@0.1 0.90, activity 0.48; held out: persons
    // 0.88 / 0.84 (34 of 38 small people: the 26x26 head's anchors as trained)
    let r = evaluate(PeopleModel::YoloMoveNet, ObjectModel::YoloV3Tiny);
    assert!(
        r.dev.people.precision() >= 0.75 && r.dev.people.recall() >= 0.6,
        "persons: {:?}",
        r.dev.people
    );
    assert!(
        r.held_out.people.precision() >= 0.8 && r.held_out.people.recall() >= 0.8,
        "held-out persons: {:?}",
        r.held_out.people
    );
    assert!(
        r.dev.pck10() >= 0.85 && r.dev.pck05() >= 0.7,
        "PCK {} / {}",
        r.dev.pck10(),
        r.dev.pck05()
    );
    assert!(r.dev.objects.tp >= 8, "objects: {:?}", r.dev.objects);
    // The photos with no person stay empty, the labelled poses mostly agree.
    assert!(
        r.cases_ok >= 4 && r.dev.activity() >= 0.4,
        "activity {} cases {}/{}",
        r.dev.activity(),
        r.cases_ok,
        r.cases
    );
}

#[test]
fn multipose_detector_keeps_its_figures() {
    // measured: persons 0.97 / 0.85 (35 / 1 / 6), PCK@0.1 0.95, cases 7 of 9; held out:
    // persons 0.87 / 0.91 (40 / 6 / 4: 34 of 38 small, 6 of 6 others)
    let r = multipose_detector();
    assert!(
        r.dev.people.precision() >= 0.9 && r.dev.people.recall() >= 0.8,
        "persons: {:?}",
        r.dev.people
    );
    assert!(
        r.held_out.people.precision() >= 0.8 && r.held_out.people.recall() >= 0.85,
        "held-out persons: {:?}",
        r.held_out.people
    );
    assert!(r.dev.pck10() >= 0.9, "PCK {}", r.dev.pck10());
    assert!(r.cases_ok >= 6, "cases {}/{}", r.cases_ok, r.cases);
}

#[test]
fn multipose_refined_keeps_its_figures() {
    // measured: persons as multipose_detector's (the same people), PCK@0.1 0.96 / @0.05 0.87
    // (against 0.95 / 0.85), activity 0.46 (0.32), cases 7 of 9; held out: PCK@0.1 1.00
    // (34 points; issue 17's target 0.90), @0.05 0.91, activity 0.62
    let r = evaluate(PeopleModel::MultiPoseRefined, ObjectModel::YoloV3Tiny);
    let same = multipose_detector();
    assert_eq!(
        (r.dev.people.tp, r.dev.people.fp, r.held_out.people.tp, r.held_out.people.fp),
        (same.dev.people.tp, same.dev.people.fp, same.held_out.people.tp, same.held_out.people.fp),
        "the refinement moves keypoints, never people"
    );
    assert!(
        r.dev.pck10() >= 0.95 && r.dev.pck05() >= 0.8,
        "PCK {} / {}",
        r.dev.pck10(),
        r.dev.pck05()
    );
    assert!(r.held_out.pck10() >= 0.9, "held-out PCK {}", r.held_out.pck10());
    assert!(
        r.cases_ok >= 6 && r.dev.activity() >= 0.4,
        "activity {} cases {}/{}",
        r.dev.activity(),
        r.cases_ok,
        r.cases
    );
}
