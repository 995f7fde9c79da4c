//! The navigator node's ROS side over considerate_nav::navigator::MoveBaseNode: move_base's
//! topics and services wired to it, its outputs as messages and log lines.
use crate::costmap_topics::CostmapTopics;
use crate::deferred::{run_deferred, run_or_defer, Queued};
use crate::error::Result;
use crate::lockstep::{Counted, Loop, Member};
use crate::nav_common::*;
use crate::node::{advertise, lock};
use crate::publish::SendLogged;
use crate::ros_rate::Rate;
use considerate_nav::navigator::{
    GoalRequest, MoveBaseNode, MoveBaseOutput, PlanStart, TrackedGoal,
};
use considerate_nav::sim::Wake;
use considerate_nav::Pose2D;
use rosrust_msg::actionlib_msgs::{GoalID, GoalStatus, GoalStatusArray};
use rosrust_msg::move_base_msgs::{
    MoveBaseActionFeedback, MoveBaseActionGoal, MoveBaseActionResult, MoveBaseFeedback,
    MoveBaseGoal, RecoveryStatus,
};
use rosrust_msg::{geometry_msgs, nav_msgs, sensor_msgs, std_srvs};
use std::sync::{Arc, Mutex};

/// The node's state, shared with its callbacks; in lockstep they queue their work for the
/// next turn.
pub type State = Arc<Mutex<Queued<MoveBaseNode>>>;

pub fn ros_status(g: &TrackedGoal) -> GoalStatus {
    GoalStatus {
        goal_id: GoalID { stamp: time_from_sec(g.stamp), id: g.id.clone() },
        status: g.status,
        text: g.text.clone(),
    }
}

pub fn plan_msg(poses: &[Pose2D], frame: &str, stamp: rosrust::Time) -> nav_msgs::Path {
    let pose =
        |p| geometry_msgs::PoseStamped { header: header(frame, stamp), pose: ros_pose(p, 0.0) };
    nav_msgs::Path { header: header(frame, stamp), poses: poses.iter().map(pose).collect() }
}

pub fn goal_request(m: &MoveBaseActionGoal) -> GoalRequest {
    let target = &m.goal.target_pose;
    GoalRequest {
        id: m.goal_id.id.clone(),
        stamp: sec(&m.goal_id.stamp),
        frame: target.header.frame_id.clone(),
        pose: pose2d(&target.pose),
    }
}

/// What move_base publishes.
pub struct Pubs {
    status: Counted<GoalStatusArray>,
    feedback: Counted<MoveBaseActionFeedback>,
    result: Counted<MoveBaseActionResult>,
    cmd: Counted<geometry_msgs::Twist>,
    /// the global planner's plan (NavfnROS/plan) and the one DWA follows (its global_plan)
    global_plans: [rosrust::Publisher<nav_msgs::Path>; 2],
    local_plan: rosrust::Publisher<nav_msgs::Path>,
    current_goal: rosrust::Publisher<geometry_msgs::PoseStamped>,
    trajectory_cloud: rosrust::Publisher<sensor_msgs::PointCloud2>,
    cost_cloud: rosrust::Publisher<sensor_msgs::PointCloud2>,
    recovery: rosrust::Publisher<RecoveryStatus>,
    global_costmap: CostmapTopics,
    local_costmap: CostmapTopics,
    global_frame: String,
}

impl Pubs {
    /// cmd_vel and the action's status, feedback and result counted for the lockstep loop
    /// (an action client can be a member); everything else under move_base's names (the
    /// plans under its navfn and DWA planners' names, which rviz configs written for
    /// upstream expect).
    pub fn advertise(lp: &Loop, global_frame: &str) -> Result<Pubs> {
        Ok(Pubs {
            status: lp.publish("move_base/status", 10)?,
            feedback: lp.publish("move_base/feedback", 10)?,
            result: lp.publish("move_base/result", 10)?,
            cmd: lp.publish("cmd_vel", 10)?,
            global_plans: [
                advertise("move_base/NavfnROS/plan", 1)?,
                advertise("move_base/DWAPlannerROS/global_plan", 1)?,
            ],
            local_plan: advertise("move_base/DWAPlannerROS/local_plan", 1)?,
            current_goal: advertise("move_base/current_goal", 1)?,
            trajectory_cloud: advertise("move_base/DWAPlannerROS/trajectory_cloud", 1)?,
            cost_cloud: advertise("move_base/DWAPlannerROS/cost_cloud", 1)?,
            recovery: advertise("move_base/recovery_status", 1)?,
            // our one costmap is in the global frame; the local one is a window of it
            global_costmap: CostmapTopics::advertise("move_base/global_costmap", global_frame)?,
            local_costmap: CostmapTopics::advertise("move_base/local_costmap", global_frame)?,
            global_frame: global_frame.to_string(),
        })
    }

