//! The model files the set-up prepares (scripts/fetch_models.sh) and their
//! expected sha256 (src/vision/models.lock.yaml, compiled in): every file is
//! hashed on load, so a truncated or swapped model is refused with a message
//! saying how to fetch it again, never half-run.

use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

pub const LOCK: &str = include_str!("../models.lock.yaml");
pub const ORT_LIBRARY: &str = "libonnxruntime.so.1.31.1";
pub const DETECTOR: &str = "yolov3-tiny.onnx";
pub const KEYPOINTS: &str = "movenet-lightning.onnx";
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
pub fn expected_hashes(lock: &str) -> Result<Vec<(String, String)>, String> {
    let v: serde_yaml_ng::Value =
        serde_yaml_ng::from_str(lock).map_err(|e| format!("models.lock.yaml: {e}"))?;
    let v = v.get("files").cloned().unwrap_or(v);
    let mut out = Vec::new();
    let entry = |name: Option<&str>, e: &serde_yaml_ng::Value, out: &mut Vec<(String, String)>| {
        let name = name.or_else(|| {
            e.get("name")
                .and_then(|n| n.as_str())
                .or_else(|| e.get("file").and_then(|n| n.as_str()))
        });
        if let (Some(n), Some(h)) = (name, e.get("sha256").and_then(|h| h.as_str())) {
            out.push((n.to_string(), h.to_ascii_lowercase()));
        }
    };
    match &v {
        serde_yaml_ng::Value::Sequence(s) => s.iter().for_each(|e| entry(None, e, &mut out)),
        serde_yaml_ng::Value::Mapping(m) => {
            m.iter().for_each(|(k, e)| entry(k.as_str(), e, &mut out))
        }
        _ => {}
    }
    if out.is_empty() {
        return Err("models.lock.yaml lists no files with a sha256".into());
    }
    Ok(out)
}

pub fn sha256_file(path: &Path) -> std::io::Result<String> {
    use std::io::Read;
    let mut f = std::fs::File::open(path)?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = f.read(&mut buf)?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// The path of `name` in `dir` after checking its sha256 against the lock.
pub fn verified(dir: &Path, name: &str) -> Result<PathBuf, String> {
    let expected = expected_hashes(LOCK)?;
    let want = expected
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, h)| h.clone())
        .ok_or_else(|| format!("{name}: not listed in models.lock.yaml"))?;
    let path = dir.join(name);
    if !path.exists() {
        return Err(format!("{}: model file missing; {FETCH_HINT}", path.display()));
    }
    let got = sha256_file(&path)
        .map_err(|e| format!("{}: cannot read: {e}; {FETCH_HINT}", path.display()))?;
    if got != want {
        return Err(format!("{}: sha256 {got} is not the expected {want} (corrupt or a different version); {FETCH_HINT}", path.display()));
    }
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lock_lists_the_models() {
        let names: Vec<String> =
            expected_hashes(LOCK).unwrap().into_iter().map(|(n, _)| n).collect();
        for n in [ORT_LIBRARY, DETECTOR, KEYPOINTS, CLASS_NAMES] {
            assert!(names.iter().any(|x| x == n), "{n} missing from the lock: {names:?}");
        }
        assert!(expected_hashes("files: []").is_err());
        let alt = expected_hashes("a.onnx: {sha256: ABC}\n").unwrap();
        assert_eq!(alt, [("a.onnx".to_string(), "abc".to_string())]);
    }

    #[test]
    fn missing_and_corrupt_files_say_how_to_fetch() {
        let dir = tempfile::tempdir().unwrap();
        let e = verified(dir.path(), DETECTOR).unwrap_err();
        assert!(e.contains("missing") && e.contains("fetch_models.sh"), "{e}");
        std::fs::write(dir.path().join(DETECTOR), b"not a model").unwrap();
        let e = verified(dir.path(), DETECTOR).unwrap_err();
        assert!(e.contains("sha256") && e.contains("fetch_models.sh"), "{e}");
        assert!(verified(dir.path(), "nope.onnx").unwrap_err().contains("not listed"));
        assert_eq!(sha256_file(&dir.path().join(DETECTOR)).unwrap().len(), 64);
    }
}
