//! The navigation nodes' parameters from the ROS parameter server: considerate_nav fills
//! its parameter structs (names, defaults, clamps) through `ParamSource`; this is the
//! parameter server behind it.
use crate::params::{param, param_f64};
use considerate_nav::param_source::ParamSource;

/// The node's private parameters (`~name`); a value of the wrong type is warned about and
/// the default used (`params`).
pub struct PrivateParams;

impl ParamSource for PrivateParams {
    fn f64(&self, name: &str, default: f64) -> f64 {
        param_f64(&format!("~{name}"), default)
    }
    fn i32(&self, name: &str, default: i32) -> i32 {
        param(&format!("~{name}"), default)
    }
    fn bool(&self, name: &str, default: bool) -> bool {
        param(&format!("~{name}"), default)
    }
}
