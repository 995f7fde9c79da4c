//! Comparing times. Stamps are whole nanoseconds carried as f64 seconds, so two stamps that
//! are a period apart in nanoseconds can differ from the period by ~1e-15 s after the
//! subtraction, in either direction, depending on their absolute values. A check such as
//! "replan every 0.5 s" or "forget points older than 1 s" must not flip on that: it would
//! make the same run take a different branch when it starts at another time (lockstep runs
//! would then depend on when a test sent its goal). Every such comparison goes through here.

/// Far below any step of the simulation or the control loops, far above rounding errors.
pub const TIME_EPS: f64 = 1e-6;

/// `elapsed >= period`, with equal-up-to-rounding counted as reached.
pub fn reached(elapsed: f64, period: f64) -> bool {
    elapsed >= period - TIME_EPS
}

/// `elapsed > limit`, with equal-up-to-rounding counted as not exceeded.
pub fn exceeded(elapsed: f64, limit: f64) -> bool {
    elapsed > limit + TIME_EPS
}

/// Seconds as whole nanoseconds (the resolution of a ROS stamp), rounded to the nearest.
pub fn to_nanos(t: f64) -> i64 {
    (t * 1e9).round() as i64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_period_apart_is_reached_whatever_the_offset() {
        // in f64, 16.4 - 15.9 is below 0.5 and 16.1 - 15.6 above it
        let (below, above) = (std::hint::black_box(16.4) - 15.9, std::hint::black_box(16.1) - 15.6);
        assert!(below < 0.5 && above > 0.5);
        assert!(reached(below, 0.5) && reached(above, 0.5));
        assert!(!exceeded(below, 0.5) && !exceeded(above, 0.5));
        assert!(!reached(0.49, 0.5) && exceeded(0.51, 0.5));
    }

    #[test]
    fn nanoseconds_round_to_the_nearest() {
        assert_eq!(to_nanos(45.3), 45_300_000_000);
        assert_eq!(to_nanos(0.1 + 0.2), 300_000_000);
        assert_eq!(to_nanos(1e-10), 0);
    }
}
