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
//! summary is also written there as JSON.

use considerate_planning::{by_name, simulate, Scenario};
use considerate_ros::instruction_msg::{from_msg, to_msg};
use considerate_ros::node::now_s;
use considerate_ros::node_args;
use considerate_ros::params::{param, param_f64};
use considerate_ros::publish::SendLogged;
use rosrust_msg::actionlib_msgs::GoalStatusArray;
use rosrust_msg::considerate_msgs::Instruction as InstructionMsg;
use rosrust_msg::considerate_msgs::{
    AddInstruction, AddInstructionReq, ListInstructions, ListInstructionsReq, PlannerStatus,
};
use rosrust_msg::considerate_msgs::{SpeechResult, SpokenText};
use serde::Deserialize;

/// One scripted sentence of the `speech:` list.
#[derive(Debug, Clone, Deserialize)]
struct SpeechLine {
    time: f64,
    device: String,
    text: String,
}

#[derive(Deserialize)]
struct SpeechScript {
    #[serde(default)]
    speech: Vec<SpeechLine>,
}
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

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

    let mut speech = match serde_yaml_ng::from_str::<SpeechScript>(&text) {
        Ok(s) => s.speech,
        Err(e) => {
            eprintln!("scenario_player: {path}: speech: {e}");
            std::process::exit(1);
        }
    };
    if let Some((i, l)) =
        speech.iter().enumerate().find(|(_, l)| !(l.time.is_finite() && l.time >= 0.0))
    {
        eprintln!(
            "scenario_player: {path}: speech[{i}].time: {} must be a finite number >= 0",
            l.time
        );
        std::process::exit(1);
    }
    speech.sort_by(|a, b| a.time.total_cmp(&b.time));

    rosrust::init("scenario_player");
    let planner: String = param("~planner", "best".to_string());
    let timeout: f64 = param_f64("~timeout", 3600.0);
    let summary_file: String = param("~summary_file", String::new());
    for srv in ["/considerate/add_instruction", "/considerate/list_instructions"] {
        if let Err(e) = rosrust::wait_for_service(srv, Some(Duration::from_secs(60))) {
            eprintln!("scenario_player: no task planner ({srv}): {e}");
            std::process::exit(1);
        }
    }
    let add = rosrust::client::<AddInstruction>("/considerate/add_instruction")
        .expect("add_instruction client");
    let list = rosrust::client::<ListInstructions>("/considerate/list_instructions")
        .expect("list_instructions client");
    let status: Arc<Mutex<Option<PlannerStatus>>> = Arc::default();
    let s2 = status.clone();
    let _status_sub = rosrust::subscribe("/considerate/status", 10, move |m: PlannerStatus| {
        *s2.lock().expect("status") = Some(m);
    })
    .expect("subscribe /considerate/status");

    let speech_pub = rosrust::publish::<SpokenText>("/speech", 100).expect("advertise /speech");
    // Instructions made from what was said, and sentences that made none.
    let spoken: Arc<Mutex<(Vec<i32>, usize)>> = Arc::default();
    let sp2 = spoken.clone();
    let _speech_sub =
        rosrust::subscribe("/considerate/verbal/result", 100, move |m: SpeechResult| {
            let mut s = sp2.lock().expect("spoken");
            s.0.extend(m.instruction_ids.iter().copied());
            s.1 += 1;
            rosrust::ros_info!(
                "scenario_player: {} said something -> {:?} ({})",
                m.speaker,
                m.instruction_ids,
                if m.accepted { &m.reply } else { &m.reason }
            );
        })
        .expect("subscribe /considerate/verbal/result");
    if !speech.is_empty() {
        let wall = Instant::now();
        while speech_pub.subscriber_count() == 0 && wall.elapsed() < Duration::from_secs(30) {
            std::thread::sleep(Duration::from_millis(50));
        }
        if speech_pub.subscriber_count() == 0 {
            eprintln!("scenario_player: the scenario speaks but nothing listens on /speech (is verbal_perception running?)");
            std::process::exit(1);
        }
    }

    let ns: String = param("~move_base_ns", "move_base".to_string());
    let nav_up = Arc::new(AtomicBool::new(false));
    let up2 = nav_up.clone();
    let _nav_sub = rosrust::subscribe(&format!("{ns}/status"), 1, move |_: GoalStatusArray| {
        up2.store(true, Ordering::SeqCst);
    })
    .expect("subscribe move_base status");

    // Wait for the planner's status, the navigation and the clock before the day starts.
    let wall = Instant::now();
    loop {
        let planner_up = status.lock().expect("status").is_some();
        let navigation_up = nav_up.load(Ordering::SeqCst);
        if !rosrust::is_ok() || (planner_up && navigation_up && now_s() > 0.0) {
            break;
        }
        if wall.elapsed() > Duration::from_secs(60) {
            let missing = if !planner_up {
                "no status from the task planner on /considerate/status".to_string()
            } else if !navigation_up {
                format!("no status from the move_base action server on {ns}/status")
            } else {
                "the clock is still at 0 (use_sim_time without /clock?)".to_string()
            };
            eprintln!("scenario_player: {missing} after 60 s");
            std::process::exit(1);
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let t0 = now_s();
    rosrust::ros_info!(
        "scenario_player: playing {path}: {} instructions from t0 = {t0:.2}",
        scenario.len()
    );
    let mut order: Vec<usize> = (0..scenario.len()).collect();
    order.sort_by(|&a, &b| {
        scenario.instructions[a].start_time.total_cmp(&scenario.instructions[b].start_time)
    });
    let ids: Vec<i32> = scenario.instructions.iter().map(|x| x.id as i32).collect();
    let mut rejected: Vec<String> = Vec::new();
    let mut next = 0;
    let mut next_line = 0;
    while rosrust::is_ok() {
        let t = now_s() - t0;
        while next < order.len() && scenario.instructions[order[next]].start_time <= t {
            let mut x = scenario.instructions[order[next]].clone();
            x.start_time += t0;
            rosrust::ros_info!(
                "scenario_player: t = {t:.1} s: instruction {} ({} for {})",
                x.id,
                x.function,
                x.target
            );
            let req = AddInstructionReq {
                instruction: to_msg(&x, InstructionMsg::PENDING, 0.0, 0.0, ""),
            };
            match add.req(&req) {
                Ok(Ok(r)) if r.accepted => {}
                Ok(Ok(r)) => rejected.push(format!("{}: {}", x.id, r.reason)),
                Ok(Err(e)) => rejected.push(format!("{}: {e}", x.id)),
                Err(e) => rejected.push(format!("{}: the add_instruction call failed: {e}", x.id)),
            }
            next += 1;
        }
        while next_line < speech.len() && speech[next_line].time <= t {
            let l = &speech[next_line];
            rosrust::ros_info!("scenario_player: t = {t:.1} s: {} says \"{}\"", l.device, l.text);
            speech_pub.send_logged(SpokenText {
                header: Default::default(),
                device_address: l.device.clone(),
                text: l.text.clone(),
            });
            next_line += 1;
        }
        let (spoken_ids, answered) = spoken.lock().expect("spoken").clone();
        let finished =
            status.lock().expect("status").as_ref().map_or(0, |s| {
                ids.iter().chain(&spoken_ids).filter(|id| s.done.contains(id)).count()
            });
        let all_said = next_line == speech.len() && answered >= speech.len();
        if next == order.len()
            && all_said
            && finished + rejected.len() >= scenario.len() + spoken_ids.len()
        {
            break;
        }
        if t > timeout {
            eprintln!(
                "scenario_player: timed out after {timeout} s with {finished} of {} done",
                scenario.len()
            );
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300)); // the last status
    let st = status.lock().expect("status").clone().unwrap_or_default();
    // Everything the day gave the robot: the scripted instructions and the
    // ones made from what people said.
    let (spoken_ids, answered) = spoken.lock().expect("spoken").clone();
    let ours = |id: i32| ids.contains(&id) || spoken_ids.contains(&id);
    let listed: Vec<InstructionMsg> = match list
        .req(&ListInstructionsReq { include_finished: true })
    {
        Ok(Ok(r)) => r.instructions.into_iter().filter(|m| ours(m.id)).collect(),
        _ => {
            eprintln!("scenario_player: list_instructions failed; figures from the status only");
            Vec::new()
        }
    };
    let done: Vec<InstructionMsg> =
        listed.iter().filter(|m| m.state == InstructionMsg::DONE).cloned().collect();
    let total = scenario.len() + spoken_ids.len();
    let reward: f64 = done.iter().map(|m| m.reward).sum();
    let makespan = done.iter().map(|m| m.completed_at - t0).fold(0.0, f64::max);
    let mut p = by_name(&planner, 0).unwrap_or_else(|e| {
        eprintln!("scenario_player: ~planner: {e}");
        std::process::exit(1);
    });
    // The core's prediction for the same inputs, spoken requests included
    // (with the launch times they really had).
    let same_inputs: Vec<_> = listed
        .iter()
        .filter_map(|m| from_msg(m, 0.0).ok())
        .map(|mut x| {
            x.start_time = (x.start_time - t0).max(0.0);
            x
        })
        .collect();
    let predicted = if same_inputs.len() == total {
        simulate(
            &Scenario::new(scenario.graph.clone(), scenario.start, scenario.speed, same_inputs),
            p.as_mut(),
        )
    } else {
        simulate(&scenario, p.as_mut())
    };
    println!("\n=== Considerate: the day in {path} ===");
    println!("{:<26} {:>14} {:>14}", "", "this run", "core predicts");
    match &predicted {
        Ok(o) => {
            println!(
                "{:<26} {:>14} {:>14}",
                "instructions completed",
                format!("{} / {total}", done.len()),
                o.completions.len()
            );
            println!("{:<26} {:>14.4} {:>14.4}", "accumulated reward", reward, o.total_reward);
            println!("{:<26} {:>14.1} {:>14.1}", "completion time (s)", makespan, o.makespan);
            println!(
                "{:<26} {:>14.1} {:>14.1}",
                "navigation time (s)", st.navigation_time, o.navigation_time
            );
            println!(
                "{:<26} {:>14.1} {:>14.1}",
                "processing time (s)", st.processing_time, o.processing_time
            );
            println!(
                "{:<26} {:>14.3} {:>14.3}",
                "time ratio (Eq. 5-2)", st.time_ratio, o.time_ratio
            );
        }
        Err(e) => println!("core prediction failed: {e}"),
    }
    if !speech.is_empty() {
        println!("spoken: {} sentences, {answered} answered, {} instructions made from them: {spoken_ids:?}", speech.len(), spoken_ids.len());
    }
    if !rejected.is_empty() {
        println!("rejected: {rejected:?}");
    }
    if !summary_file.is_empty() {
        let json = serde_json::json!({
            "scenario": path, "completed": done.len(), "instructions": total, "scripted": scenario.len(), "reward": reward,
            "makespan": makespan, "navigation_time": st.navigation_time, "processing_time": st.processing_time,
            "time_ratio": st.time_ratio,
            "spoken_sentences": speech.len(),
            "spoken_instructions": spoken_ids,
            "spoken_done": spoken_ids.iter().filter(|id| st.done.contains(id)).count(),
            "predicted": predicted.as_ref().ok().map(|o| serde_json::json!({
                "reward": o.total_reward, "makespan": o.makespan, "time_ratio": o.time_ratio, "order": o.order })),
        });
        if let Err(e) =
            std::fs::write(&summary_file, serde_json::to_string_pretty(&json).expect("json"))
        {
            eprintln!("scenario_player: {summary_file}: {e}");
        }
    }
    if done.len() < total {
        std::process::exit(3);
    }
}
