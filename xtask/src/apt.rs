//! Debian packages: which of a list are missing, and installing them (as root, or through
//! sudo when not).

use std::process::Command;

use crate::cmd;
use crate::error::Result;

/// Everything the project needs from Debian 12 (bookworm).
pub const PACKAGES: &[&str] = &[
    // ROS 1 core and the message packages the nodes use (see docs/ros.md)
    "ros-core",
    "python3-rostest",
    "tf2-tools",
    "ros-robot-state-publisher",
    "rviz",
    "ros-std-msgs",
    "ros-geometry-msgs",
    "ros-sensor-msgs",
    "ros-nav-msgs",
    "ros-visualization-msgs",
    "ros-actionlib-msgs",
    "ros-move-base-msgs",
    "ros-tf2-msgs",
    "ros-map-msgs",
    // dynamic_reconfigure's and diagnostics' messages (amcl's and move_base's interfaces)
    "libdynamic-reconfigure-config-init-mutex-dev",
    "ros-diagnostic-msgs",
    "ros-rosgraph-msgs",
    "ros-std-srvs",
    "python3-sensor-msgs",
    "python3-nav-msgs",
    "python3-visualization-msgs",
    "python3-map-msgs",
    "python3-std-srvs",
    "python3-actionlib",
    "python3-dynamic-reconfigure",
    "python3-diagnostic-msgs",
    // rosrun / rospack, and the package.xml files rospack needs for these message packages
    "rosbash",
    "libstd-srvs-dev",
    "libsensor-msgs-dev",
    "libnav-msgs-dev",
    "libvisualization-msgs-dev",
    "libmove-base-msgs-dev",
    "libmap-msgs-dev",
    // headless rviz check
    "xvfb",
    "xauth",
    "libgl1-mesa-dri",
    "imagemagick",
    "fonts-dejavu-core",
    // used by the test scripts; stress-ng loads the cores in bench/nav_stress.sh
    "python3-yaml",
    "stress-ng",
    // visual perception: OpenCV for the opencv crate (its binding generator needs clang), the
    // model set-up's virtual environment, and the package-shipped photos of the evaluation
    "libopencv-dev",
    "clang",
    "libclang-dev",
    "pkg-config",
    "python3-venv",
    "darknet",
    "opencv-doc",
    // the image-bag builder of the vision rostest
    "python3-pil",
    "python3-numpy",
    "python3-rosbag",
];

pub fn installed(package: &str) -> bool {
    let out = Command::new("dpkg-query").args(["-W", "-f=${Status}", package]).output();
    out.is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("install ok installed"))
}

pub fn missing<'a>(packages: &[&'a str]) -> Vec<&'a str> {
    packages.iter().copied().filter(|p| !installed(p)).collect()
}

/// `apt-get` (through sudo unless we are root), non-interactive.
fn apt_get() -> Command {
    // SAFETY: geteuid has no preconditions
    let mut c = if unsafe { libc::geteuid() } == 0 {
        Command::new("apt-get")
    } else {
        let mut s = Command::new("sudo");
        s.arg("apt-get");
        s
    };
    c.env("DEBIAN_FRONTEND", "noninteractive");
    c
}

/// apt-get update, then install `packages` without the recommended extras.
pub fn install(packages: &[&str]) -> Result<()> {
    cmd::run(apt_get().arg("update"))?;
    cmd::run(apt_get().args(["install", "-y", "--no-install-recommends"]).args(packages))
}

/// Installs one package, updating the package lists only when the plain install fails.
pub fn install_one(package: &str) -> Result<()> {
    let plain = apt_get().args(["install", "-y", "--no-install-recommends", package]).status();
    if plain.is_ok_and(|s| s.success()) {
        return Ok(());
    }
    install(&[package])
}
