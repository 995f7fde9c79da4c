//! navigator: move_base's interface over considerate_nav::navigator::Navigator (layered
//! costmap, A* global planner, holonomic DWA local planner, recoveries). Run it with the
//! node name `move_base` so that every name is move_base's:
//!
//!     rosrun considerate navigator __name:=move_base
//!
//! Action server `move_base` (move_base_msgs/MoveBaseAction) on the raw topics
//! move_base/{goal,cancel} in and move_base/{status,feedback,result} out, with actionlib's
//! GoalStatus codes: a new goal preempts the active one (PREEMPTED), cancel gives
//! PREEMPTED, a goal in an unknown frame, with NaN or an invalid quaternion, off the map or
//! inside a wall is ABORTED with a text saying why. Also `move_base_simple/goal`
//! (PoseStamped, republished as an action goal as move_base does), services `~make_plan`
//! (nav_msgs/GetPlan) and `~clear_costmaps` (std_srvs/Empty), `cmd_vel` out, and the plans
//! for rviz on `/considerate/global_plan` and `/considerate/local_plan` (nav_msgs/Path).
//! The robot pose is tf map -> odom (from /tf, the localizer's) composed with `odom`
//! (nav_msgs/Odometry); obstacles come from `scan`. Parameters: move_base's, costmap_2d's
//! (under ~global_costmap/), global_planner's (~GlobalPlanner/) and DWA's
//! (~DWAPlannerROS/); see docs/ros.md.
//!
//! With `/lockstep` true it is a lockstep member that runs every control period in its turn:
//! goals, cancels and scans that arrived are applied at the start of the turn, at the turn's
//! simulated time, so what it does never depends on when a message happened to arrive
//! (docs/ros.md, "Lockstep").
use considerate_nav::navigator::{GoalStatus, GoalTracker, NavParams, Navigator, TrackedGoal};
use considerate_nav::sim::Wake;
use considerate_nav::{Pose2D, Twist};
use considerate_ros::deferred::{run_deferred, run_or_defer, Deferred, Defers};
use considerate_ros::lockstep::{self, Counted, Loop, Member};
use considerate_ros::nav_common::*;
use considerate_ros::publish::SendLogged;
use rosrust_msg::actionlib_msgs::{GoalID, GoalStatus as RosStatus, GoalStatusArray};
use rosrust_msg::move_base_msgs::{
    MoveBaseActionFeedback, MoveBaseActionGoal, MoveBaseActionResult, MoveBaseFeedback,
    MoveBaseGoal,
};
use rosrust_msg::{geometry_msgs, nav_msgs, sensor_msgs, std_srvs};
use std::sync::{Arc, Mutex};

