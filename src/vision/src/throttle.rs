//! How often a node repeats a warning: each reason at most once per interval, so a camera
//! that keeps sending bad frames fills no log, while a new reason is said at once. Reasons
//! are told apart by their first 60 characters (a changing number at the end of a long
//! reason is the same reason). Time is explicit seconds on any monotonic clock.

use std::collections::HashMap;

/// The characters of a reason that tell it apart from others.
const KEY_CHARS: usize = 60;

#[derive(Debug, Clone)]
pub struct Throttle {
    interval_s: f64,
    /// When each reason was last said.
    said: HashMap<String, f64>,
}

impl Throttle {
    pub fn new(interval_s: f64) -> Throttle {
        Throttle { interval_s, said: HashMap::new() }
    }

    /// Whether `why` should be said at `now` (and if so, it counts as said).
    pub fn allow(&mut self, why: &str, now: f64) -> bool {
        let key: String = why.chars().take(KEY_CHARS).collect();
        if self.said.get(&key).is_some_and(|&t| now - t <= self.interval_s) {
            return false;
        }
        // Reasons said longer ago than the interval count as never said: forget them.
        self.said.retain(|_, t| now - *t <= self.interval_s);
        self.said.insert(key, now);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_reason_once_per_interval() {
        let mut t = Throttle::new(5.0);
        assert!(t.allow("no depth image", 0.0));
        assert!(!t.allow("no depth image", 4.0));
        assert!(t.allow("stale frame", 4.0), "another reason is said at once");
        assert!(!t.allow("no depth image", 5.0));
        assert!(t.allow("no depth image", 5.5));
        let long = "x".repeat(KEY_CHARS);
        assert!(t.allow(&format!("{long} 1.23"), 6.0));
        assert!(!t.allow(&format!("{long} 4.56"), 7.0), "the same first 60 characters");
        assert!(t.said.len() <= 3);
    }
}
