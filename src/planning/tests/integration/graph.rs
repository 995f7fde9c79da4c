use crate::common;

use considerate_planning::graph::thesis_graph_spec;
use considerate_planning::{Graph, PlanError};

/// Fig. 4-7 (c): the thesis's shortest-path matrix of its example graph.
const THESIS_SHORTEST: [[f64; 9]; 9] = [
    [0., 12., 13., 9., 15., 23., 19., 25., 17.],
    [12., 0., 2., 5., 11., 19., 15., 21., 13.],
    [13., 2., 0., 4., 10., 18., 14., 20., 12.],
    [9., 5., 4., 0., 6., 14., 10., 16., 8.],
    [15., 11., 10., 6., 0., 8., 4., 10., 2.],
    [23., 19., 18., 14., 8., 0., 12., 2., 10.],
    [19., 15., 14., 10., 4., 12., 0., 12., 4.],
    [25., 21., 20., 16., 10., 2., 12., 0., 8.],
    [17., 13., 12., 8., 2., 10., 4., 8., 0.],
];

#[test]
fn floyd_warshall_reproduces_fig_4_7_c() {
    let g = common::thesis_graph();
    for a in 0..9 {
        for b in 0..9 {
            assert_eq!(g.distance(a, b), THESIS_SHORTEST[a][b], "distance {a} -> {b}");
        }
    }
}

#[test]
fn reconstructed_paths_are_shortest_and_walk_edges() {
    let g = common::thesis_graph();
    for a in 0..9 {
        for b in 0..9 {
            let p = g.path(a, b);
            assert_eq!((p[0], *p.last().unwrap()), (a, b));
            let len: f64 = p
                .windows(2)
                .map(|w| g.edge(w[0], w[1]).expect("consecutive nodes are adjacent"))
                .sum();
            assert_eq!(len, g.distance(a, b));
        }
    }
    assert_eq!(g.path(0, 7).len(), 5, "0-3-4-8-7 or 0-3-4-5-7");
}

#[test]
fn loads_yaml_and_measures_missing_lengths() {
    let g = Graph::from_yaml_str(
        "nodes:\n  - {id: 10, name: office, x: 0, y: 0}\n  - {id: 20, name: bedroom, x: 3, y: 4}\n  - {id: 30, name: hall}\nedges:\n  - {from: 10, to: 20}\n  - {from: 20, to: 30, length: 2.5}\n",
    )
    .unwrap();
    let (a, c) = (g.index(10).unwrap(), g.index(30).unwrap());
    assert_eq!(g.distance(a, c), 7.5);
    assert_eq!(g.node(a).name, "office");
}

#[test]
fn parallel_edges_keep_the_shorter() {
    let g = Graph::from_yaml_str("nodes: [{id: 0}, {id: 1}]\nedges: [{from: 0, to: 1, length: 5}, {from: 1, to: 0, length: 3}]\n").unwrap();
    assert_eq!(g.distance(0, 1), 3.0);
}

fn err(yaml: &str) -> String {
    Graph::from_yaml_str(yaml).unwrap_err().to_string()
}

#[test]
fn bad_graphs_are_rejected_naming_the_field() {
    let e = err("nodes: [{id: 0}, {id: 1}, {id: 2}]\nedges: [{from: 0, to: 1, length: 1}]\n");
    assert!(e.contains("edges") && e.contains("disconnected") && e.contains("node 2"), "{e}");
    let e = err("nodes: [{id: 0}, {id: 1}]\nedges: [{from: 0, to: 7, length: 1}]\n");
    assert!(e.starts_with("edges[0].to:") && e.contains("unknown node id 7"), "{e}");
    let e = err("nodes: [{id: 0}, {id: 0}]\nedges: []\n");
    assert!(e.contains("nodes[1].id") && e.contains("duplicate"), "{e}");
    let e = err("nodes: [{id: 0}, {id: 1}]\nedges: [{from: 0, to: 1, length: -2}]\n");
    assert!(e.contains("edges[0].length"), "{e}");
    let e = err("nodes: [{id: 0}, {id: 1}]\nedges: [{from: 0, to: 1}]\n");
    assert!(e.contains("edges[0].length") && e.contains("missing"), "{e}");
    let e = err("nodes: []\n");
    assert!(e.contains("no nodes"), "{e}");
    assert!(matches!(Graph::from_yaml_str("nodes: [{id: x}]"), Err(PlanError::Parse(_))));
}

#[test]
fn spec_round_trip() {
    let g = common::thesis_graph();
    let again = Graph::from_spec(&g.to_spec(), "").unwrap();
    assert_eq!(g.to_spec(), again.to_spec());
    assert_eq!(thesis_graph_spec().edges.len(), g.to_spec().edges.len());
}
