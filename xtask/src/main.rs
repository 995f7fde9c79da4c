//! The project's automation, in Rust: `cargo xtask COMMAND` (the alias is in
//! .cargo/config.toml). setup.sh, test.sh, demo.sh and .ci/run are a few lines each that
//! call it. Its dependencies are small pure-Rust crates, so it builds on a fresh machine
//! with nothing but a Rust toolchain and a C linker, before setup installs the rest.

mod apt;
mod artifacts;
mod cargo_meta;
mod cmd;
mod day_bench;
mod demo;
mod error;
mod fetch_models;
mod file_lock;
mod genmsg;
mod model_manifest;
mod nav_compare;
mod nav_cpu_bench;
mod node_links;
mod paths;
mod ros_env;
mod rviz;
mod sandbox;
mod setup;
mod signals;
mod suite;
mod test_images;
mod upstream;
mod venv;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use error::{Error, Result};

const USAGE: &str = "usage: cargo xtask COMMAND [ARGS]   (COMMAND --help for its own)
  setup               apt packages, cargo build, node links, Python messages, models, photos
  test                fmt, clippy, cargo test, launch and message checks, every rostest, rviz
  ci                  setup, then test (what .ci/run runs)
  demo                the main job: a simulated day through the whole stack
  day-bench           seeded days through the whole stack: fixed speed vs learned travel times
  fetch-models        the perception models into the cache, checked against the lock
  fetch-test-images   the evaluation photos into the cache
  rviz-check, rviz-planner-shot, rviz-vision-shot, rviz-nav-shot   headless rviz
  nav-cpu-bench       CPU share of the navigation nodes while the robot tours
  nav-compare         the side-by-side benchmark: our navigation nodes against upstream's
  upstream            build the upstream navigation stack and gmapping (also done by setup)";

fn main() -> ExitCode {
    signals::install();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((command, rest)) = args.split_first() else {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    };
    if rest.iter().any(|a| a == "-h" || a == "--help") || command == "help" || command == "--help" {
        println!("{}", usage_of(command).unwrap_or(USAGE));
        return ExitCode::SUCCESS;
    }
    match dispatch(command, rest) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Error::Usage(e)) => {
            eprintln!("xtask {command}: {e}\n{}", usage_of(command).unwrap_or(USAGE));
            ExitCode::from(2)
        }
        Err(e) => {
            eprintln!("{}: ERROR: {e}", prefix(command));
            ExitCode::FAILURE
        }
    }
}

/// The name its messages start with: the script a command replaces.
fn prefix(command: &str) -> &str {
    match command {
        "setup" => "setup.sh",
        "test" => suite::NAME,
        "ci" => "ci",
        "demo" => "demo.sh",
        "fetch-models" => "fetch_models",
        "fetch-test-images" => "fetch_test_images",
        "nav-cpu-bench" => "nav_cpu_bench",
        c if c.starts_with("rviz") => "rviz",
        c => c,
    }
}

fn usage_of(command: &str) -> Option<&'static str> {
    Some(match command {
        "setup" => setup::USAGE,
        "test" => suite::USAGE,
        "demo" => demo::USAGE,
        "day-bench" => day_bench::USAGE,
        "fetch-models" => fetch_models::USAGE,
        "fetch-test-images" => test_images::USAGE,
        "nav-cpu-bench" => nav_cpu_bench::USAGE,
        "nav-compare" => nav_compare::USAGE,
        c if c.starts_with("rviz") => rviz::USAGE,
        _ => return None,
    })
}

fn dispatch(command: &str, args: &[String]) -> Result<()> {
    let root = paths::repo_root();
    // paths on the command line are the caller's; everything else is relative to the checkout
    let enter = |root: &Path| std::env::set_current_dir(root).map_err(Error::io(root));
    match command {
        "setup" => {
            no_args(args)?;
            enter(&root)?;
            setup::run(&root)
        }
        "test" => {
            let o = suite::parse_args(args)?;
            enter(&root)?;
            suite::run(&root, &o)
        }
        "ci" => {
            no_args(args)?;
            enter(&root)?;
            let start = Instant::now();
            setup::run(&root)?;
            suite::run(&root, &suite::Options::default())?;
            println!("ci: total wall time {} s", start.elapsed().as_secs());
            Ok(())
        }
        "demo" => {
            let o = demo::parse_args(args)?;
            enter(&root)?;
            demo::run(&root, &o)
        }
        "day-bench" => {
            let o = day_bench::parse_args(args)?;
            enter(&root)?;
            day_bench::run(&root, &o)
        }
        "fetch-models" => {
            let o = fetch_models::parse_args(args)?;
            fetch_models::run(&root, &o)
        }
        "fetch-test-images" => match args {
            [] => test_images::run(&root),
            [l] if l == "--list" => test_images::list(&root),
            _ => Err(Error::Usage(format!("unexpected arguments {args:?}"))),
        },
        "rviz-check" => {
            let out = optional_path(args, 0, "considerate_rviz_check.png")?;
            rviz::check(&root, &out)
        }
        "rviz-planner-shot" => {
            let out = optional_path(args, 0, "considerate_rviz_planner.png")?;
            rviz::planner_shot(&root, &out, number(args, 1, 25)?)
        }
        "rviz-vision-shot" => {
            let out = optional_path(args, 0, "considerate_rviz_vision.png")?;
            rviz::vision_shot(&root, &out, number(args, 1, 25)?)
        }
        "rviz-nav-shot" => {
            let out =
                args.first().ok_or_else(|| Error::Usage("rviz-nav-shot needs OUT.png".into()))?;
            let backend = match args.get(2).map(String::as_str) {
                None | Some("considerate") => "considerate",
                Some("ros") => "ros",
                Some(b) => {
                    return Err(Error::Usage(format!("{b}: the backend is considerate or ros")))
                }
            };
            rviz::nav_shot(&root, &paths::absolute(Path::new(out)), number(args, 1, 14)?, backend)
        }
        "nav-cpu-bench" => nav_cpu_bench::run(&root, number(args, 0, 120)?),
        "nav-compare" => nav_compare::run(&root, number(args, 0, 0)?),
        "upstream" => {
            no_args(args)?;
            let missing = apt::missing(upstream::BUILD_PACKAGES);
            if !missing.is_empty() {
                apt::install(&missing)?;
            }
            upstream::ensure(&root)
                .map(|devel| println!("upstream: devel space {}", devel.display()))
        }
        _ => Err(Error::Usage(format!("unknown command {command}"))),
    }
}

fn no_args(args: &[String]) -> Result<()> {
    match args.first() {
        None => Ok(()),
        Some(a) => Err(Error::Usage(format!("unexpected argument {a}"))),
    }
}

/// Argument `i` as a path (made absolute), else `default` in $TMPDIR.
fn optional_path(args: &[String], i: usize, default: &str) -> Result<PathBuf> {
    if args.len() > 2 {
        return Err(Error::Usage(format!("unexpected arguments {args:?}")));
    }
    Ok(args
        .get(i)
        .map(|a| paths::absolute(Path::new(a)))
        .unwrap_or_else(|| paths::tmp_dir().join(default)))
}

/// Argument `i` as a whole number of seconds, else `default`.
fn number(args: &[String], i: usize, default: u64) -> Result<u64> {
    match args.get(i) {
        None => Ok(default),
        Some(a) => {
            a.parse().map_err(|_| Error::Usage(format!("{a}: not a whole number of seconds")))
        }
    }
}
