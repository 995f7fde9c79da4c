//! The semantic graph: named places (nodes) joined by undirected weighted
//! edges, with all-pairs shortest paths (Floyd–Warshall, Section 4.2.3).
//!
//! Invariants once a `Graph` exists: node ids are unique, every edge joins
//! two known nodes with a finite length >= 0, and the graph is connected, so
//! `distance(a, b)` is finite for every pair.

use crate::error::{PlanError, Result};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// A node as written in YAML (`{id, name, x, y}`; `x`, `y` in metres, optional).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NodeSpec {
    pub id: i64,
    #[serde(default)]
    pub name: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<f64>,
}

/// An undirected edge as written in YAML. `length` may be left out when both
/// nodes have coordinates; the straight-line distance is used then.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeSpec {
    pub from: i64,
    pub to: i64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
}

/// The graph file format (also the `graph:` section of a scenario).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GraphSpec {
    pub nodes: Vec<NodeSpec>,
    #[serde(default)]
    pub edges: Vec<EdgeSpec>,
}

/// A validated, connected graph with its shortest-path tables.
#[derive(Debug, Clone)]
pub struct Graph {
    nodes: Vec<NodeSpec>,
    index_of: HashMap<i64, usize>,
    /// `adjacency[a][b]`: length of the edge a–b, `INFINITY` if none.
    adjacency: Vec<Vec<f64>>,
    neighbours: Vec<Vec<usize>>,
    dist: Vec<Vec<f64>>,
    /// `next_hop[a][b]`: first node after `a` on a shortest path to `b`.
    next_hop: Vec<Vec<usize>>,
}

impl Graph {
    /// Validate a spec and compute all-pairs shortest paths. `prefix` is the
    /// field path of the spec in its file (`graph` inside a scenario).
    pub fn from_spec(spec: &GraphSpec, prefix: &str) -> Result<Graph> {
        let f = |rest: String| if prefix.is_empty() { rest } else { format!("{prefix}.{rest}") };
        if spec.nodes.is_empty() {
            return Err(PlanError::invalid(f("nodes".into()), "the graph has no nodes"));
        }
        let mut index_of = HashMap::new();
        for (i, n) in spec.nodes.iter().enumerate() {
            if index_of.insert(n.id, i).is_some() {
                return Err(PlanError::invalid(
                    f(format!("nodes[{i}].id")),
                    format!("duplicate node id {}", n.id),
                ));
            }
            for (axis, v) in [("x", n.x), ("y", n.y)] {
                if let Some(v) = v {
                    if !v.is_finite() {
                        return Err(PlanError::invalid(
                            f(format!("nodes[{i}].{axis}")),
                            format!("{v} is not a finite number"),
                        ));
                    }
                }
            }
        }
        let n = spec.nodes.len();
        let mut adjacency = vec![vec![f64::INFINITY; n]; n];
        for (k, e) in spec.edges.iter().enumerate() {
            let field = |name: &str| f(format!("edges[{k}].{name}"));
            let a = *index_of.get(&e.from).ok_or_else(|| {
                PlanError::invalid(field("from"), format!("unknown node id {}", e.from))
            })?;
            let b = *index_of.get(&e.to).ok_or_else(|| {
                PlanError::invalid(field("to"), format!("unknown node id {}", e.to))
            })?;
            if a == b {
                return Err(PlanError::invalid(
                    field("to"),
                    format!("edge joins node {} to itself", e.from),
                ));
            }
            let len = match e.length {
                Some(l) => l,
                None => {
                    match (spec.nodes[a].x, spec.nodes[a].y, spec.nodes[b].x, spec.nodes[b].y) {
                        (Some(ax), Some(ay), Some(bx), Some(by)) => {
                            ((ax - bx).powi(2) + (ay - by).powi(2)).sqrt()
                        }
                        _ => {
                            return Err(PlanError::invalid(
                                field("length"),
                                "missing, and the nodes have no x, y to measure it from",
                            ))
                        }
                    }
                }
            };
            if !len.is_finite() || len < 0.0 {
                return Err(PlanError::invalid(
                    field("length"),
                    format!("{len} is not a finite length >= 0"),
                ));
            }
            // Parallel edges: the shorter one is the one a robot would take.
            if len < adjacency[a][b] {
                adjacency[a][b] = len;
                adjacency[b][a] = len;
            }
        }
        let neighbours: Vec<Vec<usize>> =
            (0..n).map(|a| (0..n).filter(|&b| adjacency[a][b].is_finite()).collect()).collect();

        // Floyd–Warshall with next-hop reconstruction.
        let mut dist = adjacency.clone();
        let mut next_hop = vec![vec![usize::MAX; n]; n];
        for a in 0..n {
            dist[a][a] = 0.0;
            next_hop[a][a] = a;
            for &b in &neighbours[a] {
                next_hop[a][b] = b;
            }
        }
        for k in 0..n {
            for a in 0..n {
                let dak = dist[a][k];
                if !dak.is_finite() {
                    continue;
                }
                for b in 0..n {
                    let via = dak + dist[k][b];
                    if via < dist[a][b] {
                        dist[a][b] = via;
                        next_hop[a][b] = next_hop[a][k];
                    }
                }
            }
        }
        if let Some(b) = (0..n).find(|&b| !dist[0][b].is_finite()) {
            return Err(PlanError::invalid(
                f("edges".into()),
                format!(
                    "the graph is disconnected: node {} ({}) cannot be reached from node {} ({})",
                    spec.nodes[b].id, spec.nodes[b].name, spec.nodes[0].id, spec.nodes[0].name
                ),
            ));
        }
        Ok(Graph { nodes: spec.nodes.clone(), index_of, adjacency, neighbours, dist, next_hop })
    }

