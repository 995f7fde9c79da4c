//! `cargo xtask nav-compare [GOALS]`: the side-by-side benchmark of the two navigation
//! backends. The same goal set (test/nav_compare_drive.py: the 72 ordered node pairs, 30
//! seeded random reachable poses, 3 kidnappings) through ours (lockstep, speed-up cap 4)
//! and then upstream's (free-running at speed-up 2: at 5 its move_base missed its control
//! rate), each on a private master, in one run; one table.
//!
//! CPU per node is utime+stime from /proc over the goals, divided by the *simulated* time
//! they took: the share of one core each node needs at 1x real time, comparable across the
//! two speed-ups.

use std::path::Path;
use std::thread::sleep;
use std::time::{Duration, Instant};

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::nav_cpu_bench::{clock_ticks, cpu_seconds, node_pid, NODES};
use crate::sandbox::Sandbox;

pub const USAGE: &str =
    "cargo xtask nav-compare [GOALS]   (default 0: all 102 goals, then 3 kidnappings)";

/// (backend, speed_up, lockstep)
const BACKENDS: [(&str, u32, bool); 2] = [("considerate", 4, true), ("ros", 2, false)];

/// A run's budget (wall clock): the goals at the slowest speed-up with room to spare.
const RUN_LIMIT: Duration = Duration::from_secs(3600);

#[derive(Deserialize)]
struct Goal {
    state: serde_json::Value,
    secs: f64,
    xy: f64,
    yaw: f64,
    driven: f64,
    shortest: Option<f64>,
}

#[derive(Deserialize)]
struct Summary {
    goals: Vec<Goal>,
    collisions: i64,
    min_clearance: f64,
    loc_errors: Vec<f64>,
    kidnap_recovery: Vec<Option<f64>>,
    sim_seconds: f64,
}

struct Run {
    backend: &'static str,
    summary: Summary,
    /// CPU seconds of each of NODES over the run
    cpu: Vec<f64>,
    wall: f64,
}

pub fn run(root: &Path, goals: u64) -> Result<()> {
    crate::ros_env::load(root)?;
    let mut runs = vec![];
    for (backend, speed_up, lockstep) in BACKENDS {
        eprintln!("nav-compare: {backend} (speed-up {speed_up}, lockstep {lockstep}) ...");
        runs.push(one(root, backend, speed_up, lockstep, goals)?);
    }
    println!("{}", table(&runs));
    Ok(())
}

fn launch_file(backend: &str, speed_up: u32, lockstep: bool, goals: u64) -> String {
    format!(
        r#"<launch>
  <param name="/use_sim_time" value="true"/>
  <include file="$(find considerate)/launch/navigation.launch">
    <arg name="nav_backend" value="{backend}"/>
    <arg name="speed_up" value="{speed_up}"/>
    <arg name="lockstep" value="{lockstep}"/>
  </include>
  <node pkg="considerate" type="nav_compare_drive.py" name="nav_compare_drive" output="screen" required="true">
    <param name="goals" value="{goals}"/>
  </node>
</launch>
"#
    )
}

fn one(
    root: &Path,
    backend: &'static str,
    speed_up: u32,
    lockstep: bool,
    goals: u64,
) -> Result<Run> {
    let sandbox = Sandbox::new(root)?;
    let file = sandbox.file("compare.launch");
    std::fs::write(&file, launch_file(backend, speed_up, lockstep, goals))
        .map_err(Error::io(&file))?;
    let mut launch = sandbox.roslaunch(&[&file.to_string_lossy()])?;
    let log = sandbox.file("launch.log");
    let failed = |why: &str| {
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        let tail: Vec<&str> = text.lines().rev().take(20).collect();
        let tail: Vec<&str> = tail.into_iter().rev().collect();
        Error::failed(format!(
            "nav-compare {backend}: {why}; launch log tail:\n{}",
            tail.join("\n")
        ))
    };
    let t0 = Instant::now();
    let mut wait_for = |what: &str| -> Result<String> {
        loop {
            crate::signals::check()?;
            let text = std::fs::read_to_string(&log).unwrap_or_default();
            if let Some(line) = text.lines().find(|l| l.starts_with(what)) {
                return Ok(line.to_string());
            }
            if launch.exited() {
                return Err(failed("roslaunch ended early"));
            }
            if t0.elapsed() > RUN_LIMIT {
                return Err(failed("over the time limit"));
            }
            sleep(Duration::from_millis(500));
        }
    };
    wait_for("NAVCOMPARE start")?;
    let ros_home = sandbox.work().join("ros");
    let tick = clock_ticks();
    let pids: Vec<i32> = NODES
        .iter()
        .map(|(n, _)| node_pid(&ros_home, n).ok_or_else(|| failed(&format!("/{n} not running"))))
        .collect::<Result<_>>()?;
    let cpu_now = || -> Option<Vec<f64>> { pids.iter().map(|p| cpu_seconds(*p, tick)).collect() };
    let c0 = cpu_now().ok_or_else(|| failed("a node ended"))?;
    let started = Instant::now();
    let line = wait_for("NAVCOMPARE {")?;
    let c1 = cpu_now().ok_or_else(|| failed("a node ended before its CPU time was read"))?;
    let wall = started.elapsed().as_secs_f64();
    drop(launch);
    let json = line.trim_start_matches("NAVCOMPARE ");
    let summary: Summary =
        serde_json::from_str(json).map_err(|e| failed(&format!("the driver's summary: {e}")))?;
    let cpu = c0.iter().zip(&c1).map(|(a, b)| b - a).collect();
    Ok(Run { backend, summary, cpu, wall })
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NAN, f64::max)
}

