//! Publishes the topological graph (a graph YAML like maps/household_graph.yaml) as a latched
//! visualization_msgs/MarkerArray on `/considerate/markers` (namespace "graph"): a sphere
//! and a name per node, a line per edge with its length.
//!
//!     rosrun considerate graph_markers GRAPH.yaml [_frame_id:=map]
//!
//! A bad graph file (e.g. an edge naming an unknown node) gives one line on stderr naming
//! the file, field and problem, and exit status 1.
use considerate_map::graph::load_graph;
use considerate_ros::graph_marker_msgs::graph_markers;
use considerate_ros::node::{advertise_latched, fail};
use considerate_ros::node_args;
use considerate_ros::publish::SendLogged;
use rosrust_msg::visualization_msgs;
use std::path::Path;

fn main() {
    let args = node_args();
    let file = match args.as_slice() {
        [f] => f.clone(),
        _ => {
            eprintln!("graph_markers: usage: graph_markers GRAPH.yaml [_frame_id:=map]");
            std::process::exit(2);
        }
    };
    let graph = match load_graph(Path::new(&file)) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("graph_markers: {e}");
            std::process::exit(1);
        }
    };
    let _registration = considerate_ros::node::init("graph_markers");
    let frame_id: String =
        rosrust::param("~frame_id").and_then(|p| p.get().ok()).unwrap_or_else(|| "map".into());
    let publisher = advertise_latched::<visualization_msgs::MarkerArray>("/considerate/markers", 1)
        .unwrap_or_else(|e| fail(e));
    publisher.send_logged(graph_markers(&graph, &frame_id, &[]));
    rosrust::ros_info!(
        "graph_markers: {} nodes, {} edges from {}",
        graph.nodes.len(),
        graph.edges.len(),
        file
    );
    rosrust::spin();
}
