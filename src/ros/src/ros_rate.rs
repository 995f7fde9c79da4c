//! A loop rate on the ROS clock that ends with the node. rosrust's `Rate::sleep` on a
//! simulated clock blocks until /clock reaches the next tick; when the simulator has
//! already stopped (a launch shutting down ends it first), that is never, and roslaunch
//! has to SIGKILL the node. This one sleeps in short wall-clock slices and returns as soon
//! as the node is shutting down.
use std::time::Duration;

pub struct Rate {
    period: f64,
    next: f64,
}

fn now() -> f64 {
    crate::nav_common::sec(&rosrust::now())
}

impl Rate {
    pub fn new(hz: f64) -> Rate {
        let period = 1.0 / hz.max(1e-3);
        Rate { period, next: now() + period }
    }

    /// Sleep until the next tick; false when the node is shutting down.
    pub fn sleep(&mut self) -> bool {
        while rosrust::is_ok() {
            let t = now();
            if t >= self.next {
                // a clock jump (a restarted simulator) must not make the loop race to catch up
                self.next = if t - self.next > self.period {
                    t + self.period
                } else {
                    self.next + self.period
                };
                return true;
            }
            let left = (self.next - t).clamp(0.0, 0.01);
            std::thread::sleep(Duration::from_secs_f64(left.max(0.0005)));
        }
        false
    }
}
