//! Where things are: the checkout, the model cache, private temporary folders.

use std::ffi::CString;
use std::os::unix::ffi::{OsStrExt, OsStringExt};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// The checkout: the folder above xtask's own manifest. `cargo run` tells us at run time
/// (a binary copied with its checkout still finds the right one); the compile-time value
/// is the fall-back.
pub fn repo_root() -> PathBuf {
    let manifest = std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")));
    manifest.parent().map(Path::to_path_buf).unwrap_or(manifest)
}

/// The model cache: $CONSIDERATE_MODELS, else ~/.cache/considerate/models (as the vision
/// crate's `models::default_dir`).
pub fn models_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("CONSIDERATE_MODELS").filter(|d| !d.is_empty()) {
        return PathBuf::from(d);
    }
    home().join(".cache/considerate/models")
}

pub fn home() -> PathBuf {
    std::env::var_os("HOME").map(PathBuf::from).unwrap_or_else(|| PathBuf::from("."))
}

/// A folder removed (with everything in it) when this value is dropped.
pub struct TempDir(PathBuf);

impl TempDir {
    /// A new private folder `PREFIX.XXXXXX` in `parent` (mkdtemp: 0700, a name nobody else has).
    pub fn new_in(parent: &Path, prefix: &str) -> Result<TempDir> {
        Ok(TempDir(make_temp_dir(parent, prefix)?))
    }

    /// The same in $TMPDIR (else /tmp).
    pub fn new(prefix: &str) -> Result<TempDir> {
        TempDir::new_in(&tmp_dir(), prefix)
    }

    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        // best effort on the way out: a folder that cannot be removed is left in /tmp
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

pub fn tmp_dir() -> PathBuf {
    std::env::var_os("TMPDIR")
        .filter(|d| !d.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| "/tmp".into())
}

/// A folder that stays: `PREFIX.XXXXXX` in `parent`, made by mkdtemp(3).
pub fn make_temp_dir(parent: &Path, prefix: &str) -> Result<PathBuf> {
    let template = parent.join(format!("{prefix}.XXXXXX"));
    let c = CString::new(template.as_os_str().as_bytes())
        .map_err(|_| Error::failed(format!("{}: a path with a NUL byte", template.display())))?;
    let mut bytes = c.into_bytes_with_nul();
    // SAFETY: a writable, NUL-terminated template that mkdtemp fills in place
    let made = unsafe { libc::mkdtemp(bytes.as_mut_ptr().cast()) };
    if made.is_null() {
        return Err(Error::Io { path: template, source: std::io::Error::last_os_error() });
    }
    bytes.pop();
    Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

/// `path` made absolute against the current folder (for arguments, before xtask changes
/// to the checkout).
pub fn absolute(path: &Path) -> PathBuf {
    if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir().map(|d| d.join(path)).unwrap_or_else(|_| path.to_path_buf())
    }
}

/// The relative path that leads from folder `from` to `to` (both absolute), as a relative
/// symbolic link in `from` needs it.
pub fn relative(from: &Path, to: &Path) -> PathBuf {
    let f: Vec<_> = from.components().collect();
    let t: Vec<_> = to.components().collect();
    let common = f.iter().zip(&t).take_while(|(a, b)| a == b).count();
    let mut out = PathBuf::new();
    for _ in common..f.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_climb_then_descend() {
        let r = relative(
            Path::new("/w/catkin_ws/src/considerate/bin"),
            Path::new("/w/target/debug/map_server"),
        );
        assert_eq!(r, Path::new("../../../../target/debug/map_server"));
        assert_eq!(relative(Path::new("/a/b"), Path::new("/a/b/c")), Path::new("c"));
        assert_eq!(relative(Path::new("/a/b"), Path::new("/x")), Path::new("../../x"));
    }

    #[test]
    fn temp_dirs_are_private_and_go_away() {
        let p = {
            let d = TempDir::new("xtask-test").unwrap();
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(d.path()).unwrap().permissions().mode() & 0o777;
            assert_eq!(mode, 0o700);
            std::fs::write(d.path().join("f"), "x").unwrap();
            d.path().to_path_buf()
        };
        assert!(!p.exists());
    }
}
