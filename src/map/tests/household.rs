//! The committed maps/ files are exactly what the generator produces, load back through the
//! map_server-compatible loader, and the bad-input fixtures in test/bad give one clear line.
use considerate_map::{flat, graph, household, inflate, load_map, Mode};
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

#[test]
fn committed_maps_match_the_generator() {
    let h = household::generate().unwrap();
    let maps = repo().join("maps");
    let read =
        |name: &str| std::fs::read(maps.join(name)).unwrap_or_else(|e| panic!("maps/{name}: {e}"));
    assert!(
        read(household::MAP_PGM_NAME) == h.pgm,
        "maps/household.pgm is stale: run `cargo run -p considerate_map -- generate maps`"
    );
    assert_eq!(String::from_utf8(read(household::MAP_YAML_NAME)).unwrap(), h.yaml);
    assert_eq!(String::from_utf8(read(household::GRAPH_NAME)).unwrap(), h.graph_yaml);
    assert_eq!(String::from_utf8(read(household::ROOMS_NAME)).unwrap(), h.rooms_yaml);
    assert_eq!(String::from_utf8(read(household::START_NAME)).unwrap(), h.start_yaml);
    let f = flat::generate().unwrap();
    assert!(read(flat::MAP_PGM_NAME) == f.pgm, "maps/flat.pgm is stale: regenerate");
    assert_eq!(String::from_utf8(read(flat::MAP_YAML_NAME)).unwrap(), f.yaml);
    assert_eq!(String::from_utf8(read(flat::START_NAME)).unwrap(), f.start_yaml);
    assert_eq!(String::from_utf8(read(flat::TRUE_ROOMS_NAME)).unwrap(), f.true_rooms_yaml);
}

#[test]
fn generator_binary_writes_the_same_files() {
    let dir = std::env::temp_dir().join(format!("considerate_map_gen_{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_considerate_map"))
        .arg("generate")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for name in [
        household::MAP_PGM_NAME,
        household::MAP_YAML_NAME,
        household::GRAPH_NAME,
        household::ROOMS_NAME,
        household::START_NAME,
        flat::MAP_PGM_NAME,
        flat::MAP_YAML_NAME,
        flat::START_NAME,
        flat::TRUE_ROOMS_NAME,
    ] {
        assert_eq!(
            std::fs::read(dir.join(name)).unwrap(),
            std::fs::read(repo().join("maps").join(name)).unwrap(),
            "{name}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn household_map_has_thesis_dimensions_and_fig_4_7_topology() {
    let (meta, grid) = load_map(&repo().join("maps/household.yaml")).unwrap();
    assert_eq!(meta.mode, Mode::Trinary);
    assert_eq!(grid.resolution, 0.05);
    // 6.8 m x 11.8 m house plus 0.5 m of unknown around it
    assert_eq!((grid.width, grid.height), (156, 256));
    // house corners are walls, the margin is unknown, the rooms are free
    assert_eq!(grid.get(10, 10), Some(100));
    assert_eq!(grid.get(0, 0), Some(-1));
    let (cx, cy) = grid.world_to_cell(3.0, 7.35).unwrap();
    assert_eq!(grid.get(cx as i64, cy as i64), Some(0));
    let g = graph::load_graph(&repo().join("maps/household_graph.yaml")).unwrap();
    assert_eq!(g.nodes.len(), 9);
    let mut pairs: Vec<(i64, i64)> =
        g.edges.iter().map(|e| (e.from.min(e.to), e.from.max(e.to))).collect();
    pairs.sort();
    assert_eq!(pairs, household::EDGES.to_vec());
    for (_, name, _, _) in household::NODES {
        assert!(g.nodes.iter().any(|n| n.name == name), "{name} missing");
    }
    // every edge is at least the straight-line distance and drivable
    let free = inflate::traversable(&grid, household::ROBOT_RADIUS);
    for e in &g.edges {
        let (a, b) = (g.node(e.from).unwrap(), g.node(e.to).unwrap());
        let straight =
            ((a.x.unwrap() - b.x.unwrap()).powi(2) + (a.y.unwrap() - b.y.unwrap()).powi(2)).sqrt();
        assert!(
            e.length + 0.01 >= straight,
            "{} -- {}: {} < {}",
            a.name,
            b.name,
            e.length,
            straight
        );
        let l = household::path_length(
            &grid,
            &free,
            (a.x.unwrap(), a.y.unwrap()),
            (b.x.unwrap(), b.y.unwrap()),
        )
        .unwrap();
        assert!((l - e.length).abs() < 0.006, "{} -- {}: {l} vs {}", a.name, b.name, e.length);
    }
    // the office reaches the bedroom only through the alley: longer than the straight line
    let e01 = g.edges.iter().find(|e| (e.from, e.to) == (0, 1)).unwrap();
    assert!(e01.length > 4.0);
}

fn check(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_considerate_map"))
        .args(args)
        .current_dir(repo())
        .output()
        .unwrap();
    (out.status.success(), String::from_utf8(out.stderr).unwrap())
}

#[test]
fn bad_inputs_give_one_clear_line() {
    let cases = [
        (
            "check-map",
            "test/bad/missing_image.yaml",
            "field 'image': cannot read 'test/bad/does_not_exist.pgm'",
        ),
        ("check-map", "test/bad/no_image_field.yaml", "field 'image': missing"),
        (
            "check-map",
            "test/bad/bad_resolution.yaml",
            "field 'resolution': must be a positive number",
        ),
        (
            "check-map",
            "test/bad/unreadable_pgm.yaml",
            "field 'image': 'test/bad/not_a_pgm.pgm': not a PGM/PPM image",
        ),
        ("check-map", "test/bad/nope.yaml", "test/bad/nope.yaml: cannot read map YAML"),
        (
            "check-graph",
            "test/bad/unknown_node_graph.yaml",
            "field 'edges[1].to': unknown node id 9",
        ),
    ];
    for (cmd, file, want) in cases {
        let (ok, err) = check(&[cmd, file]);
        assert!(!ok, "{file} accepted");
        assert_eq!(err.lines().count(), 1, "{file}: {err}");
        assert!(err.contains(file) && err.contains(want), "{file}: got {err:?}, want {want:?}");
    }
    let (ok, err) = check(&["check-map", "maps/household.yaml"]);
    assert!(ok, "{err}");
}
