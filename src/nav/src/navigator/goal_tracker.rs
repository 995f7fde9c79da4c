//! move_base's action-server bookkeeping without ROS: which goals it knows, their states
//! (actionlib's codes), which one the navigator drives, what a cancel request means, and
//! how long finished goals stay in the status list. The node turns the results into
//! messages.
//!
//! Policy, as actionlib's SimpleActionServer in move_base: a new goal preempts the active
//! one; a cancel with an id cancels that goal, with an empty id and a zero stamp every goal,
//! with an empty id and a stamp every goal stamped at or before it; finished goals stay in
//! the status list for `status_list_timeout` (5 s) and then leave.

/// actionlib_msgs/GoalStatus codes.
pub mod code {
    pub const PENDING: u8 = 0;
    pub const ACTIVE: u8 = 1;
    pub const PREEMPTED: u8 = 2;
    pub const SUCCEEDED: u8 = 3;
    pub const ABORTED: u8 = 4;
    pub const REJECTED: u8 = 5;
}

/// actionlib's status_list_timeout, seconds.
pub const STATUS_LIST_TIMEOUT: f64 = 5.0;

#[derive(Debug, Clone, PartialEq)]
pub struct TrackedGoal {
    pub id: String,
    /// the goal id's stamp, seconds (0: none)
    pub stamp: f64,
    pub status: u8,
    pub text: String,
    pub ended_at: Option<f64>,
}

#[derive(Debug, Default)]
pub struct GoalTracker {
    goals: Vec<TrackedGoal>,
    active: Option<String>,
    generated: u64,
}

impl GoalTracker {
    pub fn new() -> Self {
        Self::default()
    }

    /// A goal arrived at `now` with `id` and its stamp (an empty id: the server names it,
    /// and stamps it `now`). It is PENDING; returns the id it is known by, its stamp, and
    /// the goal it preempts (the active one, now PREEMPTED).
    pub fn receive(
        &mut self,
        id: &str,
        stamp: f64,
        now: f64,
    ) -> (String, f64, Option<TrackedGoal>) {
        let (id, stamp) = if id.is_empty() {
            self.generated += 1;
            let ns = crate::time::to_nanos(now.max(0.0));
            (
                format!(
                    "/move_base-{}-{}.{:09}",
                    self.generated,
                    ns / 1_000_000_000,
                    ns % 1_000_000_000
                ),
                now,
            )
        } else {
            (id.to_string(), stamp)
        };
        let preempted = self
            .active
            .clone()
            .and_then(|old| self.finish(&old, code::PREEMPTED, "preempted by a new goal", now));
        self.goals.push(TrackedGoal {
            id: id.clone(),
            stamp,
            status: code::PENDING,
            text: String::new(),
            ended_at: None,
        });
        (id, stamp, preempted)
    }

    /// The navigator took goal `id`: it is ACTIVE and the one driven.
    pub fn activate(&mut self, id: &str) {
        if let Some(g) = self.goals.iter_mut().find(|g| g.id == id) {
            g.status = code::ACTIVE;
            self.active = Some(id.to_string());
        }
    }

    /// Goal `id` ended with `status` at `now`; the goal as it ended (None: unknown id or
    /// already ended).
    pub fn finish(&mut self, id: &str, status: u8, text: &str, now: f64) -> Option<TrackedGoal> {
        if self.active.as_deref() == Some(id) {
            self.active = None;
        }
        let g = self.goals.iter_mut().find(|g| g.id == id && g.ended_at.is_none())?;
        g.status = status;
        g.text = text.to_string();
        g.ended_at = Some(now);
        Some(g.clone())
    }

