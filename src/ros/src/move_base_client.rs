//! A move_base action client over the raw action topics (no actionlib crate
//! is published for Rust): `<ns>/goal`, `<ns>/cancel` out; `<ns>/status`,
//! `<ns>/result`, `<ns>/feedback` in, matched by goal id. It works against
//! this project's navigator and against any actionlib server, e.g. Debian's
//! python3-actionlib SimpleActionServer or the real move_base.
//!
//! Its topics are counted for the lockstep loop ([`MoveBaseClient::on_loop`]): a client
//! that is a member sees at each turn every status and result move_base sent before it.
//!
//! Only the newest goal matters: results of goals we replaced (preempted)
//! are ignored. A goal the server never acknowledges in its status within
//! `LOST_AFTER` is reported lost.

use crate::error::Result;
use crate::lockstep::{Counted, Loop};
use crate::node::lock;
use crate::publish::SendLogged;
use rosrust_msg::actionlib_msgs::{GoalID, GoalStatus, GoalStatusArray};
use rosrust_msg::geometry_msgs::{Point, Pose, PoseStamped, Quaternion};
use rosrust_msg::move_base_msgs::{
    MoveBaseActionFeedback, MoveBaseActionGoal, MoveBaseActionResult, MoveBaseGoal,
};
use rosrust_msg::std_msgs::Header;
use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

const LOST_AFTER: Duration = Duration::from_secs(10);

#[derive(Debug, Clone, PartialEq)]
pub enum GoalEvent {
    Succeeded,
    /// Aborted, rejected or lost, with the server's text (or ours).
    Failed(String),
    /// Preempted or recalled (after our own cancel).
    Cancelled,
}

#[derive(Default)]
struct Shared {
    current: Option<String>,
    sent_at: Option<Instant>,
    /// the goal's stamp (ROS time), for `poll_at`
    sent_stamp: f64,
    acknowledged: bool,
    status_seen: bool,
    events: VecDeque<GoalEvent>,
    feedback: Option<PoseStamped>,
}

pub struct MoveBaseClient {
    goal_pub: Counted<MoveBaseActionGoal>,
    cancel_pub: Counted<GoalID>,
    shared: Arc<Mutex<Shared>>,
    counter: Mutex<u64>,
    _subs: Vec<rosrust::Subscriber>,
    ns: String,
}

fn status_text(s: &GoalStatus) -> String {
    let name = match s.status {
        GoalStatus::PENDING => "pending",
        GoalStatus::ACTIVE => "active",
        GoalStatus::PREEMPTED => "preempted",
        GoalStatus::SUCCEEDED => "succeeded",
        GoalStatus::ABORTED => "aborted",
        GoalStatus::REJECTED => "rejected",
        GoalStatus::PREEMPTING => "preempting",
        GoalStatus::RECALLING => "recalling",
        GoalStatus::RECALLED => "recalled",
        GoalStatus::LOST => "lost",
        _ => "unknown status",
    };
    if s.text.is_empty() {
        name.to_string()
    } else {
        format!("{name}: {}", s.text)
    }
}

impl MoveBaseClient {
    /// `ns`: the action namespace, "move_base" for move_base.
    pub fn new(ns: &str) -> Result<MoveBaseClient> {
        MoveBaseClient::on_loop(ns, &Loop::new())
    }

    /// The same on the node's lockstep loop `lp`.
    pub fn on_loop(ns: &str, lp: &Loop) -> Result<MoveBaseClient> {
        let shared = Arc::new(Mutex::new(Shared::default()));
        let s1 = shared.clone();
        let status_sub =
            lp.subscribe(&format!("{ns}/status"), 100, move |m: GoalStatusArray| {
                let mut s = lock(&s1);
                s.status_seen = true;
                if let Some(id) = s.current.clone() {
                    if m.status_list.iter().any(|g| g.goal_id.id == id) {
                        s.acknowledged = true;
                    }
                }
            })?;
        let s2 = shared.clone();
        let result_sub =
            lp.subscribe(&format!("{ns}/result"), 100, move |m: MoveBaseActionResult| {
                let mut s = lock(&s2);
                if s.current.as_deref() != Some(m.status.goal_id.id.as_str()) {
                    return; // a goal we replaced
                }
                let event = match m.status.status {
                    GoalStatus::SUCCEEDED => GoalEvent::Succeeded,
                    GoalStatus::PREEMPTED | GoalStatus::RECALLED => GoalEvent::Cancelled,
                    _ => GoalEvent::Failed(status_text(&m.status)),
                };
                s.current = None;
                s.events.push_back(event);
            })?;
        let s3 = shared.clone();
        let feedback_sub =
            lp.subscribe(&format!("{ns}/feedback"), 100, move |m: MoveBaseActionFeedback| {
                let mut s = lock(&s3);
                if s.current.as_deref() == Some(m.status.goal_id.id.as_str()) {
                    s.feedback = Some(m.feedback.base_position);
                }
            })?;
        Ok(MoveBaseClient {
            goal_pub: lp.publish(&format!("{ns}/goal"), 10)?,
            cancel_pub: lp.publish(&format!("{ns}/cancel"), 10)?,
            ns: ns.to_string(),
            shared,
            counter: Mutex::new(0),
            _subs: vec![status_sub, result_sub, feedback_sub],
        })
    }

