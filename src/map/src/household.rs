//! The household of the thesis (Section 5.1: 6.8 m wide, 11.8 m deep; Fig. 4-4), drawn as a
//! map_server map at 0.05 m, with its semantic nodes and the Fig. 4-7 topology whose edge
//! lengths are measured by A* on the map.
//!
//! Layout (map frame, metres; the house envelope is [0, 6.8] x [0, 11.8], y pointing "up"
//! the house):
//!
//! ```text
//!  y=11.8 +-------------------+-----------------+
//!         | office (0)        | bedroom (1)     |
//!  y=8.1  +---door------------+------door-------+
//!         | alley (3)                charging(2)|
//!  y=6.6  +--opening----------+-----------------+
//!         | living room (4)   =  dining room (5)|
//!         |     caregiver (8) |                 |
//!  y=2.5  +---opening---------+----opening------+
//!         | welcome place (6) = kitchen (7)     |
//!  y=0    +-------------------+-----------------+
//!        x=0                 x=3.8             x=6.8
//! ```
//! The thesis names eight places (office, bedroom, charging place, alley, living room,
//! dining room, a place to welcome guests, a place to meet the caregiver) while Fig. 4-7
//! has nine nodes; the ninth is the kitchen, next to the dining room.
use crate::canvas::Canvas;
use crate::error::MapError;
use crate::graph::{Edge, Graph, Node};
use crate::inflate;
use std::fmt::Write;
use std::path::Path;

pub const RESOLUTION: f64 = 0.05;
pub const WIDTH_M: f64 = 6.8;
pub const DEPTH_M: f64 = 11.8;
/// unknown space drawn around the house
pub const MARGIN_M: f64 = 0.5;
/// The radius obstacles are inflated by before A*: Pepper's circumscribed footprint (0.265 m,
/// the URDF's base disc) plus the 0.07 m margin the planners keep (considerate_nav's
/// pepper::INSCRIBED_RADIUS, a test there keeps them equal). An edge the generator accepts is
/// drivable with that margin; one it cannot drive so is an error naming the edge.
pub const ROBOT_RADIUS: f64 = 0.335;

pub use crate::canvas::{FREE, OCCUPIED, UNKNOWN};

const OUTER_WALL: f64 = 0.15;

/// (id, name, x, y)
pub const NODES: [(i64, &str, f64, f64); 9] = [
    (0, "office", 1.90, 9.60),
    (1, "bedroom", 4.40, 9.90),
    (2, "charging_place", 5.90, 7.35),
    (3, "alley", 3.00, 7.35),
    (4, "living_room", 2.60, 4.60),
    (5, "dining_room", 5.25, 3.30),
    (6, "welcome_place", 1.30, 1.10),
    (7, "kitchen", 5.00, 1.60),
    (8, "caregiver_place", 2.80, 3.30),
];

/// The edges of Fig. 4-7 (node numbering as there).
pub const EDGES: [(i64, i64); 12] = [
    (0, 1),
    (0, 3),
    (1, 2),
    (1, 3),
    (2, 3),
    (3, 4),
    (4, 5),
    (4, 6),
    (4, 8),
    (5, 7),
    (6, 8),
    (7, 8),
];

/// Room areas: name, rectangle [x0, y0, x1, y1] (interior, walls excluded), node ids inside.
pub const ROOMS: [(&str, [f64; 4], &[i64]); 7] = [
    ("office", [0.15, 8.1, 3.3, 11.65], &[0]),
    ("bedroom", [3.4, 8.1, 6.65, 11.65], &[1]),
    ("alley", [0.15, 6.7, 6.65, 8.0], &[2, 3]),
    ("living_room", [0.15, 2.6, 3.8, 6.6], &[4, 8]),
    ("dining_room", [3.9, 2.6, 6.65, 6.6], &[5]),
    ("entrance", [0.15, 0.15, 3.8, 2.5], &[6]),
    ("kitchen", [3.9, 0.15, 6.65, 2.5], &[7]),
];

