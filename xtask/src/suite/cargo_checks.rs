//! The Rust side of the suite: formatting, clippy, `cargo test --workspace` with its count.

use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex};

use crate::cmd;
use crate::error::{Error, Result};

pub fn fmt_and_clippy() -> Result<()> {
    if !cmd::status(Command::new("cargo").args(["fmt", "--all", "--", "--check"]))?.success() {
        return Err(Error::failed(
            "the code is not formatted as rustfmt.toml says: run cargo fmt --all",
        ));
    }
    let clippy = ["clippy", "--workspace", "--all-targets", "--quiet", "--", "-D", "warnings"];
    if !cmd::status(Command::new("cargo").args(clippy))?.success() {
        return Err(Error::failed("clippy has warnings (see above)"));
    }
    Ok(())
}

/// Runs `cargo test --workspace`, shown as it goes and copied into `log`; the number of
/// tests that passed.
pub fn test(log: &Path) -> Result<u64> {
    let file = std::fs::File::create(log).map_err(Error::io(log))?;
    let copy = Arc::new(Mutex::new(file));
    let mut c = Command::new("cargo");
    c.args(["test", "--workspace"]).stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut child = cmd::spawn(&mut c)?;
    let out = child.stdout.take().map(|s| tee(s, std::io::stdout(), copy.clone()));
    let err = child.stderr.take().map(|s| tee(s, std::io::stderr(), copy.clone()));
    let status = child.wait().map_err(Error::io(log))?;
    for t in [out, err].into_iter().flatten() {
        let _ = t.join(); // a copier that panicked only loses log lines
    }
    if !status.success() {
        return Err(Error::failed(format!("cargo test failed (log in {})", log.display())));
    }
    let text = std::fs::read_to_string(log).map_err(Error::io(log))?;
    Ok(passed(&text))
}

/// Copies a child's output, line by line, to our own stream and into the shared log.
fn tee(
    from: impl std::io::Read + Send + 'static,
    mut to: impl Write + Send + 'static,
    log: Arc<Mutex<std::fs::File>>,
) -> std::thread::JoinHandle<()> {
    std::thread::spawn(move || {
        let mut reader = BufReader::new(from);
        let mut line = Vec::new();
        while reader.read_until(b'\n', &mut line).is_ok_and(|n| n > 0) {
            // the terminal and the log are both best effort: the exit status decides
            let _ = to.write_all(&line);
            let _ = to.flush();
            if let Ok(mut f) = log.lock() {
                let _ = f.write_all(&line);
            }
            line.clear();
        }
    })
}

/// The sum of "N passed" over the harness's `test result:` lines.
pub fn passed(log: &str) -> u64 {
    log.lines()
        .filter(|l| l.starts_with("test result: "))
        .filter_map(|l| {
            let words: Vec<&str> = l.split_whitespace().collect();
            words
                .windows(2)
                .find(|w| w[1].starts_with("passed"))
                .and_then(|w| w[0].parse::<u64>().ok())
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_the_passed_counts() {
        let log = "running 3 tests\ntest a ... ok\n\
            test result: ok. 3 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; finished in 0.01s\n\
            test result: ok. 0 passed; 0 failed; 0 ignored\n\
            test result: ok. 12 passed; 0 failed; 1 ignored; 0 measured; 0 filtered out\n\
            not a test result: 99 passed\n";
        assert_eq!(passed(log), 15);
        assert_eq!(passed(""), 0);
    }
}
