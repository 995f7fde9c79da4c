//! Instruction ids that never repeat, across restarts too: the perception nodes and the
//! outbox hand them out, the task planner refuses a repeated one.
use crate::error::{Error, Result};
use crate::state_file::write_atomic;
use std::path::PathBuf;

/// Ids seeded from the wall clock (4 per second since 2023-11-14, so a restart starts
/// above anything a run could have handed out at up to 4 ids/s on average) and, when a
/// state file is given, also above the last id handed out before (written before the id
/// is used). Fits an int32 until 2040.
#[derive(Debug)]
pub struct PersistentIds {
    next: i64,
    file: Option<PathBuf>,
}

pub const ID_EPOCH_S: u64 = 1_700_000_000;
pub const IDS_PER_SECOND: i64 = 4;

impl PersistentIds {
    /// `unix_s`: the current time in seconds since 1970.
    pub fn open(file: Option<PathBuf>, unix_s: u64) -> Result<PersistentIds> {
        let from_clock = (unix_s.saturating_sub(ID_EPOCH_S) as i64) * IDS_PER_SECOND + 1;
        let stored = match &file {
            Some(f) if f.exists() => {
                let text = std::fs::read_to_string(f)
                    .map_err(|e| Error::file(f.display(), format!("cannot read: {e}")))?;
                let v: i64 = text.trim().parse().map_err(|_| {
                    Error::file(
                        f.display(),
                        format!("{:?} is not the next instruction id", text.trim()),
                    )
                })?;
                v
            }
            _ => 0,
        };
        Ok(PersistentIds { next: from_clock.max(stored).max(1), file })
    }

    pub fn peek(&self) -> i64 {
        self.next
    }

    /// Reserve `n` ids: the first is returned; the state file is written first.
    pub fn reserve(&mut self, n: usize) -> Result<i64> {
        let first = self.next;
        let after = first + n as i64;
        if after > i32::MAX as i64 {
            return Err(Error::IdsExhausted(format!(
                "instruction ids are exhausted (next {first} does not fit an int32)"
            )));
        }
        if let Some(f) = &self.file {
            write_atomic(f, format!("{after}\n").as_bytes())?;
        }
        self.next = after;
        Ok(first)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_never_repeat_across_restarts() {
        let dir = std::env::temp_dir().join(format!("considerate-ids-{}", std::process::id()));
        let file = dir.join("ids");
        let _ = std::fs::remove_dir_all(&dir);
        let t = ID_EPOCH_S + 1000;
        let mut a = PersistentIds::open(Some(file.clone()), t).unwrap();
        assert_eq!(a.peek(), 4001);
        let mut seen = Vec::new();
        for n in [1, 3, 2] {
            let first = a.reserve(n).unwrap();
            seen.extend(first..first + n as i64);
        }
        // many ids handed out within one second, then a restart at the same second:
        // the state file keeps the new run above the old one
        for _ in 0..100 {
            let first = a.reserve(1).unwrap();
            seen.push(first);
        }
        let mut b = PersistentIds::open(Some(file.clone()), t).unwrap();
        let next = b.reserve(1).unwrap();
        assert!(seen.iter().all(|&s| s < next), "{next} repeats an id");
        seen.push(next);
        // without a state file, a restart later is still above (clock seed)
        let c = PersistentIds::open(None, t + 60).unwrap();
        assert!(c.peek() > 4001 + 4 * 59);
        let mut sorted = seen.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), seen.len());
        std::fs::write(&file, "garbage").unwrap();
        assert!(PersistentIds::open(Some(file.clone()), t)
            .unwrap_err()
            .to_string()
            .contains("not the next instruction id"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
