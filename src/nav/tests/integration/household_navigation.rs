//! move_base behaviour on the household: obstacles the map does not know, goals that
//! cannot be reached, recovery behaviours, preemption and cancel.
use crate::common::{self, node};
use considerate_nav::closed_loop::{ClosedLoop, LoopConfig};
use considerate_nav::navigator::{GoalStatus, NavState};
use considerate_nav::sim::Shape;
use considerate_nav::{Pose2D, Twist};

fn run_from(start: Pose2D) -> ClosedLoop {
    ClosedLoop::new(&common::household().res, LoopConfig::default(), start)
}

#[test]
fn an_obstacle_dropped_in_the_alley_is_driven_around() {
    let (a, b) = (node("alley"), node("charging_place"));
    let mut l = run_from(a);
    // the static plan runs straight along the alley (y = 7.35)
    let plan = l.navigator.make_plan(&a, &b).unwrap();
    assert!(plan
        .poses
        .iter()
        .filter(|p| (p.x - 4.2).abs() < 0.1)
        .all(|p| (p.y - 7.35).abs() < 0.1));
    l.navigator.set_goal(b, 0.0).unwrap();
    l.run_for(1.0);
    // a box on that line, 0.3 m x 0.3 m, leaving 0.75 m free below it
    let bx = Shape::Box { x: 4.2, y: 7.6, half_x: 0.15, half_y: 0.15, yaw: 0.0 };
    l.sim.add_obstacle(bx).unwrap();
    let mut lowest_near_box = f64::INFINITY;
    while l.navigator.status() == &GoalStatus::Active && l.time() < 120.0 {
        l.tick();
        let t = l.sim.ground_truth();
        if (t.x - 4.2).abs() < 0.15 {
            lowest_near_box = lowest_near_box.min(t.y);
        }
    }
    assert_eq!(l.navigator.status(), &GoalStatus::Succeeded);
    assert!(l.sim.collisions().is_empty(), "{:?}", l.sim.collisions());
    assert!(l.sim.ground_truth().distance(&b) < 0.2);
    // it went round underneath: the centre passed at least footprint + margin below the box
    assert!(lowest_near_box < 7.45 - 0.24, "passed the box at y = {lowest_near_box:.2}");
    // the laser put the box into the costmap, which the static map does not have
    assert!(l.navigator.costmap().cost_at(4.2, 7.5) >= 253);
    let fresh =
        considerate_nav::costmap::Costmap::new(common::grid(), LoopConfig::default().nav.costmap);
    assert!(fresh.cost_at(4.2, 7.5) < 253);
}

#[test]
fn goals_in_walls_off_the_map_or_not_finite_are_refused_with_a_reason() {
    let mut l = run_from(node("living_room"));
    // the wall between the living and the dining room, at x = 3.8 .. 3.9
    let r = l.drive_to(Pose2D::new(3.85, 3.0, 0.0), 10.0);
    match &r.status {
        GoalStatus::Aborted(why) => assert!(
            why.contains("inside an obstacle of the map") && why.contains("(3.85, 3.00)"),
            "{why}"
        ),
        s => panic!("{s:?}"),
    }
    assert_eq!(r.status.code(), 4);
    assert!(r.time < 1e-9 && r.travelled == 0.0, "refused at once");
    let r = l.drive_to(Pose2D::new(40.0, 3.0, 0.0), 10.0);
    assert!(
        matches!(&r.status, GoalStatus::Aborted(w) if w.contains("off the map")),
        "{:?}",
        r.status
    );
    let r = l.drive_to(Pose2D::new(f64::NAN, 3.0, 0.0), 10.0);
    assert!(
        matches!(&r.status, GoalStatus::Rejected(w) if w.contains("non-finite")),
        "{:?}",
        r.status
    );
    assert_eq!(r.status.code(), 5);
    // the make_plan service says the same
    let e = l.navigator.make_plan(&node("living_room"), &Pose2D::new(3.85, 3.0, 0.0)).unwrap_err();
    assert!(e.to_string().contains("inside an obstacle"));
    // the navigator keeps working afterwards
    let r = l.drive_to(node("caregiver_place"), 60.0);
    assert_eq!(r.status, GoalStatus::Succeeded);
}

#[test]
fn a_goal_just_off_a_wall_is_approached_as_close_as_the_robot_fits() {
    let mut l = run_from(node("living_room"));
    // 0.1 m from the living room's west face of the dividing wall (x = 3.8)
    let goal = Pose2D::new(3.7, 3.0 + 1.0, 0.0);
    let plan = l.navigator.make_plan(&node("living_room"), &goal).unwrap();
    assert!(!plan.reaches_goal);
    let r = l.drive_to(goal, 60.0);
    assert_eq!(r.status, GoalStatus::Succeeded);
    assert!(r.collisions.is_empty());
    let miss = r.final_pose.distance(&goal);
    assert!(miss > 0.15 && miss < 0.45, "stopped {miss:.2} m from the goal");
}

