//! `cargo xtask setup`: everything on Debian 12 (bookworm) after a Rust toolchain.
//!   * installs ROS 1 from Debian's own packages, Xvfb and imagemagick (headless rviz), ...,
//!   * builds the whole Cargo workspace, ROS crate included,
//!   * links the node binaries into the catkin package so roslaunch/rostest find them,
//!   * generates the Python modules of our messages,
//!   * fetches and converts the perception models and the evaluation photos.
//!
//! Idempotent: apt is skipped when every package is installed and cargo only rebuilds what
//! changed, so a second run takes seconds. Afterwards: `source catkin_ws/env.sh`.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use crate::error::{Error, Result};
use crate::{apt, cmd, fetch_models, genmsg, node_links, signals, test_images, upstream};

const NAME: &str = "setup.sh";
pub const USAGE: &str =
    "cargo xtask setup   (./setup.sh: the same, after making sure cargo can build xtask)";

fn say(text: &str) {
    println!("{NAME}: {text}");
}

pub fn run(root: &Path) -> Result<()> {
    let start = Instant::now();
    packages()?;
    signals::check()?;

    // ROSRUST_MSG_PATH comes from .cargo/config.toml ([env], relative to this checkout): a
    // folder of links to exactly the message packages we use
    if std::env::var_os("CARGO_BUILD_JOBS").is_none() {
        std::env::set_var("CARGO_BUILD_JOBS", "2");
    }
    say("building the Cargo workspace binaries (debug profile, all members incl. the ROS crate; test.sh builds the tests)");
    cmd::run(Command::new("cargo").args(["build", "--workspace", "--bins"]))?;
    signals::check()?;
    let n = node_links::link(root)?;
    say(&format!("{n} node executables linked into {}", node_links::BIN_DIR));
    genmsg::generate(root)?;
    signals::check()?;

    // models and photos go into a cache outside git; every file is sha256-checked and only
    // what is missing or wrong is fetched
    fetch_models::run(root, &fetch_models::Options { check: true, update_lock: false })?;
    signals::check()?;
    test_images::run(root)?;
    signals::check()?;
    // nav_backend:=ros: the upstream stack, built once into its cache. A machine that has
    // neither the vendor archives nor the network to fetch them goes on without it, saying so;
    // a build that fails is an error.
    match upstream::ensure(root) {
        Ok(_) => {}
        Err(Error::Unavailable(why)) => {
            say(&format!("WARNING: no upstream navigation stack: {why}"));
            say("WARNING: nav_backend:=ros will not run on this machine (catkin_ws/upstream/README.md)");
        }
        Err(e) => return Err(e),
    }
    say(&format!(
        "done in {} s. Next: source catkin_ws/env.sh && ./test.sh",
        start.elapsed().as_secs()
    ));
    Ok(())
}

/// The Debian packages, installed when one is missing; then the tools they bring must be there.
fn packages() -> Result<()> {
    let wanted: Vec<&str> = apt::PACKAGES.iter().chain(upstream::BUILD_PACKAGES).copied().collect();
    let missing = apt::missing(&wanted);
    if missing.is_empty() {
        say(&format!("all {} Debian packages already installed", wanted.len()));
    } else {
        say(&format!(
            "installing {} missing Debian packages: {}",
            missing.len(),
            missing.join(" ")
        ));
        apt::install(&wanted)?;
    }
    for tool in ["roscore", "roslaunch", "rostest", "rostopic", "rosrun", "Xvfb", "import"] {
        if cmd::which(tool).is_none() {
            return Err(Error::failed(format!("{tool} not found after install")));
        }
    }
    if !cmd::is_executable(Path::new("/usr/lib/robot_state_publisher/robot_state_publisher")) {
        return Err(Error::failed("robot_state_publisher missing after install"));
    }
    Ok(())
}
