//! Publishes the topological graph (a graph YAML like maps/household_graph.yaml) as a latched
//! visualization_msgs/MarkerArray on `/considerate/markers` (namespace "graph"): a sphere
//! and a name per node, a line per edge with its length.
//!
//!     rosrun considerate graph_markers GRAPH.yaml [_frame_id:=map]
//!
//! A bad graph file (e.g. an edge naming an unknown node) gives one line on stderr naming
//! the file, field and problem, and exit status 1.
use considerate_map::graph::{load_graph, Graph};
use considerate_ros::node::{advertise_latched, fail};
use considerate_ros::node_args;
use considerate_ros::publish::SendLogged;
use rosrust_msg::{geometry_msgs, std_msgs, visualization_msgs};
use std::path::Path;

fn color(r: f32, g: f32, b: f32, a: f32) -> std_msgs::ColorRGBA {
    std_msgs::ColorRGBA { r, g, b, a }
}

fn point(x: f64, y: f64, z: f64) -> geometry_msgs::Point {
    geometry_msgs::Point { x, y, z }
}

fn markers(g: &Graph, frame_id: &str) -> visualization_msgs::MarkerArray {
    let header =
        std_msgs::Header { seq: 0, stamp: rosrust::Time::new(), frame_id: frame_id.to_string() };
    let base = visualization_msgs::Marker {
        header,
        ns: "graph".into(),
        action: visualization_msgs::Marker::ADD as i32,
        pose: geometry_msgs::Pose {
            position: point(0.0, 0.0, 0.0),
            orientation: geometry_msgs::Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 },
        },
        frame_locked: false,
        ..Default::default()
    };
    // a validated graph's edges name its own nodes; a node without coordinates sits at 0, 0
    let pos = |id: i64| g.node(id).map_or((0.0, 0.0), |n| (n.x.unwrap_or(0.0), n.y.unwrap_or(0.0)));
    let mut out = vec![];
    let mut m = base.clone();
    m.id = 0;
    m.type_ = visualization_msgs::Marker::SPHERE_LIST as i32;
    m.scale = geometry_msgs::Vector3 { x: 0.25, y: 0.25, z: 0.25 };
    m.color = color(0.1, 0.45, 0.9, 0.9);
    m.points =
        g.nodes.iter().map(|n| point(n.x.unwrap_or(0.0), n.y.unwrap_or(0.0), 0.05)).collect();
    out.push(m);
    let mut m = base.clone();
    m.id = 1;
    m.type_ = visualization_msgs::Marker::LINE_LIST as i32;
    m.scale = geometry_msgs::Vector3 { x: 0.04, y: 0.0, z: 0.0 };
    m.color = color(0.1, 0.45, 0.9, 0.6);
    for e in &g.edges {
        let ((ax, ay), (bx, by)) = (pos(e.from), pos(e.to));
        m.points.push(point(ax, ay, 0.03));
        m.points.push(point(bx, by, 0.03));
    }
    out.push(m);
    for (i, n) in g.nodes.iter().enumerate() {
        let mut t = base.clone();
        t.id = 100 + i as i32;
        t.type_ = visualization_msgs::Marker::TEXT_VIEW_FACING as i32;
        t.pose.position = point(n.x.unwrap_or(0.0), n.y.unwrap_or(0.0) + 0.25, 0.3);
        t.scale.z = 0.22;
        t.color = color(0.05, 0.05, 0.3, 1.0);
        t.text = format!("{} {}", n.id, n.name);
        out.push(t);
    }
    for (i, e) in g.edges.iter().enumerate() {
        let ((ax, ay), (bx, by)) = (pos(e.from), pos(e.to));
        let mut t = base.clone();
        t.id = 1000 + i as i32;
        t.type_ = visualization_msgs::Marker::TEXT_VIEW_FACING as i32;
        t.pose.position = point((ax + bx) / 2.0, (ay + by) / 2.0, 0.2);
        t.scale.z = 0.16;
        t.color = color(0.3, 0.3, 0.3, 1.0);
        t.text = format!("{:.1} m", e.length);
        out.push(t);
    }
    visualization_msgs::MarkerArray { markers: out }
}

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
    publisher.send_logged(markers(&graph, &frame_id));
    rosrust::ros_info!(
        "graph_markers: {} nodes, {} edges from {}",
        graph.nodes.len(),
        graph.edges.len(),
        file
    );
    rosrust::spin();
}
