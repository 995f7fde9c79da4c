//! A private ROS world for a check or a bench run outside rostest: its own HOME, ROS home and
//! ROS master port under a temporary folder removed at the end, so it neither sees nor
//! disturbs another master, and leaves nothing behind.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use crate::cmd;
use crate::error::{Error, Result};
use crate::paths::{self, TempDir};

pub struct Sandbox {
    work: TempDir,
    pub port: u16,
    env: Vec<(&'static str, OsString)>,
}

impl Sandbox {
    pub fn new(root: &Path) -> Result<Sandbox> {
        let work = TempDir::new("considerate-sandbox")?;
        let ros = work.path().join("ros");
        std::fs::create_dir_all(&ros).map_err(Error::io(&ros))?;
        let port = free_port(root)?;
        let env = vec![
            ("ROS_HOME", ros.into_os_string()),
            ("ROS_MASTER_URI", format!("http://localhost:{port}").into()),
            (
                "ROS_HOSTNAME",
                std::env::var_os("ROS_HOSTNAME").unwrap_or_else(|| "localhost".into()),
            ),
            // the models stay where ./setup.sh put them, whatever HOME a caller gives
            ("CONSIDERATE_MODELS", paths::models_dir().into_os_string()),
        ];
        Ok(Sandbox { work, port, env })
    }

    pub fn work(&self) -> &Path {
        self.work.path()
    }

    pub fn file(&self, name: &str) -> PathBuf {
        self.work.path().join(name)
    }

    /// Adds a variable for every program started from here on.
    pub fn set(&mut self, key: &'static str, value: impl Into<OsString>) {
        self.env.retain(|(k, _)| *k != key);
        self.env.push((key, value.into()));
    }

    pub fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.envs(self.env.iter().map(|(k, v)| (k, v)));
        c
    }

    /// `roslaunch -p PORT ARGS...` in the background, its output into work/launch.log.
    pub fn roslaunch(&self, args: &[&str]) -> Result<Launch> {
        let log = self.file("launch.log");
        let out = std::fs::File::create(&log).map_err(Error::io(&log))?;
        let err = out.try_clone().map_err(Error::io(&log))?;
        let mut c = self.command("roslaunch");
        c.args(["-p", &self.port.to_string()])
            .args(args)
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err);
        Ok(Launch(cmd::spawn(&mut c)?))
    }

    /// The launch log's last `n` lines.
    pub fn launch_tail(&self, n: usize) -> String {
        let text = std::fs::read_to_string(self.file("launch.log")).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        lines[lines.len().saturating_sub(n)..].join("\n")
    }
}

/// A running roslaunch, stopped the way Ctrl-C would stop it (its nodes and master end)
/// when dropped, however the check that started it ends.
pub struct Launch(Child);

impl Launch {
    pub fn exited(&mut self) -> bool {
        self.0.try_wait().ok().flatten().is_some()
    }

    /// Stops it now (dropping it does the same).
    pub fn stop(self) {}
}

impl Drop for Launch {
    fn drop(&mut self) {
        if cmd::interrupt_and_wait(&mut self.0, Duration::from_secs(60)).is_none() {
            eprintln!("roslaunch did not end within 60 s of SIGINT; killed");
        }
    }
}

/// A port for the private master (test/free_port.py, which the rostests use too, says why
/// it is below the kernel's ephemeral range).
fn free_port(root: &Path) -> Result<u16> {
    let script = root.join(crate::suite::TEST_DIR).join("free_port.py");
    let out = cmd::stdout(Command::new("/usr/bin/python3").arg(&script))?;
    out.trim().parse().map_err(|_| {
        Error::parse(script.display().to_string(), format!("printed {out:?}, not a port"))
    })
}
