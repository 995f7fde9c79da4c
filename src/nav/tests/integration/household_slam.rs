//! The SLAM front end on the household: Pepper's laser and odometry noise, driven round every
//! room by the navigator (which localizes on the true map: the mapper only listens). The
//! mapper's pose must stay closer to the truth than the odometry, and its map must agree with
//! the true one.
use crate::common::{self, node};
use considerate_map::OccupancyGrid;
use considerate_nav::closed_loop::{ClosedLoop, LoopConfig, ROOM_TOUR};
use considerate_nav::navigator::GoalStatus;
use considerate_nav::slam::{LoopClosure, Mapper, SlamParams};
use considerate_nav::Pose2D;

/// Of the SLAM map's known cells, the share whose state agrees with the true map (occupied:
/// a true wall within one cell), the SLAM map's frame put on the true one by `anchor`.
fn agreement(slam: &OccupancyGrid, truth: &OccupancyGrid, anchor: &Pose2D) -> f64 {
    let (mut known, mut ok) = (0usize, 0usize);
    let at = |x: f64, y: f64| -> Option<i8> {
        let (cx, cy) = truth.world_to_cell(x, y)?;
        truth.get(cx as i64, cy as i64)
    };
    let wall_near = |x: f64, y: f64| {
        let r = truth.resolution;
        (-1..=1).any(|dy| (-1..=1).any(|dx| at(x + dx as f64 * r, y + dy as f64 * r) == Some(100)))
    };
    for cy in 0..slam.height {
        for cx in 0..slam.width {
            let v = slam.data[slam.index(cx, cy)];
            if v < 0 {
                continue;
            }
            known += 1;
            let (x, y) = slam.cell_to_world(cx, cy);
            let p = anchor.compose(&Pose2D::new(x, y, 0.0));
            let agrees = if v == 0 { at(p.x, p.y) == Some(0) } else { wall_near(p.x, p.y) };
            ok += agrees as usize;
        }
    }
    ok as f64 / known.max(1) as f64
}

/// One tour of every room with the mapper listening: the mean and largest pose error at the
/// end of each leg, the odometry's, the map agreement, keyframes and loops closed.
struct Tour {
    slam_err: Vec<f64>,
    odom_err: Vec<f64>,
    agreement: f64,
    keyframes: usize,
    loops: Vec<LoopClosure>,
}

fn tour(params: SlamParams) -> Tour {
    let start = node("charging_place");
    let mut l = ClosedLoop::new(&common::household().res, LoopConfig::default(), start);
    let mut mapper = Mapper::new(params);
    // the map frame is the odometry frame at the first scan; `anchor` puts it on the world
    let anchor = start.compose(&l.sim.odom().inverse());
    let (mut slam_err, mut odom_err) = (Vec::new(), Vec::new());
    for name in ROOM_TOUR {
        let mut last = None;
        let r = l.drive_to_observed(node(name), 120.0, &mut |t, odom, scan| {
            if let Some(u) = mapper.add_scan(t, odom, scan) {
                last = Some((u.pose, odom));
            }
        });
        assert_eq!(r.status, GoalStatus::Succeeded, "to {name}");
        assert!(r.collisions.is_empty(), "to {name}");
        // the last update of the leg against the truth at the end (the robot stands still)
        let truth = anchor.relative(&l.sim.ground_truth());
        if let Some((slam, odom)) = last {
            slam_err.push(slam.distance(&truth));
            odom_err.push(odom.distance(&truth));
        }
    }
    Tour {
        agreement: agreement(&mapper.grid().to_occupancy(), common::grid(), &anchor),
        keyframes: mapper.keyframes().len(),
        loops: mapper.loops().to_vec(),
        slam_err,
        odom_err,
    }
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn max(v: &[f64]) -> f64 {
    v.iter().cloned().fold(0.0, f64::max)
}

#[test]
fn maps_the_household_closer_to_the_truth_than_odometry() {
    let with = tour(SlamParams::default());
    let without = tour(SlamParams { loop_closure: false, ..SlamParams::default() });
    for (name, t) in [("loop closure", &with), ("front end only", &without)] {
        eprintln!(
            "slam ({name}): pose error mean {:.3} max {:.3} m (odometry {:.3} / {:.3} m), map \
             agreement {:.3}, {} keyframes, {} loops closed",
            mean(&t.slam_err),
            max(&t.slam_err),
            mean(&t.odom_err),
            max(&t.odom_err),
            t.agreement,
            t.keyframes,
            t.loops.len()
        );
    }
    let t = &with;
    assert!(max(&t.slam_err) < 0.2, "{:.3?}", t.slam_err);
    assert!(
        mean(&t.slam_err) < 0.5 * mean(&t.odom_err),
        "{:.3?} against odometry {:.3?}",
        t.slam_err,
        t.odom_err
    );
    assert!(t.agreement > 0.95, "agreement {}", t.agreement);
    // the tour comes back through the alley and the living room: loops are closed, and the
    // map they rebuild agrees with the truth better than the front end's alone
    assert!(!t.loops.is_empty() && without.loops.is_empty());
    // each closure as the slam node logs it: an old visit, a tight fit, a small correction
    let lp = SlamParams::default().loops;
    for l in &t.loops {
        assert!(l.old < l.new && l.path_between >= lp.min_path, "{l:?}");
        assert!(l.inliers >= lp.inlier_share, "{l:?}");
        let c = &l.correction;
        assert!(c.x.hypot(c.y) < lp.linear_window && c.theta.abs() < lp.angular_window, "{l:?}");
    }
    assert!(t.agreement >= without.agreement, "{} vs {}", t.agreement, without.agreement);
}
