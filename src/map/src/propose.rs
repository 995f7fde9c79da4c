//! From a saved map to the places that matter (`considerate graph`): the free space is
//! segmented into rooms (`segment`), each room where the robot fits gets a node at its most
//! open spot, nodes of the same or neighbouring rooms are joined by edges as long as the
//! drivable path between them (A* with the robot's radius), and the rooms' outlines are
//! written for visual perception. A person then names and moves the nodes (in the YAML or
//! in rviz) and `connect` checks them and measures the edges again.
use crate::astar::path_length;
use crate::distance::distance_field;
use crate::error::MapError;
use crate::graph::{Edge, Graph, Node};
use crate::grid::OccupancyGrid;
use crate::inflate;
use crate::outline::outline;
use crate::segment::{segment, SegmentParams, Segmentation};
use std::collections::{BTreeSet, VecDeque};
use std::fmt::Write;
use std::path::Path;

/// Parameters of the proposal.
#[derive(Debug, Clone, PartialEq)]
pub struct ProposeParams {
    pub segment: SegmentParams,
    /// the robot's centre keeps this far from obstacles (metres; Pepper's footprint plus
    /// the planners' margin, as the household's graph)
    pub robot_radius: f64,
    /// room outlines are simplified to within this (metres)
    pub outline_tolerance: f64,
    /// an edge whose length a detour through another node matches within this factor is
    /// left out (the path passes that node anyway)
    pub detour_factor: f64,
}

impl Default for ProposeParams {
    fn default() -> Self {
        ProposeParams {
            segment: SegmentParams::default(),
            robot_radius: crate::household::ROBOT_RADIUS,
            outline_tolerance: 0.1,
            detour_factor: 1.02,
        }
    }
}

/// A room's outline (map frame, metres) and the graph nodes inside it.
#[derive(Debug, Clone, PartialEq)]
pub struct RoomOutline {
    pub name: String,
    pub polygon: Vec<(f64, f64)>,
    pub nodes: Vec<i64>,
    /// floor area (m²)
    pub area: f64,
}

/// A map analysed for its graph: rooms, where the robot can drive, and from where.
pub struct HomeMap {
    pub grid: OccupancyGrid,
    pub rooms: Segmentation,
    drivable: Vec<bool>,
    /// drivable cells connected to the start
    reachable: Vec<bool>,
    start: (f64, f64),
    params: ProposeParams,
}

fn reachable_from(drivable: &[bool], w: usize, h: usize, start: usize) -> Vec<bool> {
    let mut seen = vec![false; drivable.len()];
    let mut queue = VecDeque::from([start]);
    seen[start] = true;
    while let Some(i) = queue.pop_front() {
        let (x, y) = ((i % w) as i64, (i / w) as i64);
        for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                continue;
            }
            let j = ny as usize * w + nx as usize;
            if drivable[j] && !seen[j] {
                seen[j] = true;
                queue.push_back(j);
            }
        }
    }
    seen
}

impl HomeMap {
    /// Analyse `grid` for a robot starting at `start` (map frame). `map_file` names the map
    /// in errors: a start pose off the drivable floor is one.
    pub fn analyse(
        grid: OccupancyGrid,
        start: (f64, f64),
        params: ProposeParams,
        map_file: &Path,
    ) -> Result<HomeMap, MapError> {
        let (w, h) = (grid.width as usize, grid.height as usize);
        let drivable = inflate::traversable(&grid, params.robot_radius);
        let start_cell = grid.nearest_cell(&drivable, start, 0.5).ok_or_else(|| {
            MapError::file(
                map_file,
                format!(
                    "the start ({:.2}, {:.2}) is not on drivable floor (nothing within 0.5 m is {:.3} m clear of walls)",
                    start.0, start.1, params.robot_radius
                ),
            )
        })?;
        let reachable = reachable_from(&drivable, w, h, start_cell);
        let rooms = segment(&grid, Some(start), &params.segment);
        Ok(HomeMap { grid, rooms, drivable, reachable, start, params })
    }

    fn cell(&self, x: f64, y: f64) -> Option<usize> {
        self.grid.world_to_cell(x, y).map(|(cx, cy)| self.grid.index(cx, cy))
    }

