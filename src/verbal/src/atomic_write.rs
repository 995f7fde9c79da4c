//! The Human database is written with the planning core's crash-safe
//! `atomic_write` (temp file, fsync, rename, folder fsync), mode 0600
//! because it holds personal data.

use crate::error::{Result, VerbalError};
use considerate_planning::persist::atomic_write;
use std::path::Path;

pub fn write_private(path: &Path, bytes: &[u8]) -> Result<()> {
    atomic_write(path, bytes, 0o600).map_err(|e| VerbalError::io(path, e))
}