    /// Has someone new subscribed to a costmap (who must get the whole grid next)?
    pub fn costmap_subscribed(&self) -> bool {
        // both are asked: each remembers its own count
        let g = self.global_costmap.new_subscriber();
        self.local_costmap.new_subscriber() || g
    }

    /// Publish and say `out`, in order: results stamped `now` (when the goal ended), the
    /// rest `stamp` (the turn's time).
    pub fn send(&self, out: Vec<MoveBaseOutput>, now: f64, stamp: rosrust::Time) {
        for o in out {
            match o {
                MoveBaseOutput::Result(g) => self.result.send_logged(MoveBaseActionResult {
                    header: header("", time_from_sec(now)),
                    status: ros_status(&g),
                    ..Default::default()
                }),
                MoveBaseOutput::Cmd(t) => self.cmd.send_logged(ros_twist(&t)),
                MoveBaseOutput::Feedback(g, pose) => {
                    self.feedback.send_logged(MoveBaseActionFeedback {
                        header: header("", stamp),
                        status: ros_status(&g),
                        feedback: MoveBaseFeedback {
                            base_position: geometry_msgs::PoseStamped {
                                header: header(&self.global_frame, stamp),
                                pose: ros_pose(&pose, 0.0),
                            },
                        },
                    })
                }
                MoveBaseOutput::GlobalPlan(p) => {
                    for publisher in &self.global_plans {
                        publisher.send_logged(plan_msg(&p, &self.global_frame, stamp))
                    }
                }
                MoveBaseOutput::CurrentGoal(g) => {
                    self.current_goal.send_logged(geometry_msgs::PoseStamped {
                        header: header(&self.global_frame, stamp),
                        pose: ros_pose(&g, 0.0),
                    })
                }
                MoveBaseOutput::Recovery(r) => self.recovery.send_logged(RecoveryStatus {
                    pose_stamped: geometry_msgs::PoseStamped {
                        header: header(&self.global_frame, stamp),
                        pose: ros_pose(&r.pose, 0.0),
                    },
                    current_recovery_number: r.index as u16,
                    total_number_of_recoveries: r.total as u16,
                    recovery_behavior_name: r.name,
                }),
                MoveBaseOutput::TrajectoryCloud(points) => {
                    let names = ["x", "y", "z", "theta", "cost"];
                    let planar = points.iter().map(|p| [p[0], p[1], 0.0, p[2], p[3]]);
                    let cloud = point_cloud(&self.global_frame, stamp, &names, planar);
                    self.trajectory_cloud.send_logged(cloud)
                }
                MoveBaseOutput::CostCloud(points) => {
                    let names = ["x", "y", "z", "path_cost", "goal_cost", "occ_cost", "total_cost"];
                    let planar = points.iter().map(|p| [p[0], p[1], 0.0, p[2], p[3], p[4], p[5]]);
                    let cloud = point_cloud(&self.global_frame, stamp, &names, planar);
                    self.cost_cloud.send_logged(cloud)
                }
                MoveBaseOutput::GlobalCostmap(g) => self.global_costmap.send(g, stamp),
                MoveBaseOutput::LocalCostmap(g) => self.local_costmap.send(g, stamp),
                MoveBaseOutput::Footprint(corners) => {
                    self.global_costmap.send_footprint(&corners, stamp);
                    self.local_costmap.send_footprint(&corners, stamp);
                }
                MoveBaseOutput::LocalPlan(p) => {
                    self.local_plan.send_logged(plan_msg(&p, &self.global_frame, stamp))
                }
                MoveBaseOutput::StatusList(l) => self.status.send_logged(GoalStatusArray {
                    header: header("", stamp),
                    status_list: l.iter().map(ros_status).collect(),
                }),
                MoveBaseOutput::Info(t) => {
                    rosrust::ros_info!("move_base: {t}");
                }
                MoveBaseOutput::Warn(t) => {
                    rosrust::ros_warn!("move_base: {t}");
                }
                MoveBaseOutput::WarnRepeated(t) => {
                    rosrust::ros_warn_throttle!(5.0, "move_base: {t}");
                }
                MoveBaseOutput::Stepped { pose, map_to_odom, odom, vel, cmd } => {
                    if crate::lockstep::trace() {
                        eprintln!("NAVTRACE {now:.3} pose {pose:?} m2o {map_to_odom:?} odom {odom:?} vel {vel:?} cmd {cmd:?}");
                    }
                }
            }
        }
    }
}

