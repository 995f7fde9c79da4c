//! `cargo xtask day-bench`: seeded days through the whole simulated stack (lockstep clock,
//! our navigation), each played twice in one run: planning at the fixed speed, and with the
//! travel times the robot learned on other days (issue 14). Per day: reward, navigation time
//! and each arm's error against the core's prediction for that arm; then the means and the
//! reward ratio learned / fixed.
//!
//! 1. Learning: the household day and `--learn-days` random days (seeds of their own) with
//!    learning on, from nothing, into one travel file (`--write-seed FILE` keeps a copy, e.g.
//!    `maps/household_travel_times.yaml`, the demo's seed).
//! 2. Evaluation: the household day and `--days` random days (`considerate generate` on the
//!    household graph, 10 instructions, a request every 30 s on average), each on a fresh
//!    ROS_HOME: fixed (`learn_travel:=false`) and learned (the learned file as the seed).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::cmd;
use crate::demo::play_day;
use crate::error::{Error, Result};
use crate::ros_env;

pub const USAGE: &str = "cargo xtask day-bench [--days N] [--learn-days N] [--seed S] [--write-seed FILE] [--with-stops]
  seeded days through the full simulated stack, fixed speed vs learned travel times, with the
  core's prediction for each (defaults: 5 days, 2 learning days, seed 1; SIM_SPEED, default 5);
  --with-stops adds the behaviour before learned times: fixed speed and a stop at every node";

#[derive(Debug, PartialEq)]
pub struct Options {
    pub days: u64,
    pub learn_days: u64,
    pub seed: u64,
    pub write_seed: Option<PathBuf>,
    pub with_stops: bool,
}

pub fn parse_args(args: &[String]) -> Result<Options> {
    let mut o = Options { days: 5, learn_days: 2, seed: 1, write_seed: None, with_stops: false };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || {
            it.next().cloned().ok_or_else(|| Error::Usage(format!("day-bench: {a} needs a value")))
        };
        let number = |v: String| {
            v.parse::<u64>()
                .map_err(|_| Error::Usage(format!("day-bench: {a}: {v:?} is not a whole number")))
        };
        match a.as_str() {
            "--days" => o.days = number(value()?)?,
            "--learn-days" => o.learn_days = number(value()?)?,
            "--seed" => o.seed = number(value()?)?,
            "--write-seed" => o.write_seed = Some(crate::paths::absolute(Path::new(&value()?))),
            "--with-stops" => o.with_stops = true,
            _ => return Err(Error::Usage(format!("day-bench: unexpected argument {a}\n{USAGE}"))),
        }
    }
    Ok(o)
}

/// One arm's figures for one day, from the scenario player's summary.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Arm {
    pub completed: u64,
    pub instructions: u64,
    pub reward: f64,
    pub navigation: f64,
    pub predicted_reward: f64,
    pub predicted_navigation: f64,
}

impl Arm {
    /// `prediction`: "predicted" (fixed speed) or "predicted_learned".
    pub fn from_summary(json: &serde_json::Value, prediction: &str) -> Option<Arm> {
        let f = |v: &serde_json::Value, k: &str| v.get(k).and_then(|x| x.as_f64());
        let p = json.get(prediction)?;
        Some(Arm {
            completed: json.get("completed")?.as_u64()?,
            instructions: json.get("instructions")?.as_u64()?,
            reward: f(json, "reward")?,
            navigation: f(json, "navigation_time")?,
            predicted_reward: f(p, "reward")?,
            predicted_navigation: f(p, "navigation_time")?,
        })
    }

    pub fn reward_error(&self) -> f64 {
        relative(self.reward, self.predicted_reward)
    }

    pub fn navigation_error(&self) -> f64 {
        relative(self.navigation, self.predicted_navigation)
    }
}

fn relative(run: f64, predicted: f64) -> f64 {
    if predicted.abs() > 1e-12 {
        (run - predicted) / predicted
    } else {
        0.0
    }
}