    /// One node per room the robot fits in: at the most open drivable spot (clearance from
    /// the room's walls and doorways at least 90 % of the room's best) nearest to the room's
    /// middle. Notes say which rooms
    /// got none.
    pub fn propose_nodes(&self) -> (Vec<Node>, Vec<String>) {
        let w = self.grid.width as usize;
        let res = self.grid.resolution;
        let mut spots = vec![];
        let mut notes = vec![];
        for floor in &self.rooms.floor {
            let n = floor.len() as f64;
            let (cx, cy) = floor.iter().fold((0.0, 0.0), |(sx, sy), &i| {
                let (x, y) = self.grid.cell_to_world((i % w) as u32, (i / w) as u32);
                (sx + x / n, sy + y / n)
            });
            // clearance within the room: its doorways count as walls, so the node is inside
            let mut outside = vec![true; self.grid.data.len()];
            for &i in floor {
                outside[i] = self.grid.data[i] != 0;
            }
            let inner = distance_field(&outside, w, self.grid.height as usize, res);
            let ok: Vec<usize> = floor.iter().copied().filter(|&i| self.reachable[i]).collect();
            let best = ok.iter().map(|&i| inner[i]).fold(0.0f32, f32::max);
            let spot = ok.iter().copied().filter(|&i| inner[i] >= 0.9 * best).min_by(|&a, &b| {
                let d = |i: usize| {
                    let (x, y) = self.grid.cell_to_world((i % w) as u32, (i / w) as u32);
                    (x - cx).hypot(y - cy)
                };
                d(a).total_cmp(&d(b))
            });
            match spot {
                Some(i) => spots.push(self.grid.cell_to_world((i % w) as u32, (i / w) as u32)),
                None => notes.push(format!(
                    "a room of {:.1} m² around ({cx:.2}, {cy:.2}) has no spot the robot can reach: no node",
                    n * res * res
                )),
            }
        }
        // reading order of a floor plan: top row first, left to right
        spots.sort_by(|a, b| {
            (-(a.1 / 1.5).round(), a.0).partial_cmp(&(-(b.1 / 1.5).round(), b.0)).unwrap()
        });
        let nodes = spots
            .iter()
            .enumerate()
            .map(|(k, &(x, y))| Node {
                id: k as i64,
                name: format!("room_{}", k + 1),
                x: Some((x * 100.0).round() / 100.0),
                y: Some((y * 100.0).round() / 100.0),
            })
            .collect();
        (nodes, notes)
    }

    /// Check `nodes` against the map (each on drivable floor the start can reach, names and
    /// ids unique: the first problem is the error, naming `graph_file` and the node) and join
    /// them with edges measured on the map.
    pub fn connect(&self, nodes: Vec<Node>, graph_file: &Path) -> Result<Graph, MapError> {
        let mut graph = Graph { nodes, edges: vec![] };
        graph.validate(graph_file)?;
        let mut room_of = vec![];
        for (k, n) in graph.nodes.iter().enumerate() {
            let field = format!("nodes[{k}]");
            let (Some(x), Some(y)) = (n.x, n.y) else {
                return Err(MapError::field(
                    graph_file,
                    &field,
                    format!("node '{}' needs x and y on the map", n.name),
                ));
            };
            let at = format!("node '{}' at ({x:.2}, {y:.2})", n.name);
            let Some(i) = self.cell(x, y) else {
                return Err(MapError::field(
                    graph_file,
                    &field,
                    format!("{at} is outside the map"),
                ));
            };
            if self.grid.data[i] != 0 {
                let what = if self.grid.data[i] < 0 {
                    "in unknown space"
                } else {
                    "in a wall or furniture"
                };
                return Err(MapError::field(graph_file, &field, format!("{at} is {what}")));
            }
            if !self.drivable[i] {
                return Err(MapError::field(
                    graph_file,
                    &field,
                    format!(
                        "{at} is too close to a wall for the robot (its centre needs {:.3} m)",
                        self.params.robot_radius
                    ),
                ));
            }
            if !self.reachable[i] {
                return Err(MapError::field(
                    graph_file,
                    &field,
                    format!(
                        "{at} cannot be reached from the start ({:.2}, {:.2})",
                        self.start.0, self.start.1
                    ),
                ));
            }
            room_of.push(self.rooms.room_at(i));
        }
        let candidates = self.candidate_pairs(&room_of);
        let ends = |k: usize| (graph.nodes[k].x.unwrap_or(0.0), graph.nodes[k].y.unwrap_or(0.0));
        let mut lengths = vec![];
        for (a, b) in candidates {
            if let Some(d) = path_length(&self.grid, &self.drivable, ends(a), ends(b)) {
                lengths.push((a, b, d));
            }
        }
        let n = graph.nodes.len();
        let kept = prune(n, &lengths, self.params.detour_factor);
        let kept = join_components(n, kept, |a, b| {
            path_length(&self.grid, &self.drivable, ends(a), ends(b))
        });
        graph.edges = kept
            .into_iter()
            .map(|(a, b, d)| Edge {
                from: graph.nodes[a].id,
                to: graph.nodes[b].id,
                length: ((d * 100.0).round() / 100.0).max(0.01),
            })
            .collect();
        Ok(graph)
    }