    /// Whether a cancel request (`id`, `stamp`; see the module's policy) covers the active
    /// goal; if so, that goal, now PREEMPTED.
    pub fn cancel(&mut self, id: &str, stamp: f64, now: f64) -> Option<TrackedGoal> {
        let active = self.active.clone()?;
        let active_stamp =
            self.goals.iter().find(|g| g.id == active).map(|g| g.stamp).unwrap_or(0.0);
        let all = id.is_empty() && stamp == 0.0;
        let by_stamp = id.is_empty() && stamp != 0.0 && active_stamp <= stamp;
        if all || by_stamp || id == active {
            self.finish(&active, code::PREEMPTED, "canceled", now)
        } else {
            None
        }
    }

    pub fn active(&self) -> Option<&TrackedGoal> {
        let id = self.active.as_deref()?;
        self.goals.iter().find(|g| g.id == id)
    }

    /// The status list at `now`: finished goals leave it after STATUS_LIST_TIMEOUT (and
    /// when the clock went back, a restarted simulation).
    pub fn status_list(&mut self, now: f64) -> &[TrackedGoal] {
        self.goals.retain(|g| g.ended_at.is_none_or(|e| now - e < STATUS_LIST_TIMEOUT && now >= e));
        &self.goals
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_goal_preempts_the_active_one() {
        let mut t = GoalTracker::new();
        let (a, _, none) = t.receive("a", 1.0, 1.0);
        assert!(none.is_none());
        t.activate(&a);
        assert_eq!(t.active().unwrap().status, code::ACTIVE);
        let (b, _, pre) = t.receive("b", 2.0, 2.0);
        let pre = pre.unwrap();
        assert_eq!((pre.id.as_str(), pre.status, pre.ended_at), ("a", code::PREEMPTED, Some(2.0)));
        assert!(t.active().is_none(), "b is pending until the navigator takes it");
        t.activate(&b);
        assert_eq!(t.active().unwrap().id, "b");
    }

    #[test]
    fn unnamed_goals_get_distinct_ids() {
        let mut t = GoalTracker::new();
        let (a, stamp, _) = t.receive("", 0.0, 12.5);
        let (b, _, _) = t.receive("", 0.0, 12.5);
        assert_ne!(a, b);
        assert_eq!((a.as_str(), stamp), ("/move_base-1-12.500000000", 12.5));
    }

    #[test]
    fn cancel_by_id_by_stamp_and_all() {
        let mut t = GoalTracker::new();
        let (a, _, _) = t.receive("a", 5.0, 5.0);
        t.activate(&a);
        assert!(t.cancel("other", 0.0, 6.0).is_none());
        assert!(t.cancel("", 4.0, 6.0).is_none(), "stamped after the cut-off");
        assert_eq!(t.cancel("", 5.0, 6.0).unwrap().status, code::PREEMPTED);
        let (b, _, _) = t.receive("b", 7.0, 7.0);
        t.activate(&b);
        assert_eq!(t.cancel("", 0.0, 8.0).unwrap().id, "b");
        let (c, _, _) = t.receive("c", 9.0, 9.0);
        t.activate(&c);
        assert_eq!(t.cancel("c", 0.0, 9.5).unwrap().text, "canceled");
        assert!(t.cancel("c", 0.0, 9.6).is_none(), "nothing active any more");
    }

    #[test]
    fn finished_goals_stay_five_seconds_in_the_status_list() {
        let mut t = GoalTracker::new();
        let (a, _, _) = t.receive("a", 1.0, 1.0);
        t.activate(&a);
        assert_eq!(t.finish(&a, code::SUCCEEDED, "", 2.0).unwrap().status, code::SUCCEEDED);
        assert!(t.finish(&a, code::ABORTED, "", 2.5).is_none(), "a goal ends once");
        assert_eq!(t.status_list(6.9).len(), 1);
        assert_eq!(t.status_list(7.0).len(), 0);
        let (b, _, _) = t.receive("b", 8.0, 8.0);
        t.finish(&b, code::ABORTED, "no plan", 9.0);
        assert_eq!(t.status_list(3.0).len(), 0, "the clock went back: a restarted simulation");
    }
}
