use crate::common;

use considerate_planning::instruction::{Instruction, InstructionType};
use considerate_planning::store::{BufferStore, Op};
use considerate_planning::TaskState;
use std::io::Write;
use std::path::PathBuf;

fn x(id: i64) -> Instruction {
    Instruction {
        id,
        previous_id: None,
        gamma: 3.0,
        beta: 0.94,
        kind: InstructionType::Human,
        start_time: 1.0,
        duration: 2.0,
        source: "a".into(),
        target: "b".into(),
        status: "neutral".into(),
        function: "chat".into(),
        destination: id % 9,
    }
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("considerate-store-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn add(store: &mut BufferStore, b: &mut considerate_planning::TaskBuffer, id: i64) {
    b.add(x(id)).unwrap();
    store.record(Op::Add { instruction: x(id) }, b).unwrap();
}

#[test]
fn changes_survive_a_reopen() {
    let path = dir("reopen").join("tasks.json");
    let (mut s, mut b) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    for id in 1..=5 {
        add(&mut s, &mut b, id);
    }
    b.complete(2, 9.0).unwrap();
    s.record(Op::Complete { id: 2, at: 9.0 }, &b).unwrap();
    b.cancel(3, "no").unwrap();
    s.record(Op::Cancel { id: 3, reason: "no".into() }, &b).unwrap();
    drop(s);
    let (_, again) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    assert_eq!(again.tasks(), b.tasks());
    assert_eq!(again.get(2).unwrap().state, TaskState::Done);
}

#[test]
fn a_torn_last_line_is_ignored_and_a_corrupt_middle_line_is_an_error() {
    let path = dir("torn").join("tasks.json");
    let (mut s, mut b) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    add(&mut s, &mut b, 1);
    add(&mut s, &mut b, 2);
    let journal = s.journal_path().to_path_buf();
    drop(s);
    // A crash in the middle of appending a third record.
    std::fs::OpenOptions::new()
        .append(true)
        .open(&journal)
        .unwrap()
        .write_all(br#"{"seq":3,"op":"add","instr"#)
        .unwrap();
    let (_, again) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    assert_eq!(again.tasks().len(), 2);
    // Garbage followed by a complete record is real corruption.
    std::fs::write(&journal, "garbage\n{\"seq\":9,\"op\":\"cancel\",\"id\":1,\"reason\":\"x\"}\n")
        .unwrap();
    let e = BufferStore::open(&path, common::thesis_graph()).err().unwrap().to_string();
    assert!(e.contains(".journal") && e.contains("line 1"), "{e}");
}

#[test]
fn nothing_is_replayed_twice_after_a_crash_between_snapshot_and_truncate() {
    let path = dir("twice").join("tasks.json");
    let (mut s, mut b) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    for id in 1..=3 {
        add(&mut s, &mut b, id);
    }
    let journal = s.journal_path().to_path_buf();
    let kept = std::fs::read(&journal).unwrap();
    s.compact(&b).unwrap();
    drop(s);
    // As if the process died after writing the snapshot, before emptying the journal.
    std::fs::write(&journal, kept).unwrap();
    let (_, again) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    assert_eq!(again.tasks().len(), 3, "the snapshot's records are skipped");
}

#[test]
fn the_journal_stays_small_with_thousands_of_changes() {
    let path = dir("many").join("tasks.json");
    let (mut s, mut b) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    for id in 1..=3000 {
        add(&mut s, &mut b, id);
    }
    let journal_lines = std::fs::read_to_string(s.journal_path()).unwrap().lines().count();
    assert!(journal_lines <= 3000, "compacted: {journal_lines} lines");
    drop(s);
    let (_, again) = BufferStore::open(&path, common::thesis_graph()).unwrap();
    assert_eq!(again.tasks().len(), 3000);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o600);
    }
}
