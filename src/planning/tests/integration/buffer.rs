use crate::common;

use considerate_planning::instruction::{Instruction, InstructionType};
use considerate_planning::planners::{by_name, Decision, State};
use considerate_planning::position::Position;
use considerate_planning::{TaskBuffer, TaskState};

fn x(id: i64, prev: Option<i64>, dest: i64) -> Instruction {
    Instruction {
        id,
        previous_id: prev,
        gamma: 5.0,
        beta: 0.96,
        kind: InstructionType::Human,
        start_time: 10.0,
        duration: 3.0,
        source: "caregiver".into(),
        target: "bob".into(),
        status: "neutral".into(),
        function: "check_status".into(),
        destination: dest,
    }
}

fn buffer() -> TaskBuffer {
    TaskBuffer::new(common::thesis_graph())
}

#[test]
fn rejects_bad_instructions_with_reasons_and_keeps_the_rest() {
    let mut b = buffer();
    b.add(x(1, None, 3)).unwrap();
    let cases: Vec<(Instruction, &str)> = vec![
        (x(1, None, 2), "duplicate id 1"),
        (x(2, Some(9), 2), "unknown instruction id 9"),
        (x(3, None, 99), "unknown node id 99"),
        (Instruction { gamma: f64::NAN, ..x(4, None, 1) }, "instruction.gamma"),
        (Instruction { gamma: -1.0, ..x(4, None, 1) }, "instruction.gamma"),
        (Instruction { beta: 1.0, ..x(4, None, 1) }, "instruction.beta"),
        (Instruction { beta: 0.0, ..x(4, None, 1) }, "instruction.beta"),
        (Instruction { duration: -3.0, ..x(4, None, 1) }, "instruction.duration"),
        (x(5, Some(5), 1), "names itself"),
    ];
    for (bad, want) in cases {
        let e = b.add(bad).unwrap_err().to_string();
        assert!(e.contains(want), "{e:?} should contain {want:?}");
    }
    assert_eq!(b.tasks().len(), 1, "rejections change nothing");
}

#[test]
fn chains_complete_in_order_and_cancel_together() {
    let mut b = buffer();
    b.add(x(1, None, 3)).unwrap();
    b.add(x(2, Some(1), 0)).unwrap();
    b.add(x(3, Some(2), 5)).unwrap();
    assert!(b.complete(2, 20.0).unwrap_err().to_string().contains("before instruction 1"));
    let r = b.complete(1, 20.0).unwrap();
    assert!((r - 5.0 * 0.96f64.powf(10.0)).abs() < 1e-12);
    // The planners see 2 as free (its predecessor is done) and 3 chained to 2.
    let s = b.scenario(0, 1.0);
    assert_eq!(s.len(), 2);
    assert_eq!(s.pred, vec![None, Some(0)]);
    assert_eq!(b.cancel(2, "not needed").unwrap(), vec![2, 3]);
    assert_eq!(b.get(3).unwrap().state, TaskState::Cancelled);
    assert!(b.get(3).unwrap().reason.contains("previous instruction 2 was cancelled"));
    assert!(b.add(x(4, Some(2), 1)).unwrap_err().to_string().contains("cancelled"));
    assert!(b.cancel(1, "").is_err(), "done cannot be cancelled");
    assert!((b.accumulated_reward() - r).abs() < 1e-12);
}

#[test]
fn saves_and_loads_atomically_and_reopens_active_work() {
    let dir = std::env::temp_dir().join(format!("considerate-buffer-{}", std::process::id()));
    let path = dir.join("tasks.json");
    std::fs::create_dir_all(&dir).unwrap();
    let mut b = buffer();
    for i in 1..=4 {
        b.add(x(i, None, i)).unwrap();
    }
    b.complete(1, 30.0).unwrap();
    b.activate(2).unwrap();
    b.cancel(4, "changed mind").unwrap();
    b.save(&path).unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o600);
    }
    let again = TaskBuffer::load(&path, common::thesis_graph()).unwrap();
    let states: Vec<TaskState> = again.tasks().iter().map(|t| t.state).collect();
    assert_eq!(
        states,
        vec![TaskState::Done, TaskState::Pending, TaskState::Pending, TaskState::Cancelled]
    );
    assert_eq!(again.get(1).unwrap().reward, b.get(1).unwrap().reward);
    // No temporary files are left behind.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}

#[test]
fn corrupt_or_inconsistent_files_are_errors() {
    let g = common::thesis_graph;
    assert!(TaskBuffer::from_json("{not json", g()).is_err());
    assert!(TaskBuffer::from_json(r#"{"version": 7, "tasks": []}"#, g())
        .unwrap_err()
        .to_string()
        .contains("version"));
    let mut b = buffer();
    b.add(x(1, None, 8)).unwrap();
    let text = b.to_json().replace("\"destination\": 8", "\"destination\": 80");
    assert!(TaskBuffer::from_json(&text, g())
        .unwrap_err()
        .to_string()
        .contains("tasks[0].instruction.destination"));
}

#[test]
fn planners_work_on_the_buffer_view() {
    let mut b = buffer();
    for i in 1..=6 {
        b.add(x(i, (i > 3).then_some(i - 3), i)).unwrap();
    }
    b.complete(1, 15.0).unwrap();
    let s = b.scenario(0, 1.0);
    let n = s.len();
    let (done, rel) = (vec![false; n], vec![true; n]);
    let pending: Vec<usize> = (0..n).collect();
    let mut p = by_name("best", 0).unwrap();
    let st = State {
        scenario: &s,
        time: 20.0,
        position: Position::Node(0),
        done: &done,
        released: &rel,
        pending: &pending,
    };
    let Decision::Go(i) = p.decide(&st).unwrap() else { panic!("best goes somewhere") };
    assert!(s.pred[i].is_none());
    let plan = p.plan();
    assert_eq!(plan.len(), 5);
    let pos = |id: i64| plan.iter().position(|&x| x == id).unwrap();
    assert!(pos(2) < pos(5) && pos(3) < pos(6));
}