/// The rows of one run, in the table's order.
fn rows(r: &Run) -> Vec<String> {
    let s = &r.summary;
    let n = s.goals.len();
    let reached: Vec<&Goal> = s.goals.iter().filter(|g| g.state.as_i64() == Some(3)).collect();
    let ratios: Vec<f64> = reached
        .iter()
        .filter_map(|g| g.shortest.filter(|d| *d > 0.3).map(|d| g.driven / d))
        .collect();
    let times: Vec<f64> = reached.iter().map(|g| g.secs).collect();
    let xy: Vec<f64> = reached.iter().map(|g| g.xy).collect();
    let yaw: Vec<f64> = reached.iter().map(|g| g.yaw).collect();
    let within = reached.iter().filter(|g| g.xy <= 0.25 && g.yaw <= 0.3).count();
    let kid: Vec<f64> = s.kidnap_recovery.iter().flatten().copied().collect();
    let mut out = vec![
        format!("{}/{n}", reached.len()),
        format!("{}", s.collisions),
        format!("{:.3} m", s.min_clearance),
        format!("{:.3} / {:.3}", mean(&ratios), max(&ratios)),
        format!("{:.1} / {:.1} s", mean(&times), max(&times)),
        format!("{:.3} / {:.3} m", mean(&xy), max(&xy)),
        format!("{:.3} / {:.3} rad", mean(&yaw), max(&yaw)),
        format!("{within}/{}", reached.len()),
        format!("{:.3} / {:.3} m", mean(&s.loc_errors), max(&s.loc_errors)),
        format!(
            "{}/{}, {:.1} / {:.1} s",
            kid.len(),
            s.kidnap_recovery.len(),
            mean(&kid),
            max(&kid)
        ),
    ];
    let total: f64 = r.cpu.iter().sum();
    for c in &r.cpu {
        out.push(format!("{:.2} %", 100.0 * c / s.sim_seconds));
    }
    out.push(format!("{:.2} %", 100.0 * total / s.sim_seconds));
    out.push(format!("{:.0} s sim in {:.0} s wall", s.sim_seconds, r.wall));
    out
}

fn table(runs: &[Run]) -> String {
    let mut labels: Vec<String> = [
        "goals reached (SUCCEEDED)",
        "collisions",
        "min footprint clearance",
        "path / shortest (mean / max)",
        "time to goal (mean / max, simulated)",
        "final xy error by ground truth (mean / max)",
        "final yaw error (mean / max)",
        "within 0.25 m and 0.3 rad",
        "localization error (mean / max)",
        "kidnap recovered, time (mean / max)",
    ]
    .map(String::from)
    .to_vec();
    for (_, what) in NODES {
        labels.push(format!("CPU {what} (% of a core at 1x)"));
    }
    labels.push("CPU all four".into());
    labels.push("run".into());
    let cols: Vec<Vec<String>> = runs.iter().map(rows).collect();
    let mut out = format!(
        "| | {} |\n| --- |",
        runs.iter().map(|r| r.backend).collect::<Vec<_>>().join(" | ")
    );
    out += &" --- |".repeat(runs.len());
    for (i, label) in labels.iter().enumerate() {
        out += &format!("\n| {label} |");
        for c in &cols {
            out += &format!(" {} |", c[i]);
        }
    }
    out
}
