//! Semantic location: the room areas defined with the map
//! (maps/household_rooms.yaml) and the graph node the robot should drive to
//! for a person standing at a map position.

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::files::{parse_yaml, read_text};

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Room {
    pub name: String,
    /// Map-frame polygon, metres.
    pub polygon: Vec<[f64; 2]>,
    /// Graph node ids inside the room.
    pub nodes: Vec<i64>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rooms {
    pub rooms: Vec<Room>,
}

/// Where a map position lies: its room and the nearest graph node of that room.
#[derive(Debug, Clone, PartialEq)]
pub struct Place {
    pub room: String,
    pub node: Option<i64>,
}

fn inside(poly: &[[f64; 2]], x: f64, y: f64) -> bool {
    // Even-odd ray casting.
    let mut c = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + n - 1) % n]);
        if (a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0] {
            c = !c;
        }
    }
    c
}

impl Rooms {
    pub fn from_yaml(origin: &str, text: &str) -> Result<Rooms> {
        let r: Rooms = parse_yaml(origin, text)?;
        for (i, room) in r.rooms.iter().enumerate() {
            if room.polygon.len() < 3 {
                return Err(Error::invalid(
                    origin,
                    format!("rooms[{i}] ({}): polygon needs at least 3 points", room.name),
                ));
            }
            if room.polygon.iter().flatten().any(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    origin,
                    format!("rooms[{i}] ({}): polygon has a non-finite coordinate", room.name),
                ));
            }
        }
        Ok(r)
    }

    pub fn load(path: &std::path::Path) -> Result<Rooms> {
        Rooms::from_yaml(&path.display().to_string(), &read_text(path)?)
    }

    /// The room containing (x, y); `node_xy` gives graph node positions for the
    /// nearest-node choice. A point in a doorway (in no polygon) takes the room
    /// whose polygon edge is nearest, within `tolerance` metres.
    pub fn place(
        &self,
        x: f64,
        y: f64,
        tolerance: f64,
        node_xy: impl Fn(i64) -> Option<(f64, f64)>,
    ) -> Option<Place> {
        let room = self.rooms.iter().find(|r| inside(&r.polygon, x, y)).or_else(|| {
            self.rooms
                .iter()
                .map(|r| (edge_distance(&r.polygon, x, y), r))
                .filter(|(d, _)| *d <= tolerance)
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(_, r)| r)
        })?;
        let node = room
            .nodes
            .iter()
            .filter_map(|&n| node_xy(n).map(|(nx, ny)| ((nx - x).hypot(ny - y), n)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, n)| n)
            .or_else(|| room.nodes.first().copied());
        Some(Place { room: room.name.clone(), node })
    }
}

fn edge_distance(poly: &[[f64; 2]], x: f64, y: f64) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let l2 = dx * dx + dy * dy;
            let t = if l2 > 0.0 {
                (((x - a[0]) * dx + (y - a[1]) * dy) / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (a[0] + t * dx - x).hypot(a[1] + t * dy - y)
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn household_rooms() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../catkin_ws/src/considerate/maps/household_rooms.yaml"
        );
        let rooms = Rooms::load(std::path::Path::new(path)).unwrap();
        let graph_text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../catkin_ws/src/considerate/maps/household_graph.yaml"
        ))
        .unwrap();
        let g = considerate_planning::graph::Graph::from_yaml_str(&graph_text).unwrap();
        let xy = |id: i64| g.index(id).and_then(|i| Some((g.node(i).x?, g.node(i).y?)));
        assert_eq!(
            rooms.place(2.0, 9.0, 0.3, xy),
            Some(Place { room: "office".into(), node: Some(0) })
        );
        // The living room holds nodes 4 and 8: the nearer one.
        assert_eq!(rooms.place(2.7, 3.0, 0.3, xy).unwrap().node, Some(8));
        assert_eq!(rooms.place(2.0, 5.5, 0.3, xy).unwrap().node, Some(4));
        // In the doorway between living and dining room (x 3.80..3.90).
        assert!(rooms.place(3.85, 4.0, 0.3, xy).is_some());
        assert_eq!(rooms.place(30.0, 30.0, 0.3, xy), None);
        assert!(Rooms::from_yaml("r", "rooms: [{name: a, polygon: [[0, 0], [1, 1]], nodes: []}]")
            .unwrap_err()
            .to_string()
            .contains("3 points"));
        assert!(Rooms::from_yaml("r", "rooms: 3").is_err());
    }
}
