//! The model files the set-up prepares (`cargo xtask fetch-models`, also run by
//! scripts/fetch_models.sh and ./setup.sh) and their expected sha256
//! (src/vision/models.lock.yaml, compiled in, read by `considerate_models_lock`, the same
//! parser the set-up uses): every file is hashed on load, so a truncated or swapped model
//! is refused with a message saying how to fetch it again, never half-run.

use std::path::{Path, PathBuf};

use considerate_models_lock::{Error as LockError, Lock};

use crate::{Error, Result};

pub const LOCK: &str = include_str!("../models.lock.yaml");
pub const ORT_LIBRARY: &str = "libonnxruntime.so.1.31.1";
pub const DETECTOR: &str = "yolov3-tiny.onnx";
pub const KEYPOINTS: &str = "movenet-lightning.onnx";
pub const MULTIPOSE: &str = "movenet-multipose.onnx";
pub const CENTERNET: &str = "centernet.onnx";
pub const CLASS_NAMES: &str = "coco.names";
pub const FETCH_HINT: &str =
    "run scripts/fetch_models.sh (or ./setup.sh) to fetch and convert the models";

/// Default model folder: $CONSIDERATE_MODELS, else ~/.cache/considerate/models.
pub fn default_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("CONSIDERATE_MODELS").filter(|d| !d.is_empty()) {
        return PathBuf::from(d);
    }
    let home = std::env::var_os("HOME").map(PathBuf::from).unwrap_or_else(|| PathBuf::from("."));
    home.join(".cache/considerate/models")
}

/// (name, sha256) pairs of the lock file. It may be a list of entries or a
/// map of name -> entry, at the top or under `files:`.
pub fn expected_hashes(lock: &str) -> Result<Vec<(String, String)>> {
    let lock = Lock::parse(lock).map_err(|e| Error::Models(e.to_string()))?;
    Ok(lock.files.into_iter().map(|e| (e.name, e.sha256)).collect())
}

pub fn sha256_file(path: &Path) -> std::io::Result<String> {
    considerate_models_lock::sha256_file(path)
}

/// The path of `name` in `dir` after checking its sha256 against the lock.
pub fn verified(dir: &Path, name: &str) -> Result<PathBuf> {
    let lock = Lock::parse(LOCK).map_err(|e| Error::Models(e.to_string()))?;
    considerate_models_lock::verify(&lock, dir, name).map_err(|e| {
        Error::Models(match e {
            // the lock itself is compiled in: fetching again cannot help
            LockError::NotListed(_) | LockError::Yaml(_) | LockError::Empty => e.to_string(),
            _ => format!("{e}; {FETCH_HINT}"),
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lock_lists_the_models() {
        let names: Vec<String> =
            expected_hashes(LOCK).unwrap().into_iter().map(|(n, _)| n).collect();
        for n in [ORT_LIBRARY, DETECTOR, KEYPOINTS, MULTIPOSE, CENTERNET, CLASS_NAMES] {
            assert!(names.iter().any(|x| x == n), "{n} missing from the lock: {names:?}");
        }
        assert!(expected_hashes("files: []").is_err());
        let alt = expected_hashes("a.onnx: {sha256: ABC}\n").unwrap();
        assert_eq!(alt, [("a.onnx".to_string(), "abc".to_string())]);
    }

    #[test]
    fn missing_and_corrupt_files_say_how_to_fetch() {
        let dir = tempfile::tempdir().unwrap();
        let e = verified(dir.path(), DETECTOR).unwrap_err().to_string();
        assert!(e.contains("missing") && e.contains("fetch_models.sh"), "{e}");
        std::fs::write(dir.path().join(DETECTOR), b"not a model").unwrap();
        let e = verified(dir.path(), DETECTOR).unwrap_err().to_string();
        assert!(e.contains("sha256") && e.contains("fetch_models.sh"), "{e}");
        assert!(verified(dir.path(), "nope.onnx").unwrap_err().to_string().contains("not listed"));
        assert_eq!(sha256_file(&dir.path().join(DETECTOR)).unwrap().len(), 64);
    }
}
