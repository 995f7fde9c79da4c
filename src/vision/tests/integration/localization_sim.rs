//! The thesis's localization test (Section 5.2.1) in simulation, end to end:
//! a person walks a 1.2 m square 1.5 m to 2.7 m in front of the simulated
//! Pepper; every view goes through YOLO (ONNX Runtime), the depth window, the
//! pinhole model and the transform to the map. The thesis measured 0.28 m
//! mean and 0.58 m maximum error on the real robot: 0.3 m and 0.6 m are the
//! bounds.
//! Needs the set-up's models and Debian's darknet photo; fails (never skips)
//! without them.

use considerate_vision::models;
use considerate_vision::pipeline::{Config, Perception};
use considerate_vision::runtime::{Networks, Options};
use considerate_vision::sim_localization::*;

#[test]
fn square_walk_is_located_within_the_thesis_errors() {
    let networks = Networks::load(&models::default_dir(), &Options::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let mut house = Household::load().unwrap_or_else(|e| panic!("{e}"));
    let mut p = Perception::new(
        networks,
        house.table.clone(),
        Some(house.rooms.clone()),
        Config::default(),
    );
    let mut results = Vec::new();
    for xy in square(8) {
        let (r, _, _) = run_point(&mut p, &mut house, &ROBOT, xy).unwrap_or_else(|e| panic!("{e}"));
        let err = r.error.map_or("none".to_string(), |e| format!("{e:.3} m"));
        eprintln!(
            "person {:.2} m ahead, {:+.2} m left: error {err}, confidence {:.2}",
            xy.0,
            xy.1,
            r.confidence.unwrap_or(0.0)
        );
        results.push(r);
    }
    let s = summarize(&results);
    eprintln!("mean {:.3} m, max {:.3} m, {}/{} detected (thesis: {THESIS_MEAN_ERROR} m, {THESIS_MAX_ERROR} m)", s.mean_error, s.max_error, s.detected, s.points);
    let missed: Vec<(f64, f64)> =
        results.iter().filter(|r| r.error.is_none()).map(|r| r.robot_xy).collect();
    assert!(missed.is_empty(), "no person located at {missed:?}");
    assert!(s.mean_error < 0.3, "mean error {:.3} m", s.mean_error);
    assert!(s.max_error < 0.6, "max error {:.3} m", s.max_error);
    // Each located person is in the room the robot looks into.
    for r in &results {
        assert!(
            matches!(r.room.as_deref(), Some("living_room" | "dining_room")),
            "{:?} at {:?}",
            r.room,
            r.robot_xy
        );
    }
}
