//! graph_editor's ROS side: the editor with its files, markers and feedback topic.
use crate::graph_marker_msgs::{deletions, graph_markers};
use crate::publish::SendLogged;
use considerate_map::editor::{GraphEditor, Outcome};
use considerate_map::graph::Graph;
use considerate_map::propose::{read_start_file, HomeMap, ProposeParams};
use considerate_planning::persist::atomic_write;
use rosrust_msg::{std_msgs, visualization_msgs};
use std::path::{Path, PathBuf};

/// The editor with its files and topics.
pub struct Editing {
    pub editor: GraphEditor,
    pub graph_file: PathBuf,
    pub rooms_file: PathBuf,
    pub frame_id: String,
    pub markers: rosrust::Publisher<visualization_msgs::MarkerArray>,
    pub feedback: rosrust::Publisher<std_msgs::String>,
    /// nodes and edges shown last (their texts are deleted when the graph shrinks)
    pub shown: (usize, usize),
}

impl Editing {
    /// The graph and selection as markers.
    pub fn publish(&mut self) {
        let g = self.editor.graph();
        let selected: Vec<i64> = self.editor.selected().into_iter().collect();
        let mut m = graph_markers(g, &self.frame_id, &selected);
        let (n, e) = (g.nodes.len(), g.edges.len());
        m.markers.extend(deletions(&self.frame_id, n, e, self.shown.0, self.shown.1));
        self.shown = (n, e);
        self.markers.send_logged(m);
    }

    fn save(&self) -> Result<(), String> {
        let g = self.editor.graph();
        let header =
            "The places of this home, edited in rviz with graph_editor (considerate_map::editor).";
        let rooms = self.editor.rooms_yaml("Room outlines of this home, written by graph_editor.");
        for (file, text) in [(&self.graph_file, g.to_yaml(header)), (&self.rooms_file, rooms)] {
            atomic_write(file, text.as_bytes(), 0o644)
                .map_err(|e| format!("{}: cannot write: {e}", file.display()))?;
        }
        Ok(())
    }

    /// Log, save (when changed), answer on ~feedback and show an edit's outcome.
    pub fn handle(&mut self, outcome: Outcome) {
        let mut line = outcome.line().to_string();
        match &outcome {
            Outcome::Refused(_) => {
                rosrust::ros_warn!("graph_editor: {line}");
            }
            Outcome::Changed(_) => match self.save() {
                Ok(()) => line = format!("{line}; saved {}", self.graph_file.display()),
                Err(e) => {
                    rosrust::ros_err!("graph_editor: {e}");
                    line = format!("{line}; NOT saved: {e}");
                }
            },
            Outcome::Noted(_) => {}
        }
        if !matches!(outcome, Outcome::Refused(_)) {
            rosrust::ros_info!("graph_editor: {line}");
        }
        self.feedback.send_logged(std_msgs::String { data: line });
        self.publish();
    }
}

/// The editor for `graph_file` on `map` (its nodes proposed when the file does not exist).
pub fn open(map: &Path, graph_file: &Path, start_file: &Path) -> Result<GraphEditor, String> {
    let (_, grid) = considerate_map::load_map(map).map_err(|e| e.to_string())?;
    let (sx, sy, _) =
        read_start_file(start_file).map_err(|e| e.to_string())?.unwrap_or((0.0, 0.0, 0.0));
    let home = HomeMap::analyse(grid, (sx, sy), ProposeParams::default(), map)
        .map_err(|e| e.to_string())?;
    let nodes = if graph_file.exists() {
        let text = std::fs::read_to_string(graph_file)
            .map_err(|e| format!("{}: {e}", graph_file.display()))?;
        let g: Graph = serde_yaml_ng::from_str(&text)
            .map_err(|e| format!("{}: not a graph: {e}", graph_file.display()))?;
        g.nodes
    } else {
        home.propose_nodes().0
    };
    GraphEditor::new(home, Graph { nodes, edges: vec![] }, graph_file).map_err(|e| e.to_string())
}
