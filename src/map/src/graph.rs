//! The topological graph file shared with the planning core:
//!
//! ```yaml
//! nodes:
//!   - {id: 0, name: office, x: 1.2, y: 8.5}   # metres, map frame
//! edges:
//!   - {from: 0, to: 1, length: 12.0}          # undirected, metres
//! ```
use crate::error::MapError;
use serde::Deserialize;
use std::collections::{HashMap, HashSet};
use std::fmt::Write;
use std::path::Path;

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Node {
    pub id: i64,
    pub name: String,
    #[serde(default)]
    pub x: Option<f64>,
    #[serde(default)]
    pub y: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Edge {
    pub from: i64,
    pub to: i64,
    pub length: f64,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Graph {
    pub nodes: Vec<Node>,
    #[serde(default)]
    pub edges: Vec<Edge>,
}

impl Graph {
    pub fn node(&self, id: i64) -> Option<&Node> {
        self.nodes.iter().find(|n| n.id == id)
    }

    /// Check ids and names are unique, edges name known nodes, lengths are positive.
    pub fn validate(&self, file: &Path) -> Result<(), MapError> {
        if self.nodes.is_empty() {
            return Err(MapError::field(file, "nodes", "the graph has no nodes"));
        }
        let mut ids = HashSet::new();
        let mut names = HashMap::new();
        for (i, n) in self.nodes.iter().enumerate() {
            if !ids.insert(n.id) {
                return Err(MapError::field(
                    file,
                    &format!("nodes[{i}].id"),
                    format!("duplicate node id {}", n.id),
                ));
            }
            if n.name.trim().is_empty() {
                return Err(MapError::field(file, &format!("nodes[{i}].name"), "empty node name"));
            }
            if let Some(j) = names.insert(n.name.clone(), i) {
                return Err(MapError::field(
                    file,
                    &format!("nodes[{i}].name"),
                    format!("name '{}' already used by nodes[{j}]", n.name),
                ));
            }
            for (c, v) in [("x", n.x), ("y", n.y)] {
                if matches!(v, Some(v) if !v.is_finite()) {
                    return Err(MapError::field(
                        file,
                        &format!("nodes[{i}].{c}"),
                        "must be finite",
                    ));
                }
            }
        }
        let mut seen = HashSet::new();
        for (i, e) in self.edges.iter().enumerate() {
            for (end, id) in [("from", e.from), ("to", e.to)] {
                if !ids.contains(&id) {
                    return Err(MapError::field(
                        file,
                        &format!("edges[{i}].{end}"),
                        format!("unknown node id {id} (not in nodes)"),
                    ));
                }
            }
            if e.from == e.to {
                return Err(MapError::field(
                    file,
                    &format!("edges[{i}]"),
                    format!("edge from node {} to itself", e.from),
                ));
            }
            if !(e.length.is_finite() && e.length > 0.0) {
                return Err(MapError::field(
                    file,
                    &format!("edges[{i}].length"),
                    format!("must be a positive number of metres, found {}", e.length),
                ));
            }
            if !seen.insert((e.from.min(e.to), e.from.max(e.to))) {
                return Err(MapError::field(
                    file,
                    &format!("edges[{i}]"),
                    format!("duplicate edge between nodes {} and {}", e.from, e.to),
                ));
            }
        }
        Ok(())
    }

    /// The file format above, with coordinates and lengths to the centimetre.
    pub fn to_yaml(&self, header: &str) -> String {
        let mut s = String::new();
        for line in header.lines() {
            let _ = writeln!(s, "# {line}");
        }
        s.push_str("nodes:\n");
        for n in &self.nodes {
            let _ = write!(s, "  - {{id: {}, name: {}", n.id, n.name);
            if let (Some(x), Some(y)) = (n.x, n.y) {
                let _ = write!(s, ", x: {x:.2}, y: {y:.2}");
            }
            s.push_str("}\n");
        }
        s.push_str("edges:\n");
        for e in &self.edges {
            let _ = writeln!(s, "  - {{from: {}, to: {}, length: {:.2}}}", e.from, e.to, e.length);
        }
        s
    }
}

/// Parse and validate graph YAML text.
pub fn parse_graph(file: &Path, text: &str) -> Result<Graph, MapError> {
    let g: Graph = serde_yaml_ng::from_str(text)
        .map_err(|e| MapError::file(file, format!("not a valid graph: {e}")))?;
    g.validate(file)?;
    Ok(g)
}

/// Read, parse and validate a graph file.
pub fn load_graph(file: &Path) -> Result<Graph, MapError> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| MapError::file(file, format!("cannot read graph: {e}")))?;
    parse_graph(file, &text)
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: &str = "nodes:\n  - {id: 0, name: office, x: 1.2, y: 8.5}\n  - {id: 1, name: bedroom}\nedges:\n  - {from: 0, to: 1, length: 12.0}\n";

    #[test]
    fn parses_and_round_trips() {
        let f = Path::new("g.yaml");
        let g = parse_graph(f, G).unwrap();
        assert_eq!(g.nodes.len(), 2);
        assert_eq!(g.node(0).unwrap().x, Some(1.2));
        let again = parse_graph(f, &g.to_yaml("test")).unwrap();
        assert_eq!(again, g);
    }

    #[test]
    fn unknown_node_is_named() {
        let f = Path::new("g.yaml");
        let e = parse_graph(f, &G.replace("to: 1", "to: 7")).unwrap_err();
        assert_eq!(e.to_string(), "g.yaml: field 'edges[0].to': unknown node id 7 (not in nodes)");
        let e = parse_graph(f, &G.replace("length: 12.0", "length: -1")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("edges[0].length"));
        let e = parse_graph(f, &G.replace("id: 1", "id: 0")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("nodes[1].id"));
        assert!(parse_graph(f, "nodes: 3")
            .unwrap_err()
            .to_string()
            .starts_with("g.yaml: not a valid graph"));
    }
}