fn params() -> NavParams {
    let d = NavParams::pepper();
    let f = |n: &str, v: f64| param_f64(&format!("~{n}"), v);
    let b = |n: &str, v: bool| param::<bool>(&format!("~{n}"), v);
    let c = &d.costmap;
    let p = &d.planner;
    let w = &d.dwa;
    let gc = |n: &str, v: f64| f(&format!("global_costmap/{n}"), v);
    let dw = |n: &str, v: f64| f(&format!("DWAPlannerROS/{n}"), v);
    let du =
        |n: &str, v: usize| param::<i32>(&format!("~DWAPlannerROS/{n}"), v as i32).max(1) as usize;
    let gp = |n: &str, v: f64| f(&format!("GlobalPlanner/{n}"), v);
    NavParams {
        planner_frequency: f("planner_frequency", d.planner_frequency),
        controller_frequency: f("controller_frequency", d.controller_frequency).max(0.5),
        planner_patience: f("planner_patience", d.planner_patience),
        controller_patience: f("controller_patience", d.controller_patience),
        max_planning_retries: param("~max_planning_retries", d.max_planning_retries),
        oscillation_timeout: f("oscillation_timeout", d.oscillation_timeout),
        oscillation_distance: f("oscillation_distance", d.oscillation_distance),
        conservative_reset_dist: f("conservative_reset_dist", d.conservative_reset_dist),
        clearing_rotation_allowed: b("clearing_rotation_allowed", d.clearing_rotation_allowed),
        recovery_behavior_enabled: b("recovery_behavior_enabled", d.recovery_behavior_enabled),
        circumscribed_radius: gc("circumscribed_radius", d.circumscribed_radius),
        monitor: considerate_nav::navigator::MonitorParams {
            footprint: robot_footprint("move_base"),
            margin: f("collision_monitor/margin", d.monitor.margin),
            reaction_time: f("collision_monitor/reaction_time", d.monitor.reaction_time),
            ..d.monitor.clone()
        },
        costmap: considerate_nav::costmap::CostmapParams {
            robot_radius: gc("robot_radius", c.robot_radius),
            inflation_radius: gc("inflation_radius", c.inflation_radius),
            cost_scaling_factor: gc("cost_scaling_factor", c.cost_scaling_factor),
            obstacle_range: gc("obstacle_range", c.obstacle_range),
            raytrace_range: gc("raytrace_range", c.raytrace_range),
            track_unknown_space: b("global_costmap/track_unknown_space", c.track_unknown_space),
            footprint_clearing_enabled: b(
                "global_costmap/footprint_clearing_enabled",
                c.footprint_clearing_enabled,
            ),
            ..c.clone()
        },
        planner: considerate_nav::planner::PlannerParams {
            lethal_cost: param::<i32>("~GlobalPlanner/lethal_cost", p.lethal_cost as i32)
                .clamp(1, 254) as u8,
            neutral_cost: gp("neutral_cost", p.neutral_cost),
            cost_factor: gp("cost_factor", p.cost_factor),
            default_tolerance: gp("default_tolerance", p.default_tolerance),
            allow_unknown: b("GlobalPlanner/allow_unknown", p.allow_unknown),
        },
        dwa: considerate_nav::dwa::DwaParams {
            max_vel_x: dw("max_vel_x", w.max_vel_x),
            min_vel_x: dw("min_vel_x", w.min_vel_x),
            max_vel_y: dw("max_vel_y", w.max_vel_y),
            min_vel_y: dw("min_vel_y", w.min_vel_y),
            max_vel_trans: dw("max_vel_trans", w.max_vel_trans),
            min_vel_trans: dw("min_vel_trans", w.min_vel_trans),
            max_vel_theta: dw("max_vel_theta", w.max_vel_theta),
            min_vel_theta: dw("min_vel_theta", w.min_vel_theta),
            acc_lim_x: dw("acc_lim_x", w.acc_lim_x),
            acc_lim_y: dw("acc_lim_y", w.acc_lim_y),
            acc_lim_theta: dw("acc_lim_theta", w.acc_lim_theta),
            sim_time: dw("sim_time", w.sim_time),
            sim_granularity: dw("sim_granularity", w.sim_granularity),
            angular_sim_granularity: dw("angular_sim_granularity", w.angular_sim_granularity),
            vx_samples: du("vx_samples", w.vx_samples),
            vy_samples: du("vy_samples", w.vy_samples),
            vth_samples: du("vth_samples", w.vth_samples),
            path_distance_bias: dw("path_distance_bias", w.path_distance_bias),
            goal_distance_bias: dw("goal_distance_bias", w.goal_distance_bias),
            occdist_scale: dw("occdist_scale", w.occdist_scale),
            forward_point_distance: dw("forward_point_distance", w.forward_point_distance),
            xy_goal_tolerance: dw("xy_goal_tolerance", w.xy_goal_tolerance),
            yaw_goal_tolerance: dw("yaw_goal_tolerance", w.yaw_goal_tolerance),
            trans_stopped_vel: dw("trans_stopped_vel", w.trans_stopped_vel),
            theta_stopped_vel: dw("theta_stopped_vel", w.theta_stopped_vel),
            ..w.clone()
        },
    }
}

struct State {
    nav: Navigator,
    /// lockstep: the goals, cancels and scans that arrived since the last turn
    deferred: Deferred<State>,
    /// the action server's goals (considerate_nav::navigator::GoalTracker)
    goals: GoalTracker,
    odom: OdomHistory,
    was_active: bool,
}

struct Pubs {
    status: rosrust::Publisher<GoalStatusArray>,
    feedback: rosrust::Publisher<MoveBaseActionFeedback>,
    result: rosrust::Publisher<MoveBaseActionResult>,
    cmd: Counted<geometry_msgs::Twist>,
    global_plan: rosrust::Publisher<nav_msgs::Path>,
    local_plan: rosrust::Publisher<nav_msgs::Path>,
}

impl Defers for State {
    fn deferred(&mut self) -> &mut Deferred<State> {
        &mut self.deferred
    }
}

fn send_cmd(pubs: &Pubs, t: &Twist) {
    if let Err(e) = pubs.cmd.send(ros_twist(t)) {
        rosrust::ros_warn_throttle!(5.0, "move_base: cannot publish cmd_vel: {e}");
    }
}

fn ros_status(t: &TrackedGoal) -> RosStatus {
    RosStatus {
        goal_id: GoalID { stamp: time_from_sec(t.stamp), id: t.id.clone() },
        status: t.status,
        text: t.text.clone(),
    }
}

