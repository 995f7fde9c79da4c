//! The labelled sets of `eval/` (LABELS.md) through the analyser on the simulated
//! household: the held-out set, written by someone who never saw the rules and never
//! tuned on, must stay at >= 90 % on function, destination and class (issue 16); the
//! sets the rules were written from at >= 95 %.

use considerate_verbal::eval::{household, ratio, run_set, summarise, SETS};
use std::path::Path;

#[test]
fn accuracy_on_the_labelled_sets() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let (analyzer, db) = household(&root).unwrap();
    let mut sentences = 0;
    for set in SETS {
        let s = summarise(&run_set(&root, set, &analyzer, &db).unwrap());
        sentences += s.sentences;
        let floor = if set == "heldout" { 0.90 } else { 0.95 };
        for (what, x) in
            [("function", s.function), ("destination", s.destination), ("class", s.class)]
        {
            assert!(x.1 >= 150, "{set}: {what} counted on {} sentences only", x.1);
            assert!(ratio(x) >= floor, "{set}: {what} {}/{} is below {floor}", x.0, x.1);
        }
    }
    assert!(sentences >= 300, "{sentences} labelled sentences");
}
