//! The travel model's file beside the task buffer: opened at start (a seed file when the
//! robot has learned nothing yet, a corrupt file set aside, never deleted), saved atomically
//! after each change. No ROS: the task planner node opens it here.

use crate::error::{PlanError, Result};
use crate::persist::{atomic_write, create_private_dir};
use crate::travel::TravelModel;
use std::path::{Path, PathBuf};

/// Where the model came from, for the node's log.
#[derive(Debug, Clone, PartialEq)]
pub enum Origin {
    /// What the robot learned before, from this file.
    Learned(PathBuf),
    /// The seed file (e.g. a home's `_travel_times.yaml`), copied on the first save.
    Seed(PathBuf),
    /// Nothing learned: every edge at the prior speed.
    Prior,
}

/// Read a model file (errors name the file).
pub fn read(path: &Path) -> Result<TravelModel> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| PlanError::invalid(&name, format!("cannot read the travel times: {e}")))?;
    TravelModel::from_yaml_str(&text).map_err(|e| PlanError::invalid(&name, e.to_string()))
}

/// The model to plan with: `path` if it exists, else `seed` if it exists and is readable, else the
/// prior at `speed`. The prior speed is always `speed` (the node's `~speed`), whatever the file
/// was learned with. A `path` that cannot be read is moved aside as `<path>.corrupt-<stamp>`
/// and reported in the returned note; a bad seed is reported and skipped.
pub fn open(
    path: &Path,
    seed: Option<&Path>,
    speed: f64,
    stamp: u64,
) -> Result<(TravelModel, Origin, Option<String>)> {
    let mut note = None;
    if path.exists() {
        match read(path) {
            Ok(m) => return Ok((m.with_speed(speed)?, Origin::Learned(path.to_path_buf()), None)),
            Err(e) => {
                let aside = PathBuf::from(format!("{}.corrupt-{stamp}", path.display()));
                std::fs::rename(path, &aside).map_err(|r| {
                    PlanError::invalid(
                        path.display().to_string(),
                        format!("unreadable ({e}) and cannot be moved aside: {r}"),
                    )
                })?;
                note = Some(format!("{e}; kept as {}", aside.display()));
            }
        }
    }
    if let Some(seed) = seed.filter(|s| s.exists()) {
        match read(seed) {
            Ok(m) => return Ok((m.with_speed(speed)?, Origin::Seed(seed.to_path_buf()), note)),
            Err(e) => {
                let n = format!("seed not used: {e}");
                note = Some(note.map_or(n.clone(), |o| format!("{o}; {n}")));
            }
        }
    }
    Ok((TravelModel::prior(speed)?, Origin::Prior, note))
}

/// Save the model atomically (0600: it is the robot's own data, kept with the task buffer).
pub fn save(path: &Path, model: &TravelModel) -> std::io::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty() && !d.exists()) {
        create_private_dir(dir)?;
    }
    atomic_write(path, model.to_yaml().as_bytes(), 0o600)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("considerate-travel-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn learned_then_seed_then_prior_and_a_corrupt_file_is_kept_aside() {
        let d = dir("open");
        let (path, seed) = (d.join("travel_times.yaml"), d.join("seed.yaml"));
        let (m, origin, note) = open(&path, Some(&seed), 0.3, 1).unwrap();
        assert_eq!((origin, m), (Origin::Prior, TravelModel::prior(0.3).unwrap()));
        assert_eq!(note, None, "a home without a seed file is no problem");
        std::fs::write(&seed, "edges: 3").unwrap();
        let (_, origin, note) = open(&path, Some(&seed), 0.3, 1).unwrap();
        assert_eq!(origin, Origin::Prior);
        assert!(note.unwrap().contains("seed not used"));
        let mut learned = TravelModel::prior(0.5).unwrap();
        learned.observe_leg(1, 2, 3.0, 1.0, 12.0, false);
        save(&seed, &learned).unwrap();
        let (m, origin, _) = open(&path, Some(&seed), 0.3, 1).unwrap();
        assert_eq!(origin, Origin::Seed(seed.clone()));
        assert_eq!(m.speed(), 0.3, "the prior speed is the node's");
        assert!((m.edge_seconds(1, 2, 3.0) - 11.0).abs() < 1e-9);
        save(&path, &m).unwrap();
        let (_, origin, note) = open(&path, Some(&seed), 0.3, 1).unwrap();
        assert_eq!((origin, note), (Origin::Learned(path.clone()), None));
        std::fs::write(&path, "speed: [").unwrap();
        let (_, origin, note) = open(&path, Some(&seed), 0.3, 7).unwrap();
        assert_eq!(origin, Origin::Seed(seed.clone()));
        assert!(note.unwrap().contains("corrupt-7"));
        assert!(d.join("travel_times.yaml.corrupt-7").exists(), "kept, not deleted");
    }
}
