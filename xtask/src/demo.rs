//! `cargo xtask demo`: the main job, a simulated day in the thesis household through the
//! whole ROS stack, recorded with rosbag into demo-output/, its figures printed next to what
//! the planning core's simulator predicts. rviz opens when there is a display ($DISPLAY).

use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use crate::cmd;
use crate::error::{Error, Result};
use crate::{paths, ros_env};

const NAME: &str = "demo.sh";
pub const USAGE: &str = "cargo xtask demo                      play scenarios/household_day.yaml through the whole ROS stack
cargo xtask demo SCENARIO.yaml        another day (the planner contract's scenario format)
cargo xtask demo --replay FILE.bag    replay a recorded day into rviz
  VISION=1: also render Pepper's cameras and run visual perception (VISION_PEOPLE=NAME: another
  people model, e.g. multipose_detector); SIM_SPEED (default 5):
  the simulated clock's speed-up; NAV_BACKEND=ros: the upstream navigation stack";

#[derive(Debug, PartialEq)]
pub enum Options {
    Play(Option<PathBuf>),
    Replay(PathBuf),
}

pub fn parse_args(args: &[String]) -> Result<Options> {
    match args {
        [] => Ok(Options::Play(None)),
        [flag, bag] if flag == "--replay" => Ok(Options::Replay(paths::absolute(Path::new(bag)))),
        [flag] if flag == "--replay" => {
            Err(Error::Usage("usage: ./demo.sh --replay FILE.bag".into()))
        }
        [scenario] if !scenario.starts_with('-') => {
            Ok(Options::Play(Some(paths::absolute(Path::new(scenario)))))
        }
        _ => Err(Error::Usage(format!("demo: unexpected arguments {args:?}"))),
    }
}

pub fn run(root: &Path, opts: &Options) -> Result<()> {
    ros_env::load(root)?;
    let rviz =
        if std::env::var_os("DISPLAY").is_some_and(|d| !d.is_empty()) { "true" } else { "false" };
    match opts {
        Options::Replay(bag) => replay(bag, rviz),
        Options::Play(scenario) => {
            let scenario =
                scenario.clone().unwrap_or_else(|| root.join("scenarios/household_day.yaml"));
            play(root, &scenario, rviz)
        }
    }
}

fn replay(bag: &Path, rviz: &str) -> Result<()> {
    let info = Command::new("rosbag").arg("info").arg(bag).output();
    let readable = info.as_ref().is_ok_and(|o| o.status.success());
    if !readable {
        let why = info
            .map(|o| String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or("").to_string())
            .unwrap_or_default();
        return Err(Error::failed(format!(
            "{}: not a readable rosbag file ({why})",
            bag.display()
        )));
    }
    let err = Command::new("roslaunch")
        .args(["considerate", "replay.launch"])
        .arg(format!("bag:={}", bag.display()))
        .arg(format!("rviz:={rviz}"))
        .exec();
    Err(Error::Spawn { program: "roslaunch".into(), source: err })
}

