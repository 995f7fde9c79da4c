//! `considerate_map`: generate the household map and graph, or check map / graph files.
//!
//!     considerate_map generate [DIR]      write household.{pgm,yaml}, household_graph.yaml,
//!                                         household_rooms.yaml, household_start.yaml and the
//!                                         flat's world (flat.{pgm,yaml}, flat_start.yaml,
//!                                         flat_true_rooms.yaml) into DIR (default: maps)
//!     considerate_map check-map FILE.yaml load a map_server map and print its size
//!     considerate_map check-graph FILE    load and validate a graph YAML
//!
//! Errors: one line on stderr naming file, field and problem; exit status 1 (2 for usage).
use considerate_map::{flat, graph, household, load_map, MapError};
use std::path::Path;
use std::process::ExitCode;

const USAGE: &str =
    "usage: considerate_map generate [DIR] | check-map MAP.yaml | check-graph GRAPH.yaml";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["generate"] => generate(Path::new("maps")),
        ["generate", dir] => generate(Path::new(dir)),
        ["check-map", file] => load_map(Path::new(file)).map(|(meta, g)| {
            println!(
                "{file}: {} x {} cells at {} m, origin {:?}, {} free, {} occupied, {} unknown ({:?})",
                g.width, g.height, g.resolution, g.origin, g.count(0), g.count(100), g.count(-1), meta.mode
            )
        }),
        ["check-graph", file] => graph::load_graph(Path::new(file))
            .map(|g| println!("{file}: {} nodes, {} edges", g.nodes.len(), g.edges.len())),
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("considerate_map: {e}");
            ExitCode::FAILURE
        }
    }
}

fn generate(dir: &Path) -> Result<(), MapError> {
    let h = household::generate()?;
    let f = flat::generate()?;
    let cannot = |e: std::io::Error| MapError::file(dir, format!("cannot write: {e}"));
    household::write(dir, &h).map_err(cannot)?;
    flat::write(dir, &f).map_err(cannot)?;
    for e in &h.graph.edges {
        let name = |id| &h.graph.node(id).unwrap().name;
        println!("{:>16} -- {:<16} {:6.2} m", name(e.from), name(e.to), e.length);
    }
    println!(
        "wrote {}/{{{}, {}, {}, {}, {}}} and {{{}, {}, {}, {}}}",
        dir.display(),
        household::MAP_PGM_NAME,
        household::MAP_YAML_NAME,
        household::GRAPH_NAME,
        household::ROOMS_NAME,
        household::START_NAME,
        flat::MAP_PGM_NAME,
        flat::MAP_YAML_NAME,
        flat::START_NAME,
        flat::TRUE_ROOMS_NAME
    );
    Ok(())
}
