//! Lockstep bookkeeping, without ROS: which members of the loop must run at a simulated
//! step, what every publisher in the loop has sent so far, and who answered late.
//!
//! The protocol (docs/ros.md, "Lockstep") in one paragraph: the simulator publishes the
//! state of step k (odometry, tf, scan) and `/clock`, then gives each due member a *turn*,
//! one after the other in a fixed order, telling it how many messages each publisher of the
//! loop has sent on each topic so far. A member waits until it has received those (its
//! [`InputTracker`]), runs, publishes, and answers with its own totals and the next time it
//! must run. The simulator steps to k + 1 only when every due member has answered and it has
//! itself received the commands they counted. So what a node sees at step k never depends
//! on how fast the machine is, only on the step.
use std::collections::{BTreeMap, BTreeSet};

/// How many messages each (publisher node, topic) has sent, both names resolved.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Counts(pub BTreeMap<(String, String), u64>);

impl Counts {
    pub fn get(&self, publisher: &str, topic: &str) -> u64 {
        self.0.get(&(publisher.to_string(), topic.to_string())).copied().unwrap_or(0)
    }
    pub fn add(&mut self, publisher: &str, topic: &str) {
        *self.0.entry((publisher.to_string(), topic.to_string())).or_insert(0) += 1;
    }
    pub fn set(&mut self, publisher: &str, topic: &str, n: u64) {
        self.0.insert((publisher.to_string(), topic.to_string()), n);
    }
    /// Replace every count `publisher` reports (its totals since it started).
    pub fn set_publisher(&mut self, publisher: &str, totals: &[(String, u64)]) {
        self.0.retain(|(p, _), _| p != publisher);
        for (t, n) in totals {
            self.set(publisher, t, *n);
        }
    }
    /// The entries as three parallel lists (the message layout).
    pub fn to_lists(&self) -> (Vec<String>, Vec<String>, Vec<u64>) {
        let mut p = Vec::with_capacity(self.0.len());
        let mut t = Vec::with_capacity(self.0.len());
        let mut n = Vec::with_capacity(self.0.len());
        for ((a, b), c) in &self.0 {
            p.push(a.clone());
            t.push(b.clone());
            n.push(*c);
        }
        (p, t, n)
    }
    /// From three parallel lists; None when their lengths differ.
    pub fn from_lists(p: &[String], t: &[String], n: &[u64]) -> Option<Counts> {
        if p.len() != t.len() || t.len() != n.len() {
            return None;
        }
        let mut c = Counts::default();
        for i in 0..p.len() {
            c.set(&p[i], &t[i], n[i]);
        }
        Some(c)
    }
}

/// When a member must run next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Wake {
    /// at the next step (a new member, or one that asks for every step)
    NextStep,
    /// at the first step at or after this simulated time
    At(f64),
    /// only when the simulator published on one of its trigger topics
    OnTrigger,
}

