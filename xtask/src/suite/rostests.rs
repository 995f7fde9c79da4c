//! Every rostest under test/, each from a fresh robot (no Human database, task buffer or
//! outbox of an earlier one) and with the state folder checked for privacy after it.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::privacy;
use crate::cmd;
use crate::error::{Error, Result};
use crate::signals;

pub const TEST_DIR: &str = "catkin_ws/src/considerate/test";

/// The rostest files (`*.test`), in byte order of their names.
pub fn all(root: &Path) -> Result<Vec<String>> {
    let dir = root.join(TEST_DIR);
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(Error::io(&dir))?
        .flatten()
        .filter_map(|e| e.file_name().to_str().map(str::to_string))
        .filter(|n| n.ends_with(".test"))
        .collect();
    names.sort();
    if names.is_empty() {
        return Err(Error::failed("no rostest files under test/"));
    }
    Ok(names)
}

/// The rostest files named on the command line (a path or a bare name), checked to exist.
pub fn named(root: &Path, wanted: &[String]) -> Result<Vec<String>> {
    let all = all(root)?;
    wanted
        .iter()
        .map(|w| {
            let name = Path::new(w)
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let name = if name.ends_with(".test") { name } else { format!("{name}.test") };
            all.contains(&name).then_some(name.clone()).ok_or_else(|| {
                Error::Usage(format!(
                    "--only {w}: no {name} in test/ (there are: {})",
                    all.join(" ")
                ))
            })
        })
        .collect()
}

pub fn run(ros_home: &Path, names: &[String]) -> Result<()> {
    let private = ros_home.join("considerate");
    for name in names {
        signals::check()?;
        println!("--- rostest considerate {name}");
        let t = std::time::Instant::now();
        if private.exists() {
            std::fs::remove_dir_all(&private).map_err(Error::io(&private))?;
        }
        if !cmd::status(Command::new("/usr/bin/rostest").args(["considerate", name]))?.success() {
            signals::check()?;
            return Err(Error::failed(format!(
                "rostest {name} failed (logs in {})",
                logs(ros_home).display()
            )));
        }
        privacy::open_entries(&private).map_err(|e| Error::failed(format!("{name}: {e}")))?;
        // what each test costs the suite, to keep CI's time in view
        println!("--- {name}: passed ({} s)", t.elapsed().as_secs());
    }
    Ok(())
}

fn logs(ros_home: &Path) -> PathBuf {
    ros_home.join("log")
}