/// move_base/result for a goal that ended (and a warning when it failed).
fn publish_finished(pubs: &Pubs, g: &TrackedGoal, now: f64) {
    let mut r =
        MoveBaseActionResult { header: header("", time_from_sec(now)), ..Default::default() };
    r.status = ros_status(g);
    pubs.result.send_logged(r);
    if g.status == RosStatus::ABORTED || g.status == RosStatus::REJECTED {
        let how = if g.status == RosStatus::ABORTED { "aborted" } else { "rejected" };
        rosrust::ros_warn!("move_base: goal {} {how}: {}", g.id, g.text);
    }
}

impl State {
    fn finish(&mut self, id: &str, status: u8, text: &str, pubs: &Pubs, now: f64) {
        if let Some(g) = self.goals.finish(id, status, text, now) {
            publish_finished(pubs, &g, now);
        }
    }

    fn robot_pose(&self, m2o: &MapToOdom) -> Option<(Pose2D, Twist)> {
        let (o, v) = self.odom.latest()?;
        let (m, _) = m2o.get()?;
        Some((m.compose(&o), v))
    }
}

fn plan_msg(poses: &[Pose2D], frame: &str, stamp: rosrust::Time) -> nav_msgs::Path {
    nav_msgs::Path {
        header: header(frame, stamp),
        poses: poses
            .iter()
            .map(|p| geometry_msgs::PoseStamped {
                header: header(frame, stamp),
                pose: ros_pose(p, 0.0),
            })
            .collect(),
    }
}