    /// Node pairs worth an edge: in the same room, or in rooms next to each other (through
    /// rooms that have no node of their own).
    fn candidate_pairs(&self, room_of: &[Option<usize>]) -> Vec<(usize, usize)> {
        let rooms = self.rooms.rooms;
        let mut next_to = vec![BTreeSet::new(); rooms];
        for (a, b, _) in self.rooms.adjacent() {
            next_to[a].insert(b);
            next_to[b].insert(a);
        }
        let has_node: Vec<bool> = (0..rooms).map(|r| room_of.contains(&Some(r))).collect();
        // for each room, the rooms with nodes reached through node-less rooms
        let neighbours: Vec<BTreeSet<usize>> = (0..rooms)
            .map(|r| {
                let mut found = BTreeSet::new();
                let mut seen = BTreeSet::from([r]);
                let mut queue: VecDeque<usize> = next_to[r].iter().copied().collect();
                while let Some(q) = queue.pop_front() {
                    if !seen.insert(q) {
                        continue;
                    }
                    if has_node[q] {
                        found.insert(q);
                    } else {
                        queue.extend(next_to[q].iter().copied());
                    }
                }
                found
            })
            .collect();
        let mut out = vec![];
        for a in 0..room_of.len() {
            for b in a + 1..room_of.len() {
                let near = match (room_of[a], room_of[b]) {
                    (Some(ra), Some(rb)) => ra == rb || neighbours[ra].contains(&rb),
                    _ => false,
                };
                if near {
                    out.push((a, b));
                }
            }
        }
        out
    }

    /// The rooms' outlines with the nodes inside; a room is named after its first node, or
    /// `area_K` when it has none.
    pub fn outlines(&self, graph: &Graph) -> Vec<RoomOutline> {
        let (w, h) = (self.rooms.width, self.rooms.height);
        let origin = (self.grid.origin[0], self.grid.origin[1]);
        let res = self.grid.resolution;
        (0..self.rooms.rooms)
            .map(|r| {
                let inside: Vec<bool> = self.rooms.labels.iter().map(|&l| l == r as i32).collect();
                let nodes: Vec<i64> = graph
                    .nodes
                    .iter()
                    .filter(|n| {
                        let i = self.cell(n.x.unwrap_or(f64::NAN), n.y.unwrap_or(f64::NAN));
                        i.and_then(|i| self.rooms.room_at(i)) == Some(r)
                    })
                    .map(|n| n.id)
                    .collect();
                let name = nodes
                    .first()
                    .and_then(|&id| graph.node(id))
                    .map(|n| n.name.clone())
                    .unwrap_or(format!("area_{}", r + 1));
                RoomOutline {
                    name,
                    polygon: outline(&inside, w, h, origin, res, self.params.outline_tolerance),
                    nodes,
                    area: self.rooms.floor[r].len() as f64 * res * res,
                }
            })
            .collect()
    }
}

/// Leave out edges a detour through another node matches (within `factor`), shortest
/// first, so the graph keeps the edges a robot would really drive.
fn prune(n: usize, lengths: &[(usize, usize, f64)], factor: f64) -> Vec<(usize, usize, f64)> {
    let mut d = vec![vec![f64::INFINITY; n]; n];
    for &(a, b, l) in lengths {
        d[a][b] = l;
        d[b][a] = l;
    }
    lengths
        .iter()
        .copied()
        .filter(|&(a, b, l)| !(0..n).any(|c| c != a && c != b && d[a][c] + d[c][b] <= factor * l))
        .collect()
}

