//! `cargo xtask test`: the whole test suite. rustfmt and clippy checks, `cargo test
//! --workspace` (ROS crate included), the node links, parse checks of every launch variant,
//! the message definitions, every rostest under test/ with the privacy check after each, the
//! JUnit sum, and the headless rviz check. Fails (non-zero) when a tool is missing; nothing
//! is ever skipped. Logs and JUnit results go to $ROS_HOME (a fresh temporary folder, or
//! $ROS_HOME_FOR_TESTS).

mod cargo_checks;
mod junit;
mod launch_checks;
mod leftovers;
mod msg_checks;
mod privacy;
mod rostests;
mod tools;

pub use rostests::TEST_DIR;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::error::{Error, Result};
use crate::{cmd, node_links, paths, ros_env, rviz, signals};

pub const NAME: &str = "test.sh";
pub const USAGE: &str = "cargo xtask test [--only FILE.test]...
  --only FILE.test   run only these rostests (after the tool checks), not fmt, clippy,
                     cargo test, the launch and message checks or the rviz check";

#[derive(Debug, Default, PartialEq)]
pub struct Options {
    pub only: Vec<String>,
}

pub fn parse_args(args: &[String]) -> Result<Options> {
    let mut o = Options::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--only" => o.only.push(
                it.next().ok_or_else(|| Error::Usage("--only needs a FILE.test".into()))?.clone(),
            ),
            _ => return Err(Error::Usage(format!("test: unknown argument {a}"))),
        }
    }
    Ok(o)
}

/// A stage's heading, with the suite's time so far (what each stage costs CI).
fn section(title: &str, start: Instant) {
    println!("=== {title} (at {} s)", start.elapsed().as_secs());
}

pub fn run(root: &Path, opts: &Options) -> Result<()> {
    let start = Instant::now();
    tools::check()?;
    ros_env::load(root)?;
    tools::check_ros_env(root)?;
    let ros_home = match std::env::var_os("ROS_HOME_FOR_TESTS").filter(|v| !v.is_empty()) {
        Some(h) => PathBuf::from(h),
        None => paths::make_temp_dir(&paths::tmp_dir(), "considerate-tests")?,
    };
    std::env::set_var("ROS_HOME", &ros_home);
    println!("{NAME}: ROS logs and results in {}", ros_home.display());
    if std::env::var_os("CARGO_BUILD_JOBS").is_none() {
        std::env::set_var("CARGO_BUILD_JOBS", "2");
    }
    let result = stages(root, opts, &ros_home, start);
    // whatever the outcome, nothing the tests started outlives them
    leftovers::end(NAME, &ros_home);
    result
}

fn stages(root: &Path, opts: &Options, ros_home: &Path, start: Instant) -> Result<()> {
    if !opts.only.is_empty() {
        let names = rostests::named(root, &opts.only)?;
        let ros = rostest_stage(ros_home, &names)?;
        println!(
            "{NAME}: PASS: {ros} rostest cases in {} files (--only; {} s)",
            names.len(),
            start.elapsed().as_secs()
        );
        println!("{ros} passed, 0 failed");
        return Ok(());
    }
    section("cargo fmt --check, cargo clippy -D warnings", start);
    cargo_checks::fmt_and_clippy()?;
    signals::check()?;

    section("cargo test --workspace", start);
    let cargo_tests = cargo_checks::test(&ros_home.join("cargo-test.log"))?;
    signals::check()?;
    // the node links must point at binaries built from the current sources
    node_links::check(root)?;
    cmd::run(Command::new("cargo").args(["build", "--workspace", "--bins", "--quiet"]))?;

    section("launch files parse (every variant)", start);
    launch_checks::run()?;

    section("message definitions visible to the ROS tools", start);
    msg_checks::run()?;

    section("rostest", start);
    let names = rostests::all(root)?;
    let ros_tests = rostest_stage(ros_home, &names)?;

    section("headless rviz check", start);
    rviz::check(root, &ros_home.join("rviz_check.png"))?;

    println!(
        "{NAME}: PASS: {cargo_tests} cargo tests, {ros_tests} rostest cases in {} files, launch parse checks, rviz pixel check ({} s)",
        names.len(),
        start.elapsed().as_secs()
    );
    // the plain closing line CI reads: every test above passed (the first failure stops the suite)
    println!("{} passed, 0 failed", cargo_tests + ros_tests);
    Ok(())
}

/// The rostests, then their JUnit results summed: the number of cases.
fn rostest_stage(ros_home: &Path, names: &[String]) -> Result<u64> {
    rostests::run(ros_home, names)?;
    let totals = junit::sum_dir(&ros_home.join("test_results/considerate"))?;
    if totals.failed != 0 {
        return Err(Error::failed(format!("{} rostest cases failed", totals.failed)));
    }
    Ok(totals.tests)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_takes_a_file_each() {
        let a: Vec<String> =
            ["--only", "verbal.test", "--only", "test/map_server.test"].map(String::from).to_vec();
        assert_eq!(parse_args(&a).unwrap().only, ["verbal.test", "test/map_server.test"]);
        assert!(parse_args(&["--only".into()]).is_err());
        assert!(parse_args(&["--fast".into()]).is_err());
    }

    #[test]
    fn only_names_existing_rostests() {
        let root = paths::repo_root();
        assert_eq!(
            rostests::named(&root, &["test/verbal.test".into(), "map_server".into()]).unwrap(),
            ["verbal.test", "map_server.test"]
        );
        assert!(rostests::named(&root, &["nope.test".into()])
            .unwrap_err()
            .to_string()
            .contains("no nope.test"));
    }
}