fn draw() -> Canvas {
    let mut c = Canvas::new(WIDTH_M, DEPTH_M, RESOLUTION, MARGIN_M);
    let (x1, y1) = (WIDTH_M - OUTER_WALL, DEPTH_M - OUTER_WALL);
    // outer walls, then the interior
    c.wall(0.0, 0.0, WIDTH_M, DEPTH_M);
    c.open(OUTER_WALL, OUTER_WALL, x1, y1);

    // office | bedroom, above the alley
    c.wall(OUTER_WALL, 8.0, x1, 8.1);
    c.open(1.8, 8.0, 2.7, 8.1); // office door
    c.open(4.3, 8.0, 5.2, 8.1); // bedroom door
    c.wall(3.3, 8.1, 3.4, y1);
    // alley | living and dining rooms
    c.wall(OUTER_WALL, 6.6, x1, 6.7);
    c.open(0.9, 6.6, 2.3, 6.7); // archway alley -> living room
                                // living | dining
    c.wall(3.8, 2.6, 3.9, 6.6);
    c.open(3.8, 4.0, 3.9, 5.4);
    // living/dining | entrance/kitchen
    c.wall(OUTER_WALL, 2.5, x1, 2.6);
    c.open(1.2, 2.5, 2.3, 2.6); // entrance hall -> living room
    c.open(4.8, 2.5, 5.7, 2.6); // kitchen -> dining room
                                // entrance | kitchen
    c.wall(3.8, OUTER_WALL, 3.9, 2.5);
    c.open(3.8, 0.9, 3.9, 1.8);
    // front door (closed): a thinner leaf in the outer wall
    c.rect(0.8, 0.0, 1.8, 0.1, UNKNOWN);

    // furniture
    c.wall(0.4, 11.05, 2.0, y1); // office desk
    c.wall(OUTER_WALL, 8.6, 0.5, 10.4); // bookshelf
    c.wall(2.7, 10.8, 3.3, y1); // filing cabinet
    c.wall(5.05, 9.65, x1, y1); // bed
    c.wall(4.6, 11.2, 5.05, y1); // nightstand
    c.wall(6.05, 8.1, x1, 9.3); // wardrobe
    c.wall(6.45, 7.1, x1, 7.6); // charging dock
    c.wall(OUTER_WALL, 3.4, 1.0, 5.6); // sofa
    c.wall(1.4, 4.0, 2.0, 5.0); // coffee table
    c.wall(3.4, 2.7, 3.8, 3.7); // TV cabinet
    c.wall(2.6, 5.9, 3.3, 6.6); // armchair
                                // the table leaves a 0.9 m passage from the living-room opening to the kitchen door
    c.wall(4.8, 4.2, 5.9, 5.4); // dining table
    for x in [4.95, 5.45] {
        c.wall(x, 3.85, x + 0.4, 4.2); // chairs, south side
        c.wall(x, 5.4, x + 0.4, 5.75); // chairs, north side
    }
    c.wall(6.2, 3.0, x1, 6.2); // sideboard
    c.wall(3.9, OUTER_WALL, x1, 0.75); // kitchen counter, south wall
    c.wall(6.05, 0.75, x1, 2.5); // kitchen counter, east wall
    c.wall(3.9, 2.0, 4.5, 2.5); // fridge
    c.wall(OUTER_WALL, 1.6, 0.55, 2.5); // shoe cabinet
    c
}

pub const MAP_YAML_NAME: &str = "household.yaml";
pub const MAP_PGM_NAME: &str = "household.pgm";
pub const GRAPH_NAME: &str = "household_graph.yaml";
pub const ROOMS_NAME: &str = "household_rooms.yaml";
pub const START_NAME: &str = "household_start.yaml";

/// Where the robot starts (x, y, yaw): in the alley, off the graph's nodes so rviz shows it
/// unobstructed.
pub const START: (f64, f64, f64) = (4.6, 7.1, std::f64::consts::PI);

/// Everything the generator writes, as bytes.
pub struct Household {
    pub pgm: Vec<u8>,
    pub yaml: String,
    pub graph: Graph,
    pub graph_yaml: String,
    pub rooms_yaml: String,
    pub start_yaml: String,
}

pub use crate::astar::path_length;

