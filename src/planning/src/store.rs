//! Durable storage of a task buffer: a snapshot plus an append-only journal.
//!
//! Every change (add, cancel, complete) is appended to `<path>.journal` as
//! one JSON line and fsync'd before the caller acts on it, so the cost of a
//! change does not grow with the buffer. When the journal grows past the
//! size of the buffer, a new snapshot is written atomically and the journal
//! is emptied. Records carry sequence numbers and the snapshot the last one
//! it contains, so a crash between the two steps replays nothing twice; a
//! torn last line (a crash mid-append) is ignored, since its change was
//! never acknowledged.

use crate::buffer::TaskBuffer;
use crate::error::{PlanError, Result};
use crate::graph::Graph;
use crate::instruction::Instruction;
use crate::persist::atomic_write;
use serde::{Deserialize, Serialize};
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum Op {
    Add { instruction: Instruction },
    Cancel { id: i64, reason: String },
    Complete { id: i64, at: f64 },
}

#[derive(Serialize, Deserialize)]
struct Record {
    seq: u64,
    #[serde(flatten)]
    op: Op,
}

/// Apply one journal operation to a buffer.
pub fn apply(buffer: &mut TaskBuffer, op: &Op) -> Result<()> {
    match op {
        Op::Add { instruction } => buffer.add(instruction.clone()),
        Op::Cancel { id, reason } => buffer.cancel(*id, reason).map(|_| ()),
        Op::Complete { id, at } => buffer.complete(*id, *at).map(|_| ()),
    }
}

pub struct BufferStore {
    snapshot: PathBuf,
    journal_path: PathBuf,
    journal: File,
    seq: u64,
    since_snapshot: usize,
}

/// The journal file that goes with the snapshot at `path` (`<path>.journal`).
pub fn journal_of(path: &Path) -> PathBuf {
    let mut p = path.as_os_str().to_owned();
    p.push(".journal");
    PathBuf::from(p)
}

impl BufferStore {
    /// Open (or create) the store at `path` and rebuild the buffer from it.
    pub fn open(path: &Path, graph: Graph) -> Result<(BufferStore, TaskBuffer)> {
        let io = |what: &str, e: std::io::Error| {
            PlanError::invalid(path.display().to_string(), format!("{what}: {e}"))
        };
        let (mut buffer, snap_seq) = if path.exists() {
            let text =
                std::fs::read_to_string(path).map_err(|e| io("cannot read the snapshot", e))?;
            TaskBuffer::from_json_with_seq(&text, graph).map_err(|e| {
                PlanError::invalid(path.display().to_string(), format!("bad snapshot: {e}"))
            })?
        } else {
            (TaskBuffer::new(graph), 0)
        };
        let journal_path = journal_of(path);
        let mut seq = snap_seq;
        let mut since_snapshot = 0;
        if journal_path.exists() {
            let text = std::fs::read_to_string(&journal_path)
                .map_err(|e| io("cannot read the journal", e))?;
            let lines: Vec<&str> = text.split_inclusive('\n').collect();
            for (k, line) in lines.iter().enumerate() {
                let complete = line.ends_with('\n');
                let rec: Record = match serde_json::from_str(line.trim_end()) {
                    Ok(r) => r,
                    // A torn final line: that change was never acknowledged.
                    Err(_) if k + 1 == lines.len() && !complete => break,
                    Err(e) => {
                        return Err(PlanError::invalid(
                            journal_path.display().to_string(),
                            format!("line {}: {e}", k + 1),
                        ));
                    }
                };
                if rec.seq <= seq {
                    continue; // already in the snapshot
                }
                apply(&mut buffer, &rec.op).map_err(|e| {
                    PlanError::invalid(
                        journal_path.display().to_string(),
                        format!("line {}: cannot replay: {e}", k + 1),
                    )
                })?;
                seq = rec.seq;
                since_snapshot += 1;
            }
        }
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            crate::persist::create_private_dir(dir)
                .map_err(|e| io("cannot create the folder", e))?;
        }
        let mut opts = OpenOptions::new();
        opts.create(true).append(true);
        #[cfg(unix)]
        {
            use std::os::unix::fs::OpenOptionsExt;
            opts.mode(0o600);
        }
        let journal = opts.open(&journal_path).map_err(|e| io("cannot open the journal", e))?;
        let mut store = BufferStore {
            snapshot: path.to_path_buf(),
            journal_path,
            journal,
            seq,
            since_snapshot,
        };
        // Start from a clean snapshot (this also drops a torn last line).
        store.compact(&buffer).map_err(|e| io("cannot write the snapshot", e))?;
        Ok((store, buffer))
    }

    /// Append one change durably; compact when the journal has outgrown
    /// the buffer.
    pub fn record(&mut self, op: Op, buffer: &TaskBuffer) -> std::io::Result<()> {
        self.seq += 1;
        let mut line =
            serde_json::to_string(&Record { seq: self.seq, op }).expect("records serialise");
        line.push('\n');
        self.journal.write_all(line.as_bytes())?;
        self.journal.sync_data()?;
        self.since_snapshot += 1;
        if self.since_snapshot > buffer.tasks().len().max(256) {
            self.compact(buffer)?;
        }
        Ok(())
    }

    /// Write a snapshot of `buffer` (atomically) and empty the journal.
    pub fn compact(&mut self, buffer: &TaskBuffer) -> std::io::Result<()> {
        atomic_write(&self.snapshot, buffer.to_json_with_seq(self.seq).as_bytes(), 0o600)?;
        self.journal.set_len(0)?;
        self.journal.sync_all()?;
        self.since_snapshot = 0;
        Ok(())
    }

    pub fn journal_path(&self) -> &Path {
        &self.journal_path
    }
}
