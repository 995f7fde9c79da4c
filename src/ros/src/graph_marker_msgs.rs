//! The topological graph as rviz markers (graph_markers, graph_editor).
use considerate_map::graph::Graph;
use rosrust_msg::{geometry_msgs, std_msgs, visualization_msgs};

fn color(r: f32, g: f32, b: f32, a: f32) -> std_msgs::ColorRGBA {
    std_msgs::ColorRGBA { r, g, b, a }
}

fn point(x: f64, y: f64, z: f64) -> geometry_msgs::Point {
    geometry_msgs::Point { x, y, z }
}

/// The graph as markers in namespace "graph": a sphere per node (the `highlighted` ones in
/// orange), a line per edge, node names and edge lengths. Text ids follow the node and edge
/// order, so a caller whose graph shrank deletes the surplus with `deletions`.
pub fn graph_markers(
    g: &Graph,
    frame_id: &str,
    highlighted: &[i64],
) -> visualization_msgs::MarkerArray {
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
    m.id = 2;
    m.type_ = visualization_msgs::Marker::SPHERE_LIST as i32;
    m.scale = geometry_msgs::Vector3 { x: 0.4, y: 0.4, z: 0.4 };
    m.color = color(1.0, 0.55, 0.0, 0.8);
    m.points = g
        .nodes
        .iter()
        .filter(|n| highlighted.contains(&n.id))
        .map(|n| point(n.x.unwrap_or(0.0), n.y.unwrap_or(0.0), 0.05))
        .collect();
    // an empty list is no marker at all: delete it instead
    if m.points.is_empty() {
        m.action = visualization_msgs::Marker::DELETE as i32;
    }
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

/// Markers deleting the node and edge texts past the first `nodes` / `edges` (a graph that
/// had `before_nodes` / `before_edges`).
pub fn deletions(
    frame_id: &str,
    nodes: usize,
    edges: usize,
    before_nodes: usize,
    before_edges: usize,
) -> Vec<visualization_msgs::Marker> {
    let ids = (nodes..before_nodes)
        .map(|i| 100 + i as i32)
        .chain((edges..before_edges).map(|i| 1000 + i as i32));
    ids.map(|id| visualization_msgs::Marker {
        header: std_msgs::Header {
            seq: 0,
            stamp: rosrust::Time::new(),
            frame_id: frame_id.to_string(),
        },
        ns: "graph".into(),
        id,
        action: visualization_msgs::Marker::DELETE as i32,
        ..Default::default()
    })
    .collect()
}
