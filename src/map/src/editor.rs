//! Editing a home's graph by pointing at the map (rviz's "Publish Point" tool on
//! `/clicked_point`, the `graph_editor` node) or by commands, without ROS: a click near a
//! node selects it, the next click moves it there; a click elsewhere adds a node; commands
//! name, delete, select and deselect nodes. Every change is checked against the map and the
//! edges are measured again (`HomeMap::connect`); a change that fails the check is refused
//! with its one line, and the graph stays as it was.
use crate::graph::{Graph, Node};
use crate::propose::{rooms_yaml, HomeMap};
use std::path::{Path, PathBuf};

/// What an edit did, as a line for the person editing.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// nothing changed yet (a node selected or deselected)
    Noted(String),
    /// the graph changed and should be saved
    Changed(String),
    /// refused: the graph is unchanged
    Refused(String),
}

impl Outcome {
    pub fn line(&self) -> &str {
        match self {
            Outcome::Noted(s) | Outcome::Changed(s) | Outcome::Refused(s) => s,
        }
    }
}

/// The graph being edited on its map.
pub struct GraphEditor {
    home: HomeMap,
    graph: Graph,
    file: PathBuf,
    selected: Option<i64>,
    /// a click this close to a node (metres) selects it
    pub select_radius: f64,
}

/// Node names are written unquoted into YAML and used in speech: letters, digits, `_`, `-`.
fn name_problem(name: &str) -> Option<String> {
    if name.is_empty() {
        return Some("a node needs a name".into());
    }
    let ok = name.chars().all(|c| c.is_alphanumeric() || c == '_' || c == '-');
    (!ok).then(|| format!("name '{name}': use letters, digits, '_' and '-' only"))
}

impl GraphEditor {
    /// Edit `graph` (its nodes are checked against the map first; `file` names it in errors).
    pub fn new(home: HomeMap, graph: Graph, file: &Path) -> Result<GraphEditor, crate::MapError> {
        let graph = home.connect(graph.nodes, file)?;
        Ok(GraphEditor {
            home,
            graph,
            file: file.to_path_buf(),
            selected: None,
            select_radius: 0.4,
        })
    }

    pub fn graph(&self) -> &Graph {
        &self.graph
    }

    pub fn selected(&self) -> Option<i64> {
        self.selected
    }

    /// The rooms file for the current graph.
    pub fn rooms_yaml(&self, header: &str) -> String {
        rooms_yaml(&self.home.outlines(&self.graph), header)
    }

    fn label(&self, id: i64) -> String {
        self.graph.node(id).map_or(format!("node {id}"), |n| format!("'{}' (id {id})", n.name))
    }

    /// Try `nodes` as the new graph: `done` is the line when it passes the check.
    fn try_nodes(&mut self, nodes: Vec<Node>, done: String) -> Outcome {
        match self.home.connect(nodes, &self.file) {
            Ok(g) => {
                self.graph = g;
                Outcome::Changed(done)
            }
            Err(e) => Outcome::Refused(e.to_string()),
        }
    }

