//! One run at a time per cache folder: an exclusive flock(2) on a file in it, held until
//! the value is dropped (or the process ends).

use std::os::unix::io::AsRawFd;
use std::path::Path;

use crate::error::{Error, Result};

pub struct FileLock {
    _held: std::fs::File,
}

impl FileLock {
    pub fn exclusive(path: &Path) -> Result<FileLock> {
        let f = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(path)
            .map_err(Error::io(path))?;
        // SAFETY: flock on a descriptor we own; it blocks until the other run lets go
        if unsafe { libc::flock(f.as_raw_fd(), libc::LOCK_EX) } != 0 {
            return Err(Error::Io {
                path: path.to_path_buf(),
                source: std::io::Error::last_os_error(),
            });
        }
        Ok(FileLock { _held: f })
    }
}
