//! Regression bounds on the labelled photos (docs/eval/vision.md has the
//! figures this run measured: person precision 0.71 / recall 0.61, PCK@0.1
//! 0.90). The bounds sit a little under them, so a converter, pre-processing
//! or threshold change that costs accuracy fails here. Needs the set-up's
//! models and photos; fails with the fetch hint without them.

use std::path::Path;

use considerate_vision::models;
use considerate_vision::photo_eval;
use considerate_vision::runtime::{Networks, Options};

#[test]
fn labelled_photos_keep_their_figures() {
    let mut nets = Networks::load(&models::default_dir(), &Options::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../catkin_ws/src/considerate");
    let r = photo_eval::run(&mut nets, &root, &models::default_dir().join("eval_images"), None)
        .unwrap_or_else(|e| panic!("{e}"));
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
