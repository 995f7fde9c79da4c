//! graph_editor: names and places a home's nodes live in rviz, over
//! considerate_map::editor. With rviz's "Publish Point" tool (`/clicked_point`): a click near
//! a node selects it, the next click moves it there, a click elsewhere adds a node. Typed
//! commands on `~command` (std_msgs/String): `name ID NAME`, `delete ID`, `select ID`,
//! `deselect`. Every change is checked against the map (a node in a wall, unreachable, a
//! duplicate name: refused with one line on `~feedback` and the log), the edges are measured
//! again, and the graph and rooms files are saved at once.
//!
//!     roslaunch considerate graph_editor.launch home:=$HOME/flat
//!     rostopic pub -1 /graph_editor/command std_msgs/String "name 3 kitchen"
//!
//! Parameters: `~map` (the map YAML), `~graph` (edited in place; proposed by `considerate
//! graph`'s method when it does not exist yet), `~rooms`, `~start` (the start file: where the
//! robot starts, from which every node must be reachable), `~frame_id` (map). Publishes the
//! graph on `/considerate/markers` (latched, as graph_markers) with the selection in orange.
use considerate_map::editor::Outcome;
use considerate_ros::graph_editor_io::{open, Editing};
use considerate_ros::nav_common::subscribe;
use considerate_ros::node::{advertise_latched, fail, lock};
use considerate_ros::params::param;
use considerate_ros::publish::SendLogged;
use rosrust_msg::{geometry_msgs, std_msgs};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

fn main() {
    let _registration = considerate_ros::node::init("graph_editor");
    let map: String = param("~map", String::new());
    if map.is_empty() {
        fail("graph_editor: ~map (the map YAML) is required");
    }
    let prefix = map.trim_end_matches(".yaml").to_string();
    let file = |name: &str, suffix: &str| PathBuf::from(param(name, format!("{prefix}{suffix}")));
    let (graph_file, rooms_file) = (file("~graph", "_graph.yaml"), file("~rooms", "_rooms.yaml"));
    let editor = open(Path::new(&map), &graph_file, &file("~start", "_start.yaml"))
        .unwrap_or_else(|e| fail(format!("graph_editor: {e}")));
    let frame_id: String = param("~frame_id", "map".to_string());
    let markers = advertise_latched("/considerate/markers", 1).unwrap_or_else(|e| fail(e));
    let feedback = advertise_latched("~feedback", 10).unwrap_or_else(|e| fail(e));
    let editing =
        Editing { editor, graph_file, rooms_file, frame_id, markers, feedback, shown: (0, 0) };
    let editing = Arc::new(Mutex::new(editing));
    let (e1, e2) = (editing.clone(), editing.clone());
    let _click = subscribe("/clicked_point", 10, move |p: geometry_msgs::PointStamped| {
        let mut ed = lock(&e1);
        let frame = p.header.frame_id.trim_start_matches('/');
        let outcome = if frame.is_empty() || frame == ed.frame_id {
            ed.editor.click(p.point.x, p.point.y)
        } else {
            Outcome::Refused(format!(
                "a point in frame '{frame}': set rviz's fixed frame to '{}'",
                ed.frame_id
            ))
        };
        ed.handle(outcome);
    })
    .unwrap_or_else(|e| fail(e));
    let _command = subscribe("~command", 10, move |m: std_msgs::String| {
        let mut ed = lock(&e2);
        let outcome = ed.editor.command(&m.data);
        ed.handle(outcome);
    })
    .unwrap_or_else(|e| fail(e));
    {
        let mut ed = lock(&editing);
        let g = ed.editor.graph();
        let line = format!(
            "editing {} nodes, {} edges; save to {}",
            g.nodes.len(),
            g.edges.len(),
            ed.graph_file.display()
        );
        rosrust::ros_info!("graph_editor: {line}");
        ed.feedback.send_logged(std_msgs::String { data: line });
        ed.publish();
    }
    rosrust::spin();
}
