//! The simulator's side of the lockstep protocol (docs/ros.md, "Lockstep"): it gives the
//! members their turns on `/lockstep/step` and waits for their answers on `/lockstep/ack`;
//! who runs when is considerate_nav::sim::Coordinator's bookkeeping. Any simulator node can
//! step a loop with it.
use crate::error::{Error, Result};
use crate::lockstep::{Loop, ACK_TOPIC, STEP_TOPIC};
use considerate_nav::sim::{Coordinator, Wake};
use rosrust_msg::considerate_msgs::{LockstepAck, LockstepStep};
use std::sync::mpsc::{channel, Receiver};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub struct Stepper {
    pub coordinator: Coordinator,
    acks: Receiver<LockstepAck>,
    _ack_sub: rosrust::Subscriber,
    step_pub: rosrust::Publisher<LockstepStep>,
    /// the bound on every wait (`/lockstep_timeout`)
    pub timeout: Duration,
}

/// What an answer says its node has sent, per topic.
fn sent_totals(a: &LockstepAck) -> Vec<(String, u64)> {
    a.topics.iter().cloned().zip(a.counts.iter().copied()).collect()
}

impl Stepper {
    /// Step the loop of `members` (node names as written in the launch; resolved here), who
    /// run in that order within a step.
    pub fn new(lp: &Loop, members: &[String]) -> Result<Stepper> {
        let members: Vec<String> = members.iter().map(|n| lp.resolve(n)).collect();
        let (tx, acks) = channel();
        let tx = Mutex::new(tx);
        let ack_sub = rosrust::subscribe(ACK_TOPIC, 1000, move |m: LockstepAck| {
            // the receiver lives as long as the subscription: a failed send means shutdown
            let _ = crate::node::lock(&tx).send(m);
        })
        .map_err(|e| Error::ros(format!("subscribe {ACK_TOPIC}"), e))?;
        let step_pub = crate::node::advertise(STEP_TOPIC, 100)?;
        Ok(Stepper {
            coordinator: Coordinator::new(lp.node(), &members),
            acks,
            _ack_sub: ack_sub,
            step_pub,
            timeout: crate::lockstep::timeout(),
        })
    }

    /// Handle an answer that is not the one awaited: hellos, and late answers.
    fn other_answer(&mut self, lp: &Loop, a: &LockstepAck) {
        if a.stamp < 0.0 {
            if self.coordinator.hello(&a.node) {
                lp.forget(&a.node);
            }
        } else {
            self.coordinator.rejoin(&a.node, &sent_totals(a));
        }
    }

    /// Handle every answer that came in meanwhile.
    pub fn drain(&mut self, lp: &Loop) {
        while let Ok(a) = self.acks.try_recv() {
            self.other_answer(lp, &a);
        }
    }

    /// The join turns of the step at `t` (members whose hello arrived), before the step's
    /// state goes out: a member's baseline is what was sent before it.
    pub fn join_turns(&mut self, lp: &Loop, t: f64) {
        self.drain(lp);
        for turn in self.coordinator.turns(t).into_iter().filter(|turn| turn.join) {
            self.turn(lp, t, &turn.member, true);
        }
    }

    /// The members' turns of the step at `t`, once its state is out; then wait until the
    /// commands they counted are in, so the step integrates them.
    pub fn member_turns(&mut self, lp: &Loop, t: f64) {
        for turn in self.coordinator.turns(t).into_iter().filter(|turn| !turn.join) {
            self.turn(lp, t, &turn.member, false);
        }
        self.coordinator.end_step();
        if let Err(missing) = lp.wait_for(self.coordinator.counts(), self.timeout) {
            rosrust::ros_warn!("lockstep: stepping t = {t:.3} without {missing:?}");
        }
    }

    /// Give `member` its turn at `t` and wait for the answer (at most `timeout`; a member
    /// that does not answer is left out until it does, and reported).
    pub fn turn(&mut self, lp: &Loop, t: f64, member: &str, join: bool) {
        if join {
            if let Err(e) = lp.wait_connected(self.timeout) {
                rosrust::ros_warn!("lockstep: {member} joins before everything is connected ({e})");
            }
        }
        let (publishers, topics, counts) = self.coordinator.counts().to_lists();
        let step =
            LockstepStep { stamp: t, turn: member.to_string(), join, publishers, topics, counts };
        if let Err(e) = self.step_pub.send(step) {
            rosrust::ros_err!("lockstep: cannot publish {STEP_TOPIC}: {e}");
        }
        let deadline = Instant::now() + self.timeout;
        while rosrust::is_ok() {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.acks.recv_timeout(left.min(Duration::from_millis(200))) {
                Ok(a) if a.node == member && (a.stamp - t).abs() < 1e-9 => {
                    let totals = sent_totals(&a);
                    self.coordinator.answered(
                        member,
                        join,
                        Wake::from_f64(a.next),
                        a.triggers,
                        &totals,
                    );
                    return;
                }
                Ok(a) => self.other_answer(lp, &a),
                Err(_) if Instant::now() < deadline => {}
                Err(_) => {
                    self.coordinator.timed_out(member);
                    rosrust::ros_warn!(
                        "lockstep: {member} did not answer its turn at t = {t:.3} within {:.1} s (/lockstep_timeout); going on without it until it answers",
                        self.timeout.as_secs_f64()
                    );
                    return;
                }
            }
        }
    }

    /// Hold the clock until every member has said hello (reported every 5 s), at most
    /// `join_limit`; late members join when they say hello. `tick` runs every 20 ms
    /// meanwhile (the simulator publishes its first clock value with it, for nodes that
    /// start later).
    pub fn wait_for_members(&mut self, lp: &Loop, join_limit: Duration, mut tick: impl FnMut()) {
        let started = Instant::now();
        let mut reported = Instant::now();
        while rosrust::is_ok() {
            self.drain(lp);
            let missing = self.coordinator.missing();
            let waiting = self.coordinator.waiting_to_join();
            if missing.len() == waiting.len() {
                rosrust::ros_info!(
                    "lockstep: {} answered; the clock starts",
                    self.coordinator.member_names().join(", ")
                );
                return;
            }
            let not_heard: Vec<String> =
                missing.into_iter().filter(|m| !waiting.contains(m)).collect();
            if started.elapsed() >= join_limit {
                rosrust::ros_warn!(
                    "lockstep: no hello from {} within {:.0} s; the clock starts without them",
                    not_heard.join(", "),
                    join_limit.as_secs_f64()
                );
                return;
            }
            if reported.elapsed() >= Duration::from_secs(5) {
                rosrust::ros_info!("lockstep: the clock waits for {}", not_heard.join(", "));
                reported = Instant::now();
            }
            tick();
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}