pub fn run(root: &Path, o: &Options) -> Result<()> {
    ros_env::load(root)?;
    cmd::run(Command::new("cargo").args(["build", "--quiet", "--workspace", "--bins"]))?;
    let out = root.join("demo-output").join("day_bench");
    let _ = std::fs::remove_dir_all(&out); // a fresh bench; nothing of an earlier one is reused
    std::fs::create_dir_all(&out).map_err(Error::io(&out))?;
    let household = root.join("scenarios/household_day.yaml");
    let start = start_node(&household)?;
    let speed_up = std::env::var("SIM_SPEED").unwrap_or_else(|_| "5".into());
    let base = [format!("speed_up:={speed_up}"), "rviz:=false".to_string()];

    // 1. learning, from nothing
    let learn_home = out.join("learning");
    let travel = out.join("learned_travel_times.yaml");
    let mut learning = vec![household.clone()];
    for k in 0..o.learn_days {
        learning.push(generate(root, &out, 1000 + o.seed + k, start)?);
    }
    for (i, day) in learning.iter().enumerate() {
        println!("day-bench: learning {}/{}: {}", i + 1, learning.len(), day.display());
        let mut args = base.to_vec();
        args.push("travel_seed:=".into());
        args.push(format!("travel_file:={}", travel.display()));
        args.push(format!("buffer_file:={}", out.join(format!("learn_{i}.json")).display()));
        day_in(&learn_home, day, &out.join(format!("learn_{i}_summary.json")), &args)?;
    }
    if !travel.exists() {
        return Err(Error::failed(format!("no travel times learned ({})", travel.display())));
    }
    if let Some(seed) = &o.write_seed {
        std::fs::copy(&travel, seed).map_err(Error::io(seed))?;
        println!("day-bench: learned travel times written to {}", seed.display());
    }

    // 2. evaluation: every day fixed and learned
    let mut days = vec![("household".to_string(), household)];
    for k in 0..o.days {
        let s = o.seed + k;
        days.push((format!("seed {s}"), generate(root, &out, s, start)?));
    }
    // (name, learned, passing through waypoints)
    let mut kinds = vec![("fixed", false, true), ("learned", true, true)];
    if o.with_stops {
        kinds.push(("stops", false, false));
    }
    let mut rows = Vec::new();
    for (i, (name, day)) in days.iter().enumerate() {
        let mut arms = Vec::new();
        for &(arm, learned, passing) in &kinds {
            println!("day-bench: {name}, {arm}");
            let home = out.join(format!("day_{i}_{arm}"));
            let summary = home.join("summary.json");
            let mut args = base.to_vec();
            args.push(format!("learn_travel:={learned}"));
            if !passing {
                args.push("pass_radius:=0".into());
            }
            args.push(format!("travel_seed:={}", travel.display()));
            // each day learns on from the learned file, into a file of its own
            args.push(format!("travel_file:={}", home.join("travel_times.yaml").display()));
            args.push(format!("buffer_file:={}", home.join("buffer.json").display()));
            let json = day_in(&home, day, &summary, &args)?;
            let which = if learned { "predicted_learned" } else { "predicted" };
            arms.push((
                arm,
                Arm::from_summary(&json, which).ok_or_else(|| {
                    Error::failed(format!("{}: no {which} figures", summary.display()))
                })?,
            ));
        }
        rows.push((name.clone(), arms));
    }
    print!("{}", table(&rows));
    Ok(())
}

/// One day on its own ROS_HOME; the summary's JSON.
fn day_in(home: &Path, day: &Path, summary: &Path, args: &[String]) -> Result<serde_json::Value> {
    std::fs::create_dir_all(home).map_err(Error::io(home))?;
    std::env::set_var("ROS_HOME", home);
    play_day(day, summary, args)?;
    let text = std::fs::read_to_string(summary).map_err(Error::io(summary))?;
    serde_json::from_str(&text)
        .map_err(|e| Error::failed(format!("{}: not the summary JSON: {e}", summary.display())))
}

/// The household day's start node: the random days start where the robot stands.
fn start_node(household: &Path) -> Result<i64> {
    let text = std::fs::read_to_string(household).map_err(Error::io(household))?;
    let v: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text)
        .map_err(|e| Error::failed(format!("{}: {e}", household.display())))?;
    v["robot"]["start_node"]
        .as_i64()
        .ok_or_else(|| Error::failed(format!("{}: no robot.start_node", household.display())))
}

