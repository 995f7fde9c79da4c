//! `considerate`: the task planner's command line (contract:
//! shared/contracts/planner-cli.md) and a home's graph from its map (`graph`). Runs
//! without ROS, OpenCV or ONNX.

mod args;
mod bench;
mod error;
mod eval_cmd;
mod generate;
mod graph_cmd;
mod plan;
mod plot;

use error::CliError;
use std::process::ExitCode;

const USAGE: &str = "\
usage: considerate <command> [options]

commands:
  plan --scenario FILE [--planner NAME] [--seed N] [--travel-times FILE] [--json]
        simulate a planner on a scenario file and print the outcome (with a robot's
        learned travel times: the task planner's travel_times.yaml)
  eval [--runs N] [--seed N] [--out DIR] [--quick]
        Section 5.3 evaluation: Tables 5-7 and 5-9, Figs. 5-8 and 5-9 (PNG in DIR)
  bench [--quick]
        decision latency per planner and exact-solver timings
  generate [--graph thesis|random:N|FILE] [--instructions N] [--seed N]
           [--mean-gap S] [--chains P] [--start-node ID] [--speed M/S]
        write a random scenario file (YAML) to stdout
  graph MAP.yaml [--out PREFIX] [--nodes GRAPH.yaml] [--start X,Y[,YAW]]
        [--robot-radius M] [--min-room-area M2] [--png FILE]
        propose a home's graph and room outlines from a saved map (rooms by
        segmentation, edges by A*), or check edited nodes and measure the edges again
  planners
        list the planner names
";

fn main() -> ExitCode {
    // Behave like a Unix filter: `considerate bench | head` ends quietly
    // instead of panicking on a closed pipe.
    // SAFETY: resetting a signal disposition at start-up, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let result = match argv.first().map(String::as_str) {
        Some("plan") => plan::run(&argv[1..]),
        Some("eval") => eval_cmd::run(&argv[1..]),
        Some("bench") => bench::run(&argv[1..]),
        Some("generate") => generate::run(&argv[1..]),
        Some("graph") => graph_cmd::run(&argv[1..]),
        Some("planners") => {
            for (name, what) in considerate_planning::PLANNERS {
                println!("{name:8} {what}");
            }
            Ok(())
        }
        Some("-h" | "--help" | "help") => {
            print!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(CliError::usage(format!("unknown command {other:?} (try --help)"))),
        None => Err(CliError::usage("no command given (try --help)")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            // One line, always: callers (and roslaunch) show it as is.
            eprintln!("considerate: {}", msg.to_string().replace('\n', " "));
            ExitCode::from(2)
        }
    }
}
