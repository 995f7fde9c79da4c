//! The command line exactly as shared/contracts/planner-cli.md fixes it,
//! and one clear line for every kind of bad scenario file.

use std::path::PathBuf;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_considerate"))
}

fn repo(path: &str) -> String {
    format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))
}

fn write_temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("considerate-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn plan(args: &[&str]) -> Output {
    bin().arg("plan").args(args).output().unwrap()
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "stderr: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("one JSON object on stdout")
}

const CONTRACT_EXAMPLE: &str = r#"graph:
  nodes:
    - {id: 0, name: office, x: 1.2, y: 8.5}
    - {id: 1, name: bedroom, x: 4.0, y: 9.1}
  edges:
    - {from: 0, to: 1, length: 12.0}
robot:
  start_node: 0
  speed: 1.0
instructions:
  - id: 1
    previous_id: null
    gamma: 8.0
    beta: 0.98
    type: human
    start_time: 0.0
    duration: 5.0
    source: alex
    target: alex
    status: negative
    function: chat
    destination: 1
  - {id: 2, previous_id: 1, gamma: 3.0, beta: 0.94, type: robot, start_time: 2.0, duration: 1.0, source: robot, target: alex, status: neutral, function: remind, destination: 0}
"#;

#[test]
fn contract_output_has_every_field_and_every_instruction() {
    let f = write_temp("contract.yaml", CONTRACT_EXAMPLE);
    let v = json(&plan(&["--scenario", f.to_str().unwrap(), "--json"]));
    assert_eq!(v["planner"], "best", "best is the default");
    assert_eq!(v["order"], serde_json::json!([1, 2]));
    let c = v["completions"].as_array().unwrap();
    assert_eq!(c.len(), 2);
    assert_eq!(c[0]["id"], 1);
    // 12 m at 1 m/s, then 5 s of work.
    assert_eq!(c[0]["completed_at"].as_f64().unwrap(), 17.0);
    assert_eq!(c[1]["completed_at"].as_f64().unwrap(), 30.0);
    let want = 8.0 * 0.98f64.powf(17.0) + 3.0 * 0.94f64.powf(28.0);
    assert!((v["total_reward"].as_f64().unwrap() - want).abs() < 1e-9);
    for key in ["makespan", "navigation_time", "processing_time", "decision_time_ms"] {
        assert!(v[key].is_number(), "{key}");
    }
    assert_eq!(v["makespan"].as_f64().unwrap(), 30.0);
    assert_eq!(v["navigation_time"].as_f64().unwrap(), 24.0);
    assert_eq!(v["processing_time"].as_f64().unwrap(), 6.0);
}

#[test]
fn every_required_planner_name_runs_and_seeds_reproduce() {
    let f = repo("scenarios/household_day.yaml");
    for p in ["fcfs", "rand", "pf", "sf", "thesis", "optimal", "best", "ls"] {
        let v = json(&plan(&["--scenario", &f, "--planner", p, "--seed", "4", "--json"]));
        assert_eq!(v["planner"], p);
        if p != "thesis" {
            assert_eq!(v["completions"].as_array().unwrap().len(), 12, "{p}");
        }
    }
    let a = json(&plan(&["--scenario", &f, "--planner", "rand", "--seed", "9", "--json"]));
    let b = json(&plan(&["--scenario", &f, "--planner", "rand", "--seed", "9", "--json"]));
    assert_eq!(a["order"], b["order"]);
    let opt = json(&plan(&["--scenario", &f, "--planner", "optimal", "--json"]));
    assert_eq!(opt["clairvoyant"], true, "optimal says it sees the future");
}

