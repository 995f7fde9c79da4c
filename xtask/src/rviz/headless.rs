//! rviz without a display: an Xvfb screen of its own (the display number Xvfb picks and
//! tells us), a private HOME and XDG runtime folder for rviz's settings, software OpenGL,
//! and sim.launch with rviz on it; screenshots of the whole screen with imagemagick's
//! `import`.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Stdio};
use std::time::Duration;

use crate::cmd;
use crate::error::{Error, Result};
use crate::sandbox::{Launch, Sandbox};

const SCREEN: &str = "1280x800x24";

pub struct Headless {
    pub name: &'static str,
    pub sandbox: Sandbox,
    xvfb: Child,
}

impl Headless {
    /// Checks the tools (`extra` besides Xvfb, import, roslaunch, rviz), then starts the screen.
    pub fn start(root: &Path, name: &'static str, extra: &[&str]) -> Result<Headless> {
        crate::ros_env::load(root)?;
        for t in ["Xvfb", "import", "roslaunch", "rviz"].iter().chain(extra) {
            if cmd::which(t).is_none() {
                return Err(Error::failed(format!("{t} not installed (run ./setup.sh)")));
            }
        }
        let mut sandbox = Sandbox::new(root)?;
        let (home, xdg) = (sandbox.file("home"), sandbox.file("xdg"));
        for d in [&home, &xdg] {
            std::fs::create_dir_all(d).map_err(Error::io(d))?;
        }
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&xdg, std::fs::Permissions::from_mode(0o700))
            .map_err(Error::io(&xdg))?;
        sandbox.set("HOME", home);
        sandbox.set("XDG_RUNTIME_DIR", xdg);
        sandbox.set("LIBGL_ALWAYS_SOFTWARE", "1");
        let (xvfb, display) = start_xvfb(&sandbox)?;
        sandbox.set("DISPLAY", display);
        Ok(Headless { name, sandbox, xvfb })
    }

    /// sim.launch with rviz and `args`, in the background.
    pub fn sim_launch(&self, args: &[&str]) -> Result<Launch> {
        let mut all = vec!["considerate", "sim.launch", "rviz:=true"];
        all.extend_from_slice(args);
        self.sandbox.roslaunch(&all)
    }

    /// A screenshot of the whole screen into `png`; false when `import` failed.
    pub fn screenshot(&self, png: &Path) -> bool {
        let mut c = self.sandbox.command("import");
        c.args(["-window", "root"]).arg(png).stderr(Stdio::null());
        c.status().is_ok_and(|s| s.success())
    }

    /// Runs a Python checker of ours on a screenshot, its output into `log`; whether it passed.
    pub fn pixel_check(
        &self,
        root: &Path,
        script: &str,
        png: &Path,
        log: Option<&Path>,
    ) -> Result<bool> {
        let mut c = self.sandbox.command("/usr/bin/python3");
        c.arg(root.join(crate::suite::TEST_DIR).join(script)).arg(png);
        if let Some(log) = log {
            let out = std::fs::File::create(log).map_err(Error::io(log))?;
            let err = out.try_clone().map_err(Error::io(log))?;
            c.stdout(out).stderr(err);
        }
        Ok(cmd::status(&mut c)?.success())
    }

    pub fn fail(&self, what: &str) -> Error {
        Error::failed(format!("{}: {what}", self.name))
    }
}

impl Drop for Headless {
    fn drop(&mut self) {
        // the screen goes last: whatever still draws on it then ends with it
        // SAFETY: kill(2) on our own child, not reaped yet
        unsafe { libc::kill(self.xvfb.id() as libc::pid_t, libc::SIGTERM) };
        if cmd::wait_within(&mut self.xvfb, Duration::from_secs(10)).is_none() {
            eprintln!("{}: Xvfb did not end on SIGTERM; killed", self.name);
        }
    }
}

/// Xvfb on the first free display: `-displayfd 1` makes it print the number on its standard
/// output once it accepts connections.
fn start_xvfb(sandbox: &Sandbox) -> Result<(Child, String)> {
    let log = sandbox.file("xvfb.log");
    let err = std::fs::File::create(&log).map_err(Error::io(&log))?;
    let mut c = sandbox.command("Xvfb");
    c.args(["-displayfd", "1", "-screen", "0", SCREEN, "-nolisten", "tcp"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(err);
    let mut child = cmd::spawn(&mut c)?;
    let mut line = String::new();
    if let Some(out) = child.stdout.take() {
        // the rest of its output (none) is never read: the pipe may close with this reader
        let _ = BufReader::new(out).read_line(&mut line);
    }
    match line.trim().parse::<u32>() {
        Ok(n) => Ok((child, format!(":{n}"))),
        Err(_) => {
            let _ = child.kill(); // it may have exited already
            let _ = child.wait();
            let text = std::fs::read_to_string(&log).unwrap_or_default();
            Err(Error::failed(format!(
                "Xvfb did not start: {}",
                text.lines().last().unwrap_or("no output")
            )))
        }
    }
}
