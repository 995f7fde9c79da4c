//! scenario_player: plays a scripted day of requests (a scenario file in the
//! planner contract's format) into the running stack, each instruction on
//! /instructions at its start time (ROS time, so a sped-up simulated clock
//! plays the day faster), waits until every one is completed, and prints the
//! run's figures next to what the planning core's simulator predicts for the
//! same scenario.
//!
//!     rosrun considerate scenario_player SCENARIO.yaml [_planner:=best] [_timeout:=3600]
//!
//! A bad scenario file gives one line naming the file, field and problem,
//! and exit status 1, before touching ROS. With `_summary_file:=PATH` the
//! summary is also written there as JSON.

use considerate_planning::{by_name, simulate, Scenario};
use considerate_ros::instruction_msg::to_msg;
use considerate_ros::node_args;
use rosrust_msg::considerate_msgs::{Instruction as InstructionMsg, PlannerStatus};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

fn now_s() -> f64 {
    let t = rosrust::now();
    t.sec as f64 + t.nsec as f64 * 1e-9
}

fn param<T: serde::de::DeserializeOwned>(name: &str, default: T) -> T {
    rosrust::param(name).and_then(|p| p.get::<T>().ok()).unwrap_or(default)
}

fn main() {
    let args = node_args();
    let [path] = args.as_slice() else {
        eprintln!("scenario_player: usage: scenario_player SCENARIO.yaml [_planner:=best] [_timeout:=3600]");
        std::process::exit(2);
    };
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        eprintln!("scenario_player: {path}: cannot read the scenario: {e}");
        std::process::exit(1);
    });
    let scenario = Scenario::from_yaml_str(&text).unwrap_or_else(|e| {
        eprintln!("scenario_player: {path}: {e}");
        std::process::exit(1);
    });

    rosrust::init("scenario_player");
    let planner: String = param("~planner", "best".to_string());
    let timeout: f64 = param("~timeout", 3600.0);
    let summary_file: String = param("~summary_file", String::new());
    let publisher = rosrust::publish::<InstructionMsg>("/instructions", 1000).expect("advertise /instructions");
    let done: Arc<Mutex<HashMap<i64, (f64, f64)>>> = Arc::default();
    let d2 = done.clone();
    let _done_sub = rosrust::subscribe("/considerate/completed", 1000, move |m: InstructionMsg| {
        d2.lock().expect("done").insert(m.id as i64, (m.completed_at, m.reward));
    })
    .expect("subscribe /considerate/completed");
    let status: Arc<Mutex<Option<PlannerStatus>>> = Arc::default();
    let s2 = status.clone();
    let _status_sub = rosrust::subscribe("/considerate/status", 10, move |m: PlannerStatus| {
        *s2.lock().expect("status") = Some(m);
    })
    .expect("subscribe /considerate/status");
    let rejected: Arc<Mutex<Vec<String>>> = Arc::default();
    let r2 = rejected.clone();
    let _rej_sub = rosrust::subscribe("/considerate/rejected", 1000, move |m: InstructionMsg| {
        r2.lock().expect("rejected").push(format!("{}: {}", m.id, m.reason));
    })
    .expect("subscribe /considerate/rejected");

    // Wait for the planner (and the clock) before the day starts.
    let wall = Instant::now();
    while rosrust::is_ok() && (publisher.subscriber_count() == 0 || status.lock().expect("status").is_none() || now_s() <= 0.0) {
        if wall.elapsed() > Duration::from_secs(60) {
            eprintln!("scenario_player: no task planner on /instructions after 60 s");
            std::process::exit(1);
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let t0 = now_s();
    rosrust::ros_info!("scenario_player: playing {path}: {} instructions from t0 = {t0:.2}", scenario.len());
    let mut order: Vec<usize> = (0..scenario.len()).collect();
    order.sort_by(|&a, &b| scenario.instructions[a].start_time.total_cmp(&scenario.instructions[b].start_time));
    let mut next = 0;
    while rosrust::is_ok() {
        let t = now_s() - t0;
        while next < order.len() && scenario.instructions[order[next]].start_time <= t {
            let mut x = scenario.instructions[order[next]].clone();
            x.start_time += t0;
            rosrust::ros_info!("scenario_player: t = {t:.1} s: instruction {} ({} for {})", x.id, x.function, x.target);
            let _ = publisher.send(to_msg(&x, InstructionMsg::PENDING, 0.0, 0.0, ""));
            next += 1;
        }
        let finished = done.lock().expect("done").len();
        let rejected_n = rejected.lock().expect("rejected").len();
        if next == order.len() && finished + rejected_n >= scenario.len() {
            break;
        }
        if t > timeout {
            eprintln!("scenario_player: timed out after {timeout} s with {finished} of {} done", scenario.len());
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300)); // the last status
    let done = done.lock().expect("done").clone();
    let st = status.lock().expect("status").clone().unwrap_or_default();
    let reward: f64 = done.values().map(|v| v.1).sum();
    let makespan = done.values().map(|v| v.0 - t0).fold(0.0, f64::max);
    let mut p = by_name(&planner, 0).unwrap_or_else(|e| {
        eprintln!("scenario_player: ~planner: {e}");
        std::process::exit(1);
    });
    let predicted = simulate(&scenario, p.as_mut());
    println!("\n=== Considerate: the day in {path} ===");
    println!("{:<26} {:>14} {:>14}", "", "this run", "core predicts");
    match &predicted {
        Ok(o) => {
            println!("{:<26} {:>14} {:>14}", "instructions completed", format!("{} / {}", done.len(), scenario.len()), o.completions.len());
            println!("{:<26} {:>14.4} {:>14.4}", "accumulated reward", reward, o.total_reward);
            println!("{:<26} {:>14.1} {:>14.1}", "completion time (s)", makespan, o.makespan);
            println!("{:<26} {:>14.1} {:>14.1}", "navigation time (s)", st.navigation_time, o.navigation_time);
            println!("{:<26} {:>14.1} {:>14.1}", "processing time (s)", st.processing_time, o.processing_time);
            println!("{:<26} {:>14.3} {:>14.3}", "time ratio (Eq. 5-2)", st.time_ratio, o.time_ratio);
        }
        Err(e) => println!("core prediction failed: {e}"),
    }
    let rejected = rejected.lock().expect("rejected").clone();
    if !rejected.is_empty() {
        println!("rejected: {rejected:?}");
    }
    if !summary_file.is_empty() {
        let json = serde_json::json!({
            "scenario": path, "completed": done.len(), "instructions": scenario.len(), "reward": reward,
            "makespan": makespan, "navigation_time": st.navigation_time, "processing_time": st.processing_time,
            "time_ratio": st.time_ratio,
            "predicted": predicted.as_ref().ok().map(|o| serde_json::json!({
                "reward": o.total_reward, "makespan": o.makespan, "time_ratio": o.time_ratio, "order": o.order })),
        });
        if let Err(e) = std::fs::write(&summary_file, serde_json::to_string_pretty(&json).expect("json")) {
            eprintln!("scenario_player: {summary_file}: {e}");
        }
    }
    if done.len() < scenario.len() {
        std::process::exit(3);
    }
}