fn play(root: &Path, scenario: &Path, rviz: &str) -> Result<()> {
    let scenario = scenario.canonicalize().map_err(Error::io(scenario))?;
    let out = root.join("demo-output");
    std::fs::create_dir_all(&out).map_err(Error::io(&out))?;
    let name = scenario.file_stem().unwrap_or_default().to_string_lossy().into_owned();
    let ros_home = std::env::var_os("ROS_HOME")
        .filter(|h| !h.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| out.join("ros"));
    std::env::set_var("ROS_HOME", &ros_home);
    // a fresh day: no task buffer and no unanswered perception instructions from an earlier run
    let state = ros_home.join("considerate");
    for f in
        ["demo_buffer.json", "demo_buffer.json.journal", "verbal_outbox.yaml", "vision_outbox.yaml"]
    {
        let _ = std::fs::remove_file(state.join(f)); // absent is what we want
    }
    cmd::run(Command::new("cargo").args(["build", "--quiet", "--workspace", "--bins"]))?;
    let (bag, summary) = (out.join(format!("{name}.bag")), out.join(format!("{name}.json")));
    println!(
        "{NAME}: playing {} (rviz: {rviz}); recording to {}",
        scenario.display(),
        bag.display()
    );
    let speed = std::env::var("SIM_SPEED").unwrap_or_else(|_| "5".into());
    let vision = std::env::var("VISION").is_ok_and(|v| v == "1");
    // NAV_BACKEND=ros: the upstream navigation stack instead of ours (sim.launch checks it)
    let backend = std::env::var("NAV_BACKEND").unwrap_or_else(|_| "considerate".into());
    println!("{NAME}: navigation backend {backend}, simulated clock {speed}x");
    let people_model = std::env::var("VISION_PEOPLE").unwrap_or_default();
    let args = [
        format!("rviz:={rviz}"),
        format!("record:={}", bag.display()),
        format!("buffer_file:={}", state.join("demo_buffer.json").display()),
        format!("vision:={vision}"),
        format!("people_model:={people_model}"),
        format!("nav_backend:={backend}"),
        format!("speed_up:={speed}"),
    ];
    let table = play_day(&scenario, &summary, &args)?;
    println!();
    println!(
        "{NAME}: the day is over; summary in {}; replay with: ./demo.sh --replay {}",
        summary.display(),
        bag.display()
    );
    print!("{table}");
    Ok(())
}

/// Plays `scenario` through sim.launch (the simulated clock, `args` added) until its summary
/// is written to `summary` (JSON, the table beside it as .txt), then ends the launch the way
/// Ctrl-C would; returns the table. The launch's ROS_HOME is the caller's environment's.
pub fn play_day(scenario: &Path, summary: &Path, args: &[String]) -> Result<String> {
    let _ = std::fs::remove_file(summary); // a summary from an earlier run is not this day's
    let mut launch = cmd::spawn(
        Command::new("roslaunch")
            .args(["considerate", "sim.launch"])
            .arg(format!("scenario:={}", scenario.display()))
            .arg(format!("summary_file:={}", summary.display()))
            .arg("use_sim_time:=true")
            // the launch is ended here once the day is summed up: no "REQUIRED process has
            // died" banner, and the summary is the last thing printed
            .arg("scenario_required:=false")
            .args(args),
    )?;
    let table = wait_for_summary(&mut launch, summary)?;
    cmd::interrupt_and_wait(&mut launch, Duration::from_secs(60));
    Ok(table)
}

/// Waits until the scenario player has written the day's summary (its JSON, then the table
/// beside it as `.txt`) and returns the table; an error when the launch ends without one.
fn wait_for_summary(launch: &mut std::process::Child, summary: &Path) -> Result<String> {
    let table = summary.with_extension("txt");
    let _ = std::fs::remove_file(&table);
    loop {
        if let Ok(text) = std::fs::read_to_string(&table) {
            if !text.is_empty() && summary.exists() {
                return Ok(text);
            }
        }
        if let Err(e) = crate::signals::check() {
            cmd::interrupt_and_wait(launch, Duration::from_secs(60));
            return Err(e);
        }
        if let Ok(Some(st)) = launch.try_wait() {
            return Err(Error::failed(format!(
                "the launch ended ({st}) before the day was over (no summary in {})",
                summary.display()
            )));
        }
        std::thread::sleep(Duration::from_millis(200));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arguments() {
        assert_eq!(parse_args(&[]).unwrap(), Options::Play(None));
        let a = |v: &[&str]| parse_args(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        assert_eq!(a(&["--replay", "/d/x.bag"]).unwrap(), Options::Replay("/d/x.bag".into()));
        assert_eq!(a(&["/s/day.yaml"]).unwrap(), Options::Play(Some("/s/day.yaml".into())));
        assert!(a(&["--replay"]).unwrap_err().to_string().contains("usage"));
        assert!(a(&["a", "b"]).is_err());
    }
}
