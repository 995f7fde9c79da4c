//! The sentence table (tests/data/sentences.txt): every row's sentence goes
//! through the whole analysis and must give exactly the expected chains of
//! instructions, with Table 5-5's gamma and beta, and the expected reply.

use crate::common;

use considerate_planning::instruction::validate_instructions;
use considerate_planning::{InstructionSpec, InstructionType, PriorityTable};
use considerate_verbal::{SequentialIds, VerbalAnalyzer, VerbalError};

struct Row {
    line: usize,
    device: String,
    sentence: String,
    expected: String,
    reply: Option<String>,
}

fn rows() -> Vec<Row> {
    let text = std::fs::read_to_string(common::data("sentences.txt")).unwrap();
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .map(|(i, l)| {
            let cols: Vec<&str> = l.split('|').collect();
            assert!(cols.len() == 3 || cols.len() == 4, "line {}: need 3 or 4 columns: {l}", i + 1);
            Row {
                line: i + 1,
                device: cols[0].trim().into(),
                // Keep the sentence as written: leading spaces are part of some rows.
                sentence: cols[1]
                    .strip_prefix(' ')
                    .unwrap_or(cols[1])
                    .strip_suffix(' ')
                    .unwrap_or(cols[1])
                    .into(),
                expected: cols[2].trim().into(),
                reply: cols.get(3).map(|r| r.trim().to_string()),
            }
        })
        .collect()
}

/// `function/priority/target@node` for each step; chains joined with ` > `.
fn describe(specs: &[InstructionSpec]) -> String {
    if specs.is_empty() {
        return "-".into();
    }
    let mut chains: Vec<String> = Vec::new();
    for (k, s) in specs.iter().enumerate() {
        let step =
            format!("{}/{}/{}@{}", s.function, s.priority.unwrap().name(), s.target, s.destination);
        match s.previous_id {
            Some(p) => {
                assert_eq!(p, specs[k - 1].id, "a chained step follows the step it waits for");
                chains.last_mut().unwrap().push_str(&format!(" > {step}"));
            }
            None => chains.push(step),
        }
    }
    chains.join(" ; ")
}

fn error_name(e: &VerbalError) -> &'static str {
    match e {
        VerbalError::UnknownDevice { .. } => "!unknown_device",
        VerbalError::NoDestination { .. } => "!no_destination",
        VerbalError::EmptyText => "!empty",
        VerbalError::TextTooLong { .. } => "!too_long",
        VerbalError::InvalidUtf8 { .. } => "!invalid_utf8",
        _ => "!other",
    }
}

#[test]
fn sentence_table() {
    let db = common::household();
    let graph = common::graph();
    let table = PriorityTable::default();
    let analyzer = VerbalAnalyzer::default();
    let rows = rows();
    assert!(rows.len() >= 40, "the table has {} rows", rows.len());
    let mut ids = SequentialIds::starting_at(100);
    let mut failures = Vec::new();
    for row in &rows {
        let first_id = ids.peek();
        let time = 10.0 * row.line as f64;
        let got = match analyzer.analyze(&db, &row.device, &row.sentence, time, &mut ids) {
            Err(e) => {
                assert_eq!(
                    ids.peek(),
                    first_id,
                    "line {}: a rejected sentence takes no ids",
                    row.line
                );
                assert!(!e.to_string().is_empty());
                (error_name(&e).to_string(), None)
            }
            Ok(a) => {
                let speaker = db.by_device(&row.device).unwrap();
                for (k, s) in a.instructions.iter().enumerate() {
                    assert_eq!(
                        s.id,
                        first_id + k as i64,
                        "line {}: ids in order from the allocator",
                        row.line
                    );
                    let model = table.get(s.priority.unwrap());
                    assert_eq!(
                        (s.gamma, s.beta),
                        (Some(model.gamma), Some(model.beta)),
                        "line {}",
                        row.line
                    );
                    assert_eq!(s.source, speaker.name, "line {}", row.line);
                    assert_eq!(s.kind, InstructionType::Human);
                    assert_eq!(s.start_time, time);
                    // The status says why it has its class.
                    assert_eq!(s.status, s.priority.unwrap().name(), "line {}", row.line);
                    assert!(s.duration > 0.0);
                }
                // The planner accepts them as they are.
                validate_instructions(&a.instructions, &graph, &table, "instructions")
                    .unwrap_or_else(|e| panic!("line {}: planner rejects: {e}", row.line));
                (describe(&a.instructions), Some(a.reply))
            }
        };
        let reply_ok = match (&row.reply, &got.1) {
            (Some(want), Some(have)) => want == have,
            _ => true,
        };
        if got.0 != row.expected || !reply_ok {
            failures.push(format!(
                "line {}: {:?}\n   want {} | {}\n   got  {} | {}",
                row.line,
                row.sentence,
                row.expected,
                row.reply.as_deref().unwrap_or(""),
                got.0,
                got.1.as_deref().unwrap_or("")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} rows differ:\n{}",
        failures.len(),
        rows.len(),
        failures.join("\n")
    );
}
