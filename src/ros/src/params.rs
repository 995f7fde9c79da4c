//! Node parameters with defaults, shared by every node.

/// A parameter, or `default` when it is unset or of the wrong type (with a warning then).
pub fn param<T: serde::de::DeserializeOwned>(name: &str, default: T) -> T {
    match rosrust::param(name) {
        Some(p) if p.exists().unwrap_or(false) => match p.get::<T>() {
            Ok(v) => v,
            Err(e) => {
                rosrust::ros_warn!("parameter {name} has the wrong type ({e}); using the default");
                default
            }
        },
        _ => default,
    }
}

/// f64 parameter that also accepts an integer value (`<param value="1"/>` is an int).
pub fn param_f64(name: &str, default: f64) -> f64 {
    match rosrust::param(name) {
        Some(p) if p.exists().unwrap_or(false) => {
            if let Ok(v) = p.get::<f64>() {
                v
            } else if let Ok(v) = p.get::<i32>() {
                v as f64
            } else {
                rosrust::ros_warn!("parameter {name} is not a number; using the default {default}");
                default
            }
        }
        _ => default,
    }
}