/// Draw the household and compute its graph.
pub fn generate() -> Result<Household, MapError> {
    let canvas = draw();
    let pgm = canvas.pgm();
    let yaml = canvas.map_yaml(
        "The thesis household (Section 5.1, Fig. 4-4), drawn by `considerate_map generate`.",
        MAP_PGM_NAME,
    );
    // Read the map back exactly as the map server does, then plan on it.
    let grid = canvas.grid(&yaml, MAP_YAML_NAME)?;
    let free = inflate::traversable(&grid, ROBOT_RADIUS);

    let nodes: Vec<Node> = NODES
        .iter()
        .map(|&(id, name, x, y)| Node { id, name: name.to_string(), x: Some(x), y: Some(y) })
        .collect();
    for n in &nodes {
        let ok =
            grid.world_to_cell(n.x.unwrap(), n.y.unwrap()).map(|(x, y)| free[grid.index(x, y)]);
        if ok != Some(true) {
            return Err(MapError::field(
                Path::new(GRAPH_NAME),
                &format!("nodes[{}]", n.id),
                format!("node '{}' is not in drivable free space", n.name),
            ));
        }
    }
    let mut edges = vec![];
    for (i, &(a, b)) in EDGES.iter().enumerate() {
        let (na, nb) = (&nodes[a as usize], &nodes[b as usize]);
        let length = path_length(
            &grid,
            &free,
            (na.x.unwrap(), na.y.unwrap()),
            (nb.x.unwrap(), nb.y.unwrap()),
        )
        .ok_or_else(|| {
            MapError::field(
                Path::new(GRAPH_NAME),
                &format!("edges[{i}]"),
                format!("no drivable path from {} to {}", na.name, nb.name),
            )
        })?;
        edges.push(Edge { from: a, to: b, length: (length * 100.0).round() / 100.0 });
    }
    let graph = Graph { nodes, edges };
    graph.validate(Path::new(GRAPH_NAME))?;
    let graph_yaml = graph.to_yaml(&format!(
        "Topological graph of the thesis household (Fig. 4-4 / Fig. 4-7), generated by\n\
         `cargo run -p considerate_map -- generate maps` (src/map/src/household.rs); do not edit.\n\
         Node x, y: metres in the map frame of {MAP_YAML_NAME}. Edges are undirected; length is the\n\
         shortest drivable path in metres: 8-connected A* on the map with obstacles inflated by\n\
         {ROBOT_RADIUS:.3} m (Pepper's footprint + 0.07 m margin), shortened by line-of-sight shortcutting."
    ));

    let mut rooms_yaml = String::from(
        "# Room areas of the thesis household (map frame, metres; interior, walls excluded),\n\
         # generated by `considerate_map generate`; nodes lists the graph node ids inside.\nrooms:\n",
    );
    for (name, [x0, y0, x1, y1], ids) in ROOMS {
        let ids: Vec<String> = ids.iter().map(|i| i.to_string()).collect();
        let _ = writeln!(
            rooms_yaml,
            "  - {{name: {name}, polygon: [[{x0:.2}, {y0:.2}], [{x1:.2}, {y0:.2}], [{x1:.2}, {y1:.2}], [{x0:.2}, {y1:.2}]], nodes: [{}]}}",
            ids.join(", ")
        );
    }
    let (sx, sy, sa) = START;
    let start_yaml = format!(
        "# Where the robot starts in the household (map frame of {MAP_YAML_NAME}), by amcl's\n\
         # parameter names; generated by `considerate_map generate`.\n\
         initial_pose_x: {sx:.2}\ninitial_pose_y: {sy:.2}\ninitial_pose_a: {sa:.5}\n"
    );
    Ok(Household { pgm, yaml, graph, graph_yaml, rooms_yaml, start_yaml })
}

/// Write the five files into `dir`.
pub fn write(dir: &Path, h: &Household) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    std::fs::write(dir.join(MAP_PGM_NAME), &h.pgm)?;
    std::fs::write(dir.join(MAP_YAML_NAME), &h.yaml)?;
    std::fs::write(dir.join(GRAPH_NAME), &h.graph_yaml)?;
    std::fs::write(dir.join(ROOMS_NAME), &h.rooms_yaml)?;
    std::fs::write(dir.join(START_NAME), &h.start_yaml)?;
    Ok(())
}