/// Join the graph's components by their nearest pairs (all nodes are reachable, so a path
/// exists) until it is connected.
fn join_components(
    n: usize,
    mut edges: Vec<(usize, usize, f64)>,
    length: impl Fn(usize, usize) -> Option<f64>,
) -> Vec<(usize, usize, f64)> {
    loop {
        let mut comp: Vec<usize> = (0..n).collect();
        fn find(c: &mut [usize], i: usize) -> usize {
            if c[i] != i {
                let r = find(c, c[i]);
                c[i] = r;
            }
            c[i]
        }
        for &(a, b, _) in &edges {
            let (ra, rb) = (find(&mut comp, a), find(&mut comp, b));
            comp[ra] = rb;
        }
        let roots: Vec<usize> = (0..n).map(|i| find(&mut comp, i)).collect();
        if roots.iter().all(|&r| r == roots[0]) {
            return edges;
        }
        let mut best: Option<(usize, usize, f64)> = None;
        for a in 0..n {
            for b in 0..n {
                if roots[a] == roots[0] && roots[b] != roots[0] {
                    if let Some(l) = length(a, b) {
                        if best.is_none_or(|(_, _, bl)| l < bl) {
                            best = Some((a, b, l));
                        }
                    }
                }
            }
        }
        match best {
            Some(e) => edges.push(e),
            None => return edges,
        }
    }
}

/// The rooms file (the format of maps/household_rooms.yaml), headed by `header`.
pub fn rooms_yaml(rooms: &[RoomOutline], header: &str) -> String {
    let mut s = String::new();
    for line in header.lines() {
        let _ = writeln!(s, "# {line}");
    }
    s.push_str("rooms:\n");
    for r in rooms {
        let pts: Vec<String> = r.polygon.iter().map(|(x, y)| format!("[{x:.2}, {y:.2}]")).collect();
        let ids: Vec<String> = r.nodes.iter().map(i64::to_string).collect();
        let _ = writeln!(
            s,
            "  - {{name: {}, polygon: [{}], nodes: [{}]}}",
            r.name,
            pts.join(", "),
            ids.join(", ")
        );
    }
    s
}

/// The pose in a start file (amcl's names initial_pose_x, _y, _a; yaw 0 when absent), or
/// None when there is no such file.
pub fn read_start_file(path: &Path) -> Result<Option<(f64, f64, f64)>, MapError> {
    let Ok(text) = std::fs::read_to_string(path) else { return Ok(None) };
    let v: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text)
        .map_err(|e| MapError::file(path, format!("not YAML: {e}")))?;
    let get = |k: &str| v.get(k).and_then(serde_yaml_ng::Value::as_f64);
    match (get("initial_pose_x"), get("initial_pose_y")) {
        (Some(x), Some(y)) => Ok(Some((x, y, get("initial_pose_a").unwrap_or(0.0)))),
        _ => Err(MapError::file(path, "needs initial_pose_x and initial_pose_y (metres)")),
    }
}

