//! pepper_sim: Pepper's holonomic base on the occupancy map (stands in for the robot and for
//! stage), over considerate_nav::sim::Simulator.
//!
//!     rosrun considerate pepper_sim [_initial_pose_x:=4.6 _initial_pose_y:=7.1 _initial_pose_a:=3.14]
//!
//! Subscribes `cmd_vel` (clamped to Pepper's limits; NaN/inf refused with a warning, the
//! base stops); publishes `odom` (nav_msgs/Odometry, odom -> base_footprint), tf
//! odom -> base_footprint, `scan` (61 naoqi-shaped beams in base_footprint, or
//! `~laser_beams` dense ones), `base_pose_ground_truth` (nav_msgs/Odometry in map, as stage
//! does), `~collision` (geometry_msgs/PoseStamped where the base stopped) with a warning,
//! `~obstacles` (visualization_msgs/MarkerArray, latched) and, when `/use_sim_time` is true,
//! `/clock`, and `~status` (considerate_msgs/SimStatus: real-time factor, clearance of the
//! footprint now and over the run, trajectory digest, lockstep members and late answers)
//! once per simulated second.
//!
//! Clock: with `/lockstep` true (and `/use_sim_time`) the clock steps only when the members
//! `~lockstep_members` (default [amcl, move_base], in the order they run within a step)
//! have answered their turns (docs/ros.md, "Lockstep"); `~speed_up` is then a cap (<= 0:
//! as fast as they answer). Free-running, the clock runs `~speed_up` times faster than the
//! wall clock, slowed by a governor while the controller's cmd_vel falls behind
//! (`~command_period`, 0.1 s). The footprint is the URDF's (`robot_description`, else
//! Pepper's built-in numbers; `~footprint_radius` overrides the radius). Tests move things with
//! `~obstacle` (visualization_msgs/Marker: ADD a CYLINDER (scale.x = diameter) or CUBE at
//! pose, DELETE by id, DELETEALL) and `~teleport` (geometry_msgs/PoseStamped in map: the
//! ground truth jumps, odometry does not notice: a kidnap).
use considerate_nav::sim::{Governor, LaserParams, SimParams, Simulator, StaticWorld};
use considerate_nav::{Pose2D, Twist};
use considerate_ros::lockstep::{self, Loop};
use considerate_ros::lockstep_stepper::Stepper;
use considerate_ros::nav_common::*;
use considerate_ros::sim_inputs::{shape_of, Command, Obstacles};
use considerate_ros::sim_outputs::{publish_state, warn_err, StatePubs, StatusClock};
use rosrust_msg::considerate_msgs::SimStatus;
use rosrust_msg::{geometry_msgs, rosgraph_msgs, visualization_msgs};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

fn sim_params() -> SimParams {
    let d = SimParams::default();
    let fp = robot_footprint("pepper_sim");
    let beams: i32 = param("~laser_beams", 61);
    let laser = if beams == 61 {
        LaserParams::default()
    } else {
        LaserParams::dense(beams.max(2) as usize)
    };
    SimParams {
        max_vel_x: param_f64("~max_vel_x", d.max_vel_x),
        max_vel_y: param_f64("~max_vel_y", d.max_vel_y),
        max_vel_trans: param_f64("~max_vel_trans", d.max_vel_trans),
        max_vel_theta: param_f64("~max_vel_theta", d.max_vel_theta),
        acc_lim_x: param_f64("~acc_lim_x", d.acc_lim_x),
        acc_lim_y: param_f64("~acc_lim_y", d.acc_lim_y),
        acc_lim_theta: param_f64("~acc_lim_theta", d.acc_lim_theta),
        footprint_radius: param_f64("~footprint_radius", fp.radius),
        footprint_offset_x: fp.offset_x,
        odom_noise_trans: param_f64("~odom_noise_trans", d.odom_noise_trans),
        odom_noise_rot: param_f64("~odom_noise_rot", d.odom_noise_rot),
        odom_noise_rot_per_m: param_f64("~odom_noise_rot_per_m", d.odom_noise_rot_per_m),
        laser: LaserParams {
            range_noise: param_f64("~laser_range_noise", LaserParams::default().range_noise),
            ..laser
        },
        seed: param::<i32>("~seed", d.seed as i32) as u64,
    }
}

