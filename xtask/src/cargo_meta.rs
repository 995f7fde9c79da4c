//! What `cargo metadata` says about the workspace: where binaries are built and which
//! binary targets the ROS crate has (the node executables roslaunch starts).

use std::path::PathBuf;
use std::process::Command;

use serde::Deserialize;

use crate::cmd;
use crate::error::{Error, Result};

#[derive(Debug, Deserialize)]
struct Metadata {
    target_directory: PathBuf,
    packages: Vec<Package>,
}

#[derive(Debug, Deserialize)]
struct Package {
    name: String,
    targets: Vec<Target>,
}

#[derive(Debug, Deserialize)]
struct Target {
    name: String,
    kind: Vec<String>,
}

/// The target folder and the names of `package`'s binaries.
#[derive(Debug, PartialEq)]
pub struct Binaries {
    pub target_dir: PathBuf,
    pub names: Vec<String>,
}

pub fn binaries(package: &str) -> Result<Binaries> {
    let json = cmd::stdout(Command::new("cargo").args([
        "metadata",
        "--format-version",
        "1",
        "--no-deps",
    ]))?;
    parse(&json, package)
}

fn parse(json: &str, package: &str) -> Result<Binaries> {
    let m: Metadata = serde_json::from_str(json).map_err(|e| Error::parse("cargo metadata", e))?;
    let p = m.packages.iter().find(|p| p.name == package).ok_or_else(|| {
        Error::failed(format!("cargo metadata: no package {package} in the workspace"))
    })?;
    let names = p
        .targets
        .iter()
        .filter(|t| t.kind.iter().any(|k| k == "bin"))
        .map(|t| t.name.clone())
        .collect();
    Ok(Binaries { target_dir: m.target_directory, names })
}

#[cfg(test)]
mod tests {
    use super::*;

    const JSON: &str = r#"{"packages": [
        {"name": "considerate_ros", "version": "0.1.0", "targets": [
            {"name": "considerate_ros", "kind": ["lib"], "src_path": "src/lib.rs"},
            {"name": "map_server", "kind": ["bin"], "src_path": "src/bin/map_server.rs"},
            {"name": "junit", "kind": ["test"], "src_path": "tests/junit.rs"},
            {"name": "navigator", "kind": ["bin"], "src_path": "src/bin/navigator.rs"}]},
        {"name": "xtask", "targets": [{"name": "xtask", "kind": ["bin"]}]}],
        "target_directory": "/w/target", "version": 1}"#;

    #[test]
    fn binaries_by_target_kind() {
        let b = parse(JSON, "considerate_ros").unwrap();
        assert_eq!(b.target_dir, PathBuf::from("/w/target"));
        assert_eq!(b.names, ["map_server", "navigator"]);
        assert!(parse(JSON, "nope").unwrap_err().to_string().contains("no package nope"));
        assert!(parse("{", "x").is_err());
    }
}
