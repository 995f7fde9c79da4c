//! Parameters by their ROS names, without ROS. The nodes fill the parameter structs
//! (`NavParams::read`, `AmclParams::read`, `SimLoopParams::read`) from a [`ParamSource`]: the
//! ROS parameter server in `considerate_ros::nav_params`, a list in tests. So the names
//! (move_base's, amcl's, ...), the defaults and the clamps are this crate's, and tested.

/// A node's private parameters, named without the `~`.
pub trait ParamSource {
    /// A number (an integer value too), or `default` when it is unset or not a number.
    fn f64(&self, name: &str, default: f64) -> f64;
    /// An integer, or `default` when it is unset or not an integer.
    fn i32(&self, name: &str, default: i32) -> i32;
    /// A flag, or `default` when it is unset or not a flag.
    fn bool(&self, name: &str, default: bool) -> bool;

    /// A count of at least 1 (an `int` parameter).
    fn count(&self, name: &str, default: usize) -> usize {
        self.i32(name, default as i32).max(1) as usize
    }
}

/// Nothing set: every parameter at its default.
pub struct Defaults;

impl ParamSource for Defaults {
    fn f64(&self, _: &str, default: f64) -> f64 {
        default
    }
    fn i32(&self, _: &str, default: i32) -> i32 {
        default
    }
    fn bool(&self, _: &str, default: bool) -> bool {
        default
    }
}

/// Parameters from a list of (name, value): what a test sets. Flags are 0 / 1; a value
/// with a fraction is not an integer (the integer's default is kept, as ROS does for a
/// double given to an int parameter).
#[derive(Debug, Clone, Default)]
pub struct ParamList(pub Vec<(String, f64)>);

impl ParamList {
    pub fn new(values: &[(&str, f64)]) -> Self {
        ParamList(values.iter().map(|(n, v)| (n.to_string(), *v)).collect())
    }
    fn get(&self, name: &str) -> Option<f64> {
        self.0.iter().rev().find(|(n, _)| n == name).map(|(_, v)| *v)
    }
}

impl ParamSource for ParamList {
    fn f64(&self, name: &str, default: f64) -> f64 {
        self.get(name).unwrap_or(default)
    }
    fn i32(&self, name: &str, default: i32) -> i32 {
        match self.get(name) {
            Some(v) if v.fract() == 0.0 && v.abs() <= i32::MAX as f64 => v as i32,
            _ => default,
        }
    }
    fn bool(&self, name: &str, default: bool) -> bool {
        self.get(name).map_or(default, |v| v != 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_list_gives_what_is_set_and_defaults_for_the_rest() {
        let p = ParamList::new(&[("a", 2.5), ("n", 3.0), ("flag", 1.0), ("n", 0.0)]);
        assert_eq!(p.f64("a", 1.0), 2.5);
        assert_eq!(p.f64("b", 1.0), 1.0);
        assert_eq!(p.i32("a", 7), 7, "2.5 is not an integer");
        assert_eq!(p.count("n", 5), 1, "the last value counts, and a count is at least 1");
        assert!(p.bool("flag", false) && !p.bool("other", false));
        assert_eq!(Defaults.count("n", 4), 4);
    }
}
