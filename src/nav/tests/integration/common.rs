//! The household map and graph, loaded once for every test through considerate_map.
use considerate_map::{graph, household, inflate, load_map, OccupancyGrid};
use considerate_nav::closed_loop::{LoopConfig, MapResources};
use considerate_nav::Pose2D;
use std::path::PathBuf;
use std::sync::OnceLock;

pub struct Household {
    pub res: MapResources,
    /// (name, pose) of every semantic node; headings 0
    pub nodes: Vec<(String, Pose2D)>,
    /// traversable cells at considerate_map's robot radius, for shortest paths
    pub free: Vec<bool>,
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub fn household() -> &'static Household {
    static H: OnceLock<Household> = OnceLock::new();
    H.get_or_init(|| {
        let (_, grid) = load_map(&repo().join("maps/household.yaml")).expect("maps/household.yaml");
        let g = graph::load_graph(&repo().join("maps/household_graph.yaml"))
            .expect("maps/household_graph.yaml");
        let nodes = g
            .nodes
            .iter()
            .map(|n| (n.name.clone(), Pose2D::new(n.x.unwrap(), n.y.unwrap(), 0.0)))
            .collect();
        let free = inflate::traversable(&grid, household::ROBOT_RADIUS);
        let cfg = LoopConfig::default();
        Household { res: MapResources::new(grid, &cfg.nav.costmap, &cfg.amcl), nodes, free }
    })
}

pub fn grid() -> &'static OccupancyGrid {
    &household().res.grid
}

/// The shortest drivable path between two points (considerate_map's A* + shortcutting).
pub fn shortest(a: &Pose2D, b: &Pose2D) -> f64 {
    let h = household();
    household::path_length(&h.res.grid, &h.free, (a.x, a.y), (b.x, b.y)).expect("a drivable path")
}

/// The pose of the semantic node `name`.
pub fn node(name: &str) -> Pose2D {
    household().nodes.iter().find(|n| n.0 == name).map(|n| n.1).expect("a node of the graph")
}