#[test]
fn thesis_livelock_is_reported_in_the_output_not_a_hang() {
    let f = write_temp(
        "star.yaml",
        "graph:\n  nodes: [{id: 0}, {id: 1}, {id: 2}, {id: 3}]\n  edges: [{from: 0, to: 1, length: 6}, {from: 0, to: 2, length: 6}, {from: 0, to: 3, length: 6}]\nrobot: {start_node: 0, speed: 1}\ninstructions:\n  - {id: 1, gamma: 3, beta: 0.9, duration: 2, destination: 1}\n  - {id: 2, gamma: 3, beta: 0.9, duration: 2, destination: 2}\n  - {id: 3, gamma: 3, beta: 0.9, duration: 2, destination: 3}\n",
    );
    let o = plan(&["--scenario", f.to_str().unwrap(), "--planner", "thesis", "--json"]);
    let v = json(&o);
    assert_eq!(v["livelock"]["stuck_ids"].as_array().unwrap().len(), 3);
    assert!(String::from_utf8_lossy(&o.stderr).contains("livelocked"));
}

/// Bad input: non-zero exit and exactly one stderr line naming the file,
/// the field and the problem; never a panic.
fn rejects(name: &str, yaml: &str, field: &str, problem: &str) {
    let f = write_temp(name, yaml);
    let o = plan(&["--scenario", f.to_str().unwrap(), "--json"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{name}: must fail");
    assert!(o.stdout.is_empty(), "{name}: nothing on stdout");
    assert_eq!(err.trim_end().lines().count(), 1, "{name}: one line, got {err:?}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    for want in [f.to_str().unwrap(), field, problem] {
        assert!(err.contains(want), "{name}: {err:?} should contain {want:?}");
    }
}

const G: &str = "graph:\n  nodes: [{id: 0}, {id: 1}]\n  edges: [{from: 0, to: 1, length: 3}]\nrobot: {start_node: 0, speed: 1}\n";

#[test]
fn malformed_yaml() {
    rejects("malformed.yaml", "graph: {nodes: [\n  - id: 0\nrobot: : :\n", "", "line");
}

#[test]
fn unknown_node() {
    rejects(
        "unknown_node.yaml",
        &format!(
            "{G}instructions:\n  - {{id: 1, gamma: 3, beta: 0.9, duration: 2, destination: 42}}\n"
        ),
        "instructions[0].destination",
        "unknown node id 42",
    );
}

#[test]
fn beta_not_below_one() {
    rejects(
        "beta.yaml",
        &format!(
            "{G}instructions:\n  - {{id: 1, gamma: 3, beta: 1.0, duration: 2, destination: 1}}\n"
        ),
        "instructions[0].beta",
        "strictly between 0 and 1",
    );
}

#[test]
fn negative_duration() {
    rejects(
        "duration.yaml",
        &format!(
            "{G}instructions:\n  - {{id: 1, gamma: 3, beta: 0.9, duration: -2, destination: 1}}\n"
        ),
        "instructions[0].duration",
        ">= 0",
    );
}

#[test]
fn cyclic_chain() {
    rejects(
        "cycle.yaml",
        &format!("{G}instructions:\n  - {{id: 1, previous_id: 2, gamma: 3, beta: 0.9, duration: 2, destination: 1}}\n  - {{id: 2, previous_id: 1, gamma: 3, beta: 0.9, duration: 2, destination: 0}}\n"),
        "instructions[0].previous_id",
        "cyclic chain",
    );
}

#[test]
fn disconnected_graph() {
    rejects(
        "disconnected.yaml",
        "graph:\n  nodes: [{id: 0}, {id: 1}, {id: 2, name: attic}]\n  edges: [{from: 0, to: 1, length: 3}]\nrobot: {start_node: 0}\ninstructions:\n  - {id: 1, gamma: 3, beta: 0.9, duration: 2, destination: 1}\n",
        "graph.edges",
        "disconnected: node 2 (attic)",
    );
}

#[test]
fn empty_instruction_list() {
    rejects("empty.yaml", &format!("{G}instructions: []\n"), "instructions", "empty");
}

#[test]
fn missing_file_unknown_planner_and_bad_flags() {
    let o = plan(&["--scenario", "/nonexistent/scenario.yaml", "--json"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/scenario.yaml"));
    let f = write_temp("ok.yaml", CONTRACT_EXAMPLE);
    let o = plan(&["--scenario", f.to_str().unwrap(), "--planner", "dijkstra", "--json"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown planner \"dijkstra\""));
    let o = plan(&["--scenario", f.to_str().unwrap(), "--seed", "minus-one"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--seed"));
    let o = plan(&["--json"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--scenario"));
}

#[test]
fn eval_prints_the_tables_and_writes_the_plots() {
    let out = std::env::temp_dir().join(format!("considerate-eval-test-{}", std::process::id()));
    let o = bin()
        .args(["eval", "--quick", "--runs", "3", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    for want in [
        "Tables 5-7 and 5-9",
        "similarity cost",
        "Figs. 5-8 and 5-9",
        "| optimal |",
        "| thesis |",
        "| best |",
    ] {
        assert!(text.contains(want), "missing {want:?}");
    }
    for png in ["fig5-8_completion_time.png", "fig5-9_time_ratio.png", "reward_vs_instructions.png"]
    {
        let bytes = std::fs::read(out.join(png)).unwrap();
        assert_eq!(&bytes[1..4], b"PNG", "{png} is a PNG");
        assert!(bytes.len() > 10_000, "{png} has content");
    }
}

#[test]
fn generate_writes_a_scenario_that_plan_accepts() {
    let o = bin()
        .args([
            "generate",
            "--graph",
            "random:12",
            "--instructions",
            "15",
            "--mean-gap",
            "5",
            "--chains",
            "0.3",
            "--seed",
            "3",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let f = write_temp("generated.yaml", &String::from_utf8_lossy(&o.stdout));
    let v = json(&plan(&["--scenario", f.to_str().unwrap(), "--json"]));
    assert_eq!(v["completions"].as_array().unwrap().len(), 15);
}

#[test]
fn learned_travel_times_change_the_prediction_and_bad_files_are_named() {
    let day = write_temp(
        "tour.yaml",
        &String::from_utf8_lossy(
            &bin()
                .args(["generate", "--graph", &repo("maps/household_graph.yaml")])
                .args(["--instructions", "6", "--seed", "4", "--start-node", "2", "--speed", "0.3"])
                .output()
                .unwrap()
                .stdout,
        ),
    );
    let text = std::fs::read_to_string(&day).unwrap();
    assert!(text.contains("start_node: 2") && text.contains("speed: 0.3"), "{text}");
    let d = day.to_str().unwrap();
    let fixed = json(&plan(&["--scenario", d, "--json"]));
    // every edge twice as slow as 0.3 m/s, and 4 s per trip
    let mut times = String::from("speed: 0.3\nstop: {recent: [4.0], count: 1}\nedges:\n");
    let g: serde_yaml_ng::Value = serde_yaml_ng::from_str(
        &std::fs::read_to_string(repo("maps/household_graph.yaml")).unwrap(),
    )
    .unwrap();
    for e in g["edges"].as_sequence().unwrap() {
        let (a, b, l) =
            (e["from"].as_i64().unwrap(), e["to"].as_i64().unwrap(), e["length"].as_f64().unwrap());
        times += &format!(
            "  - {{from: {a}, to: {b}, recent: [{0}, {0}, {0}], count: 3}}\n",
            2.0 * l / 0.3
        );
    }
    let t = write_temp("travel_times.yaml", &times);
    let learned = json(&plan(&["--scenario", d, "--travel-times", t.to_str().unwrap(), "--json"]));
    let nav = |v: &serde_json::Value| v["navigation_time"].as_f64().unwrap();
    assert!(nav(&learned) > 1.8 * nav(&fixed), "{} vs {}", nav(&learned), nav(&fixed));
    let bad = write_temp("bad_times.yaml", "speed: 0.3\nedges: [{from: 1, to: 1}]\n");
    let o = plan(&["--scenario", d, "--travel-times", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("bad_times.yaml") && err.contains("edges[0].to"),
        "{err}"
    );
    let o = bin().args(["generate", "--graph", "thesis", "--start-node", "99"]).output().unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("no node 99"));
}