/// The start file (amcl's initial pose names) for a pose in the map frame.
pub fn start_yaml(x: f64, y: f64, yaw: f64, header: &str) -> String {
    let mut s = String::new();
    for line in header.lines() {
        let _ = writeln!(s, "# {line}");
    }
    let _ = write!(s, "initial_pose_x: {x:.2}\ninitial_pose_y: {y:.2}\ninitial_pose_a: {yaw:.5}\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat() -> OccupancyGrid {
        let f = crate::flat::generate().unwrap();
        let img = crate::pnm::decode(&f.pgm, Path::new("flat.pgm")).unwrap();
        let meta = crate::mapfile::parse_map_yaml(Path::new("flat.yaml"), &f.yaml).unwrap();
        crate::mapfile::grid_from_image(&img, &meta)
    }

    fn true_room(x: f64, y: f64) -> &'static str {
        crate::flat::ROOMS
            .iter()
            .find(|(_, [x0, y0, x1, y1])| x >= *x0 && x <= *x1 && y >= *y0 && y <= *y1)
            .map(|(n, _)| *n)
            .unwrap_or("none")
    }

    #[test]
    fn the_flat_gets_one_node_per_room_and_edges_through_its_doors() {
        let (sx, sy, _) = crate::flat::START;
        let home =
            HomeMap::analyse(flat(), (sx, sy), ProposeParams::default(), Path::new("flat.yaml"))
                .unwrap();
        let (nodes, notes) = home.propose_nodes();
        assert!(notes.is_empty(), "{notes:?}");
        let mut rooms: Vec<&str> =
            nodes.iter().map(|n| true_room(n.x.unwrap(), n.y.unwrap())).collect();
        rooms.sort();
        assert_eq!(
            rooms,
            ["bathroom", "bedroom", "corridor", "kitchen", "living_room", "study"],
            "{nodes:?}"
        );
        let g = home.connect(nodes, Path::new("flat_graph.yaml")).unwrap();
        let name =
            |id: i64| true_room(g.node(id).unwrap().x.unwrap(), g.node(id).unwrap().y.unwrap());
        let mut edges: Vec<(&str, &str)> = g
            .edges
            .iter()
            .map(|e| {
                let (a, b) = (name(e.from), name(e.to));
                (a.min(b), a.max(b))
            })
            .collect();
        edges.sort();
        // every room off the corridor, and the door between living room and kitchen
        assert_eq!(
            edges,
            [
                ("bathroom", "corridor"),
                ("bedroom", "corridor"),
                ("corridor", "kitchen"),
                ("corridor", "living_room"),
                ("corridor", "study"),
                ("kitchen", "living_room")
            ],
            "{:?}",
            g.edges
        );
        let outlines = home.outlines(&g);
        assert_eq!(outlines.len(), 6);
        assert!(outlines.iter().all(|r| r.nodes.len() == 1 && r.polygon.len() >= 4));
    }

    /// The thesis household too, with its wide openings and the dining table: one node in
    /// each of its seven rooms.
    #[test]
    fn the_household_gets_one_node_per_room() {
        let h = crate::household::generate().unwrap();
        let img = crate::pnm::decode(&h.pgm, Path::new("h.pgm")).unwrap();
        let meta = crate::mapfile::parse_map_yaml(Path::new("h.yaml"), &h.yaml).unwrap();
        let grid = crate::mapfile::grid_from_image(&img, &meta);
        let (sx, sy, _) = crate::household::START;
        let home = HomeMap::analyse(grid, (sx, sy), ProposeParams::default(), Path::new("h.yaml"))
            .unwrap();
        let (nodes, _) = home.propose_nodes();
        let mut rooms: Vec<&str> = nodes
            .iter()
            .map(|n| {
                let (x, y) = (n.x.unwrap(), n.y.unwrap());
                crate::household::ROOMS
                    .iter()
                    .find(|(_, [x0, y0, x1, y1], _)| x >= *x0 && x <= *x1 && y >= *y0 && y <= *y1)
                    .map(|r| r.0)
                    .unwrap_or("none")
            })
            .collect();
        rooms.sort();
        assert_eq!(
            rooms,
            ["alley", "bedroom", "dining_room", "entrance", "kitchen", "living_room", "office"],
            "{nodes:?}"
        );
    }

    #[test]
    fn bad_nodes_get_one_line_each() {
        let (sx, sy, _) = crate::flat::START;
        let home =
            HomeMap::analyse(flat(), (sx, sy), ProposeParams::default(), Path::new("flat.yaml"))
                .unwrap();
        let node = |id, name: &str, x, y| Node { id, name: name.into(), x: Some(x), y: Some(y) };
        let file = Path::new("g.yaml");
        let err = |nodes| home.connect(nodes, file).unwrap_err().to_string();
        assert_eq!(
            err(vec![node(0, "hall", 1.0, 3.7), node(1, "kitchen", 5.85, 2.5)]),
            "g.yaml: field 'nodes[1]': node 'kitchen' at (5.85, 2.50) is in a wall or furniture"
        );
        assert!(err(vec![node(0, "hall", 1.0, 3.7), node(1, "hall", 2.0, 3.7)])
            .contains("name 'hall' already used"));
        assert!(err(vec![node(0, "hall", 0.3, 3.7)]).contains("too close to a wall"));
        assert!(err(vec![node(0, "out", 40.0, 3.7)]).contains("outside the map"));
        let mut g = flat();
        // close the bathroom door: the bathroom cannot be reached any more
        for x in 0..g.width {
            for y in 0..g.height {
                let (wx, wy) = g.cell_to_world(x, y);
                if (4.25..=5.05).contains(&wx) && (4.3..=4.4).contains(&wy) {
                    let i = g.index(x, y);
                    g.data[i] = 100;
                }
            }
        }
        let home = HomeMap::analyse(g, (sx, sy), ProposeParams::default(), Path::new("flat.yaml"))
            .unwrap();
        let e = home
            .connect(vec![node(0, "hall", 1.0, 3.7), node(1, "bath", 4.4, 5.0)], file)
            .unwrap_err();
        assert!(
            e.to_string().contains("node 'bath' at (4.40, 5.00) cannot be reached from the start"),
            "{e}"
        );
        // a start in a wall is the map's problem
        let e =
            HomeMap::analyse(flat(), (1.0, 5.6), ProposeParams::default(), Path::new("flat.yaml"))
                .err()
                .unwrap();
        assert!(
            e.to_string().starts_with("flat.yaml: the start (1.00, 5.60) is not on drivable floor"),
            "{e}"
        );
    }
}