fn main() {
    rosrust::init("pepper_sim");
    considerate_ros::keep_sockets_low_latency();
    let grid = match wait_for_map(param("~use_map_topic", false)) {
        Some(g) => g,
        None => return,
    };
    let use_sim_time: bool = param("/use_sim_time", false);
    let mut lockstep_on = lockstep::enabled();
    if lockstep_on && !use_sim_time {
        rosrust::ros_err!("pepper_sim: /lockstep needs /use_sim_time true (the simulator must own the clock); running free");
        lockstep_on = false;
    }
    let speed_up = param_f64("~speed_up", 1.0);
    let start = Pose2D::new(
        param_f64("~initial_pose_x", 4.6),
        param_f64("~initial_pose_y", 7.1),
        param_f64("~initial_pose_a", std::f64::consts::PI),
    );
    let dt = param_f64("~sim_dt", 0.05).clamp(0.005, 0.2);
    let scan_period = 1.0 / param_f64("~laser_frequency", 10.0).max(0.1);
    let odom_frame: String = param("~odom_frame_id", "odom".to_string());
    let base_frame: String = param("~base_frame_id", "base_footprint".to_string());
    let params = sim_params();
    let world = Arc::new(StaticWorld::from_grid(&grid));
    let mut sim = Simulator::new(world, params.clone(), start);

    let lp = Loop::new();
    let inbox: Arc<Mutex<Vec<Command>>> = Arc::default();
    let q = inbox.clone();
    let _cmd_sub = lp
        .subscribe("cmd_vel", 100, move |m: geometry_msgs::Twist| {
            q.lock().unwrap_or_else(|e| e.into_inner()).push(Command::Cmd(twist2d(&m)));
        })
        .expect("subscribe cmd_vel");
    let q = inbox.clone();
    let _obs_sub = rosrust::subscribe("~obstacle", 20, move |m: visualization_msgs::Marker| {
        let c = match m.action as u8 {
            visualization_msgs::Marker::ADD => match shape_of(&m) {
                Some(s) => Command::Add(m.id, s),
                None => {
                    rosrust::ros_warn!("pepper_sim: obstacle {} refused: type must be CYLINDER, SPHERE or CUBE with finite positive sizes", m.id);
                    return;
                }
            },
            visualization_msgs::Marker::DELETE => Command::Delete(m.id),
            visualization_msgs::Marker::DELETEALL => Command::DeleteAll,
            a => {
                rosrust::ros_warn!("pepper_sim: obstacle action {a} not understood");
                return;
            }
        };
        q.lock().unwrap_or_else(|e| e.into_inner()).push(c);
    })
    .expect("subscribe ~obstacle");
    let q = inbox.clone();
    let _tp_sub = rosrust::subscribe("~teleport", 5, move |m: geometry_msgs::PoseStamped| {
        match pose2d(&m.pose) {
            Some(p) if m.header.frame_id.trim_start_matches('/') == "map" => {
                q.lock().unwrap_or_else(|e| e.into_inner()).push(Command::Teleport(p))
            }
            _ => {
                rosrust::ros_warn!(
                    "pepper_sim: teleport refused: needs a finite pose in frame 'map' (got '{}')",
                    m.header.frame_id
                );
            }
        }
    })
    .expect("subscribe ~teleport");

    let clock_pub = if use_sim_time {
        Some(rosrust::publish::<rosgraph_msgs::Clock>("/clock", 1).expect("advertise /clock"))
    } else {
        None
    };
    let pubs = StatePubs {
        odom: lp.publish("odom", 100).expect("advertise odom"),
        ground_truth: lp
            .publish("base_pose_ground_truth", 100)
            .expect("advertise base_pose_ground_truth"),
        scan: lp.publish("scan", 100).expect("advertise scan"),
        tf: lp.publish("/tf", 100).expect("advertise /tf"),
    };
    let coll_pub = rosrust::publish::<geometry_msgs::PoseStamped>("~collision", 10)
        .expect("advertise ~collision");
    let status_pub = rosrust::publish::<SimStatus>("~status", 10).expect("advertise ~status");
    let mut obs_pub = rosrust::publish::<visualization_msgs::MarkerArray>("~obstacles", 1)
        .expect("advertise ~obstacles");
    obs_pub.set_latching(true);
    let members: Vec<String> =
        param("~lockstep_members", vec!["amcl".to_string(), "move_base".to_string()]);
    let mut ls =
        lockstep_on.then(|| Stepper::new(&lp, &members).expect("set up the lockstep topics"));

    // simulated time starts at 1 s on a fresh clock (0 means "no time yet" to ROS nodes)
    let t_offset = if use_sim_time { 1.0 } else { sec(&rosrust::now()) };
    let mut governor =
        Governor::new(if use_sim_time { speed_up } else { 1.0 }, param_f64("~command_period", 0.1));
    let mut next_scan = 0.0;
    let mut obstacles = Obstacles::default();
    let mut in_collision = false;
    let mut steps: u64 = 0;
    let mut status = StatusClock::new(t_offset);
    rosrust::ros_info!(
        "pepper_sim: {}x{} map, start ({:.2}, {:.2}, {:.2}), dt {} s, footprint r {:.3} m at x {:.3}, {}",
        grid.width, grid.height, start.x, start.y, start.theta, dt, params.footprint_radius, params.footprint_offset_x,
        match (use_sim_time, lockstep_on) {
            (false, _) => "wall clock".to_string(),
            (true, true) => format!("lockstep clock (cap x{speed_up})"),
            (true, false) => format!("free-running clock x{speed_up}"),
        }
    );
    if let Some(p) = &clock_pub {
        warn_err("/clock", p.send(rosgraph_msgs::Clock { clock: time_from_sec(t_offset) }));
    }
    if let Some(l) = ls.as_mut() {
        let join_limit =
            Duration::from_secs_f64(param_f64("~lockstep_join_timeout", 60.0).max(0.0));
        // nodes that start meanwhile need a first clock value
        l.wait_for_members(&lp, join_limit, || {
            if let Some(p) = &clock_pub {
                warn_err("/clock", p.send(rosgraph_msgs::Clock { clock: time_from_sec(t_offset) }));
            }
        });
    }
    let mut wall_next = Instant::now();
    while rosrust::is_ok() {
        let now = t_offset + sim.time();
        let stamp = time_from_sec(now);
        if let Some(l) = ls.as_mut() {
            l.drain(&lp);
            for t in l.coordinator.turns(now).into_iter().filter(|t| t.join) {
                l.turn(&lp, now, &t.member, true);
            }
        }
        // the state of this step, then the clock
        let scan_due = considerate_nav::time::reached(sim.time(), next_scan);
        publish_state(
            &mut sim,
            &pubs,
            &odom_frame,
            &base_frame,
            stamp,
            scan_due.then_some(scan_period),
            ls.as_mut().map(|l| &mut l.coordinator),
        );
        if scan_due {
            next_scan += scan_period;
        }
        if let Some(p) = &clock_pub {
            warn_err("/clock", p.send(rosgraph_msgs::Clock { clock: stamp }));
        }
        if let Some(l) = ls.as_mut() {
            for t in l.coordinator.turns(now).into_iter().filter(|t| !t.join) {
                l.turn(&lp, now, &t.member, false);
            }
            l.coordinator.end_step();
            // the commands the members counted must be in before the step integrates them
            if let Err(missing) = lp.wait_for(l.coordinator.counts(), l.timeout) {
                rosrust::ros_warn!("lockstep: stepping t = {now:.3} without {missing:?}");
            }
        }
        for c in std::mem::take(&mut *inbox.lock().unwrap_or_else(|e| e.into_inner())) {
            if let Command::Cmd(t) = &c {
                governor.command(now, t.speed() > 1e-6 || t.wz.abs() > 1e-6);
            }
            obstacles.apply(&mut sim, c, &obs_pub, stamp);
        }

        let was_moving = sim.velocity() != Twist::ZERO;
        let collision = sim.step(dt);
        steps += 1;
        if was_moving && sim.velocity() == Twist::ZERO {
            let p = sim.ground_truth();
            rosrust::ros_info!(
                "pepper_sim: at rest at t = {:.2} at ({:.6}, {:.6}, {:.6}), trajectory {:016x}",
                t_offset + sim.time(),
                p.x,
                p.y,
                p.theta,
                sim.trajectory_digest()
            );
        }
        match collision {
            Some(c) if !in_collision => {
                in_collision = true;
                rosrust::ros_warn!(
                    "pepper_sim: collision at ({:.2}, {:.2}){}; the base stopped",
                    c.pose.x,
                    c.pose.y,
                    c.obstacle.map(|_| " with a movable obstacle").unwrap_or("")
                );
                warn_err(
                    "~collision",
                    coll_pub.send(geometry_msgs::PoseStamped {
                        header: header("map", time_from_sec(t_offset + sim.time())),
                        pose: ros_pose(&c.pose, 0.0),
                    }),
                );
            }
            Some(_) => {}
            None => in_collision = false,
        }
        let factor = if ls.is_some() { speed_up } else { governor.factor(t_offset + sim.time()) };
        if let Some(msg) = status.due(
            &sim,
            t_offset,
            steps,
            ls.as_ref().map(|l| &l.coordinator),
            governor.late_steps(),
        ) {
            warn_err("~status", status_pub.send(msg));
        }
        // pace: at most `factor` simulated seconds per wall second (none when <= 0)
        if factor > 0.0 {
            wall_next += Duration::from_secs_f64(dt / factor);
            let now_wall = Instant::now();
            if wall_next > now_wall {
                std::thread::sleep(wall_next - now_wall);
            } else if now_wall - wall_next > Duration::from_secs(1) {
                wall_next = now_wall; // do not race to catch up after a stall
            }
        }
    }
}
