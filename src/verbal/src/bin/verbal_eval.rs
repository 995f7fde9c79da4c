//! Accuracy of verbal perception on the labelled sentence sets (eval/LABELS.md):
//! the dev part the rules were written from, and the held-out part written by
//! someone else and never tuned on. Function, destination, class and reminder
//! time are each scored on their own.
//!
//!   cargo run --release -p considerate_verbal --bin verbal_eval [-- --failures dev]
//!
//! The household: maps/household_graph.yaml, maps/household_places.yaml,
//! maps/household_people.yaml; the clock says 10:00 on Tuesday 10 March 2026.

use considerate_verbal::eval::{household, ratio, run_set, summarise, Item, Summary, SETS};
use std::path::Path;

fn fail(e: impl std::fmt::Display) -> ! {
    eprintln!("verbal_eval: {e}");
    std::process::exit(2)
}

fn percent(x: (usize, usize)) -> String {
    format!("{:.1} % ({}/{})", 100.0 * ratio(x), x.0, x.1)
}

fn row(name: &str, s: &Summary) {
    println!(
        "| {name} | {} | {} | {} | {} | {} |",
        s.sentences,
        percent(s.function),
        percent(s.destination),
        percent(s.class),
        percent(s.time)
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let failures_of = args.iter().position(|a| a == "--failures").and_then(|i| args.get(i + 1));
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let (analyzer, db) = household(&root).unwrap_or_else(|e| fail(e));
    println!("| set | sentences | function | destination | class | reminder time |");
    println!("|---|---|---|---|---|---|");
    for set in SETS {
        let outcomes = run_set(&root, set, &analyzer, &db).unwrap_or_else(|e| fail(e));
        let name = if set == "heldout" { "held-out (never tuned on)" } else { set };
        row(name, &summarise(&outcomes));
        if failures_of.map(String::as_str) == Some(set) {
            for o in outcomes.iter().filter(|o| !o.all_ok()) {
                eprintln!(
                    "  line {}: {} | {}{} | want {} | got {}",
                    o.case.line,
                    o.case.device,
                    if o.case.continues { "> " } else { "" },
                    o.case.sentence,
                    show(&o.case.expected),
                    show(&o.got)
                );
            }
        }
    }
}

fn show(items: &[Item]) -> String {
    if items.is_empty() {
        return "-".into();
    }
    items.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(";")
}
