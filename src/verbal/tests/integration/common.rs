//! Shared fixtures: the test household and its graph.

use considerate_planning::graph::{EdgeSpec, NodeSpec};
use considerate_planning::{Graph, GraphSpec};
use considerate_verbal::HumanDb;
use std::path::{Path, PathBuf};

pub fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

pub fn household() -> HumanDb {
    HumanDb::load(&data("household.yaml")).expect("test household loads")
}

/// Nodes 0..=8 of the household graph, joined in a line (only ids matter here).
pub fn graph() -> Graph {
    let nodes =
        (0..=8).map(|id| NodeSpec { id, name: format!("n{id}"), x: None, y: None }).collect();
    let edges = (0..8).map(|id| EdgeSpec { from: id, to: id + 1, length: Some(1.0) }).collect();
    Graph::from_spec(&GraphSpec { nodes, edges }, "graph").expect("test graph")
}