    /// The action namespace.
    pub fn namespace(&self) -> &str {
        &self.ns
    }

    /// The server listens to our goals and has sent at least one status.
    pub fn server_ready(&self) -> bool {
        self.goal_pub.subscriber_count() > 0 && lock(&self.shared).status_seen
    }

    /// Send a goal (replacing any current one, which the server preempts).
    pub fn send(&self, frame_id: &str, x: f64, y: f64, yaw: f64) -> String {
        self.send_at(rosrust::now(), frame_id, x, y, yaw)
    }

    /// The same, stamped `now` (a lockstep member's turn).
    pub fn send_at(&self, now: rosrust::Time, frame_id: &str, x: f64, y: f64, yaw: f64) -> String {
        let id = {
            let mut c = lock(&self.counter);
            *c += 1;
            format!("{}-{}-{}.{:09}", rosrust::name(), *c, now.sec, now.nsec)
        };
        {
            let mut s = lock(&self.shared);
            s.current = Some(id.clone());
            s.sent_at = Some(Instant::now());
            s.sent_stamp = now.seconds();
            s.acknowledged = false;
            s.events.clear();
            s.feedback = None;
        }
        let target_pose = PoseStamped {
            header: Header { seq: 0, stamp: now, frame_id: frame_id.to_string() },
            pose: Pose {
                position: Point { x, y, z: 0.0 },
                orientation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: (yaw / 2.0).sin(),
                    w: (yaw / 2.0).cos(),
                },
            },
        };
        let goal = MoveBaseActionGoal {
            header: Header { seq: 0, stamp: now, frame_id: String::new() },
            goal_id: GoalID { stamp: now, id: id.clone() },
            goal: MoveBaseGoal { target_pose },
        };
        if let Err(e) = self.goal_pub.send(goal) {
            rosrust::ros_err!("move_base client: cannot publish the goal: {e}");
        }
        id
    }

    /// Cancel the current goal, if any.
    pub fn cancel(&self) {
        let id = lock(&self.shared).current.take();
        if let Some(id) = id {
            self.cancel_pub.send_logged(GoalID { stamp: rosrust::Time::new(), id });
        }
    }

    pub fn has_goal(&self) -> bool {
        lock(&self.shared).current.is_some()
    }

    /// The next event of the current goal, if one happened (a goal is lost after
    /// `LOST_AFTER` of wall time).
    pub fn poll(&self) -> Option<GoalEvent> {
        self.next_event(|s| s.sent_at.is_some_and(|t| t.elapsed() > LOST_AFTER))
    }

    /// The same on the turn clock of a lockstep member, `now` (ROS time): a goal is lost
    /// after `LOST_AFTER` of it, so the verdict does not depend on the machine's load.
    pub fn poll_at(&self, now: rosrust::Time) -> Option<GoalEvent> {
        self.next_event(|s| now.seconds() - s.sent_stamp > LOST_AFTER.as_secs_f64())
    }

    fn next_event(&self, overdue: impl Fn(&Shared) -> bool) -> Option<GoalEvent> {
        let mut s = lock(&self.shared);
        if let Some(e) = s.events.pop_front() {
            return Some(e);
        }
        if s.current.is_some() && !s.acknowledged && overdue(&s) {
            s.current = None;
            return Some(GoalEvent::Failed(format!(
                "lost: the server did not acknowledge the goal within {} s",
                LOST_AFTER.as_secs()
            )));
        }
        None
    }

    /// The robot pose from the last feedback of the current goal.
    pub fn feedback(&self) -> Option<PoseStamped> {
        lock(&self.shared).feedback.clone()
    }
}