#[test]
fn a_blocked_door_runs_the_recoveries_then_aborts_with_move_base_s_reason() {
    let mut l = run_from(node("alley"));
    // close the office door (x 1.8 .. 2.7 at y 8.0 .. 8.1) with a board in front of it
    l.sim
        .add_obstacle(Shape::Box { x: 2.25, y: 7.9, half_x: 0.55, half_y: 0.05, yaw: 0.0 })
        .unwrap();
    let r = l.drive_to(node("office"), 200.0);
    match &r.status {
        GoalStatus::Aborted(why) => {
            assert!(
                why.starts_with(
                    "Failed to find a valid plan. Even after executing recovery behaviors."
                ),
                "{why}"
            );
            assert!(why.contains("no path to the goal"), "{why}");
        }
        s => panic!("{s:?} after {:.1} s", r.time),
    }
    assert_eq!(
        l.navigator.recoveries_run(),
        ["conservative_reset", "rotate_recovery", "aggressive_reset", "rotate_recovery"]
    );
    assert!(r.collisions.is_empty());
    // planner_patience (5 s) and two full turns at most 1 rad/s
    assert!(r.time > 5.0 + 2.0 * std::f64::consts::TAU, "{:.1}", r.time);
    assert_eq!(l.navigator.state(), NavState::Idle);
    // with the board gone the same goal succeeds
    l.sim.remove_obstacle(1);
    l.navigator.clear_costmaps();
    assert_eq!(l.drive_to(node("office"), 120.0).status, GoalStatus::Succeeded);
}

#[test]
fn a_new_goal_preempts_and_cancel_stops() {
    let mut l = run_from(node("living_room"));
    l.navigator.set_goal(node("kitchen"), 0.0).unwrap();
    l.run_for(3.0);
    assert_eq!(l.navigator.status(), &GoalStatus::Active);
    assert!(l.sim.velocity().speed() > 0.1);
    // a new goal replaces the active one and is the one reached
    let r = l.drive_to(node("caregiver_place"), 60.0);
    assert_eq!(r.status, GoalStatus::Succeeded);
    assert!(l.sim.ground_truth().distance(&node("caregiver_place")) < 0.2);
    // cancel: PREEMPTED, zero velocity commands from then on
    l.navigator.set_goal(node("office"), l.time()).unwrap();
    l.run_for(3.0);
    l.navigator.cancel();
    assert_eq!(l.navigator.status(), &GoalStatus::Preempted);
    assert_eq!(l.navigator.status().code(), 2);
    l.run_for(3.0);
    assert_eq!(l.sim.cmd_vel(), Twist::ZERO);
    assert!(l.sim.velocity().speed() < 1e-9);
}

#[test]
fn oscillation_is_detected_when_the_robot_cannot_make_progress() {
    // a base whose wheels only turn it in place: it never gets anywhere
    let mut cfg = LoopConfig::default();
    (cfg.sim.max_vel_x, cfg.sim.max_vel_y, cfg.sim.max_vel_trans) = (0.0, 0.0, 0.0);
    let mut l = ClosedLoop::new(&common::household().res, cfg, node("living_room"));
    l.navigator.set_goal(node("kitchen"), 0.0).unwrap();
    let mut clearing_at = None;
    while l.navigator.status() == &GoalStatus::Active && l.time() < 300.0 {
        l.tick();
        if clearing_at.is_none() && l.navigator.state() == NavState::Clearing {
            clearing_at = Some(l.time());
        }
    }
    // oscillation_timeout is 10 s in the Pepper set-up
    let t = clearing_at.expect("went to CLEARING");
    assert!(t > 9.9 && t < 10.5, "clearing started at {t}");
    assert!(
        matches!(l.navigator.status(), GoalStatus::Aborted(w) if w.starts_with("Robot is oscillating. Even after executing recovery behaviors.")),
        "{:?}",
        l.navigator.status()
    );
    assert_eq!(l.navigator.recoveries_run().len(), 4);
}

#[test]
fn runs_are_reproducible() {
    let run = || {
        let mut l = run_from(node("office"));
        let r = l.drive_to(node("alley"), 60.0);
        (r, l.estimated_pose(), l.localizer.particles().len())
    };
    assert_eq!(run(), run());
}
