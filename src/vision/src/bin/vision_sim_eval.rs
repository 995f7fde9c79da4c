//! Person detection on rendered frames with exact ground truth, by distance (the size of the
//! person in the image), for both people models side by side. The robot stands where the
//! localization test puts it (the living room, 5.5 m free ahead); one person (the sprite of
//! Debian's person.jpg) stands at each of a grid of spots ahead of it, 1 m to 5 m away and up to
//! 0.8 m to either side (those in the head's line of sight); every view is rendered by the
//! simulated Pepper head and goes through the whole pipeline. A spot counts as found when a person is localized within 0.5 m of where
//! she stands; every other person reported is a false one.
//!
//!   cargo run --release -p considerate_vision --bin vision_sim_eval

use considerate_vision::coco;
use considerate_vision::models;
use considerate_vision::pipeline::{Config, Perception};
use considerate_vision::runtime::{Networks, Options, PeopleModel};
use considerate_vision::sim_localization::*;

/// A spot's person is found when localized this close to the truth, metres.
const FOUND_WITHIN: f64 = 0.5;

fn fail(e: impl std::fmt::Display) -> ! {
    eprintln!("vision_sim_eval: {e}");
    std::process::exit(1)
}

/// Distance buckets: near (the person fills the frame's height and more), middle, far.
const BUCKETS: [(&str, f64, f64); 3] =
    [("near, 1-2 m", 0.0, 2.0), ("middle, 2-3.5 m", 2.0, 3.5), ("far, 3.5-5 m", 3.5, 9.0)];

fn spots() -> Vec<(f64, f64)> {
    let mut v = Vec::new();
    for i in 0..=8 {
        let ahead = 1.0 + 0.5 * i as f64;
        for left in [-0.8, -0.4, 0.0, 0.4, 0.8] {
            v.push((ahead, left));
        }
    }
    v
}

fn main() {
    let mut house = Household::load().unwrap_or_else(|e| fail(e));
    // only spots the head can see: the floor free from the robot to a body's width behind
    // the spot (a spot behind the doorway's wall is no miss)
    let spots: Vec<(f64, f64)> = spots()
        .into_iter()
        .filter(|&(ahead, left)| {
            // and within the cameras' 57.2 deg field of view, with room for the body
            if left.atan2(ahead).abs() > 25f64.to_radians() {
                return false;
            }
            let yaw = ROBOT.yaw + left.atan2(ahead);
            house.scene.free_distance(ROBOT.x, ROBOT.y, yaw, 20.0) >= ahead.hypot(left) + 0.3
        })
        .collect();
    println!(
        "vision_sim_eval: {} rendered views, one person each, robot at ({:.2}, {:.2}); found = \
         localized within {FOUND_WITHIN} m",
        spots.len(),
        ROBOT.x,
        ROBOT.y
    );
    println!("\n| people model | bucket | spots | found | recall | false persons | mean error m |");
    println!("|---|---|---|---|---|---|---|");
    for people in [
        PeopleModel::MultiPoseRefined,
        PeopleModel::MultiPoseDetector,
        PeopleModel::MultiPose,
        PeopleModel::YoloMoveNet,
    ] {
        let o = Options { people, ..Options::default() };
        let networks = Networks::load(&models::default_dir(), &o).unwrap_or_else(|e| fail(e));
        let (table, rooms) = (house.table.clone(), Some(house.rooms.clone()));
        let mut p = Perception::new(networks, table, rooms, Config::default());
        // per bucket: spots, found, false persons, summed error
        let mut tally = [(0usize, 0usize, 0usize, 0.0f64); 3];
        for &(ahead, left) in &spots {
            let (r, _, frame) =
                run_point(&mut p, &mut house, &ROBOT, (ahead, left)).unwrap_or_else(|e| fail(e));
            let dist = ahead.hypot(left);
            let b = BUCKETS.iter().position(|&(_, lo, hi)| dist >= lo && dist < hi).unwrap_or(2);
            let persons = frame.detections.iter().filter(|d| d.class_id == coco::PERSON).count();
            let nearest = frame
                .people
                .iter()
                .filter_map(|q| q.position.map(|e| (e.x - r.truth.0).hypot(e.y - r.truth.1)))
                .fold(f64::INFINITY, f64::min);
            let found = nearest <= FOUND_WITHIN;
            let t = &mut tally[b];
            t.0 += 1;
            if found {
                t.1 += 1;
                t.3 += nearest;
            }
            t.2 += persons - found as usize;
        }
        let mut all = (0usize, 0usize, 0usize, 0.0f64);
        for (k, t) in tally.iter().enumerate() {
            all = (all.0 + t.0, all.1 + t.1, all.2 + t.2, all.3 + t.3);
            println!(
                "| `{}` | {} | {} | {} | {:.2} | {} | {:.3} |",
                people.name(),
                BUCKETS[k].0,
                t.0,
                t.1,
                t.1 as f64 / t.0.max(1) as f64,
                t.2,
                t.3 / t.1.max(1) as f64
            );
        }
        println!(
            "| `{}` | all | {} | {} | {:.2} | {} | {:.3} |",
            people.name(),
            all.0,
            all.1,
            all.1 as f64 / all.0.max(1) as f64,
            all.2,
            all.3 / all.1.max(1) as f64
        );
    }
}
