//! Helpers shared by the integration tests.

use considerate_planning::eval::{random_graph, random_instructions, RandomSpec};
use considerate_planning::graph::thesis_graph_spec;
use considerate_planning::rng::SplitMix64;
use considerate_planning::{Graph, Scenario};

pub fn thesis_graph() -> Graph {
    Graph::from_spec(&thesis_graph_spec(), "graph").unwrap()
}

/// A random scenario: graph of 2..=14 nodes (or the thesis graph), with
/// optional arrivals over time and chains.
pub fn random_case(seed: u64, max_instructions: usize, dynamic: bool, chains: f64) -> Scenario {
    let mut rng = SplitMix64::new(seed);
    let graph = if rng.below(4) == 0 {
        thesis_graph()
    } else {
        Graph::from_spec(&random_graph(2 + rng.below(13), &mut rng), "graph").unwrap()
    };
    let mut spec = RandomSpec::thesis(1 + rng.below(max_instructions));
    spec.mean_gap = dynamic.then(|| rng.range(0.5, 15.0));
    spec.chain_probability = chains;
    spec.duration = (0, 6);
    let instructions = random_instructions(&graph, &spec, &mut rng);
    let start = rng.below(graph.len());
    Scenario::new(graph, start, rng.range(0.3, 2.0), instructions)
}
