use considerate_planning::instruction::reward;
use considerate_planning::{Priority, PriorityTable, Scenario};

#[test]
fn reward_follows_eq_4_2() {
    assert_eq!(reward(8.0, 0.98, 0.0), 8.0);
    assert!((reward(8.0, 0.98, 10.0) - 8.0 * 0.98f64.powi(10)).abs() < 1e-12);
    assert!((reward(1.0, 0.9, 100.0) - 0.9f64.powi(100)).abs() < 1e-15);
}

#[test]
fn priority_defaults_are_table_5_5() {
    let t = PriorityTable::default();
    let got: Vec<(f64, f64)> =
        Priority::ALL.iter().map(|&p| (t.get(p).gamma, t.get(p).beta)).collect();
    assert_eq!(got, vec![(8.0, 0.98), (5.0, 0.96), (3.0, 0.94), (2.0, 0.92), (1.0, 0.90)]);
    let custom = PriorityTable::from_yaml_str(
        "physical: {gamma: 13, beta: 0.99}\nnegative: {gamma: 8, beta: 0.97}\nneutral: {gamma: 5, beta: 0.95}\npositive: {gamma: 3, beta: 0.93}\nself_generated: {gamma: 1, beta: 0.9}\n",
    )
    .unwrap();
    assert_eq!(custom.get(Priority::Physical).gamma, 13.0);
    let bad = PriorityTable::from_yaml_str(
        "physical: {gamma: 13, beta: 1.5}\nnegative: {gamma: 8, beta: 0.97}\nneutral: {gamma: 5, beta: 0.95}\npositive: {gamma: 3, beta: 0.93}\nself_generated: {gamma: 1, beta: 0.9}\n",
    )
    .unwrap_err();
    assert!(bad.to_string().contains("priorities.physical.beta"), "{bad}");
}

const GRAPH: &str = "graph:\n  nodes: [{id: 0, name: office}, {id: 1, name: bedroom}]\n  edges: [{from: 0, to: 1, length: 4}]\nrobot: {start_node: 0, speed: 1.0}\n";

fn scenario(instructions: &str) -> Result<Scenario, String> {
    Scenario::from_yaml_str(&format!("{GRAPH}instructions:\n{instructions}"))
        .map_err(|e| e.to_string())
}

fn line(id: i64, extra: &str) -> String {
    format!("  - {{id: {id}, gamma: 8, beta: 0.98, duration: 5, destination: 1{extra}}}\n")
}

#[test]
fn a_valid_scenario_loads_with_every_table_4_1_field() {
    let s = scenario(
        "  - {id: 1, previous_id: null, gamma: 8.0, beta: 0.98, type: human, start_time: 0.0, duration: 5.0, source: alex, target: alex, status: negative, function: chat, destination: 1}\n  - {id: 2, previous_id: 1, priority: physical, type: robot, start_time: 3, duration: 0, destination: 0}\n",
    )
    .unwrap();
    assert_eq!(s.len(), 2);
    assert_eq!(s.instructions[0].function, "chat");
    assert_eq!(
        (s.instructions[1].gamma, s.instructions[1].beta),
        (8.0, 0.98),
        "filled from the priority class"
    );
    assert_eq!(s.pred[1], Some(0));
    assert_eq!(s.succ[0], vec![1]);
}

#[test]
fn every_kind_of_bad_instruction_is_named() {
    let cases: Vec<(String, &str)> = vec![
        (
            "  - {id: 1, gamma: 8, beta: 1.0, duration: 5, destination: 1}\n".to_string(),
            "instructions[0].beta",
        ),
        (
            "  - {id: 1, gamma: 8, beta: 0.0, duration: 5, destination: 1}\n".to_string(),
            "instructions[0].beta",
        ),
        (
            "  - {id: 1, gamma: 0, beta: 0.5, duration: 5, destination: 1}\n".to_string(),
            "instructions[0].gamma",
        ),
        (
            "  - {id: 1, gamma: .nan, beta: 0.5, duration: 5, destination: 1}\n".to_string(),
            "instructions[0].gamma",
        ),
        (
            "  - {id: 1, gamma: 3, beta: 0.5, duration: -1, destination: 1}\n".to_string(),
            "instructions[0].duration",
        ),
        (
            "  - {id: 1, gamma: 3, beta: 0.5, duration: 1, destination: 9}\n".to_string(),
            "instructions[0].destination",
        ),
        (
            "  - {id: 1, gamma: 3, beta: 0.5, duration: 1, destination: 1, start_time: -4}\n"
                .to_string(),
            "instructions[0].start_time",
        ),
        (line(1, "") + &line(1, ""), "instructions[1].id"),
        (line(1, ", previous_id: 5"), "instructions[0].previous_id"),
        (line(1, ", previous_id: 1"), "instructions[0].previous_id"),
        (
            line(1, ", previous_id: 3")
                + &line(2, ", previous_id: 1")
                + &line(3, ", previous_id: 2"),
            "cyclic",
        ),
        ("  - {id: 1, duration: 1, destination: 1}\n".to_string(), "instructions[0].gamma"),
    ];
    for (yaml, want) in cases {
        let e = scenario(&yaml).unwrap_err();
        assert!(e.contains(want), "for {yaml:?}: error {e:?} should mention {want:?}");
    }
    let e = Scenario::from_yaml_str(&format!("{GRAPH}instructions: []\n")).unwrap_err().to_string();
    assert!(e.contains("instructions") && e.contains("empty"), "{e}");
    let e = Scenario::from_yaml_str(
        &(GRAPH.replace("start_node: 0", "start_node: 4") + "instructions:\n" + &line(1, "")),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("robot.start_node"), "{e}");
    let e = Scenario::from_yaml_str(
        &(GRAPH.replace("speed: 1.0", "speed: 0") + "instructions:\n" + &line(1, "")),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("robot.speed"), "{e}");
    let e = Scenario::from_yaml_str("graph: [\n").unwrap_err().to_string();
    assert!(!e.is_empty());
    let e = Scenario::from_yaml_str(&format!(
        "{GRAPH}instructions:\n  - {{id: 1, gamma: 8, beta: high, duration: 5, destination: 1}}\n"
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("instructions[0].beta"), "{e}");
}
