//! The localizer on the household with Pepper's laser: convergence from an uncertain
//! initial pose, recovery from a kidnap through global localization, accuracy over a
//! tour of every room, and a denser laser.
use crate::common::{self, node};
use considerate_nav::amcl::AmclParams;
use considerate_nav::closed_loop::{ClosedLoop, LoopConfig, ROOM_TOUR};
use considerate_nav::navigator::GoalStatus;
use considerate_nav::sim::LaserParams;
use considerate_nav::{Pose2D, Twist};

fn error(l: &ClosedLoop) -> f64 {
    l.estimated_pose().distance(&l.sim.ground_truth())
}

/// Turn in place by hand (no goal active) for `secs`.
fn turn(l: &mut ClosedLoop, secs: f64) {
    l.sim.set_cmd_vel(Twist::new(0.0, 0.0, 0.6)).unwrap();
    l.run_for(secs);
    l.sim.set_cmd_vel(Twist::ZERO).unwrap();
    l.run_for(1.0);
}

#[test]
fn converges_from_an_uncertain_initial_pose() {
    let truth = node("living_room");
    let mut l = ClosedLoop::new(&common::household().res, LoopConfig::default(), truth);
    // rviz's 2D Pose Estimate: 0.35 m and 0.15 rad off, with amcl's initial covariance
    let d = AmclParams::default();
    let cov =
        [[d.initial_cov_xx, 0.0, 0.0], [0.0, d.initial_cov_yy, 0.0], [0.0, 0.0, d.initial_cov_aa]];
    l.localizer.set_initial_pose(Pose2D::new(truth.x + 0.3, truth.y - 0.18, 0.15), cov).unwrap();
    assert!(error(&l) > 0.3);
    turn(&mut l, 6.0);
    let (e, a) = l.localizer.error_to(&l.sim.ground_truth());
    assert!(e < 0.1 && a < 0.1, "after one turn: {e:.3} m, {a:.3} rad");
    assert!(
        l.localizer.estimate().position_stddev() < 0.15,
        "{:?}",
        l.localizer.estimate().covariance
    );
    // and stays converged while driving
    let r = l.drive_to(node("dining_room"), 60.0);
    assert_eq!(r.status, GoalStatus::Succeeded);
    assert!(error(&l) < 0.1, "{}", error(&l));
}

#[test]
fn recovers_from_a_kidnap_through_global_localization() {
    let mut l =
        ClosedLoop::new(&common::household().res, LoopConfig::default(), node("living_room"));
    assert_eq!(l.drive_to(node("caregiver_place"), 60.0).status, GoalStatus::Succeeded);
    assert!(error(&l) < 0.1);
    // carried to the bedroom: odometry notices nothing, the estimate is 7 m off
    l.sim.teleport(Pose2D::new(4.2, 10.2, -2.0));
    l.run_for(1.0);
    assert!(error(&l) > 5.0);
    l.localizer.global_localization();
    assert_eq!(l.localizer.particles().len(), AmclParams::default().max_particles);
    assert!(l.localizer.is_searching());
    turn(&mut l, 12.0);
    let (e, a) = l.localizer.error_to(&l.sim.ground_truth());
    assert!(
        e < 0.15 && a < 0.15,
        "after global localization: {e:.3} m, {a:.3} rad, {} particles",
        l.localizer.particles().len()
    );
    assert!(!l.localizer.is_searching());
    assert!(
        l.localizer.particles().len() < 1000,
        "KLD shrank the set: {}",
        l.localizer.particles().len()
    );
    // localized again: it can navigate
    let r = l.drive_to(node("alley"), 60.0);
    assert_eq!(r.status, GoalStatus::Succeeded);
    assert!(r.collisions.is_empty());
    assert!(error(&l) < 0.1);
}

#[test]
fn global_localization_finds_the_robot_in_other_rooms_too() {
    for spot in [
        Pose2D::new(1.5, 9.0, 1.0),
        Pose2D::new(5.2, 3.1, 3.0),
        Pose2D::new(2.5, 5.2, 2.0),
        Pose2D::new(4.0, 7.3, 0.0),
    ] {
        let mut l =
            ClosedLoop::new(&common::household().res, LoopConfig::default(), node("living_room"));
        l.run_for(1.0);
        l.sim.teleport(spot);
        l.localizer.global_localization();
        turn(&mut l, 12.0);
        let (e, a) = l.localizer.error_to(&l.sim.ground_truth());
        assert!(e < 0.15 && a < 0.15, "kidnapped to {spot:?}: {e:.3} m, {a:.3} rad");
    }
}

#[test]
fn mean_error_over_a_tour_of_every_room_is_under_ten_centimetres() {
    let tour = ROOM_TOUR;
    let mut l = ClosedLoop::new(&common::household().res, LoopConfig::default(), node(tour[0]));
    for name in &tour[1..] {
        let r = l.drive_to(node(name), 120.0);
        assert_eq!(r.status, GoalStatus::Succeeded, "to {name}");
        assert!(r.collisions.is_empty(), "to {name}");
    }
    let e = l.localization_error;
    eprintln!(
        "tour: {:.0} s, {:.1} m, localization error mean {:.3} m, max {:.3} m at {:?}",
        l.time(),
        l.sim.travelled(),
        e.mean(),
        e.max,
        e.max_at
    );
    assert!(e.count > 1000);
    assert!(e.mean() < 0.10, "mean {:.3}", e.mean());
    assert!(e.max < 0.3, "max {:.3}", e.max);
}

#[test]
fn a_denser_laser_works_the_same_way() {
    let mut cfg = LoopConfig::default();
    cfg.sim.laser = LaserParams::dense(240);
    let mut l = ClosedLoop::new(&common::household().res, cfg, node("office"));
    assert_eq!(l.sim.scan().ranges.len(), 240);
    let r = l.drive_to(node("kitchen"), 120.0);
    assert_eq!(r.status, GoalStatus::Succeeded);
    assert!(r.collisions.is_empty());
    assert!(l.localization_error.mean() < 0.1);
}
