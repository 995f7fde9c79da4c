//! The launch files parse in every variant (`roslaunch --nodes`), and the node sets that
//! depend on arguments are the right ones.

use std::process::Command;

use crate::cmd;
use crate::error::{Error, Result};

/// What a variant's node list must show.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Expect {
    /// it parses
    Parses,
    /// one line is exactly this node
    Lists(&'static str),
    /// no line contains any of these
    Lacks(&'static [&'static str]),
    /// some line contains this (an error node the launch file starts on a bad argument)
    Mentions(&'static str),
}

use Expect::*;

/// (launch file, arguments, expectation, what is wrong when it is not met)
pub const VARIANTS: &[(&str, &[&str], Expect, &str)] = &[
    ("sim.launch", &[], Parses, ""),
    ("sim.launch", &["rviz:=false"], Parses, ""),
    (
        "sim.launch",
        &["rviz:=false", "scenario:=scenarios/household_day.yaml", "record:=day.bag"],
        Parses,
        "",
    ),
    (
        "sim.launch",
        &["rviz:=false", "vision:=true"],
        Lists("/sim_cameras"),
        "sim.launch vision:=true starts no sim_cameras",
    ),
    (
        "sim.launch",
        &["rviz:=false"],
        Lacks(&["sim_cameras", "vision_perception"]),
        "sim.launch starts visual perception without vision:=true",
    ),
    (
        "sim.launch",
        &["rviz:=false", "nav_backend:=ros"],
        Lists("/amcl"),
        "sim.launch nav_backend:=ros starts no amcl",
    ),
    (
        "sim.launch",
        &["rviz:=false", "nav_backend:=ros", "mapping:=true"],
        Lists("/slam_gmapping"),
        "sim.launch nav_backend:=ros mapping:=true starts no slam_gmapping",
    ),
    (
        "sim.launch",
        &["rviz:=false", "mapping:=true"],
        Lists("/slam_gmapping"),
        "sim.launch mapping:=true starts no SLAM node (our slam, as slam_gmapping)",
    ),
    (
        "sim.launch",
        &["rviz:=false", "mapping:=true"],
        Lacks(&["/amcl", "/map_server"]),
        "sim.launch mapping:=true still starts the localizer or the map server",
    ),
    (
        "sim.launch",
        &["rviz:=false", "home:=maps/flat", "mapping:=true", "explore:=true", "map_file:=/tmp/x"],
        Lists("/explore"),
        "sim.launch mapping:=true explore:=true starts no explore node",
    ),
    (
        "sim.launch",
        &["rviz:=false", "mapping:=true"],
        Lacks(&["/task_planner", "/graph_markers", "/verbal_perception"]),
        "sim.launch mapping:=true starts nodes that need the home's graph",
    ),
    (
        "sim.launch",
        &["rviz:=false", "nav_backend:=bogus"],
        Mentions("bad_nav_backend"),
        "sim.launch accepts an unknown nav_backend",
    ),
    ("replay.launch", &["bag:=day.bag", "rviz:=false"], Parses, ""),
    ("pepper.launch", &["nav_backend:=considerate"], Parses, ""),
    (
        "pepper.launch",
        &["nav_backend:=considerate", "mapping:=true", "start_driver:=false"],
        Lists("/slam_gmapping"),
        "pepper.launch mapping:=true starts no SLAM node (our slam, as slam_gmapping)",
    ),
    (
        "pepper.launch",
        &["start_driver:=false"],
        Lists("/task_planner"),
        "pepper.launch starts no task planner on the real robot",
    ),
    (
        "pepper.launch",
        &["mapping:=true", "start_driver:=false"],
        Lacks(&["/task_planner"]),
        "pepper.launch mapping:=true starts the task planner without a graph",
    ),
    ("pepper.launch", &["nav_backend:=ros"], Parses, ""),
    ("pepper.launch", &["nav_backend:=ros", "mapping:=true", "start_driver:=false"], Parses, ""),
    ("pepper.launch", &["vision:=false"], Parses, ""),
    ("vision.launch", &[], Parses, ""),
    (
        "pepper.launch",
        &["nav_backend:=bogus"],
        Mentions("bad_nav_backend"),
        "pepper.launch accepts an unknown nav_backend",
    ),
];

/// Whether a node list meets the expectation.
pub fn meets(nodes: &str, expect: Expect) -> bool {
    match expect {
        Parses => true,
        Lists(node) => nodes.lines().any(|l| l == node),
        Lacks(names) => !nodes.lines().any(|l| names.iter().any(|n| l.contains(n))),
        Mentions(text) => nodes.lines().any(|l| l.contains(text)),
    }
}

pub fn run() -> Result<()> {
    for (file, args, expect, wrong) in VARIANTS {
        let nodes = cmd::stdout(
            Command::new("roslaunch").args(["--nodes", "considerate", file]).args(*args),
        )?;
        if !meets(&nodes, *expect) {
            return Err(Error::failed(*wrong));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expectations() {
        let nodes = "/map_server\n/sim_cameras\n/vision_perception\n";
        assert!(meets(nodes, Lists("/sim_cameras")));
        assert!(!meets(nodes, Lists("/sim")));
        assert!(!meets(nodes, Lacks(&["sim_cameras"])));
        assert!(meets("/map_server\n", Lacks(&["sim_cameras", "vision_perception"])));
        assert!(meets("/bad_nav_backend_error\n", Mentions("bad_nav_backend")));
    }

    #[test]
    fn every_check_that_can_fail_says_why() {
        for (file, args, expect, wrong) in VARIANTS {
            assert!(file.ends_with(".launch"));
            assert!(args.iter().all(|a| a.contains(":=")), "{args:?}");
            assert_eq!(*expect == Parses, wrong.is_empty(), "{file} {args:?}");
        }
        // both navigation back-ends, with and without mapping
        for backend in ["considerate", "ros"] {
            let arg = format!("nav_backend:={backend}");
            assert_eq!(
                VARIANTS.iter().filter(|v| v.0 == "pepper.launch" && v.1[0] == arg).count(),
                2
            );
        }
    }
}
