//! The nodes' state files (outboxes, id counters) on disk.
use crate::error::{Error, Result};
use std::path::Path;

/// Write a node's state file with the planning core's crash-safe `persist::atomic_write`
/// (temp file, fsync, rename, folder fsync), mode 0600 (it names people); its folder is made
/// private (0700) when missing.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        considerate_planning::persist::create_private_dir(dir).map_err(|err| {
            Error::file(path.display(), format!("cannot create its folder: {err}"))
        })?;
    }
    considerate_planning::persist::atomic_write(path, bytes, 0o600)
        .map_err(|err| Error::file(path.display(), format!("cannot write: {err}")))
}
