//! Replace a file so that a reader (or a crash) sees the old content or the
//! new, never half of it: write a temporary file in the same folder, fsync
//! it, rename it over the target, fsync the folder. The file is created
//! with mode 0600 because the Human database holds personal data.

use crate::error::{Result, VerbalError};
use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

pub fn write_private(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path.file_name().ok_or_else(|| VerbalError::io(path, "not a file path"))?;
    // Unique per process and per call, so concurrent saves never share one.
    static SAVES: AtomicU64 = AtomicU64::new(0);
    let n = SAVES.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!(".{}.tmp.{}.{n}", name.to_string_lossy(), std::process::id()));
    let result = write_then_rename(&tmp, path, dir, bytes);
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

fn write_then_rename(tmp: &Path, path: &Path, dir: &Path, bytes: &[u8]) -> Result<()> {
    let mut options = OpenOptions::new();
    options.write(true).create(true).truncate(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.mode(0o600);
    }
    let mut file = options.open(tmp).map_err(|e| VerbalError::io(tmp, e))?;
    // A leftover temporary file from an earlier run keeps its old mode: set it.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        file.set_permissions(fs::Permissions::from_mode(0o600)).map_err(|e| VerbalError::io(tmp, e))?;
    }
    file.write_all(bytes).map_err(|e| VerbalError::io(tmp, e))?;
    file.sync_all().map_err(|e| VerbalError::io(tmp, e))?;
    drop(file);
    fs::rename(tmp, path).map_err(|e| VerbalError::io(path, e))?;
    // Make the rename itself durable; some file systems refuse to open a
    // folder for syncing, which is not worth failing the write for.
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(())
}