/// move_base's subscriptions and services; they last as long as this.
pub struct Wiring {
    _subscribers: Vec<rosrust::Subscriber>,
    _services: Vec<rosrust::Service>,
}

/// The order a turn applies its inputs in (`run_or_defer`): the scan, then SLAM's map
/// (which rebuilds the costmap), then the action's goal and cancel (planned on that map).
/// Without a fixed order a scan and a map reaching one turn went in as their callback threads
/// happened to run, and a loaded machine drove another route.
const SCAN: u8 = 0;
const MAP: u8 = 1;
const ACTION: u8 = 2;

/// odom, scan, the action's goal and cancel, map (all counted: from a lockstep member they
/// are applied at the turn after they were sent, in the order above), move_base_simple/goal
/// (sent on as an action goal, as move_base does), ~make_plan (also as ~NavfnROS/make_plan)
/// and ~clear_costmaps.
pub fn wire(lp: &Loop, state: &State, pubs: &Arc<Pubs>, m2o: &MapToOdom) -> Result<Wiring> {
    let st = state.clone();
    let odom = lp.subscribe("odom", 100, move |m: nav_msgs::Odometry| {
        if let Some(p) = pose2d(&m.pose.pose) {
            lock(&st).odom(sec(&m.header.stamp), p, twist2d(&m.twist.twist));
        }
    })?;
    let (st, mo) = (state.clone(), m2o.clone());
    let scan = lp.subscribe("scan", 100, move |m: sensor_msgs::LaserScan| {
        let mo = mo.clone();
        // the robot's pose when the scan was taken, not now
        run_or_defer(&st, SCAN, move |s, _| s.scan(sec(&m.header.stamp), &nav_scan(&m), mo.pose()));
    })?;
    let (st, pb, mo) = (state.clone(), pubs.clone(), m2o.clone());
    let goal = lp.subscribe("move_base/goal", 10, move |m: MoveBaseActionGoal| {
        let (g, pb, mo) = (goal_request(&m), pb.clone(), mo.clone());
        run_or_defer(&st, ACTION, move |s, now| {
            pb.send(s.goal(g, mo.pose(), now), now, time_from_sec(now))
        });
    })?;
    let (st, pb) = (state.clone(), pubs.clone());
    let cancel = lp.subscribe("move_base/cancel", 10, move |m: GoalID| {
        let pb = pb.clone();
        run_or_defer(&st, ACTION, move |s, now| {
            pb.send(s.cancel(&m.id, sec(&m.stamp), now), now, time_from_sec(now))
        });
    })?;
    let simple_pub: rosrust::Publisher<MoveBaseActionGoal> = advertise("move_base/goal", 10)?;
    let simple = subscribe("move_base_simple/goal", 1, move |m: geometry_msgs::PoseStamped| {
        let t = rosrust::now();
        simple_pub.send_logged(MoveBaseActionGoal {
            header: header("", t),
            goal_id: GoalID { stamp: t, id: String::new() },
            goal: MoveBaseGoal { target_pose: m },
        });
    })?;
    // the same planner under move_base's name and under its global planner's (navfn's)
    let plan_service = |name: &str| {
        let (st, mo) = (state.clone(), m2o.clone());
        service::<nav_msgs::GetPlan>(name, move |req| make_plan(&st, &mo, req))
    };
    let make_plan = plan_service("~make_plan")?;
    let navfn_make_plan = plan_service("~NavfnROS/make_plan")?;
    // a new map (change_map, SLAM) replaces the costmap's static map
    let (st, pb) = (state.clone(), pubs.clone());
    // counted: a map dropped from a full queue would be waited for in vain
    let map = lp.subscribe("map", 10, move |m: nav_msgs::OccupancyGrid| {
        let (grid, pb) = (grid_of(&m), pb.clone());
        if let Some(e) = grid.defect() {
            rosrust::ros_warn!("move_base: a map on 'map' is unusable ({e}); the costmap is kept");
            return;
        }
        run_or_defer(&st, MAP, move |s, now| pb.send(s.map(grid), now, time_from_sec(now)));
    })?;
    let st = state.clone();
    let clear = service::<std_srvs::Empty>("~clear_costmaps", move |_| {
        lock(&st).clear_costmaps();
        Ok(std_srvs::EmptyRes {})
    })?;
    Ok(Wiring {
        _subscribers: vec![odom, scan, goal, cancel, simple, map],
        _services: vec![make_plan, navfn_make_plan, clear],
    })
}

