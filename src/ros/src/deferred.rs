//! Work that subscriber callbacks hand to a lockstep member's turn.
//!
//! In lockstep a node acts on its inputs at the simulated time of its turn, not whenever a
//! callback thread happens to run (docs/ros.md, "Lockstep"), so callbacks queue their work
//! and the turn runs it: by the input's rank, then in arrival order. The rank matters because
//! rosrust runs each subscription on its own thread: two messages on different topics that
//! reach one turn (a scan and SLAM's map) are queued in whichever order the scheduler let
//! their threads run, which a loaded machine changes; one topic's messages keep their order.
//! Free-running, the work runs at once, at the ROS clock's time. One queue per node state,
//! behind the same mutex as the state.
// a panicking job must not take the node down with a poisoned lock
use crate::node::lock;
use std::sync::Mutex;

/// A callback's work: (node state, the time it acts at).
pub type Job<S> = Box<dyn FnOnce(&mut S, f64) + Send>;

pub struct Deferred<S> {
    lockstep: bool,
    /// (rank, job) in arrival order
    jobs: Vec<(u8, Job<S>)>,
}

impl<S> Deferred<S> {
    pub fn new(lockstep: bool) -> Self {
        Deferred { lockstep, jobs: vec![] }
    }

    pub fn lockstep(&self) -> bool {
        self.lockstep
    }

    pub fn len(&self) -> usize {
        self.jobs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.jobs.is_empty()
    }
}

/// A node state that owns a queue.
pub trait Defers: Sized {
    fn deferred(&mut self) -> &mut Deferred<Self>;
}

/// A node's state and its queue, behind one mutex: what a member shares with its
/// callbacks. Jobs see the state through it (`Deref`).
pub struct Queued<T> {
    pub state: T,
    queue: Deferred<Queued<T>>,
}

impl<T> Queued<T> {
    pub fn new(state: T, lockstep: bool) -> Self {
        Queued { state, queue: Deferred::new(lockstep) }
    }
}

impl<T> Defers for Queued<T> {
    fn deferred(&mut self) -> &mut Deferred<Self> {
        &mut self.queue
    }
}

impl<T> std::ops::Deref for Queued<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.state
    }
}

impl<T> std::ops::DerefMut for Queued<T> {
    fn deref_mut(&mut self) -> &mut T {
        &mut self.state
    }
}

/// Run `job` now (free-running) or at the next turn (lockstep) after every queued job of a
/// lower `rank`: give each input topic of a node its own rank.
pub fn run_or_defer<S: Defers>(
    state: &Mutex<S>,
    rank: u8,
    job: impl FnOnce(&mut S, f64) + Send + 'static,
) {
    run_or_defer_at(state, rank, || crate::nav_common::sec(&rosrust::now()), job)
}

fn run_or_defer_at<S: Defers>(
    state: &Mutex<S>,
    rank: u8,
    now: impl FnOnce() -> f64,
    job: impl FnOnce(&mut S, f64) + Send + 'static,
) {
    let mut s = lock(state);
    if s.deferred().lockstep {
        s.deferred().jobs.push((rank, Box::new(job)));
    } else {
        job(&mut s, now());
    }
}

/// Run what was queued since the last turn, by rank and then in arrival order, at the turn's
/// time `now`.
pub fn run_deferred<S: Defers>(s: &mut S, now: f64) {
    let mut jobs = std::mem::take(&mut s.deferred().jobs);
    // stable: one rank's jobs keep their arrival order
    jobs.sort_by_key(|(rank, _)| *rank);
    for (_, job) in jobs {
        job(s, now);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Log {
        q: Deferred<Log>,
        seen: Vec<(u32, f64)>,
    }
    impl Defers for Log {
        fn deferred(&mut self) -> &mut Deferred<Log> {
            &mut self.q
        }
    }

    #[test]
    fn lockstep_runs_the_work_at_the_turn_in_arrival_order() {
        let st = Mutex::new(Log { q: Deferred::new(true), seen: vec![] });
        for i in 0..3 {
            run_or_defer_at(
                &st,
                0,
                || panic!("no clock is read in lockstep"),
                move |s: &mut Log, t| s.seen.push((i, t)),
            );
        }
        assert!(st.lock().unwrap().seen.is_empty());
        let mut s = st.lock().unwrap();
        assert_eq!(s.q.len(), 3);
        run_deferred(&mut *s, 2.5);
        assert_eq!(s.seen, vec![(0, 2.5), (1, 2.5), (2, 2.5)]);
        assert!(s.q.is_empty());
    }

    #[test]
    fn a_turn_runs_the_inputs_by_rank_whatever_order_they_came_in() {
        // a map (rank 1) that overtook a scan (rank 0) and a goal (rank 2) on another thread
        let st = Mutex::new(Log { q: Deferred::new(true), seen: vec![] });
        for (rank, id) in [(1, 10), (2, 20), (0, 1), (0, 2), (1, 11)] {
            run_or_defer_at(&st, rank, || 0.0, move |s: &mut Log, t| s.seen.push((id, t)));
        }
        let mut s = st.lock().unwrap();
        run_deferred(&mut *s, 1.0);
        let order: Vec<u32> = s.seen.iter().map(|(id, _)| *id).collect();
        assert_eq!(order, [1, 2, 10, 11, 20], "by rank; one rank in arrival order");
    }

    #[test]
    fn a_queued_state_defers_jobs_on_itself() {
        let st = Mutex::new(Queued::new(vec![1], true));
        run_or_defer_at(&st, 0, || 0.0, |s: &mut Queued<Vec<i32>>, t| s.push(t as i32));
        assert_eq!(st.lock().unwrap().len(), 1, "queued until the turn");
        run_deferred(&mut *st.lock().unwrap(), 4.0);
        assert_eq!(st.lock().unwrap().state, [1, 4]);
    }

    #[test]
    fn free_running_work_runs_at_once_at_the_clock() {
        let st = Mutex::new(Log { q: Deferred::new(false), seen: vec![] });
        run_or_defer_at(&st, 0, || 7.0, |s: &mut Log, t| s.seen.push((9, t)));
        assert_eq!(st.lock().unwrap().seen, vec![(9, 7.0)]);
        assert!(st.lock().unwrap().q.is_empty());
    }
}
