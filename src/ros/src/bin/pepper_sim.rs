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
//! `/clock` running `~speed_up` times faster than the wall clock. Tests move things with
//! `~obstacle` (visualization_msgs/Marker: ADD a CYLINDER (scale.x = diameter) or CUBE at
//! pose, DELETE by id, DELETEALL) and `~teleport` (geometry_msgs/PoseStamped in map: the
//! ground truth jumps, odometry does not notice: a kidnap).
use considerate_nav::sim::{LaserParams, Shape, SimParams, Simulator, StaticWorld};
use considerate_nav::{Pose2D, Twist};
use considerate_ros::nav_common::*;
use rosrust_msg::{geometry_msgs, nav_msgs, rosgraph_msgs, sensor_msgs, visualization_msgs};
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

enum Command {
    Cmd(Twist),
    Add(i32, Shape),
    Delete(i32),
    DeleteAll,
    Teleport(Pose2D),
}

fn shape_of(m: &visualization_msgs::Marker) -> Option<Shape> {
    let yaw = yaw_of(&m.pose.orientation).unwrap_or(0.0);
    let (x, y) = (m.pose.position.x, m.pose.position.y);
    let s = match m.type_ as u8 {
        visualization_msgs::Marker::CYLINDER | visualization_msgs::Marker::SPHERE => Shape::Circle { x, y, radius: m.scale.x / 2.0 },
        visualization_msgs::Marker::CUBE => Shape::Box { x, y, half_x: m.scale.x / 2.0, half_y: m.scale.y / 2.0, yaw },
        _ => return None,
    };
    s.is_valid().then_some(s)
}

fn marker_of(id: i32, s: &Shape, stamp: rosrust::Time) -> visualization_msgs::Marker {
    let mut m = visualization_msgs::Marker { header: header("map", stamp), ns: "pepper_sim_obstacles".into(), id, action: 0, ..Default::default() };
    m.color = rosrust_msg::std_msgs::ColorRGBA { r: 0.9, g: 0.4, b: 0.1, a: 0.9 };
    match *s {
        Shape::Circle { x, y, radius } => {
            m.type_ = visualization_msgs::Marker::CYLINDER as i32;
            m.pose = ros_pose(&Pose2D::new(x, y, 0.0), 0.4);
            m.scale = geometry_msgs::Vector3 { x: 2.0 * radius, y: 2.0 * radius, z: 0.8 };
        }
        Shape::Box { x, y, half_x, half_y, yaw } => {
            m.type_ = visualization_msgs::Marker::CUBE as i32;
            m.pose = ros_pose(&Pose2D::new(x, y, yaw), 0.4);
            m.scale = geometry_msgs::Vector3 { x: 2.0 * half_x, y: 2.0 * half_y, z: 0.8 };
        }
    }
    m
}

