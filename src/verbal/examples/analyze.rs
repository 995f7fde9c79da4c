//! Try the analysis by hand: each stdin line is `DEVICE | sentence`; prints
//! the instructions and the reply. The database is the first argument.
//!
//!   cargo run -p considerate_verbal --example analyze -- tests/data/household.yaml

use considerate_verbal::{HumanDb, SequentialIds, VerbalAnalyzer};
use std::io::BufRead;
use std::path::Path;

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| "tests/data/household.yaml".into());
    let db = match HumanDb::load(Path::new(&path)) {
        Ok(db) => db,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let analyzer = VerbalAnalyzer::default();
    let mut ids = SequentialIds::starting_at(1);
    for line in std::io::stdin().lock().lines().map_while(Result::ok) {
        let Some((device, text)) = line.split_once('|') else { continue };
        println!("> {}", text.trim());
        match analyzer.analyze(&db, device.trim(), text, 0.0, &mut ids) {
            Err(e) => println!("  rejected: {e}"),
            Ok(a) => {
                println!(
                    "  compound {:.4} {:?}; conditions {:?}",
                    a.sentiment.compound, a.sentiment.mood, a.conditions
                );
                for i in &a.instructions {
                    println!(
                        "  #{} prev {:?} {} {:?} g{} b{} {}->{} @{} ({}s)",
                        i.id,
                        i.previous_id,
                        i.function,
                        i.priority.unwrap(),
                        i.gamma.unwrap(),
                        i.beta.unwrap(),
                        i.source,
                        i.target,
                        i.destination,
                        i.duration
                    );
                }
                println!(
                    "  functions {:?}; answered {:?}; asking {}",
                    a.functions, a.answered, a.asking
                );
                println!("  says: {}", a.reply);
            }
        }
    }
}