/// A ~make_plan request: from the robot when the start has no frame, else from the start.
fn make_plan(
    st: &State,
    mo: &MapToOdom,
    req: nav_msgs::GetPlanReq,
) -> std::result::Result<nav_msgs::GetPlanRes, String> {
    let s = lock(st);
    let start = if req.start.header.frame_id.is_empty() {
        PlanStart::Robot
    } else {
        PlanStart::Pose(pose2d(&req.start.pose))
    };
    let (plan, why) =
        s.make_plan(start, pose2d(&req.goal.pose), mo.pose()).map_err(|e| e.to_string())?;
    if let Some(e) = why {
        rosrust::ros_warn!("move_base: make_plan: {e}");
    }
    Ok(nav_msgs::GetPlanRes { plan: plan_msg(&plan, &s.frames().global, rosrust::now()) })
}

/// An unorganised PointCloud2 of float32 fields `names`, one point per row.
pub fn point_cloud<const N: usize>(
    frame: &str,
    stamp: rosrust::Time,
    names: &[&str; N],
    rows: impl Iterator<Item = [f64; N]>,
) -> sensor_msgs::PointCloud2 {
    let fields = names
        .iter()
        .enumerate()
        .map(|(i, n)| sensor_msgs::PointField {
            name: n.to_string(),
            offset: 4 * i as u32,
            datatype: sensor_msgs::PointField::FLOAT32,
            count: 1,
        })
        .collect();
    let mut data = vec![];
    let mut width = 0;
    for row in rows {
        for v in row {
            data.extend_from_slice(&(v as f32).to_le_bytes());
        }
        width += 1;
    }
    let point_step = 4 * N as u32;
    sensor_msgs::PointCloud2 {
        header: header(frame, stamp),
        height: 1,
        width,
        fields,
        is_bigendian: false,
        point_step,
        row_step: point_step * width,
        data,
        is_dense: true,
    }
}

/// The control loop on the ROS clock (simulated when /use_sim_time is true) until the node
/// stops: a lockstep member's turns, or a free-running rate (a sim-time Rate waits for the
/// first /clock). controller_frequency may be reconfigured: the period is the one in force.
pub fn control_loop(
    lp: &Loop,
    state: &State,
    pubs: &Pubs,
    m2o: &MapToOdom,
    controller_frequency: f64,
    lockstep_on: bool,
) {
    let mut hz = controller_frequency;
    let mut rate = (!lockstep_on).then(|| Rate::new(hz));
    let mut member = lockstep_on.then(|| {
        Member::new(lp, Wake::NextStep, &[])
            .unwrap_or_else(|e| crate::node::fail(format!("lockstep: {e}")))
    });
    while rosrust::is_ok() {
        let turn = match member.as_mut().map(|m| m.next_turn()) {
            Some(None) => break,
            Some(t) => t,
            None => None,
        };
        let stamp = turn.map(|t| time_from_sec(t.stamp)).unwrap_or_else(rosrust::now);
        let now = sec(&stamp);
        {
            let mut s = lock(state);
            if pubs.costmap_subscribed() {
                s.resend_costmaps();
            }
            run_deferred(&mut *s, now);
            pubs.send(s.step(now, m2o.pose()), now, stamp);
            let in_force = s.navigator().params().controller_frequency;
            if in_force != hz {
                hz = in_force;
                rate = rate.map(|_| Rate::new(hz));
            }
        }
        let period = 1.0 / hz;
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
