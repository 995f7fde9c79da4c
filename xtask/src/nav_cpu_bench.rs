//! `cargo xtask nav-cpu-bench [SECONDS]`: the CPU share of each navigation node at 1x real
//! time while the simulated Pepper tours the household (map_server + navigation.launch +
//! test/nav_tour_drive.py on a private master). utime+stime from /proc/PID/stat over the
//! window, as % of one core; the first 15 s are not counted.

use std::path::Path;
use std::thread::sleep;
use std::time::{Duration, Instant};

use crate::error::{Error, Result};
use crate::sandbox::Sandbox;

pub const USAGE: &str =
    "cargo xtask nav-cpu-bench [SECONDS]   (default 120; the first 15 s are not counted)";

const LAUNCH: &str = r#"<launch>
  <node pkg="considerate" type="map_server" name="map_server" args="$(find considerate)/maps/household.yaml" required="true"/>
  <include file="$(find considerate)/launch/navigation.launch"/>
  <node pkg="considerate" type="nav_tour_drive.py" name="nav_tour_drive" output="screen"/>
</launch>
"#;

/// (node name, what it is)
pub(crate) const NODES: [(&str, &str); 4] = [
    ("pepper_sim", "pepper_sim (simulator)"),
    ("amcl", "localizer (amcl)"),
    ("move_base", "navigator (move_base)"),
    ("map_server", "map_server"),
];

pub fn run(root: &Path, secs: u64) -> Result<()> {
    crate::ros_env::load(root)?;
    let sandbox = Sandbox::new(root)?;
    let file = sandbox.file("bench.launch");
    std::fs::write(&file, LAUNCH).map_err(Error::io(&file))?;
    let launch = sandbox.roslaunch(&[&file.to_string_lossy()])?;
    let result = measure(&sandbox, secs);
    launch.stop();
    let table = result?;
    println!("{table}");
    let log = std::fs::read_to_string(sandbox.file("launch.log")).unwrap_or_default();
    let goals: Vec<&str> = log.lines().filter(|l| l.starts_with("goal")).collect();
    println!("  goals finished during the run: {}", goals.len());
    for g in goals.iter().filter(|g| !g.contains("state 3")) {
        println!("  NOT REACHED: {g}");
    }
    Ok(())
}

fn measure(sandbox: &Sandbox, secs: u64) -> Result<String> {
    sleep(Duration::from_secs(15));
    crate::signals::check()?;
    let ros_home = sandbox.work().join("ros");
    let mut pids = Vec::new();
    for (node, _) in NODES {
        match node_pid(&ros_home, node) {
            Some(pid) => pids.push(pid),
            None => return Err(Error::failed(format!("nav_cpu_bench: node /{node} not running"))),
        }
    }
    let tick = clock_ticks();
    let t0 = Instant::now();
    let c0: Vec<f64> =
        pids.iter().map(|p| cpu_seconds(*p, tick)).collect::<Option<_>>().ok_or_else(gone)?;
    sleep(Duration::from_secs(secs));
    let c1: Vec<f64> =
        pids.iter().map(|p| cpu_seconds(*p, tick)).collect::<Option<_>>().ok_or_else(gone)?;
    let window = t0.elapsed().as_secs_f64();
    let mut out = format!("CPU share at 1x real time over {window:.0} s of touring (% of one core, /proc utime+stime):");
    for (i, (_, label)) in NODES.iter().enumerate() {
        out += &format!("\n  {label:<26} {:5.1} %", 100.0 * (c1[i] - c0[i]) / window);
    }
    Ok(out)
}

fn gone() -> Error {
    Error::failed("nav_cpu_bench: a node ended during the run")
}

/// The node roslaunch started with `__name:=NODE` in this sandbox (its ROS_HOME tells).
pub(crate) fn node_pid(ros_home: &Path, node: &str) -> Option<i32> {
    let env = format!("ROS_HOME={}", ros_home.display());
    let arg = format!("__name:={node}");
    std::fs::read_dir("/proc")
        .ok()?
        .flatten()
        .filter_map(|e| e.file_name().to_str()?.parse::<i32>().ok())
        .find(|pid| {
            let has = |file: &str, want: &str| {
                std::fs::read(format!("/proc/{pid}/{file}"))
                    .is_ok_and(|b| b.split(|c| *c == 0).any(|a| a == want.as_bytes()))
            };
            has("cmdline", &arg) && has("environ", &env)
        })
}

pub(crate) fn clock_ticks() -> f64 {
    // SAFETY: sysconf has no preconditions
    let t = unsafe { libc::sysconf(libc::_SC_CLK_TCK) };
    if t > 0 {
        t as f64
    } else {
        100.0
    }
}

pub(crate) fn cpu_seconds(pid: i32, tick: f64) -> Option<f64> {
    parse_cpu(&std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?, tick)
}

/// utime + stime of a /proc/PID/stat line, in seconds.
fn parse_cpu(stat: &str, tick: f64) -> Option<f64> {
    // after "pid (comm)": state is field 0, utime 11, stime 12
    let f: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    Some((f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?) as f64 / tick)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utime_plus_stime() {
        let stat =
            "4242 (pepper (sim)) S 1 4242 4242 0 -1 4194560 100 0 0 0 250 50 0 0 20 0 3 0 123 0 0";
        assert_eq!(parse_cpu(stat, 100.0), Some(3.0));
        assert_eq!(parse_cpu("garbage", 100.0), None);
    }
}
