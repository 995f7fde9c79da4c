//! The robot mid-route in rviz: a goal from the alley to the kitchen on
//! move_base_simple/goal (rviz's 2D Nav Goal topic), and `wait` seconds later a screenshot
//! showing the global and local plans, the costmaps and the footprint, the particle cloud,
//! the laser and Pepper, on either navigation backend. 2 s before
//! the shot an operator's 2D Pose Estimate at the true pose with 0.4 m of doubt spreads the
//! particle cloud so it can be seen next to the robot. Passes when the screenshot exists
//! and the robot has left its start pose.

use std::path::Path;
use std::process::{Command, Stdio};
use std::thread::sleep;
use std::time::Duration;

use serde_yaml_ng::Value;

use super::headless::Headless;
use crate::cmd;
use crate::error::{Error, Result};

const GOAL: &str =
    "{header: {frame_id: map}, pose: {position: {x: 5.0, y: 1.6}, orientation: {z: -0.7071, w: 0.7071}}}";
const TRUE_POSE: &str = "/base_pose_ground_truth/pose/pose";
/// x of the start pose, as rostopic prints it: still there means the robot did not drive
const START_X_LINE: &str = "x: 4.6";

/// `backend`: sim.launch's nav_backend (considerate or ros).
/// The rviz config `text` with the GlobalCostmap display enabled.
fn with_global_costmap(text: &str) -> String {
    let Some(at) = text.find("Name: GlobalCostmap") else { return text.to_string() };
    let start = text[..at].rfind("- Alpha:").unwrap_or(at);
    let end = text[at..].find("\n    - ").map_or(text.len(), |e| at + e);
    let display = text[start..end]
        .replace("Enabled: false", "Enabled: true")
        .replace("Value: false", "Value: true");
    format!("{}{display}{}", &text[..start], &text[end..])
}

pub fn nav_shot(root: &Path, out: &Path, wait: u64, backend: &str) -> Result<()> {
    let h = Headless::start(root, "rviz_nav_shot", &["rostopic"])?;
    let shot = h.sandbox.file("shot.png");
    // the project's rviz config with the global costmap display on (off by default: it
    // tints the whole map)
    let config = h.sandbox.file("nav_shot.rviz");
    let text = std::fs::read_to_string(root.join("rviz/considerate.rviz"))
        .map_err(Error::io(&root.join("rviz/considerate.rviz")))?;
    std::fs::write(&config, with_global_costmap(&text)).map_err(Error::io(&config))?;
    let launch = h.sim_launch(&[
        &format!("nav_backend:={backend}"),
        &format!("rviz_config:={}", config.display()),
    ])?;
    for _ in 0..60 {
        sleep(Duration::from_secs(1));
        let topics = cmd::stdout_within(&mut rostopic(&h, &["list"]), Duration::from_secs(10))
            .unwrap_or_default();
        if topics.lines().any(|l| l == "/move_base/status") {
            break;
        }
    }
    sleep(Duration::from_secs(6)); // rviz up, the localizer's first scans
    let goal =
        rostopic(&h, &["pub", "-1", "/move_base_simple/goal", "geometry_msgs/PoseStamped", GOAL])
            .stdout(Stdio::null())
            .status();
    if !goal.is_ok_and(|s| s.success()) {
        eprintln!("rviz_nav_shot: the goal could not be published");
    }
    sleep(Duration::from_secs(wait.saturating_sub(2)));
    let pose = cmd::stdout_within(
        &mut rostopic(&h, &["echo", "-n", "1", TRUE_POSE]),
        Duration::from_secs(5),
    );
    // latched, so amcl has it however late it connects; ended after the shot
    let mut estimate = pose.as_deref().and_then(initial_pose).and_then(|msg| {
        let mut c = rostopic(
            &h,
            &["pub", "-l", "/initialpose", "geometry_msgs/PoseWithCovarianceStamped", &msg],
        );
        c.stdout(Stdio::null()).spawn().ok()
    });
    if estimate.is_none() {
        eprintln!("rviz_nav_shot: no ground-truth pose for the pose estimate");
    }
    sleep(Duration::from_millis(2300));
    let took = h.screenshot(&shot);
    if let Some(p) = estimate.as_mut() {
        cmd::interrupt_and_wait(p, Duration::from_secs(10));
    }
    let position = cmd::stdout_within(
        &mut rostopic(&h, &["echo", "-n", "1", &format!("{TRUE_POSE}/position")]),
        Duration::from_secs(5),
    )
    .unwrap_or_default();
    launch.stop();
    if shot.exists() {
        std::fs::copy(&shot, out).map_err(Error::io(out))?;
    }
    print!("{position}");
    if !took || !moved(&position) {
        eprintln!("rviz_nav_shot: FAILED; roslaunch log tail:\n{}", h.sandbox.launch_tail(20));
        return Err(h.fail("no screenshot of the robot on its way"));
    }
    println!("rviz_nav_shot: screenshot {}", out.display());
    Ok(())
}

