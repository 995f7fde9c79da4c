//! Every process the suite starts inherits its ROS_HOME; whatever still runs with it when
//! the suite ends (a master a launch left behind, a node of a failed test) is named and
//! ended.

use std::path::Path;

/// The processes whose environment has exactly `ROS_HOME=ros_home`, without xtask and its
/// ancestors.
pub fn find(ros_home: &Path) -> Vec<(i32, String)> {
    let needle = format!("ROS_HOME={}", ros_home.display());
    let spared = ancestors(std::process::id() as i32);
    let Ok(procs) = std::fs::read_dir("/proc") else { return Vec::new() };
    let mut found: Vec<(i32, String)> = procs
        .flatten()
        .filter_map(|e| e.file_name().to_str()?.parse::<i32>().ok())
        .filter(|pid| !spared.contains(pid))
        // a process may end while it is looked at: an unreadable one is passed over
        .filter(|pid| {
            std::fs::read(format!("/proc/{pid}/environ"))
                .is_ok_and(|env| env.split(|b| *b == 0).any(|kv| kv == needle.as_bytes()))
        })
        .map(|pid| (pid, cmdline(pid)))
        .collect();
    found.sort();
    found
}

/// Ends them (SIGKILL), saying which.
pub fn end(prefix: &str, ros_home: &Path) {
    let found = find(ros_home);
    if found.is_empty() {
        return;
    }
    eprintln!("{prefix}: ending {} processes the tests left running:", found.len());
    for (pid, cmd) in &found {
        eprintln!("  {pid} {cmd}");
        // SAFETY: kill(2); a process that ended meanwhile only makes it fail with ESRCH
        unsafe { libc::kill(*pid, libc::SIGKILL) };
    }
}

fn cmdline(pid: i32) -> String {
    let raw = std::fs::read(format!("/proc/{pid}/cmdline")).unwrap_or_default();
    raw.split(|b| *b == 0)
        .map(|a| String::from_utf8_lossy(a).into_owned())
        .collect::<Vec<_>>()
        .join(" ")
        .trim()
        .to_string()
}

/// `pid` and its parents up to init.
fn ancestors(mut pid: i32) -> Vec<i32> {
    let mut out = vec![pid];
    while pid > 1 {
        let Some(parent) = parent_of(pid) else { break };
        out.push(parent);
        pid = parent;
    }
    out
}

fn parent_of(pid: i32) -> Option<i32> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // "pid (comm) state ppid ...": comm may hold spaces and parentheses, so split after the last ')'
    stat.rsplit_once(')')?.1.split_whitespace().nth(1)?.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::process::Command;

    #[test]
    fn finds_a_child_by_its_ros_home_and_spares_us() {
        let home = std::env::temp_dir().join(format!("xtask-leftover-{}", std::process::id()));
        let mut child = Command::new("sleep").arg("30").env("ROS_HOME", &home).spawn().unwrap();
        let found = find(&home);
        let _ = child.kill();
        child.wait().unwrap();
        assert_eq!(found.iter().map(|f| f.0).collect::<Vec<_>>(), [child.id() as i32]);
        assert_eq!(found[0].1, "sleep 30");
    }
}