fn main() {
    rosrust::init("pepper_sim");
    considerate_ros::keep_sockets_low_latency();
    let grid = match wait_for_map(param("~use_map_topic", false)) {
        Some(g) => g,
        None => return,
    };
    let use_sim_time: bool = param("/use_sim_time", false);
    let speed_up = param_f64("~speed_up", 1.0).max(0.01);
    let start = Pose2D::new(param_f64("~initial_pose_x", 4.6), param_f64("~initial_pose_y", 7.1), param_f64("~initial_pose_a", 3.14159));
    let dt = param_f64("~sim_dt", 0.05).clamp(0.005, 0.2);
    let scan_period = 1.0 / param_f64("~laser_frequency", 10.0).max(0.1);
    let odom_frame: String = param("~odom_frame_id", "odom".to_string());
    let base_frame: String = param("~base_frame_id", "base_footprint".to_string());
    let d = SimParams::default();
    let beams: i32 = param("~laser_beams", 61);
    let laser = if beams == 61 { LaserParams::default() } else { LaserParams::dense(beams.max(2) as usize) };
    let params = SimParams {
        max_vel_x: param_f64("~max_vel_x", d.max_vel_x),
        max_vel_y: param_f64("~max_vel_y", d.max_vel_y),
        max_vel_trans: param_f64("~max_vel_trans", d.max_vel_trans),
        max_vel_theta: param_f64("~max_vel_theta", d.max_vel_theta),
        acc_lim_x: param_f64("~acc_lim_x", d.acc_lim_x),
        acc_lim_y: param_f64("~acc_lim_y", d.acc_lim_y),
        acc_lim_theta: param_f64("~acc_lim_theta", d.acc_lim_theta),
        footprint_radius: param_f64("~footprint_radius", d.footprint_radius),
        odom_noise_trans: param_f64("~odom_noise_trans", d.odom_noise_trans),
        odom_noise_rot: param_f64("~odom_noise_rot", d.odom_noise_rot),
        odom_noise_rot_per_m: param_f64("~odom_noise_rot_per_m", d.odom_noise_rot_per_m),
        laser: LaserParams { range_noise: param_f64("~laser_range_noise", LaserParams::default().range_noise), ..laser },
        seed: param::<i32>("~seed", d.seed as i32) as u64,
    };
    let world = Arc::new(StaticWorld::from_grid(&grid));
    let mut sim = Simulator::new(world, params, start);

    let inbox: Arc<Mutex<Vec<Command>>> = Arc::default();
    let q = inbox.clone();
    let _cmd_sub = rosrust::subscribe("cmd_vel", 1, move |m: geometry_msgs::Twist| {
        q.lock().unwrap().push(Command::Cmd(twist2d(&m)));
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
        q.lock().unwrap().push(c);
    })
    .expect("subscribe ~obstacle");
    let q = inbox.clone();
    let _tp_sub = rosrust::subscribe("~teleport", 5, move |m: geometry_msgs::PoseStamped| match pose2d(&m.pose) {
        Some(p) if m.header.frame_id.trim_start_matches('/') == "map" => q.lock().unwrap().push(Command::Teleport(p)),
        _ => {
 rosrust::ros_warn!("pepper_sim: teleport refused: needs a finite pose in frame 'map' (got '{}')", m.header.frame_id);
 },
    })
    .expect("subscribe ~teleport");

    let clock_pub = if use_sim_time { Some(rosrust::publish::<rosgraph_msgs::Clock>("/clock", 1).expect("advertise /clock")) } else { None };
    let odom_pub = rosrust::publish::<nav_msgs::Odometry>("odom", 10).expect("advertise odom");
    let gt_pub = rosrust::publish::<nav_msgs::Odometry>("base_pose_ground_truth", 10).expect("advertise base_pose_ground_truth");
    let scan_pub = rosrust::publish::<sensor_msgs::LaserScan>("scan", 10).expect("advertise scan");
    let tf_pub = rosrust::publish::<rosrust_msg::tf2_msgs::TFMessage>("/tf", 100).expect("advertise /tf");
    let coll_pub = rosrust::publish::<geometry_msgs::PoseStamped>("~collision", 10).expect("advertise ~collision");
    let mut obs_pub = rosrust::publish::<visualization_msgs::MarkerArray>("~obstacles", 1).expect("advertise ~obstacles");
    obs_pub.set_latching(true);

    // simulated time starts at 1 s on a fresh clock (0 means "no time yet" to ROS nodes)
    let t_offset = if use_sim_time { 1.0 } else { sec(&rosrust::now()) };
    let wall_start = Instant::now();
    let mut next_scan = 0.0;
    let mut ids: BTreeMap<i32, u32> = BTreeMap::new();
    let mut shapes: BTreeMap<i32, Shape> = BTreeMap::new();
    let mut in_collision = false;
    let mut steps: u64 = 0;
    rosrust::ros_info!(
        "pepper_sim: {}x{} map, start ({:.2}, {:.2}, {:.2}), dt {} s, {} clock x{}",
        grid.width, grid.height, start.x, start.y, start.theta, dt,
        if use_sim_time { "simulated" } else { "wall" }, if use_sim_time { speed_up } else { 1.0 }
    );
    if let Some(p) = &clock_pub {
        let _ = p.send(rosgraph_msgs::Clock { clock: time_from_sec(t_offset) });
    }
    while rosrust::is_ok() {
        let mut obstacles_changed = false;
        for c in std::mem::take(&mut *inbox.lock().unwrap()) {
            match c {
                Command::Cmd(t) => {
                    if let Err(e) = sim.set_cmd_vel(t) {
                        rosrust::ros_warn!("pepper_sim: cmd_vel ({}, {}, {}) refused ({e:?}); stopping", t.vx, t.vy, t.wz);
                    }
                }
                Command::Add(id, s) => {
                    if let Some(old) = ids.remove(&id) {
                        sim.remove_obstacle(old);
                    }
                    match sim.add_obstacle(s) {
                        Ok(h) => {
                            ids.insert(id, h);
                            shapes.insert(id, s);
                        }
                        Err(e) => {
 rosrust::ros_warn!("pepper_sim: obstacle {id} refused ({e:?})");
 },
                    }
                    obstacles_changed = true;
                }
                Command::Delete(id) => {
                    if let Some(h) = ids.remove(&id) {
                        sim.remove_obstacle(h);
                    }
                    shapes.remove(&id);
                    obstacles_changed = true;
                }
                Command::DeleteAll => {
                    for (_, h) in std::mem::take(&mut ids) {
                        sim.remove_obstacle(h);
                    }
                    shapes.clear();
                    obstacles_changed = true;
                }
                Command::Teleport(p) => {
                    sim.teleport(p);
                    rosrust::ros_info!("pepper_sim: teleported to ({:.2}, {:.2}, {:.2})", p.x, p.y, p.theta);
                }
            }
        }
        if obstacles_changed {
            let stamp = time_from_sec(t_offset + sim.time());
            let mut markers = vec![visualization_msgs::Marker { ns: "pepper_sim_obstacles".into(), action: visualization_msgs::Marker::DELETEALL as i32, ..Default::default() }];
            markers.extend(shapes.iter().map(|(id, s)| marker_of(*id, s, stamp.clone())));
            let _ = obs_pub.send(visualization_msgs::MarkerArray { markers });
        }

        let collision = sim.step(dt);
        steps += 1;
        let now = t_offset + sim.time();
        let stamp = time_from_sec(now);
        if let Some(p) = &clock_pub {
            let _ = p.send(rosgraph_msgs::Clock { clock: stamp.clone() });
        }
        match collision {
            Some(c) if !in_collision => {
                in_collision = true;
                rosrust::ros_warn!("pepper_sim: collision at ({:.2}, {:.2}){}; the base stopped", c.pose.x, c.pose.y, c.obstacle.map(|_| " with a movable obstacle").unwrap_or(""));
                let _ = coll_pub.send(geometry_msgs::PoseStamped { header: header("map", stamp.clone()), pose: ros_pose(&c.pose, 0.0) });
            }
            Some(_) => {}
            None => in_collision = false,
        }
        let odom = sim.odom();
        let vel = sim.velocity();
        let mut msg = nav_msgs::Odometry { header: header(&odom_frame, stamp.clone()), child_frame_id: base_frame.clone(), ..Default::default() };
        msg.pose.pose = ros_pose(&odom, 0.0);
        msg.twist.twist = ros_twist(&vel);
        let _ = odom_pub.send(msg.clone());
        let _ = tf_pub.send(tf_message(transform(&odom_frame, &base_frame, stamp.clone(), &odom, 0.0)));
        msg.header.frame_id = "map".into();
        msg.pose.pose = ros_pose(&sim.ground_truth(), 0.0);
        let _ = gt_pub.send(msg);
        if sim.time() + 1e-9 >= next_scan {
            next_scan += scan_period;
            let scan = sim.scan();
            let _ = scan_pub.send(ros_scan(&scan, &base_frame, stamp, scan_period));
        }
        // pace: simulated time runs speed_up times faster than the wall clock
        let wall_target = Duration::from_secs_f64(steps as f64 * dt / if use_sim_time { speed_up } else { 1.0 });
        let elapsed = wall_start.elapsed();
        if wall_target > elapsed {
            std::thread::sleep(wall_target - elapsed);
        }
    }
}
