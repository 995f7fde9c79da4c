//! Running programs: each failure names the command line and how it ended.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use crate::error::{Error, Result};

/// `program args...` as a shell would show it, for messages.
pub fn show(cmd: &Command) -> String {
    let mut s = cmd.get_program().to_string_lossy().into_owned();
    for a in cmd.get_args() {
        s.push(' ');
        s.push_str(&a.to_string_lossy());
    }
    s
}

pub fn spawn(cmd: &mut Command) -> Result<Child> {
    cmd.spawn().map_err(|source| Error::Spawn { program: show(cmd), source })
}

pub fn status(cmd: &mut Command) -> Result<ExitStatus> {
    spawn(cmd)?.wait().map_err(|source| Error::Spawn { program: show(cmd), source })
}

/// Runs to the end; an exit other than 0 is an error naming the command.
pub fn run(cmd: &mut Command) -> Result<()> {
    let st = status(cmd)?;
    if st.success() {
        Ok(())
    } else {
        Err(Error::failed(format!("`{}` failed ({st})", show(cmd))))
    }
}

/// Whether the command exits 0; its output is discarded.
pub fn succeeds(cmd: &mut Command) -> bool {
    cmd.stdin(Stdio::null()).stdout(Stdio::null()).stderr(Stdio::null());
    cmd.status().is_ok_and(|s| s.success())
}

/// The standard output of a command that must exit 0 (standard error is shown).
pub fn stdout(cmd: &mut Command) -> Result<String> {
    let out = cmd
        .stdin(Stdio::null())
        .stderr(Stdio::inherit())
        .output()
        .map_err(|source| Error::Spawn { program: show(cmd), source })?;
    if !out.status.success() {
        return Err(Error::failed(format!("`{}` failed ({})", show(cmd), out.status)));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The standard output of a command ended after `limit` when still running (as
/// coreutils' `timeout` would); None when it could not run or did not exit 0.
pub fn stdout_within(cmd: &mut Command, limit: Duration) -> Option<String> {
    use std::io::Read;
    let mut child =
        cmd.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::null()).spawn().ok()?;
    let mut pipe = child.stdout.take()?;
    // the reader ends when the child does (or is killed), so it never outlives the limit
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        pipe.read_to_string(&mut s).map(|_| s).ok()
    });
    let ok = wait_within(&mut child, limit).is_some_and(|s| s.success());
    let text = reader.join().ok().flatten()?;
    ok.then_some(text)
}

/// Waits up to `limit`; kills the child when it is still running then.
pub fn wait_within(child: &mut Child, limit: Duration) -> Option<ExitStatus> {
    let end = Instant::now() + limit;
    while Instant::now() < end {
        match child.try_wait() {
            Ok(Some(st)) => return Some(st),
            Ok(None) => std::thread::sleep(Duration::from_millis(50)),
            Err(_) => return None,
        }
    }
    let _ = child.kill(); // it may have ended just now: nothing left to kill is fine
    child.wait().ok();
    None
}

/// Sends SIGINT (what Ctrl-C would: roslaunch then ends its nodes) and waits up to `limit`,
/// then kills it.
pub fn interrupt_and_wait(child: &mut Child, limit: Duration) -> Option<ExitStatus> {
    if let Ok(Some(st)) = child.try_wait() {
        return Some(st);
    }
    // SAFETY: kill(2) with the pid of our own child, which has not been reaped yet
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    wait_within(child, limit)
}

/// The program's path in $PATH (or the path itself when it has a slash and is executable).
pub fn which(program: impl AsRef<OsStr>) -> Option<PathBuf> {
    let program = Path::new(program.as_ref());
    if program.components().count() > 1 {
        return is_executable(program).then(|| program.to_path_buf());
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path).map(|d| d.join(program)).find(|p| is_executable(p))
}

pub fn is_executable(path: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(path).is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn which_and_run_report_plainly() {
        assert!(which("sh").is_some());
        assert!(which("no-such-program-xtask").is_none());
        let e = run(Command::new("sh").args(["-c", "exit 3"])).unwrap_err().to_string();
        assert!(e.contains("sh -c exit 3") && e.contains('3'), "{e}");
        assert!(matches!(
            run(&mut Command::new("no-such-program-xtask")),
            Err(Error::Spawn { .. })
        ));
        assert_eq!(stdout(Command::new("echo").arg("hi")).unwrap(), "hi\n");
    }

    #[test]
    fn a_slow_command_is_ended_at_its_limit() {
        let t = Instant::now();
        assert_eq!(stdout_within(Command::new("sleep").arg("5"), Duration::from_millis(200)), None);
        assert!(t.elapsed() < Duration::from_secs(3));
        let out = stdout_within(Command::new("echo").arg("x"), Duration::from_secs(5));
        assert_eq!(out.as_deref(), Some("x\n"));
    }
}
