//! The headless rviz checks and screenshots: sim.launch with rviz on an Xvfb screen,
//! screenshots, and our pixel checkers (test/rviz_*pixels.py) on them.
//!
//!   check         the map and the robot drawn (test.sh's check)
//!   planner-shot  the household day on a sped-up clock: reward ripple, plan, robot
//!   vision-shot   vision:=true, the robot looking at Carol: the annotated camera pane
//!   nav-shot      the robot mid-route with plans, costmaps, footprint, particle cloud and
//!                 laser, on either navigation backend

mod headless;
mod nav_shot;

use std::path::Path;
use std::thread::sleep;
use std::time::Duration;

use crate::error::{Error, Result};
use headless::Headless;

pub use nav_shot::nav_shot;

pub const USAGE: &str =
    "cargo xtask rviz-check [OUT.png]           (default $TMPDIR/considerate_rviz_check.png)
cargo xtask rviz-planner-shot [OUT.png] [WAIT]   (default WAIT 25 s)
cargo xtask rviz-vision-shot [OUT.png] [WAIT]    (default WAIT 25 s)
cargo xtask rviz-nav-shot OUT.png [WAIT [BACKEND]] (default WAIT 14 s, BACKEND considerate; or ros)";

/// Passes when test/rviz_pixels.py finds the map and the robot drawn (pixels, not just a
/// file); the last screenshot is kept in `out`.
pub fn check(root: &Path, out: &Path) -> Result<()> {
    let h = Headless::start(root, "rviz_check", &["convert"])?;
    let (shot, log) = (h.sandbox.file("shot.png"), h.sandbox.file("check.log"));
    let mut launch = h.sim_launch(&[])?;
    let mut passed = false;
    for _ in 0..40 {
        sleep(Duration::from_secs(2));
        crate::signals::check()?;
        if launch.exited() {
            eprintln!("rviz_check: roslaunch exited early");
            break;
        }
        if !h.screenshot(&shot) {
            continue;
        }
        if h.pixel_check(root, "rviz_pixels.py", &shot, Some(&log))? {
            sleep(Duration::from_secs(3)); // let the markers and labels settle, then keep a final shot
            passed =
                h.screenshot(&shot) && h.pixel_check(root, "rviz_pixels.py", &shot, Some(&log))?;
            break;
        }
    }
    launch.stop();
    if shot.exists() {
        std::fs::copy(&shot, out).map_err(Error::io(out))?;
    }
    print!("{}", std::fs::read_to_string(&log).unwrap_or_default());
    if !passed {
        eprintln!(
            "rviz_check: FAILED (screenshot: {}); roslaunch log tail:\n{}",
            out.display(),
            h.sandbox.launch_tail(20)
        );
        return Err(h.fail("map and robot not drawn"));
    }
    println!("rviz_check: map and robot drawn; screenshot {}", out.display());
    Ok(())
}

/// sim.launch with rviz and `args`, a screenshot `wait` seconds later into `out`.
fn shot_after(h: &Headless, wait: u64, args: &[&str], out: &Path) -> Result<()> {
    let shot = h.sandbox.file("shot.png");
    let launch = h.sim_launch(args)?;
    sleep(Duration::from_secs(wait));
    h.screenshot(&shot);
    launch.stop();
    crate::signals::check()?;
    if !shot.exists() {
        eprintln!("{}: no screenshot; launch log:\n{}", h.name, h.sandbox.launch_tail(20));
        return Err(h.fail("no screenshot"));
    }
    std::fs::copy(&shot, out).map_err(Error::io(out))?;
    Ok(())
}

/// The task planner at work: the household day on a 4x clock; test/rviz_planner_pixels.py
/// checks that the reward ripple, the planned sequence and the robot are drawn.
pub fn planner_shot(root: &Path, out: &Path, wait: u64) -> Result<()> {
    let h = Headless::start(root, "rviz_planner_shot", &[])?;
    let scenario = format!("scenario:={}", root.join("scenarios/household_day.yaml").display());
    shot_after(&h, wait, &["use_sim_time:=true", "speed_up:=4", &scenario], out)?;
    if !h.pixel_check(root, "rviz_planner_pixels.py", out, None)? {
        return Err(h.fail("the planner's markers are not drawn"));
    }
    Ok(())
}

/// Visual perception in the simulator: the robot in the living room looking through the
/// opening into the dining room at Carol (maps/household_people_sim.yaml) 2 m ahead;
/// test/rviz_vision_pixels.py checks that the annotated camera image (her yellow shirt, the
/// skeleton, the person box) and the map are drawn.
pub fn vision_shot(root: &Path, out: &Path, wait: u64) -> Result<()> {
    let h = Headless::start(root, "rviz_vision_shot", &[])?;
    let db = format!("people_db:={}", h.sandbox.file("ros/people.yaml").display());
    let args =
        ["vision:=true", "start_x:=3.45", "start_y:=4.93", "start_yaw:=-1.0472", db.as_str()];
    shot_after(&h, wait, &args, out)?;
    println!("rviz_vision_shot: screenshot {}", out.display());
    if !h.pixel_check(root, "rviz_vision_pixels.py", out, None)? {
        let log = std::fs::read_to_string(h.sandbox.file("launch.log")).unwrap_or_default();
        let warnings: Vec<&str> = log
            .lines()
            .filter(|l| ["warn", "err"].iter().any(|w| l.to_lowercase().contains(w)))
            .collect();
        eprintln!(
            "rviz_vision_shot: launch log:\n{}",
            warnings[warnings.len().saturating_sub(20)..].join("\n")
        );
        return Err(h.fail("the camera pane does not show Carol"));
    }
    Ok(())
}
