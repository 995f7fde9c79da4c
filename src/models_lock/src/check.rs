use std::io::Read;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use crate::{Error, Lock, Result};

/// The sha256 of a file, lower-case hex.
pub fn sha256_file(path: &Path) -> std::io::Result<String> {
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
pub fn verify(lock: &Lock, dir: &Path, name: &str) -> Result<PathBuf> {
    let want = &lock.get(name).ok_or_else(|| Error::NotListed(name.to_string()))?.sha256;
    let path = dir.join(name);
    if !path.exists() {
        return Err(Error::Missing(path));
    }
    let got =
        sha256_file(&path).map_err(|source| Error::Unreadable { path: path.clone(), source })?;
    if &got != want {
        return Err(Error::Mismatch { path, got, want: want.clone() });
    }
    Ok(path)
}

/// How a file differs from its lock entry (sha256 or size), for the cache check.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mismatch {
    pub name: String,
    pub got: (String, u64),
    /// None when the lock has no such entry
    pub want: Option<(String, Option<u64>)>,
}

impl Lock {
    /// Every entry of `self` (the files as they are) that differs from `want` (the lock).
    pub fn differences(&self, want: &Lock) -> Vec<Mismatch> {
        self.files
            .iter()
            .filter_map(|e| {
                let w = want.get(&e.name);
                let same = w.is_some_and(|w| w.sha256 == e.sha256 && w.size == e.size);
                (!same).then(|| Mismatch {
                    name: e.name.clone(),
                    got: (e.sha256.clone(), e.size.unwrap_or(0)),
                    want: w.map(|w| (w.sha256.clone(), w.size)),
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EMPTY_SHA: &str = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";

    #[test]
    fn verify_names_what_is_wrong() {
        let dir = tempfile::tempdir().unwrap();
        let lock = Lock::parse(&format!("files:\n  - name: m\n    sha256: {EMPTY_SHA}\n")).unwrap();
        assert!(matches!(verify(&lock, dir.path(), "m"), Err(Error::Missing(_))));
        assert!(matches!(verify(&lock, dir.path(), "x"), Err(Error::NotListed(_))));
        std::fs::write(dir.path().join("m"), b"not empty").unwrap();
        let e = verify(&lock, dir.path(), "m").unwrap_err();
        assert!(matches!(e, Error::Mismatch { .. }) && e.to_string().contains("sha256"), "{e}");
        std::fs::write(dir.path().join("m"), b"").unwrap();
        assert_eq!(verify(&lock, dir.path(), "m").unwrap(), dir.path().join("m"));
    }

    #[test]
    fn differences_compare_hash_and_size() {
        let want = Lock::parse(
            "files:\n  - {name: a, sha256: aa, size: 1}\n  - {name: b, sha256: bb, size: 2}\n",
        )
        .unwrap();
        let got = Lock::parse("files:\n  - {name: a, sha256: aa, size: 1}\n  - {name: b, sha256: bb, size: 3}\n  - {name: c, sha256: cc, size: 4}\n").unwrap();
        let d = got.differences(&want);
        assert_eq!(d.iter().map(|m| m.name.as_str()).collect::<Vec<_>>(), ["b", "c"]);
        assert_eq!(d[0].want, Some(("bb".to_string(), Some(2))));
        assert_eq!(d[1].want, None);
    }
}
