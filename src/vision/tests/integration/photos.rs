//! Regression bounds on the labelled photos, for both people models (docs/eval/vision.md has
//! the figures vision_eval measured). The bounds sit a little under them, so a converter,
//! pre-processing or threshold change that costs accuracy fails here. Needs the set-up's
//! models and photos; fails with the fetch hint without them.

use std::path::Path;

use considerate_vision::models;
use considerate_vision::photo_eval::{self, Report};
use considerate_vision::runtime::{Networks, ObjectModel, Options, PeopleModel};

fn evaluate(people: PeopleModel, objects: ObjectModel) -> Report {
    let o = Options { people, objects, ..Options::default() };
    let mut nets = Networks::load(&models::default_dir(), &o).unwrap_or_else(|e| panic!("{e}"));
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../catkin_ws/src/considerate");
    photo_eval::run(&mut nets, &root, &models::default_dir().join("eval_images"), None)
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn multipose_keeps_its_figures() {
    // measured: persons 0.97 / 0.83, PCK@0.1 0.94 / @0.05 0.81, cases 7 of 9, activity 0.30
    let r = evaluate(PeopleModel::MultiPose, ObjectModel::YoloV3Tiny);
    assert!(r.people.precision() >= 0.9 && r.people.recall() >= 0.75, "persons: {:?}", r.people);
    assert!(r.pck10 >= 0.9 && r.pck05 >= 0.75, "PCK {} / {}", r.pck10, r.pck05);
    assert!(r.objects.tp >= 4, "objects: {:?}", r.objects);
    assert!(
        r.cases_ok >= 6 && r.activity >= 0.25,
        "activity {} cases {}/{}",
        r.activity,
        r.cases_ok,
        r.cases
    );
}

#[test]
fn centernet_keeps_its_objects() {
    // measured: objects 0.50 / 0.45 (10 TP, 10 FP, 12 FN)
    let r = evaluate(PeopleModel::MultiPose, ObjectModel::CenterNet);
    assert!(r.objects.precision() >= 0.45 && r.objects.recall() >= 0.4, "objects: {:?}", r.objects);
    assert!(r.people.precision() >= 0.9 && r.people.recall() >= 0.75, "persons: {:?}", r.people);
}

#[test]
fn yolo_and_movenet_keep_their_figures() {
    // measured: persons 0.71 / 0.61, PCK@0.1 0.90
    let r = evaluate(PeopleModel::YoloMoveNet, ObjectModel::YoloV3Tiny);
    assert!(r.people.precision() >= 0.65 && r.people.recall() >= 0.55, "persons: {:?}", r.people);
    assert!(r.pck10 >= 0.85 && r.pck05 >= 0.7, "PCK {} / {}", r.pck10, r.pck05);
    assert!(r.objects.tp >= 4, "objects: {:?}", r.objects);
    // The photos with no person stay empty, the labelled poses mostly agree.
    assert!(
        r.cases_ok >= 4 && r.activity >= 0.35,
        "activity {} cases {}/{}",
        r.activity,
        r.cases_ok,
        r.cases
    );
}
