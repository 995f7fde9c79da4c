//! The free-running simulator's real-time factor governor, without ROS.
//!
//! A controller that cannot answer a step handshake (upstream move_base) still sends a
//! velocity command every control period while it drives. When those commands arrive late in
//! simulated time, the machine is too slow for the requested speed-up: the governor lowers
//! the factor (10 % per late step, never below `min_factor`) and raises it back towards the
//! cap (2 % per step) while commands come on time. A loaded machine then slows the run
//! instead of changing its outcome, as a simulator's real-time factor does.
use std::time::{Duration, Instant};

#[derive(Debug, Clone, PartialEq)]
pub struct Governor {
    cap: f64,
    min_factor: f64,
    /// the controller's command period in simulated seconds
    period: f64,
    factor: f64,
    last_command: Option<f64>,
    driving: bool,
    late_steps: u64,
}

impl Governor {
    /// `cap`: the requested speed-up; `period`: the controller's command period (s).
    pub fn new(cap: f64, period: f64) -> Self {
        let cap = if cap.is_finite() && cap > 0.0 { cap } else { 1.0 };
        Governor {
            cap,
            min_factor: (0.05f64).min(cap),
            period: period.max(1e-3),
            factor: cap,
            last_command: None,
            driving: false,
            late_steps: 0,
        }
    }

    /// A velocity command arrived at simulated time `now`; `moving`: it asks for motion.
    pub fn command(&mut self, now: f64, moving: bool) {
        self.last_command = Some(now);
        self.driving = moving;
    }

    /// The factor to pace the step ending at `now` with.
    pub fn factor(&mut self, now: f64) -> f64 {
        let late = self.driving && self.last_command.is_some_and(|t| now - t > 2.0 * self.period);
        if late {
            self.late_steps += 1;
            self.factor = (self.factor * 0.9).max(self.min_factor);
        } else {
            self.factor = (self.factor * 1.02).min(self.cap);
        }
        self.factor
    }

    /// Steps at which the controller's command was overdue.
    pub fn late_steps(&self) -> u64 {
        self.late_steps
    }
}

/// Pacing steps to a real-time factor on the wall clock. The caller reads the clock and
/// sleeps; this keeps the schedule: each step of `dt` simulated seconds is due `dt / factor`
/// wall seconds after the previous one, and after a stall of more than a second the
/// schedule restarts from now instead of racing to catch up.
#[derive(Debug, Clone)]
pub struct Pacer {
    next: Instant,
}

impl Pacer {
    pub fn new(now: Instant) -> Self {
        Pacer { next: now }
    }

    /// How long to sleep, at wall time `now`, after a step of `dt` at `factor` (<= 0: no
    /// pacing).
    pub fn pause(&mut self, dt: f64, factor: f64, now: Instant) -> Option<Duration> {
        if factor <= 0.0 {
            return None;
        }
        self.next += Duration::from_secs_f64(dt / factor);
        if self.next > now {
            Some(self.next - now)
        } else {
            if now - self.next > Duration::from_secs(1) {
                self.next = now;
            }
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slows_down_when_commands_are_late_and_recovers() {
        let mut g = Governor::new(10.0, 0.1);
        assert_eq!(g.factor(0.0), 10.0);
        g.command(0.0, true);
        // commands stop while the robot was told to move: the factor falls
        let mut f = 10.0;
        for k in 1..=20 {
            f = g.factor(0.05 * k as f64);
        }
        assert!(f < 3.0, "{f}");
        assert!(g.late_steps() > 10);
        // commands on time again: back up to the cap, never over it
        for k in 21..400 {
            let t = 0.05 * k as f64;
            g.command(t, true);
            f = g.factor(t);
        }
        assert_eq!(f, 10.0);
    }

    #[test]
    fn a_stopped_robot_needs_no_commands() {
        let mut g = Governor::new(4.0, 0.1);
        g.command(0.0, false);
        for k in 1..100 {
            assert_eq!(g.factor(0.05 * k as f64), 4.0);
        }
        assert_eq!(Governor::new(f64::NAN, 0.1).factor(0.0), 1.0);
    }

    #[test]
    fn the_pacer_keeps_a_schedule_and_restarts_it_after_a_stall() {
        let t0 = Instant::now();
        let mut p = Pacer::new(t0);
        let ms = Duration::from_millis;
        assert_eq!(p.pause(0.05, 2.0, t0), Some(ms(25)));
        // the step took 10 ms of the next 25: sleep the rest
        assert_eq!(p.pause(0.05, 2.0, t0 + ms(35)), Some(ms(15)));
        assert_eq!(p.pause(0.05, 0.0, t0 + ms(50)), None, "no cap");
        // 2 s late: no sleep, and the schedule starts again from now
        assert_eq!(p.pause(0.05, 2.0, t0 + ms(2000)), None);
        assert_eq!(p.pause(0.05, 2.0, t0 + ms(2000)), Some(ms(25)));
    }
}