/// A seeded random day on the household graph, written to `out`.
fn generate(root: &Path, out: &Path, seed: u64, start: i64) -> Result<PathBuf> {
    let graph = root.join("maps/household_graph.yaml");
    let yaml = cmd::stdout(
        Command::new("cargo")
            .args([
                "run",
                "--quiet",
                "--release",
                "-p",
                "considerate",
                "--bin",
                "considerate",
                "--",
            ])
            .arg("generate")
            .arg("--graph")
            .arg(&graph)
            .args(["--instructions", "10", "--mean-gap", "30", "--chains", "0.1"])
            .args(["--seed", &seed.to_string(), "--start-node", &start.to_string()])
            .args(["--speed", "0.3"]),
    )?;
    let path = out.join(format!("day_seed_{seed}.yaml"));
    std::fs::write(&path, yaml).map_err(Error::io(&path))?;
    Ok(path)
}

/// A day's name and its arms (the first "fixed", the second "learned", maybe "stops").
pub type Row = (String, Vec<(&'static str, Arm)>);

/// The per-day table, the means and the targets.
pub fn table(rows: &[Row]) -> String {
    let mut s = String::from(
        "\nday          arm      done  reward  core   error  | nav s   core    error\n",
    );
    let pct = |v: f64| format!("{:+.1} %", 100.0 * v);
    for (name, arms) in rows {
        for (arm, a) in arms {
            s += &format!(
                "{name:<12} {arm:<8} {:>2}/{:<2} {:>6.3} {:>6.3} {:>8} | {:>6.1} {:>6.1} {:>8}\n",
                a.completed,
                a.instructions,
                a.reward,
                a.predicted_reward,
                pct(a.reward_error()),
                a.navigation,
                a.predicted_navigation,
                pct(a.navigation_error())
            );
        }
    }
    let n = rows.len().max(1) as f64;
    let names: Vec<&str> = rows.first().map_or(vec![], |r| r.1.iter().map(|a| a.0).collect());
    let mean = |k: usize, f: &dyn Fn(&Arm) -> f64| {
        rows.iter().filter_map(|r| r.1.get(k)).map(|a| f(&a.1)).sum::<f64>() / n
    };
    s += &format!("\nmean over {} days: reward", rows.len());
    for (k, name) in names.iter().enumerate() {
        s += &format!(" {name} {:.3}", mean(k, &|a| a.reward));
    }
    s += "\n";
    let learned = mean(1, &|a| a.reward);
    for (k, name) in names.iter().enumerate().filter(|(k, _)| *k != 1) {
        let other = mean(k, &|a| a.reward);
        let ratio = if other > 0.0 { learned / other } else { 0.0 };
        let target = if *name == "fixed" { " (target >= 1.10)" } else { "" };
        s += &format!("ratio learned / {name}: {ratio:.2}{target}\n");
    }
    for (k, name) in names.iter().enumerate() {
        s += &format!(
            "{name:<8} prediction error, mean |.|: reward {:.1} % (target 10), navigation time {:.1} % (target 15)\n",
            100.0 * mean(k, &|a| a.reward_error().abs()),
            100.0 * mean(k, &|a| a.navigation_error().abs())
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arguments_and_the_table() {
        let a = |v: &[&str]| parse_args(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        let defaults =
            Options { days: 5, learn_days: 2, seed: 1, write_seed: None, with_stops: false };
        assert_eq!(a(&[]).unwrap(), defaults);
        assert!(a(&["--with-stops"]).unwrap().with_stops);
        assert_eq!(a(&["--days", "2", "--seed", "9"]).unwrap().days, 2);
        assert!(a(&["--days"]).is_err() && a(&["--days", "x"]).is_err() && a(&["-x"]).is_err());
        let json = serde_json::json!({"completed": 10, "instructions": 10, "reward": 5.0,
            "navigation_time": 110.0, "predicted": {"reward": 4.0, "navigation_time": 100.0}});
        let arm = Arm::from_summary(&json, "predicted").unwrap();
        assert!((arm.reward_error() - 0.25).abs() < 1e-12);
        assert!((arm.navigation_error() - 0.1).abs() < 1e-12);
        assert!(Arm::from_summary(&json, "predicted_learned").is_none());
        let arms = vec![
            ("fixed", arm.clone()),
            ("learned", Arm { reward: 6.0, ..arm.clone() }),
            ("stops", Arm { reward: 3.0, ..arm }),
        ];
        let t = table(&[("d".into(), arms)]);
        assert!(t.contains("ratio learned / fixed: 1.20"), "{t}");
        assert!(t.contains("ratio learned / stops: 2.00"), "{t}");
        assert!(t.contains("+25.0 %"), "{t}");
    }
}