impl Wake {
    /// The message encoding: 0 = next step, < 0 = on trigger only, else the time.
    pub fn from_f64(v: f64) -> Wake {
        if v == 0.0 || !v.is_finite() {
            Wake::NextStep
        } else if v < 0.0 {
            Wake::OnTrigger
        } else {
            Wake::At(v)
        }
    }
    pub fn to_f64(self) -> f64 {
        match self {
            Wake::NextStep => 0.0,
            Wake::OnTrigger => -1.0,
            Wake::At(t) => t,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Member {
    name: String,
    /// answered a join turn and has not timed out since
    joined: bool,
    /// asked to join (a hello) and waits for its join turn
    hello: bool,
    wake: Wake,
    triggers: Vec<String>,
    late: u32,
}

/// One turn the simulator must give at this step.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Turn {
    pub member: String,
    /// a join turn: the member takes the counts as its baseline and answers at once
    pub join: bool,
}

/// The simulator's side: members, their wake times, the loop's message counts.
#[derive(Debug, Clone)]
pub struct Coordinator {
    simulator: String,
    members: Vec<Member>,
    counts: Counts,
    published_now: BTreeSet<String>,
    late_answers: u64,
}

impl Coordinator {
    /// `members` in the order they run within a step (sensor processing before control).
    pub fn new(simulator: &str, members: &[String]) -> Self {
        let members = members
            .iter()
            .map(|n| Member {
                name: n.clone(),
                joined: false,
                hello: false,
                wake: Wake::NextStep,
                triggers: vec![],
                late: 0,
            })
            .collect();
        Coordinator {
            simulator: simulator.to_string(),
            members,
            counts: Counts::default(),
            published_now: BTreeSet::new(),
            late_answers: 0,
        }
    }

    pub fn member_names(&self) -> Vec<String> {
        self.members.iter().map(|m| m.name.clone()).collect()
    }
    pub fn is_member(&self, name: &str) -> bool {
        self.members.iter().any(|m| m.name == name)
    }
    /// Members that have not joined yet (or dropped out by answering late).
    pub fn missing(&self) -> Vec<String> {
        self.members.iter().filter(|m| !m.joined).map(|m| m.name.clone()).collect()
    }
    /// Members whose hello arrived and who wait for their join turn.
    pub fn waiting_to_join(&self) -> Vec<String> {
        self.members.iter().filter(|m| !m.joined && m.hello).map(|m| m.name.clone()).collect()
    }
    pub fn all_joined(&self) -> bool {
        self.members.iter().all(|m| m.joined)
    }
    pub fn counts(&self) -> &Counts {
        &self.counts
    }
    /// Turns that ran out of time so far.
    pub fn late_answers(&self) -> u64 {
        self.late_answers
    }

    /// A member asks to join (again, after a restart): it gets a join turn at the next
    /// step, and its counts start over, as a new process's do. Unknown names are ignored
    /// (false).
    pub fn hello(&mut self, name: &str) -> bool {
        let Some(m) = self.members.iter_mut().find(|m| m.name == name) else { return false };
        if !m.hello || m.joined {
            m.hello = true;
            m.joined = false;
            self.counts.0.retain(|(p, _), _| p != name);
        }
        true
    }

    /// A member the simulator had left out answers again (a late answer from the same
    /// process): it joins at the next step, keeping its counts.
    pub fn rejoin(&mut self, name: &str, totals: &[(String, u64)]) {
        if let Some(m) = self.members.iter_mut().find(|m| m.name == name) {
            if !m.joined {
                m.hello = true;
                self.counts.set_publisher(name, totals);
            }
        }
    }

    /// The simulator published on `topic` in this step.
    pub fn published(&mut self, topic: &str) {
        self.counts.add(&self.simulator.clone(), topic);
        self.published_now.insert(topic.to_string());
    }

    /// The turns of the step at simulated time `t`, in order. Join turns are given to every
    /// member whose hello arrived; a joined member is due when its wake time has come or a
    /// trigger topic of it was published in this step.
    pub fn turns(&self, t: f64) -> Vec<Turn> {
        self.members
            .iter()
            .filter_map(|m| {
                if !m.joined {
                    return m.hello.then(|| Turn { member: m.name.clone(), join: true });
                }
                let due = match m.wake {
                    Wake::NextStep => true,
                    // wake times are sums of periods: rounding must not skip a turn
                    Wake::At(w) => crate::time::reached(t, w),
                    Wake::OnTrigger => false,
                } || m.triggers.iter().any(|tr| self.published_now.contains(tr));
                due.then(|| Turn { member: m.name.clone(), join: false })
            })
            .collect()
    }

    /// A member answered its turn: its totals, when it runs next, what wakes it.
    pub fn answered(
        &mut self,
        name: &str,
        join: bool,
        wake: Wake,
        triggers: Vec<String>,
        totals: &[(String, u64)],
    ) {
        let Some(m) = self.members.iter_mut().find(|m| m.name == name) else { return };
        if join {
            m.joined = true;
            m.hello = false;
        }
        m.wake = wake;
        m.triggers = triggers;
        m.late = 0;
        self.counts.set_publisher(name, totals);
    }

    /// A member did not answer in time: the step goes on without it, and it is left out of
    /// later steps until it says hello again (so a crashed node costs one wait, not one per
    /// step).
    pub fn timed_out(&mut self, name: &str) {
        self.late_answers += 1;
        if let Some(m) = self.members.iter_mut().find(|m| m.name == name) {
            m.late += 1;
            m.joined = false;
            m.hello = false;
        }
    }

    /// The step is over: trigger topics start afresh.
    pub fn end_step(&mut self) {
        self.published_now.clear();
    }
}

/// A member's side: what it has received from each publisher, and whether it has all that a
/// turn says was sent. Counts before the member's join turn are its baseline: it can only be
/// asked for messages sent after it joined.
#[derive(Debug, Clone, Default)]
pub struct InputTracker {
    received: Counts,
    baseline_sent: Counts,
    baseline_received: Counts,
}

impl InputTracker {
    /// A message from `publisher` on `topic` has been received and handled.
    pub fn received(&mut self, publisher: &str, topic: &str) {
        self.received.add(publisher, topic);
    }
    /// A publisher started over (a new process under the same name): count it from zero.
    pub fn forget(&mut self, publisher: &str) {
        for c in [&mut self.received, &mut self.baseline_sent, &mut self.baseline_received] {
            c.0.retain(|(p, _), _| p != publisher);
        }
    }
    /// The join turn: everything sent so far is the baseline.
    pub fn join(&mut self, sent: &Counts) {
        self.baseline_sent = sent.clone();
        self.baseline_received = self.received.clone();
    }
    /// The (publisher, topic, missing) of every input not received yet, for topics in
    /// `inputs`, ignoring what `me` sent.
    pub fn missing(
        &self,
        sent: &Counts,
        inputs: &BTreeSet<String>,
        me: &str,
    ) -> Vec<(String, String, u64)> {
        sent.0
            .iter()
            .filter(|((p, t), _)| p != me && inputs.contains(t))
            .filter_map(|((p, t), n)| {
                let want = n.saturating_sub(self.baseline_sent.get(p, t));
                let got = self.received.get(p, t).saturating_sub(self.baseline_received.get(p, t));
                (got < want).then(|| (p.clone(), t.clone(), want - got))
            })
            .collect()
    }
}

/// A ROS graph name resolved as rosrust resolves topic names: absolute names stay, `~name`
/// is under the node, others under the node's namespace; then the remappings (given as
/// resolved pairs) apply.
pub fn resolve_name(name: &str, node: &str, remaps: &[(String, String)]) -> String {
    let node = if node.starts_with('/') { node.to_string() } else { format!("/{node}") };
    let ns = match node.rfind('/') {
        Some(0) | None => "",
        Some(i) => &node[..i],
    };
    let r = if name.starts_with('/') {
        name.to_string()
    } else if let Some(rest) = name.strip_prefix('~') {
        format!("{node}/{}", rest.trim_start_matches('/'))
    } else {
        format!("{ns}/{name}")
    };
    remaps.iter().find(|(from, _)| *from == r).map(|(_, to)| to.clone()).unwrap_or(r)
}

/// Command-line remappings `from:=to` (not `_param:=` or `__special:=`), both sides resolved
/// for `node`.
pub fn remaps_from_args(args: &[String], node: &str) -> Vec<(String, String)> {
    args.iter()
        .filter_map(|a| a.split_once(":="))
        .filter(|(f, _)| !f.starts_with('_'))
        .map(|(f, t)| (resolve_name(f, node, &[]), resolve_name(t, node, &[])))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn join_then_periodic_and_triggered_turns() {
        let mut c = Coordinator::new("/sim", &names(&["/amcl", "/move_base"]));
        assert!(c.turns(1.0).is_empty(), "no turns before anyone said hello");
        assert!(c.hello("/move_base") && c.hello("/amcl") && !c.hello("/stranger"));
        let t = c.turns(1.0);
        assert_eq!(
            t,
            vec![
                Turn { member: "/amcl".into(), join: true },
                Turn { member: "/move_base".into(), join: true }
            ]
        );
        c.answered("/amcl", true, Wake::OnTrigger, names(&["/scan"]), &[]);
        c.answered("/move_base", true, Wake::NextStep, vec![], &[]);
        assert!(c.all_joined());
        // step 1.05: no scan, move_base runs every step until it asks otherwise
        c.end_step();
        c.published("/odom");
        assert_eq!(c.turns(1.05), vec![Turn { member: "/move_base".into(), join: false }]);
        c.answered("/move_base", false, Wake::At(1.15), vec![], &[("/cmd_vel".into(), 1)]);
        c.end_step();
        // step 1.1: a scan wakes amcl, move_base is not due
        c.published("/odom");
        c.published("/scan");
        assert_eq!(c.turns(1.1), vec![Turn { member: "/amcl".into(), join: false }]);
        c.end_step();
        // 1.15 with rounding error still wakes it
        assert_eq!(c.turns(1.15 - 1e-9), vec![Turn { member: "/move_base".into(), join: false }]);
        assert_eq!(c.counts().get("/sim", "/scan"), 1);
        assert_eq!(c.counts().get("/move_base", "/cmd_vel"), 1);
    }

    #[test]
    fn a_late_member_drops_out_until_it_says_hello_and_restarts_its_counts() {
        let mut c = Coordinator::new("/sim", &names(&["/move_base"]));
        c.hello("/move_base");
        c.answered("/move_base", true, Wake::NextStep, vec![], &[("/cmd_vel".into(), 7)]);
        c.timed_out("/move_base");
        assert_eq!(c.late_answers(), 1);
        assert!(c.turns(2.0).is_empty(), "not waited for again");
        assert_eq!(c.missing(), names(&["/move_base"]));
        c.hello("/move_base");
        assert_eq!(c.counts().get("/move_base", "/cmd_vel"), 0, "a new process counts from zero");
        assert_eq!(c.turns(2.0), vec![Turn { member: "/move_base".into(), join: true }]);
        c.answered("/move_base", true, Wake::NextStep, vec![], &[("/cmd_vel".into(), 2)]);
        // late again, then its answer turns up: the same process, so its counts stay
        c.timed_out("/move_base");
        c.rejoin("/move_base", &[("/cmd_vel".into(), 3)]);
        assert_eq!(c.counts().get("/move_base", "/cmd_vel"), 3);
        assert_eq!(c.turns(2.1), vec![Turn { member: "/move_base".into(), join: true }]);
    }

    #[test]
    fn tracker_waits_for_what_was_sent_after_it_joined() {
        let inputs: BTreeSet<String> = ["/scan".to_string(), "/odom".to_string()].into();
        let mut sent = Counts::default();
        sent.set("/sim", "/scan", 3);
        sent.set("/sim", "/odom", 10);
        sent.set("/sim", "/base_pose_ground_truth", 10);
        let mut tr = InputTracker::default();
        tr.received("/sim", "/odom"); // one arrived before the join turn
        tr.join(&sent);
        assert!(tr.missing(&sent, &inputs, "/amcl").is_empty());
        sent.set("/sim", "/scan", 4);
        sent.set("/sim", "/odom", 11);
        sent.set("/amcl", "/scan", 99); // its own: ignored
        let m = tr.missing(&sent, &inputs, "/amcl");
        assert_eq!(m, vec![("/sim".into(), "/odom".into(), 1), ("/sim".into(), "/scan".into(), 1)]);
        tr.received("/sim", "/odom");
        tr.received("/sim", "/scan");
        assert!(
            tr.missing(&sent, &inputs, "/amcl").is_empty(),
            "topics it does not read are not waited for"
        );
    }

    #[test]
    fn counts_round_trip_and_wake_encoding() {
        let mut c = Counts::default();
        c.set("/a", "/x", 2);
        c.set("/b", "/y", 5);
        let (p, t, n) = c.to_lists();
        assert_eq!(Counts::from_lists(&p, &t, &n), Some(c));
        assert_eq!(Counts::from_lists(&p, &t, &n[..1]), None);
        for w in [Wake::NextStep, Wake::OnTrigger, Wake::At(3.5)] {
            assert_eq!(Wake::from_f64(w.to_f64()), w);
        }
    }

    #[test]
    fn names_resolve_like_ros() {
        assert_eq!(resolve_name("scan", "/move_base", &[]), "/scan");
        assert_eq!(resolve_name("scan", "/robot1/move_base", &[]), "/robot1/scan");
        assert_eq!(resolve_name("/tf", "/robot1/move_base", &[]), "/tf");
        assert_eq!(resolve_name("~collision", "/pepper_sim", &[]), "/pepper_sim/collision");
        let remaps = remaps_from_args(
            &names(&["cmd_vel:=nav_vel", "_speed_up:=3", "__name:=x"]),
            "/move_base",
        );
        assert_eq!(remaps, vec![("/cmd_vel".to_string(), "/nav_vel".to_string())]);
        assert_eq!(resolve_name("cmd_vel", "/move_base", &remaps), "/nav_vel");
    }
}