fn main() {
    rosrust::init("move_base");
    considerate_ros::keep_sockets_low_latency();
    let p = params();
    let global_frame: String = param("~global_costmap/global_frame", "map".to_string());
    let odom_frame: String = param("~odom_frame_id", "odom".to_string());
    let Some(grid) = wait_for_map(param("~use_map_topic", false)) else { return };
    let nav = Navigator::new(p.clone(), &grid);
    rosrust::ros_info!(
        "move_base: map {}x{}, controller {} Hz, planner {} Hz, robot_radius {} m",
        grid.width,
        grid.height,
        p.controller_frequency,
        p.planner_frequency,
        p.costmap.robot_radius
    );
    let lockstep_on = lockstep::enabled();
    let lp = Loop::new();
    let state = Arc::new(Mutex::new(State {
        nav,
        deferred: Deferred::new(lockstep_on),
        goals: GoalTracker::new(),
        odom: OdomHistory::default(),
        was_active: false,
    }));
    let pubs = Arc::new(Pubs {
        status: rosrust::publish("move_base/status", 10).expect("advertise status"),
        feedback: rosrust::publish("move_base/feedback", 10).expect("advertise feedback"),
        result: rosrust::publish("move_base/result", 10).expect("advertise result"),
        cmd: lp.publish("cmd_vel", 10).expect("advertise cmd_vel"),
        global_plan: rosrust::publish("/considerate/global_plan", 1)
            .expect("advertise global_plan"),
        local_plan: rosrust::publish("/considerate/local_plan", 1).expect("advertise local_plan"),
    });
    let (m2o, _tf_sub) = MapToOdom::listen_in(&lp, &global_frame, &odom_frame);

    let st = state.clone();
    let _odom_sub = lp
        .subscribe("odom", 100, move |m: nav_msgs::Odometry| {
            if let Some(p) = pose2d(&m.pose.pose) {
                st.lock().unwrap_or_else(|e| e.into_inner()).odom.push(
                    sec(&m.header.stamp),
                    p,
                    twist2d(&m.twist.twist),
                );
            }
        })
        .expect("subscribe odom");

    let (st, mo) = (state.clone(), m2o.clone());
    let _scan_sub = lp
        .subscribe("scan", 100, move |m: sensor_msgs::LaserScan| {
            let mo = mo.clone();
            run_or_defer(&st, move |s, _| {
                // the robot's pose when the scan was taken, not now
                let at_scan = s.odom.at(sec(&m.header.stamp), 0.2);
                if let (Some(o), Some((m2o, _))) = (at_scan, mo.get()) {
                    s.nav.update_scan(sec(&m.header.stamp), &m2o.compose(&o), &nav_scan(&m));
                }
            });
        })
        .expect("subscribe scan");

    // action goals
    let (st, pb, mo, gf, of) =
        (state.clone(), pubs.clone(), m2o.clone(), global_frame.clone(), odom_frame.clone());
    let _goal_sub = rosrust::subscribe("move_base/goal", 10, move |m: MoveBaseActionGoal| {
        let (pb, mo, gf, of) = (pb.clone(), mo.clone(), gf.clone(), of.clone());
        run_or_defer(&st, move |s, now| {
        let (id_s, _, preempted) = s.goals.receive(&m.goal_id.id, sec(&m.goal_id.stamp), now);
        if let Some(old) = preempted {
            publish_finished(&pb, &old, now);
        }
        let target = &m.goal.target_pose;
        let frame = target.header.frame_id.trim_start_matches('/').to_string();
        let goal = match pose2d(&target.pose) {
            None => Err("Aborting on goal because it was sent with an invalid quaternion or a non-finite position".to_string()),
            Some(g) if frame == gf => Ok(g),
            Some(g) if frame == of => match mo.get() {
                Some((m2o, _)) => Ok(m2o.compose(&g)),
                None => Err(format!("goal in frame '{of}' but no transform {gf} -> {of} yet")),
            },
            Some(_) => Err(format!("goal frame '{frame}' unknown: goals must be in '{gf}' or '{of}'")),
        };
        match goal {
            Err(text) => {
                s.nav.cancel();
                s.finish(&id_s, RosStatus::ABORTED, &text, &pb, now);
            }
            Ok(g) => match s.nav.set_goal(g, now) {
                Ok(()) => {
                    s.goals.activate(&id_s);
                    rosrust::ros_info!(
                        "move_base: goal ({:.2}, {:.2}, {:.2}) at t = {now:.2}, from ({})",
                        g.x, g.y, g.theta,
                        s.robot_pose(&mo).map(|(p, _)| format!("{:.6}, {:.6}, {:.6}", p.x, p.y, p.theta)).unwrap_or_else(|| "no pose yet".into())
                    );
                }
                Err(e) => {
                    // move_base aborts goals it cannot use (e.g. an invalid quaternion)
                    let code = if matches!(e.status, GoalStatus::Rejected(_)) { RosStatus::REJECTED } else { RosStatus::ABORTED };
                    s.finish(&id_s, code, e.status.text(), &pb, now);
                }
            },
        }
        });
    })
    .expect("subscribe move_base/goal");

    let (st, pb) = (state.clone(), pubs.clone());
    let _cancel_sub = rosrust::subscribe("move_base/cancel", 10, move |m: GoalID| {
        let pb = pb.clone();
        run_or_defer(&st, move |s, now| {
            if let Some(g) = s.goals.cancel(&m.id, sec(&m.stamp), now) {
                s.nav.cancel();
                publish_finished(&pb, &g, now);
                send_cmd(&pb, &Twist::ZERO);
                rosrust::ros_info!("move_base: goal {} canceled", g.id);
            }
        });
    })
    .expect("subscribe move_base/cancel");

    // move_base_simple/goal -> an action goal on our own server
    let simple_pub: rosrust::Publisher<MoveBaseActionGoal> =
        rosrust::publish("move_base/goal", 10).expect("advertise move_base/goal");
    let _simple_sub =
        rosrust::subscribe("move_base_simple/goal", 1, move |m: geometry_msgs::PoseStamped| {
            let t = rosrust::now();
            simple_pub.send_logged(MoveBaseActionGoal {
                header: header("", t),
                goal_id: GoalID { stamp: t, id: String::new() },
                goal: MoveBaseGoal { target_pose: m },
            });
        })
        .expect("subscribe move_base_simple/goal");

    let (st, mo, gf) = (state.clone(), m2o.clone(), global_frame.clone());
    let _plan_srv = rosrust::service::<nav_msgs::GetPlan, _>("~make_plan", move |req| {
        let s = st.lock().unwrap();
        let start = if req.start.header.frame_id.is_empty() {
            s.robot_pose(&mo)
                .map(|(p, _)| p)
                .ok_or_else(|| "no robot pose yet (tf map -> odom and odom)".to_string())?
        } else {
            pose2d(&req.start.pose)
                .ok_or_else(|| "start has NaN or an invalid quaternion".to_string())?
        };
        let goal = pose2d(&req.goal.pose)
            .ok_or_else(|| "goal has NaN or an invalid quaternion".to_string())?;
        let plan = match s.nav.make_plan(&start, &goal) {
            Ok(p) => p.poses,
            Err(e) => {
                rosrust::ros_warn!("move_base: make_plan: {e}");
                vec![]
            }
        };
        Ok(nav_msgs::GetPlanRes { plan: plan_msg(&plan, &gf, rosrust::now()) })
    })
    .expect("advertise ~make_plan");
    let st = state.clone();
    let _clear_srv = rosrust::service::<std_srvs::Empty, _>("~clear_costmaps", move |_| {
        st.lock().unwrap().nav.clear_costmaps();
        Ok(std_srvs::EmptyRes {})
    })
    .expect("advertise ~clear_costmaps");

    // the control loop on the ROS clock (simulated when /use_sim_time is true)
    // free-running only: a sim-time Rate waits for the first /clock
    let mut rate =
        (!lockstep_on).then(|| considerate_ros::ros_rate::Rate::new(p.controller_frequency));
    let period = 1.0 / p.controller_frequency;
    let mut member =
        lockstep_on.then(|| Member::new(&lp, Wake::NextStep, &[]).expect("join the lockstep loop"));
    let status_period = 0.2; // actionlib's status_frequency 5 Hz
    let mut last_status = f64::NEG_INFINITY;
    let mut last_plan_len = usize::MAX;
    let mut last_plan_end = Pose2D::new(f64::NAN, 0.0, 0.0);
    while rosrust::is_ok() {
        let turn = match member.as_mut() {
            Some(m) => match m.next_turn() {
                Some(t) => Some(t),
                None => break,
            },
            None => None,
        };
        let now_t = turn.map(|t| time_from_sec(t.stamp)).unwrap_or_else(rosrust::now);
        let now = sec(&now_t);
        {
            let mut guard = state.lock().unwrap_or_else(|e| e.into_inner());
            let s = &mut *guard;
            run_deferred(s, now);
            if let Some(active) = s.goals.active().map(|g| g.id.clone()) {
                match s.robot_pose(&m2o) {
                    None => {
                        rosrust::ros_warn_throttle!(5.0, "move_base: no robot pose (tf {global_frame} -> {odom_frame} and odom); waiting");
                    }
                    Some((pose, vel)) => {
                        let out = s.nav.step(now, &pose, &vel);
                        if lockstep::trace() {
                            eprintln!(
                                "NAVTRACE {now:.3} pose {:?} m2o {:?} odom {:?} vel {:?} cmd {:?}",
                                pose,
                                m2o.get(),
                                s.odom.latest(),
                                vel,
                                out.cmd_vel
                            );
                        }
                        match &out.status {
                            GoalStatus::Active => {
                                send_cmd(&pubs, &out.cmd_vel);
                                let mut fb = MoveBaseActionFeedback {
                                    header: header("", now_t),
                                    ..Default::default()
                                };
                                if let Some(g) = s.goals.active() {
                                    fb.status = ros_status(g);
                                }
                                fb.feedback = MoveBaseFeedback {
                                    base_position: geometry_msgs::PoseStamped {
                                        header: header(&global_frame, now_t),
                                        pose: ros_pose(&pose, 0.0),
                                    },
                                };
                                pubs.feedback.send_logged(fb);
                                if let Some((i, r)) = out.recovery_started {
                                    rosrust::ros_warn!(
                                        "move_base: recovery behaviour {} ({})",
                                        i,
                                        r.name(p.conservative_reset_dist)
                                    );
                                }
                            }
                            st => {
                                let (code, text) = (st.code(), st.text().to_string());
                                send_cmd(&pubs, &Twist::ZERO);
                                s.finish(&active, code, &text, &pubs, now);
                            }
                        }
                    }
                }
                s.was_active = true;
            } else if s.was_active {
                send_cmd(&pubs, &Twist::ZERO);
                s.was_active = false;
            }
            // plans for rviz
            if let Some(plan) = s.nav.global_plan() {
                let end = *plan.poses.last().unwrap_or(&Pose2D::new(0.0, 0.0, 0.0));
                if plan.poses.len() != last_plan_len || end != last_plan_end {
                    last_plan_len = plan.poses.len();
                    last_plan_end = end;
                    pubs.global_plan.send_logged(plan_msg(&plan.poses, &global_frame, now_t));
                }
            }
            if s.goals.active().is_some() {
                if let Some(local) = s.nav.local_plan() {
                    pubs.local_plan.send_logged(plan_msg(&local.poses, &global_frame, now_t));
                }
            }
            if considerate_nav::time::reached(now - last_status, status_period) || now < last_status
            {
                last_status = now;
                let status_list = s.goals.status_list(now).iter().map(ros_status).collect();
                pubs.status.send_logged(GoalStatusArray { header: header("", now_t), status_list });
            }
        }
        match (member.as_ref(), turn) {
            (Some(m), Some(t)) => m.done(t, Wake::At(t.stamp + period)),
            _ => {
                if let Some(r) = rate.as_mut() {
                    r.sleep();
                }
            }
        }
    }
}