    /// Load a stand-alone graph YAML file (`nodes:` / `edges:`).
    pub fn from_yaml_str(text: &str) -> Result<Graph> {
        let spec: GraphSpec =
            serde_yaml_ng::from_str(text).map_err(|e| PlanError::Parse(e.to_string()))?;
        Graph::from_spec(&spec, "")
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
    /// Internal index of a node id from the file.
    pub fn index(&self, id: i64) -> Option<usize> {
        self.index_of.get(&id).copied()
    }
    pub fn node(&self, index: usize) -> &NodeSpec {
        &self.nodes[index]
    }
    pub fn nodes(&self) -> &[NodeSpec] {
        &self.nodes
    }
    /// Length of the edge a–b, or `None` if they are not adjacent.
    pub fn edge(&self, a: usize, b: usize) -> Option<f64> {
        let l = self.adjacency[a][b];
        l.is_finite().then_some(l)
    }
    pub fn neighbours(&self, a: usize) -> &[usize] {
        &self.neighbours[a]
    }
    /// Shortest-path length between two nodes.
    pub fn distance(&self, a: usize, b: usize) -> f64 {
        self.dist[a][b]
    }
    /// First node after `a` on a shortest path to `b` (`a` itself if a == b).
    pub fn next_hop(&self, a: usize, b: usize) -> usize {
        self.next_hop[a][b]
    }
    /// The node sequence of a shortest path, both ends included.
    pub fn path(&self, a: usize, b: usize) -> Vec<usize> {
        let mut p = vec![a];
        let mut at = a;
        while at != b {
            at = self.next_hop[at][b];
            p.push(at);
        }
        p
    }
    /// The graph as a spec again (edges once each, with their lengths).
    pub fn to_spec(&self) -> GraphSpec {
        let mut edges = Vec::new();
        for a in 0..self.len() {
            for &b in self.neighbours(a).iter().filter(|&&b| b > a) {
                edges.push(EdgeSpec {
                    from: self.nodes[a].id,
                    to: self.nodes[b].id,
                    length: Some(self.adjacency[a][b]),
                });
            }
        }
        GraphSpec { nodes: self.nodes.clone(), edges }
    }

    /// Shortest edge in the graph (0 if there are no edges).
    pub fn shortest_edge(&self) -> f64 {
        let mut m = f64::INFINITY;
        for a in 0..self.len() {
            for &b in &self.neighbours[a] {
                m = m.min(self.adjacency[a][b]);
            }
        }
        if m.is_finite() {
            m
        } else {
            0.0
        }
    }
}

/// The thesis's example graph (Fig. 4-7 (a), adjacency matrix (b)): nine
/// nodes, integer edge lengths in steps. Used by `eval` and the tests.
pub fn thesis_graph_spec() -> GraphSpec {
    // The thesis does not name the nine nodes of Fig. 4-7, so neither do we.
    const EDGES: [(i64, i64, f64); 12] = [
        (0, 1, 12.0),
        (0, 3, 9.0),
        (1, 2, 2.0),
        (1, 3, 5.0),
        (2, 3, 4.0),
        (3, 4, 6.0),
        (4, 5, 8.0),
        (4, 6, 4.0),
        (4, 8, 2.0),
        (5, 7, 2.0),
        (6, 8, 4.0),
        (7, 8, 8.0),
    ];
    GraphSpec {
        nodes: (0..9)
            .map(|i| NodeSpec { id: i, name: format!("n{i}"), x: None, y: None })
            .collect(),
        edges: EDGES
            .iter()
            .map(|&(a, b, l)| EdgeSpec { from: a, to: b, length: Some(l) })
            .collect(),
    }
}
