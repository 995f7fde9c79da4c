//! Publishing without dropping failures silently. rosrust's `send` fails when the message
//! cannot be queued (the publisher's stream is gone, at shutdown for instance); a node goes
//! on, but says so: every failure is counted and logged, at most once per 5 s.
use std::sync::atomic::{AtomicU64, Ordering};

static FAILURES: AtomicU64 = AtomicU64::new(0);

/// How many publishes of this process have failed so far.
pub fn failures() -> u64 {
    FAILURES.load(Ordering::Relaxed)
}

/// Count and log a failed publish of `what` (a message type or topic).
pub fn report(what: &str, err: &dyn std::fmt::Display) {
    let n = FAILURES.fetch_add(1, Ordering::Relaxed) + 1;
    rosrust::ros_warn_throttle!(
        5.0,
        "cannot publish a {what} ({n} publish failures so far): {err}"
    );
}

/// `send` that reports a failure instead of returning it.
pub trait SendLogged<T> {
    fn send_logged(&self, msg: T);
}

impl<T: rosrust::Message> SendLogged<T> for rosrust::Publisher<T> {
    fn send_logged(&self, msg: T) {
        if let Err(e) = self.send(msg) {
            report(&T::msg_type(), &e);
        }
    }
}