    fn nearest(&self, x: f64, y: f64) -> Option<(i64, f64)> {
        self.graph
            .nodes
            .iter()
            .map(|n| (n.id, (n.x.unwrap_or(f64::NAN) - x).hypot(n.y.unwrap_or(f64::NAN) - y)))
            .filter(|(_, d)| d.is_finite())
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// A click on the map at (x, y), map frame.
    pub fn click(&mut self, x: f64, y: f64) -> Outcome {
        let near = self.nearest(x, y).filter(|&(_, d)| d <= self.select_radius).map(|(id, _)| id);
        match (self.selected, near) {
            (Some(s), Some(n)) if s == n => {
                self.selected = None;
                Outcome::Noted(format!("{} stays where it is", self.label(s)))
            }
            (_, Some(n)) => {
                self.selected = Some(n);
                Outcome::Noted(format!("selected {}: click where it should go", self.label(n)))
            }
            (Some(s), None) => {
                let mut nodes = self.graph.nodes.clone();
                if let Some(n) = nodes.iter_mut().find(|n| n.id == s) {
                    n.x = Some((x * 100.0).round() / 100.0);
                    n.y = Some((y * 100.0).round() / 100.0);
                }
                let line = format!("moved {} to ({x:.2}, {y:.2})", self.label(s));
                let out = self.try_nodes(nodes, line);
                if matches!(out, Outcome::Changed(_)) {
                    self.selected = None;
                }
                out
            }
            (None, None) => {
                let id = self.graph.nodes.iter().map(|n| n.id).max().map_or(0, |m| m + 1);
                let mut k = self.graph.nodes.len() + 1;
                while self.graph.nodes.iter().any(|n| n.name == format!("place_{k}")) {
                    k += 1;
                }
                let name = format!("place_{k}");
                let mut nodes = self.graph.nodes.clone();
                let (rx, ry) = ((x * 100.0).round() / 100.0, (y * 100.0).round() / 100.0);
                nodes.push(Node { id, name: name.clone(), x: Some(rx), y: Some(ry) });
                self.try_nodes(nodes, format!("added '{name}' (id {id}) at ({x:.2}, {y:.2}); name it with: name {id} NAME"))
            }
        }
    }

    /// A typed command: `name ID NAME`, `delete ID`, `select ID`, `deselect`.
    pub fn command(&mut self, text: &str) -> Outcome {
        let words: Vec<&str> = text.split_whitespace().collect();
        let id_of = |w: &str| -> Result<i64, String> {
            let id: i64 = w.parse().map_err(|_| format!("{w:?} is not a node id"))?;
            self.graph.node(id).map(|_| id).ok_or(format!("there is no node {id}"))
        };
        let result = match words.as_slice() {
            ["name", id, name] => id_of(id).map(|id| {
                if let Some(p) = name_problem(name) {
                    return Outcome::Refused(p);
                }
                let old = self.label(id);
                let mut nodes = self.graph.nodes.clone();
                if let Some(n) = nodes.iter_mut().find(|n| n.id == id) {
                    n.name = name.to_string();
                }
                self.try_nodes(nodes, format!("{old} is now '{name}'"))
            }),
            ["delete", id] => id_of(id).map(|id| {
                if self.graph.nodes.len() == 1 {
                    return Outcome::Refused("the graph needs at least one node".into());
                }
                let old = self.label(id);
                let nodes = self.graph.nodes.iter().filter(|n| n.id != id).cloned().collect();
                let out = self.try_nodes(nodes, format!("deleted {old}"));
                if self.selected == Some(id) && matches!(out, Outcome::Changed(_)) {
                    self.selected = None;
                }
                out
            }),
            ["select", id] => id_of(id).map(|id| {
                self.selected = Some(id);
                Outcome::Noted(format!("selected {}: click where it should go", self.label(id)))
            }),
            ["deselect"] => {
                self.selected = None;
                Ok(Outcome::Noted("nothing selected".into()))
            }
            _ => Err(format!(
                "unknown command {text:?}: name ID NAME | delete ID | select ID | deselect"
            )),
        };
        result.unwrap_or_else(Outcome::Refused)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::propose::ProposeParams;

    fn editor() -> GraphEditor {
        let f = crate::flat::generate().unwrap();
        let img = crate::pnm::decode(&f.pgm, Path::new("flat.pgm")).unwrap();
        let meta = crate::mapfile::parse_map_yaml(Path::new("flat.yaml"), &f.yaml).unwrap();
        let grid = crate::mapfile::grid_from_image(&img, &meta);
        let (sx, sy, _) = crate::flat::START;
        let home =
            HomeMap::analyse(grid, (sx, sy), ProposeParams::default(), Path::new("flat.yaml"))
                .unwrap();
        let (nodes, _) = home.propose_nodes();
        GraphEditor::new(home, Graph { nodes, edges: vec![] }, Path::new("flat_graph.yaml"))
            .unwrap()
    }

    #[test]
    fn click_to_add_select_and_move() {
        let mut e = editor();
        let n0 = e.graph().nodes.len();
        // a new place in the corridor's east end
        let out = e.click(9.2, 3.7);
        assert!(matches!(out, Outcome::Changed(_)), "{out:?}");
        assert_eq!(e.graph().nodes.len(), n0 + 1);
        let id = e.graph().nodes.last().unwrap().id;
        assert!(e.graph().edges.iter().any(|x| x.from == id || x.to == id));
        // select it and move it, then a move into a wall is refused
        assert!(matches!(e.click(9.25, 3.75), Outcome::Noted(_)));
        assert_eq!(e.selected(), Some(id));
        assert!(matches!(e.click(8.5, 3.7), Outcome::Changed(_)));
        assert_eq!(e.graph().node(id).unwrap().x, Some(8.5));
        e.command(&format!("select {id}"));
        let out = e.click(5.85, 2.5);
        assert_eq!(
            out,
            Outcome::Refused(format!(
                "flat_graph.yaml: field 'nodes[{n0}]': node 'place_{}' at (5.85, 2.50) is in a wall or furniture",
                n0 + 1
            ))
        );
        assert_eq!(e.graph().node(id).unwrap().x, Some(8.5));
    }

    #[test]
    fn commands_name_and_delete_with_one_line_errors() {
        let mut e = editor();
        let first = e.graph().nodes[0].id;
        assert!(matches!(e.command(&format!("name {first} kitchen")), Outcome::Changed(_)));
        assert_eq!(e.graph().node(first).unwrap().name, "kitchen");
        let other = e.graph().nodes[1].id;
        let out = e.command(&format!("name {other} kitchen"));
        assert!(out.line().contains("name 'kitchen' already used"), "{out:?}");
        assert!(e.command(&format!("name {other} my room")).line().starts_with("unknown command"));
        assert!(e.command(&format!("name {other} a:b")).line().contains("letters, digits"));
        assert_eq!(e.command("delete 99").line(), "there is no node 99");
        let n = e.graph().nodes.len();
        assert!(matches!(e.command(&format!("delete {other}")), Outcome::Changed(_)));
        assert_eq!(e.graph().nodes.len(), n - 1);
        assert!(e.rooms_yaml("t").contains("name: kitchen"));
    }
}
