//! The model cache's manifest.yaml (the lock's entries with the cached files' own sha256
//! and size) and the comparison with the committed lock, or, after a deliberate change of a
//! pinned package or converter, the lock rewritten from the cache. The lock names the files
//! and keeps their sources and licences.

use std::path::Path;

use considerate_models_lock::{sha256_file, Entry, Lock};

use crate::error::{Error, Result};

const MANIFEST_HEADER: &str =
    "# Perception model files in this folder, written by `cargo xtask fetch-models`.\n\
# Same entries as src/vision/models.lock.yaml in the repository.\n";

/// Writes the manifest; every file must match the lock (each difference is printed).
pub fn check(cache: &Path, lock: &Lock, lock_path: &Path) -> Result<()> {
    let actual = write_manifest(cache, lock)?;
    let bad = actual.differences(lock);
    for m in &bad {
        let (want_sha, want_size) = match &m.want {
            Some((s, size)) => (s.clone(), size.map_or("none".into(), |n| n.to_string())),
            None => ("no entry".into(), "none".into()),
        };
        eprintln!(
            "fetch_models: ERROR: {}: sha256 {} size {}, lock has {want_sha} size {want_size}",
            m.name, m.got.0, m.got.1
        );
    }
    if !bad.is_empty() {
        return Err(Error::failed(format!("the cache does not match {}", lock_path.display())));
    }
    Ok(())
}

/// Writes the manifest and the lock from the cache, the lock's header comment kept.
pub fn rewrite_lock(cache: &Path, lock: &Lock, lock_path: &Path) -> Result<()> {
    let actual = write_manifest(cache, lock)?;
    let text = std::fs::read_to_string(lock_path).map_err(Error::io(lock_path))?;
    write(lock_path, &actual.render(&comment_header(&text)))
}

/// The lock's entries as the cache has them, also written to CACHE/manifest.yaml.
fn write_manifest(cache: &Path, lock: &Lock) -> Result<Lock> {
    let mut files = Vec::new();
    for e in &lock.files {
        let path = cache.join(&e.name);
        let meta = std::fs::metadata(&path)
            .map_err(|_| Error::failed(format!("{} missing", path.display())))?;
        let sha256 = sha256_file(&path).map_err(Error::io(&path))?;
        files.push(Entry { sha256, size: Some(meta.len()), ..e.clone() });
    }
    let actual = Lock { files };
    write(&cache.join("manifest.yaml"), &actual.render(MANIFEST_HEADER))?;
    Ok(actual)
}

/// The comment lines a lock starts with.
fn comment_header(text: &str) -> String {
    text.lines().take_while(|l| l.starts_with('#')).map(|l| format!("{l}\n")).collect()
}

/// Written whole or not at all: a temporary file renamed over the old one.
fn write(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("yaml.tmp");
    std::fs::write(&tmp, text).map_err(Error::io(&tmp))?;
    std::fs::rename(&tmp, path).map_err(Error::io(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cache_against_the_lock() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("a.onnx"), b"").unwrap();
        let empty = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";
        let lock_text = format!("# header\nfiles:\n  - name: a.onnx\n    sha256: {empty}\n    size: 0\n    source: \"s\"\n");
        let lock_path = d.path().join("models.lock.yaml");
        std::fs::write(&lock_path, &lock_text).unwrap();
        let lock = Lock::parse(&lock_text).unwrap();
        check(d.path(), &lock, &lock_path).unwrap();
        let manifest = std::fs::read_to_string(d.path().join("manifest.yaml")).unwrap();
        assert!(
            manifest.starts_with("# Perception model files") && manifest.contains("source: \"s\"")
        );

        std::fs::write(d.path().join("a.onnx"), b"new bytes").unwrap();
        assert!(check(d.path(), &lock, &lock_path)
            .unwrap_err()
            .to_string()
            .contains("does not match"));
        rewrite_lock(d.path(), &lock, &lock_path).unwrap();
        let rewritten = std::fs::read_to_string(&lock_path).unwrap();
        assert!(
            rewritten.starts_with("# header\nfiles:\n") && rewritten.contains("size: 9"),
            "{rewritten}"
        );
        check(d.path(), &Lock::parse(&rewritten).unwrap(), &lock_path).unwrap();
    }
}
