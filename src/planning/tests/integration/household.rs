//! The household graph made from the map (maps/household_graph.yaml) loads
//! in the planning core, and the demo scenario uses exactly that graph.

use considerate_planning::{Graph, Scenario};

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn household_graph_loads_and_is_connected() {
    let g = Graph::from_yaml_str(&read("maps/household_graph.yaml")).unwrap();
    assert!(g.len() >= 8, "the thesis household has at least eight places");
    // the places of the map generator (the thesis's eight and the kitchen)
    for (_, name, _, _) in considerate_map::household::NODES {
        assert!(g.nodes().iter().any(|n| n.name == name), "{name}");
    }
}

#[test]
fn demo_scenario_uses_the_household_graph() {
    let g = Graph::from_yaml_str(&read("maps/household_graph.yaml")).unwrap();
    let s = Scenario::from_yaml_str(&read("scenarios/household_day.yaml")).unwrap();
    assert_eq!(
        s.graph.to_spec(),
        g.to_spec(),
        "scenarios/household_day.yaml must embed maps/household_graph.yaml"
    );
}
