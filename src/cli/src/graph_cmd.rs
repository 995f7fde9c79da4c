//! `considerate graph`: the places that matter, proposed from a saved map (rooms by
//! segmentation, one node per room, edges through the doorways measured by A*), or a
//! person's edited nodes checked against the map and joined up again.
//!
//!     considerate graph MAP.yaml [--out PREFIX] [--nodes GRAPH.yaml] [--start X,Y[,YAW]]
//!                      [--robot-radius M] [--min-room-area M2] [--png FILE]
//!
//! Writes PREFIX_graph.yaml and PREFIX_rooms.yaml (PREFIX: the map's path without `.yaml`),
//! and PREFIX_start.yaml when there is none yet (the start pose: `--start`, else the map
//! frame's origin, where SLAM began).
use crate::args::Args;
use crate::error::{CliError, Result};
use considerate_map::graph::{Graph, Node};
use considerate_map::propose::{read_start_file, rooms_yaml, start_yaml, HomeMap, ProposeParams};
use std::path::{Path, PathBuf};

const VALUED: &[&str] =
    &["--out", "--nodes", "--start", "--robot-radius", "--min-room-area", "--png"];

fn parse_start(s: &str) -> Result<(f64, f64, f64)> {
    let v: Vec<f64> =
        s.split(',').map(|p| p.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| {
            CliError::usage(format!("--start {s:?}: X,Y or X,Y,YAW in metres and radians expected"))
        })?;
    match v[..] {
        [x, y] if x.is_finite() && y.is_finite() => Ok((x, y, 0.0)),
        [x, y, a] if x.is_finite() && y.is_finite() && a.is_finite() => Ok((x, y, a)),
        _ => Err(CliError::usage(format!("--start {s:?}: X,Y or X,Y,YAW expected"))),
    }
}

fn read_nodes(path: &Path) -> Result<Vec<Node>> {
    let text = std::fs::read_to_string(path).map_err(|e| CliError::file(path.display(), e))?;
    let g: Graph = serde_yaml_ng::from_str(&text)
        .map_err(|e| CliError::file(path.display(), format!("not a valid graph: {e}")))?;
    Ok(g.nodes)
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text)
        .map_err(|e| CliError::file(path.display(), format!("cannot write: {e}")))
}

pub fn run(argv: &[String]) -> Result<()> {
    let (map, rest) = match argv.split_first() {
        Some((m, rest)) if !m.starts_with("--") => (PathBuf::from(m), rest),
        _ => {
            return Err(CliError::usage(
                "graph needs a map file: considerate graph MAP.yaml [options]",
            ))
        }
    };
    let a = Args::parse(rest, VALUED, &[])?;
    let prefix = match a.string("--out") {
        Some(p) => PathBuf::from(p),
        None => map.with_extension(""),
    };
    let with = |suffix: &str| PathBuf::from(format!("{}{suffix}", prefix.display()));
    let (graph_file, rooms_file, start_file) =
        (with("_graph.yaml"), with("_rooms.yaml"), with("_start.yaml"));
    let start = match a.string("--start") {
        Some(s) => Some(parse_start(s)?),
        None => read_start_file(&start_file).map_err(|e| CliError::Output(e.to_string()))?,
    };
    let d = ProposeParams::default();
    let mut params = ProposeParams { robot_radius: a.get("--robot-radius", d.robot_radius)?, ..d };
    params.segment.min_room_area = a.get("--min-room-area", params.segment.min_room_area)?;
    if !(params.robot_radius > 0.0 && params.segment.min_room_area > 0.0) {
        return Err(CliError::usage("--robot-radius and --min-room-area must be > 0"));
    }

    let (_, grid) = considerate_map::load_map(&map).map_err(|e| CliError::Output(e.to_string()))?;
    let (sx, sy, syaw) = start.unwrap_or((0.0, 0.0, 0.0));
    let home = HomeMap::analyse(grid, (sx, sy), params, &map)
        .map_err(|e| CliError::Output(e.to_string()))?;
    let (nodes, notes, source) = match a.string("--nodes") {
        Some(f) => (read_nodes(Path::new(f))?, vec![], f.to_string()),
        None => {
            let (n, notes) = home.propose_nodes();
            (n, notes, "proposed".to_string())
        }
    };
    let checked_as = a.string("--nodes").map(PathBuf::from).unwrap_or(graph_file.clone());
    let graph = home.connect(nodes, &checked_as).map_err(|e| CliError::Output(e.to_string()))?;
    let rooms = home.outlines(&graph);
    let map_name = map.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    write(
        &graph_file,
        &graph.to_yaml(&format!(
            "The places of the home mapped in {map_name} ({source} nodes), written by `considerate graph`.\n\
             Rename and move nodes here (or live in rviz: `rosrun considerate graph_editor`), then run\n\
             `considerate graph {map_name} --nodes THIS_FILE` to check them and measure the edges again.\n\
             Node x, y: metres in the map frame. Edge length: the drivable path (A*, obstacles\n\
             inflated by the robot's radius {:.3} m).",
            home_radius(&a)?
        )),
    )?;
    write(
        &rooms_file,
        &rooms_yaml(
            &rooms,
            &format!(
                "Room outlines of the home mapped in {map_name} (map frame, metres; up to the middle of\n\
                 their walls), by room segmentation in `considerate graph`; nodes: graph node ids inside."
            ),
        ),
    )?;
    if !start_file.exists() {
        write(
            &start_file,
            &start_yaml(sx, sy, syaw, "Where the robot starts in this home's map (amcl's names): where mapping began\nunless set otherwise; written by `considerate graph`."),
        )?;
    }
    for n in &notes {
        println!("note: {n}");
    }
    for r in &rooms {
        let ids: Vec<String> = r.nodes.iter().map(i64::to_string).collect();
        println!("room {:<16} {:6.1} m²  nodes [{}]", r.name, r.area, ids.join(", "));
    }
    for e in &graph.edges {
        let name = |id| graph.node(id).map(|n| n.name.as_str()).unwrap_or("?");
        println!("edge {:>16} -- {:<16} {:6.2} m", name(e.from), name(e.to), e.length);
    }
    println!("wrote {} and {}", graph_file.display(), rooms_file.display());
    if let Some(png) = a.string("--png") {
        crate::plot::home_picture(Path::new(png), &home, &graph)?;
        println!("wrote {png}");
    }
    Ok(())
}

fn home_radius(a: &Args) -> Result<f64> {
    a.get("--robot-radius", ProposeParams::default().robot_radius)
}
