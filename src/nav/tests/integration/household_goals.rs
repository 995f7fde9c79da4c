//! The closed loop (simulator + localizer + navigator) drives Pepper from every semantic
//! node of the household to every other one: 72 goals, all reached without touching
//! anything, each on a path at most 1.2 times the shortest drivable one.
use crate::common;
use considerate_map::household;
use considerate_nav::closed_loop::{ClosedLoop, LoopConfig};
use considerate_nav::navigator::GoalStatus;

/// Drive from node `from` to each other node, each goal in a fresh run from `from`.
fn from_node(from: usize) {
    let h = common::household();
    let mut report = vec![];
    for to in 0..h.nodes.len() {
        if to == from {
            continue;
        }
        let (a, b) = (h.nodes[from].1, h.nodes[to].1);
        let mut l = ClosedLoop::new(&h.res, LoopConfig::default(), a);
        let r = l.drive_to(b, 240.0);
        let shortest = common::shortest(&a, &b);
        let ratio = r.travelled / shortest;
        let name = format!("{} -> {}", h.nodes[from].0, h.nodes[to].0);
        assert_eq!(r.status, GoalStatus::Succeeded, "{name}: {:?} after {:.1} s", r.status, r.time);
        assert!(r.collisions.is_empty(), "{name}: collided {:?}", r.collisions.first());
        // the local planner stops within xy_goal_tolerance of its estimate of the goal
        let miss = r.final_pose.distance(&b);
        assert!(miss < 0.2, "{name}: stopped {miss:.3} m from the goal");
        assert!(
            ratio <= 1.2,
            "{name}: drove {:.2} m, shortest {shortest:.2} m (x{ratio:.3})",
            r.travelled
        );
        assert!(
            l.localization_error.mean() < 0.1,
            "{name}: mean localization error {:.3}",
            l.localization_error.mean()
        );
        report.push(format!(
            "{name}: {:.1} s, x{ratio:.3}, localization mean {:.3} max {:.3}",
            r.time,
            l.localization_error.mean(),
            l.localization_error.max
        ));
    }
    eprintln!("{}", report.join("\n"));
}

macro_rules! from {
    ($($name:ident: $i:expr),* $(,)?) => { $( #[test] fn $name() { from_node($i); } )* };
}

from! {
    from_office: 0,
    from_bedroom: 1,
    from_charging_place: 2,
    from_alley: 3,
    from_living_room: 4,
    from_dining_room: 5,
    from_welcome_place: 6,
    from_kitchen: 7,
    from_caregiver_place: 8,
}

#[test]
fn the_graph_has_the_generators_nine_nodes_in_order() {
    // the test names above count on this order
    let names: Vec<&str> = common::household().nodes.iter().map(|n| n.0.as_str()).collect();
    assert_eq!(names, household::NODES.map(|n| n.1));
}
