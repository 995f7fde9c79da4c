//! The node executables in the catkin package: roslaunch looks for `type="NAME"` inside the
//! package folder, so each ROS crate binary (and the `considerate` command) gets a relative
//! link there.

use std::path::Path;

use crate::cargo_meta;
use crate::cmd;
use crate::error::{Error, Result};
use crate::paths;

pub const BIN_DIR: &str = "catkin_ws/src/considerate/bin";

/// The crates whose binaries roslaunch and rosrun find in the package: the ROS nodes, and the
/// `considerate` command (`rosrun considerate considerate graph ...`, used by the new-home
/// rostest).
const LINKED_PACKAGES: [&str; 2] = ["considerate_ros", "considerate"];

/// Links every binary target of LINKED_PACKAGES (debug profile) into BIN_DIR.
pub fn link(root: &Path) -> Result<usize> {
    let bin_dir = root.join(BIN_DIR);
    std::fs::create_dir_all(&bin_dir).map_err(Error::io(&bin_dir))?;
    let mut linked = 0;
    for package in LINKED_PACKAGES {
        let bins = cargo_meta::binaries(package)?;
        for name in &bins.names {
            let built = bins.target_dir.join("debug").join(name);
            if !cmd::is_executable(&built) {
                return Err(Error::failed(format!("built binary {} missing", built.display())));
            }
            let link = bin_dir.join(name);
            if link.symlink_metadata().is_ok() {
                std::fs::remove_file(&link).map_err(Error::io(&link))?;
            }
            let target = paths::relative(&paths::absolute(&bin_dir), &built);
            std::os::unix::fs::symlink(&target, &link).map_err(Error::io(&link))?;
        }
        linked += bins.names.len();
    }
    Ok(linked)
}

/// Every entry of BIN_DIR must run (a dangling link means the build went elsewhere).
pub fn check(root: &Path) -> Result<()> {
    let bin_dir = root.join(BIN_DIR);
    let entries = std::fs::read_dir(&bin_dir).map_err(Error::io(&bin_dir))?;
    for e in entries {
        let path = e.map_err(Error::io(&bin_dir))?.path();
        if !cmd::is_executable(&path) {
            return Err(Error::failed(format!(
                "{} is not an executable (run ./setup.sh)",
                path.strip_prefix(root).unwrap_or(&path).display()
            )));
        }
    }
    Ok(())
}
