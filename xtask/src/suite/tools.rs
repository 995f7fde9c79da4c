//! Everything the suite needs is there before anything runs: a missing tool fails the
//! suite at once, naming it (nothing is ever skipped).

use std::path::Path;
use std::process::Command;

use crate::cmd;
use crate::error::{Error, Result};

const PROGRAMS: &[&str] = &[
    "cargo",
    "roscore",
    "rosmaster",
    "rostest",
    "roslaunch",
    "rosrun",
    "rostopic",
    "rosmsg",
    "rossrv",
    "Xvfb",
    "import",
    "convert",
    "rviz",
];
const FILES: &[(&str, &str)] = &[
    ("/usr/bin/python3", "/usr/bin/python3"),
    ("/usr/lib/robot_state_publisher/robot_state_publisher", "robot_state_publisher"),
    ("/usr/lib/tf2_ros/static_transform_publisher", "tf2_ros"),
];

/// Before the ROS environment: programs, the toolchain's fmt and clippy, ROS's Python.
pub fn check() -> Result<()> {
    for p in PROGRAMS {
        if cmd::which(p).is_none() {
            return Err(Error::failed(format!("{p} not found; run ./setup.sh")));
        }
    }
    for (path, what) in FILES {
        if !cmd::is_executable(Path::new(path)) {
            return Err(Error::failed(format!("{what} missing; run ./setup.sh")));
        }
    }
    for (c, component) in [("fmt", "rustfmt"), ("clippy", "clippy")] {
        if !cmd::succeeds(Command::new("cargo").args([c, "--version"])) {
            return Err(Error::failed(format!(
                "cargo {c} not found (the Rust toolchain's {c} component: rustup component add {component})"
            )));
        }
    }
    python_imports(
        "rospy, rostest, tf2_ros, nav_msgs.srv, yaml",
        "ROS Python modules missing; run ./setup.sh",
    )
}

/// After it: our generated messages and our package are found.
pub fn check_ros_env(root: &Path) -> Result<()> {
    python_imports(
        "considerate_msgs.msg, considerate_msgs.srv",
        "considerate_msgs Python modules missing; run ./setup.sh",
    )?;
    let found =
        cmd::stdout(Command::new("rospack").args(["find", "considerate"])).unwrap_or_default();
    if Path::new(found.trim()) != root.join("catkin_ws/src/considerate") {
        return Err(Error::failed("rospack does not find the considerate package"));
    }
    Ok(())
}

fn python_imports(modules: &str, missing: &str) -> Result<()> {
    if cmd::status(Command::new("/usr/bin/python3").args(["-c", &format!("import {modules}")]))?
        .success()
    {
        Ok(())
    } else {
        Err(Error::failed(missing))
    }
}
