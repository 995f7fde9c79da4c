//! `considerate plan`: simulate one planner on one scenario file.
use crate::error::{CliError, Result};

use crate::args::Args;
use considerate_planning::{by_name, simulate, Scenario, TravelModel};
use serde::Serialize;

/// The contract's JSON object, plus extra fields clients may ignore.
#[derive(Serialize)]
struct Output<'a> {
    planner: &'a str,
    order: &'a [i64],
    completions: Vec<CompletionOut>,
    total_reward: f64,
    makespan: f64,
    navigation_time: f64,
    processing_time: f64,
    decision_time_ms: f64,
    idle_time: f64,
    time_ratio: f64,
    clairvoyant: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    livelock: Option<&'a considerate_planning::sim::Livelock>,
}

#[derive(Serialize)]
struct CompletionOut {
    id: i64,
    completed_at: f64,
    reward: f64,
}

pub fn load_scenario(path: &str) -> Result<Scenario> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::file(path, format!("cannot read the scenario file: {e}")))?;
    Scenario::from_yaml_str(&text).map_err(|e| CliError::file(path, e))
}

pub fn run(argv: &[String]) -> Result<()> {
    let args =
        Args::parse(argv, &["--scenario", "--planner", "--seed", "--travel-times"], &["--json"])?;
    let path =
        args.string("--scenario").ok_or(CliError::usage("plan: --scenario FILE is required"))?;
    let planner_name = args.string("--planner").unwrap_or("best");
    let seed: u64 = args.get("--seed", 0)?;
    let mut scenario = load_scenario(path)?;
    if let Some(file) = args.string("--travel-times") {
        // the robot's learned travel times (a task planner's travel_times.yaml); edges it
        // never drove stay at the scenario's speed
        let text = std::fs::read_to_string(file)
            .map_err(|e| CliError::file(file, format!("cannot read the travel times: {e}")))?;
        let model = TravelModel::from_yaml_str(&text)
            .and_then(|m| m.with_speed(scenario.speed))
            .map_err(|e| CliError::file(file, e))?;
        scenario = scenario.with_travel_model(&model);
    }
    let mut planner = by_name(planner_name, seed)?;
    let out = simulate(&scenario, planner.as_mut()).map_err(|e| CliError::file(path, e))?;
    if let Some(l) = &out.livelock {
        if !l.stuck_ids.is_empty() {
            eprintln!(
                "considerate: warning: planner {} livelocked near node(s) {:?} at t={:.1}s; {} instruction(s) never completed: {:?}",
                out.planner, l.near_nodes, l.time, l.stuck_ids.len(), l.stuck_ids
            );
        }
    }
    if out.clairvoyant && !args.flag("--json") {
        eprintln!(
            "note: planner {} is clairvoyant: it sees every instruction from time 0",
            out.planner
        );
    }
    if args.flag("--json") {
        let o = Output {
            planner: &out.planner,
            order: &out.order,
            completions: out
                .completions
                .iter()
                .map(|c| CompletionOut { id: c.id, completed_at: c.completed_at, reward: c.reward })
                .collect(),
            total_reward: out.total_reward,
            makespan: out.makespan,
            navigation_time: out.navigation_time,
            processing_time: out.processing_time,
            decision_time_ms: out.decision_time_ms,
            idle_time: out.idle_time,
            time_ratio: out.time_ratio,
            clairvoyant: out.clairvoyant,
            livelock: out.livelock.as_ref(),
        };
        println!("{}", serde_json::to_string(&o).map_err(|e| CliError::Output(e.to_string()))?);
    } else {
        println!("planner        {}", out.planner);
        println!("order          {:?}", out.order);
        println!("total reward   {:.4}", out.total_reward);
        println!("makespan       {:.2} s", out.makespan);
        println!("navigation     {:.2} s", out.navigation_time);
        println!("processing     {:.2} s", out.processing_time);
        println!("idle           {:.2} s", out.idle_time);
        println!("time ratio     {:.3}", out.time_ratio);
        println!("decision time  {:.3} ms", out.decision_time_ms);
        println!("\n  id  completed_at   reward");
        for c in &out.completions {
            println!("{:4}  {:12.2}  {:7.4}", c.id, c.completed_at, c.reward);
        }
    }
    Ok(())
}
