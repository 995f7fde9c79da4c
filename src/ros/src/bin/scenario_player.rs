//! scenario_player: plays a scripted day of requests (a scenario file in the
//! planner contract's format) into the running stack, each instruction on
//! /instructions at its start time (ROS time, so a sped-up simulated clock
//! plays the day faster), waits until every one is completed, and prints the
//! run's figures next to what the planning core's simulator predicts for the
//! same scenario. Instructions go through the planner's add_instruction
//! service (an answer for each, nothing lost in transit); progress comes
//! from the latched status; the figures from list_instructions at the end.
//!
//!     rosrun considerate scenario_player SCENARIO.yaml [_planner:=best] [_timeout:=3600]
//!         [_move_base_ns:=move_base]
//!
//! The day starts (its t = 0) once the planner reports its status and the
//! move_base action server publishes its status: on a sped-up clock a
//! navigation stack that comes up late would otherwise hold the first
//! requests back for simulated minutes and change the whole day.
//!
//! Beyond the contract, a scenario may also script what people *say*: a
//! `speech:` list of `{time, device, text}` (seconds from the start, the
//! phone's device address as in the Human database, the sentence). Each is
//! published as considerate_msgs/SpokenText on /speech at its time, and the
//! instructions verbal_perception makes of it are waited for as well.
//!
//! A bad scenario file gives one line naming the file, field and problem,
//! and exit status 1, before touching ROS. With `_summary_file:=PATH` the
//! summary is also written there as JSON, and the printed table beside it (`.txt`).
//!
//! The prediction is made twice: at the scenario's fixed speed, and with the travel times the
//! planner had learned when the day began (its status lists them), when it has any.

use considerate_planning::day_player::{DayPlayer, DayScript, DaySummary};
use considerate_planning::travel::TravelEstimates;
use considerate_ros::node::now_s;
use considerate_ros::node_args;
use considerate_ros::params::{param, param_f64};
use considerate_ros::scenario_io::{write_summary, StackLink};
use std::path::Path;
use std::time::Duration;

/// Stop with `msg` and exit status 1 (2: usage).
fn exit(code: i32, msg: impl std::fmt::Display) -> ! {
    eprintln!("scenario_player: {msg}");
    std::process::exit(code)
}

fn main() {
    let args = node_args();
    let [path] = args.as_slice() else {
        exit(2, "usage: scenario_player SCENARIO.yaml [_planner:=best] [_timeout:=3600]")
    };
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| exit(1, format!("{path}: cannot read the scenario: {e}")));
    let script =
        DayScript::from_yaml_str(&text).unwrap_or_else(|e| exit(1, format!("{path}: {e}")));
    let mut day = DayPlayer::new(script);

    let _registration = considerate_ros::node::init("scenario_player");
    let planner: String = param("~planner", "best".to_string());
    let timeout: f64 = param_f64("~timeout", 3600.0);
    let ns: String = param("~move_base_ns", "move_base".to_string());
    let stack = StackLink::connect(&ns).unwrap_or_else(|e| exit(1, e));
    if !day.script().speech.is_empty() {
        stack.wait_for_listener().unwrap_or_else(|e| exit(1, e));
    }
    let t0 = stack.wait_for_start().unwrap_or_else(|e| exit(1, e));
    // the travel times the planner had learned before the day: the honest prediction
    let learned = stack.travel_estimates(day.script().scenario.speed);
    if let Some(t) = &learned {
        rosrust::ros_info!("scenario_player: predicting with {} learned legs too", t.measured());
    }
    let scripted = day.script().scenario.len();
    rosrust::ros_info!(
        "scenario_player: playing {path}: {scripted} instructions from t0 = {t0:.2}"
    );
    play(&mut day, &stack, t0, timeout);
    std::thread::sleep(Duration::from_millis(300)); // the last status
    let summary = report(&day, &stack, &planner, t0, path, learned.as_ref());
    if summary.completed < summary.total {
        std::process::exit(3);
    }
}

/// Feeds the day's instructions and sentences in at their times until every one is done or
/// `timeout` (seconds of ROS time) has passed.
fn play(day: &mut DayPlayer, stack: &StackLink, t0: f64, timeout: f64) {
    let scripted = day.script().scenario.len();
    while rosrust::is_ok() {
        let t = now_s() - t0;
        for x in day.due_instructions(t, t0) {
            rosrust::ros_info!(
                "scenario_player: t = {t:.1} s: instruction {} ({} for {})",
                x.id,
                x.function,
                x.target
            );
            if let Err(reason) = stack.add(&x) {
                day.rejected(x.id, reason);
            }
        }
        for l in day.due_speech(t) {
            rosrust::ros_info!("scenario_player: t = {t:.1} s: {} says \"{}\"", l.device, l.text);
            stack.say(&l);
        }
        let progress = stack.progress();
        if day.is_over(&progress) {
            break;
        }
        if t > timeout {
            let finished = day.finished(&progress);
            eprintln!(
                "scenario_player: timed out after {timeout} s with {finished} of {scripted} done"
            );
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The run's figures beside the core's prediction, printed (and written as JSON with
/// `~summary_file`).
fn report(
    day: &DayPlayer,
    stack: &StackLink,
    planner: &str,
    t0: f64,
    path: &str,
    learned: Option<&TravelEstimates>,
) -> DaySummary {
    let summary_file: String = param("~summary_file", String::new());
    let scripted = day.script().scenario.len();
    let progress = stack.progress();
    let listed = stack.list().unwrap_or_else(|e| {
        eprintln!("scenario_player: {e}; figures from the status only");
        Vec::new()
    });
    let listed: Vec<_> =
        listed.into_iter().filter(|r| day.is_ours(r.instruction.id, &progress)).collect();
    let summary = day
        .summary(planner, &listed, stack.totals(), progress, t0, learned)
        .unwrap_or_else(|e| exit(1, e));
    let table = summary.table(path);
    print!("{table}");
    if !summary_file.is_empty() {
        let json = summary.to_json(path, scripted);
        if let Err(e) = write_summary(Path::new(&summary_file), &json, &table) {
            eprintln!("scenario_player: {summary_file}: {e}");
        }
    }
    summary
}