fn rostopic(h: &Headless, args: &[&str]) -> Command {
    let mut c = h.sandbox.command("rostopic");
    c.args(args);
    c
}

/// Whether `rostopic echo` of a position shows one away from the start.
fn moved(position: &str) -> bool {
    position.lines().any(|l| l.trim_start().starts_with("x:"))
        && !position.lines().any(|l| l == START_X_LINE)
}

/// A PoseWithCovarianceStamped in rostopic's YAML: at the pose `rostopic echo` printed, with
/// 0.4 m of doubt in x and y (variance 0.16) and 0.1 rad² in yaw.
fn initial_pose(echo: &str) -> Option<String> {
    let text: String = echo.lines().filter(|l| *l != "---").map(|l| format!("{l}\n")).collect();
    let p: Value = serde_yaml_ng::from_str(&text).ok()?;
    let f = |a: &str, b: &str| p.get(a)?.get(b)?.as_f64();
    let (x, y, z, w) =
        (f("position", "x")?, f("position", "y")?, f("orientation", "z")?, f("orientation", "w")?);
    let mut cov = [0.0f64; 36];
    cov[0] = 0.16;
    cov[7] = 0.16;
    cov[35] = 0.1;
    let cov: Vec<String> = cov.iter().map(|c| c.to_string()).collect();
    Some(format!(
        "{{header: {{frame_id: map}}, pose: {{pose: {{position: {{x: {x}, y: {y}}}, orientation: {{z: {z}, w: {w}}}}}, covariance: [{}]}}}}",
        cov.join(", ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_global_costmap_display_is_switched_on() {
        let text = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../rviz/considerate.rviz"),
        )
        .unwrap();
        let on = with_global_costmap(&text);
        let display = |t: &str, name: &str| {
            let at = t.find(&format!("Name: {name}")).unwrap();
            t[t[..at].rfind("- Alpha:").unwrap()..at].contains("Enabled: true")
        };
        assert!(!display(&text, "GlobalCostmap") && display(&on, "GlobalCostmap"));
        let count = |t: &str| t.matches("Enabled: true").count();
        assert_eq!(count(&on), count(&text) + 1, "one display more, nothing else");
        assert_eq!(on.len() + 2, text.len(), "Enabled and Value: false -> true");
    }

    #[test]
    fn the_estimate_is_at_the_echoed_pose() {
        let echo = "position: \n  x: 4.2\n  y: 1.5\n  z: 0.0\norientation: \n  x: 0.0\n  y: 0.0\n  z: -0.5\n  w: 0.8660254\n---\n";
        let msg = initial_pose(echo).unwrap();
        let v: Value = serde_yaml_ng::from_str(&msg).unwrap();
        assert_eq!(v["pose"]["pose"]["position"]["x"].as_f64(), Some(4.2));
        assert_eq!(v["pose"]["pose"]["orientation"]["w"].as_f64(), Some(0.8660254));
        let cov = v["pose"]["covariance"].as_sequence().unwrap();
        assert_eq!((cov.len(), cov[7].as_f64(), cov[35].as_f64()), (36, Some(0.16), Some(0.1)));
        assert!(initial_pose("nothing").is_none());
    }

    #[test]
    fn moved_means_a_position_away_from_the_start() {
        assert!(moved("x: 3.1\ny: 1.6\nz: 0.0\n"));
        assert!(!moved("x: 4.6\ny: 1.6\n"));
        assert!(!moved(""));
    }
}
