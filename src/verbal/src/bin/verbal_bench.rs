//! Sentences per second through the whole verbal analysis (device lookup,
//! input checks, VADER, keyword matching, instructions, reply) on one
//! thread, and the process's peak memory (VmHWM).
//!
//!   cargo run --release -p considerate_verbal --bin verbal_bench [-- --seconds 3]
//!
//! Pin it to one core with `taskset -c 0` for a steadier figure.

use considerate_verbal::{Human, HumanDb, SentimentAnalyzer, SequentialIds, VerbalAnalyzer};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// A mix like a household's day: requests, moods, negations, chains.
const SENTENCES: &[(&str, &str)] = &[
    ("10.0.0.11", "Chat with me, I feel bad."),
    ("10.0.0.13", "Check Bob's status."),
    ("10.0.0.12", "Please bring my medicine, I have a headache."),
    ("10.0.0.12", "I don't need medicine."),
    ("10.0.0.12", "I fell and I can't get up!"),
    ("10.0.0.14", "I am feeling lonely, can we talk?"),
    ("10.0.0.14", "Remind me to take my pills at eight."),
    ("10.0.0.11", "Play music for Dana."),
    ("10.0.0.13", "Check on Dana and bring Bob his pills."),
    ("10.0.0.11", "What a lovely day!"),
    ("10.0.0.12", "I don't have a fever, but my head hurts."),
    ("10.0.0.11", "Bring me a glass of water."),
    ("10.0.0.11", "I feel so sad today, nothing is going right and I am tired."),
    ("10.0.0.13", "How is Bob doing?"),
    ("10.0.0.12", "My throat hurts and I have been coughing all night."),
    ("10.0.0.11", "The weather is nice, thanks."),
];

fn household() -> HumanDb {
    let mut db = HumanDb::new();
    for (name, device, location, room) in [
        ("Alex", "10.0.0.11", Some(0), Some(0)),
        ("Bob", "10.0.0.12", Some(4), Some(1)),
        ("Carol", "10.0.0.13", Some(8), None),
        ("Dana", "10.0.0.14", None, Some(1)),
    ] {
        let mut h = Human::new(name, device);
        h.location = location;
        h.room = room;
        db.register(h).expect("valid person");
    }
    db
}

fn peak_memory_kib() -> Option<(u64, u64)> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let field = |key: &str| {
        status.lines().find(|l| l.starts_with(key))?.split_whitespace().nth(1)?.parse::<u64>().ok()
    };
    Some((field("VmHWM:")?, field("VmRSS:")?))
}

/// Run `f` over the sentences for about `budget`; sentences per second.
fn rate(budget: Duration, mut f: impl FnMut(&str, &str)) -> (f64, u64) {
    let start = Instant::now();
    let mut n = 0u64;
    while start.elapsed() < budget {
        for (device, text) in SENTENCES {
            f(device, text);
        }
        n += SENTENCES.len() as u64;
    }
    (n as f64 / start.elapsed().as_secs_f64(), n)
}

fn main() {
    let mut seconds = 3.0;
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let [flag, value] = args.as_slice() {
        if flag == "--seconds" {
            seconds = value.parse().unwrap_or(seconds);
        }
    }
    let budget = Duration::from_secs_f64(seconds);
    let db = household();
    let analyzer = VerbalAnalyzer::default();
    let vader = SentimentAnalyzer::new();
    let mut ids = SequentialIds::starting_at(0);
    let mut instructions = 0usize;

    // Warm up (builds VADER's lexicon once) and check every sentence works.
    for (device, text) in SENTENCES {
        analyzer.analyze(&db, device, text, 0.0, &mut ids).expect("benchmark sentence analyses");
    }
    let (whole, n) = rate(budget, |device, text| {
        let a = analyzer.analyze(&db, device, text, 0.0, &mut ids).expect("analyses");
        instructions += black_box(a).instructions.len();
    });
    let (sentiment_only, _) = rate(budget / 3, |_, text| {
        black_box(vader.score(text).expect("scores"));
    });
    println!("verbal_bench: {} distinct sentences, one thread, {:.1} s", SENTENCES.len(), seconds);
    println!(
        "whole analysis:  {:>10.0} sentences/s  ({:.2} us each; {n} sentences, {instructions} instructions)",
        whole,
        1e6 / whole
    );
    println!(
        "VADER alone:     {:>10.0} sentences/s  ({:.2} us each)",
        sentiment_only,
        1e6 / sentiment_only
    );
    println!(
        "target:          {:>10} sentences/s  -> {}",
        10_000,
        if whole >= 10_000.0 { "met" } else { "NOT met" }
    );
    match peak_memory_kib() {
        Some((hwm, rss)) => println!(
            "memory: peak resident (VmHWM) {:.1} MiB, now (VmRSS) {:.1} MiB",
            hwm as f64 / 1024.0,
            rss as f64 / 1024.0
        ),
        None => println!("memory: /proc/self/status not available on this system"),
    }
}
