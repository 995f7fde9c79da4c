//! The model set-up's Python virtual environment (in the cache): the converters need onnx
//! and numpy at pinned versions (tools/models/requirements.txt), which Debian does not
//! ship. Re-created only when the requirements change or it is broken.

use std::path::{Path, PathBuf};
use std::process::Command;

use considerate_models_lock::sha256_file;

use crate::cmd;
use crate::error::{Error, Result};

pub struct Venv {
    pub python: PathBuf,
}

const STAMP: &str = ".considerate-stamp";

impl Venv {
    /// The venv at `dir` for `requirements`; the text says whether it was cached or made.
    pub fn ensure(dir: &Path, requirements: &Path, say: impl Fn(&str)) -> Result<(Venv, String)> {
        let venv = Venv { python: dir.join("bin/python") };
        let stamp = sha256_file(requirements).map_err(Error::io(requirements))?;
        let stamped = std::fs::read_to_string(dir.join(STAMP)).unwrap_or_default();
        if cmd::is_executable(&venv.python)
            && stamped.trim() == stamp
            && cmd::succeeds(venv.py().args(["-c", "import numpy, onnx, PIL"]))
        {
            return Ok((venv, "cached".into()));
        }
        if dir.exists() {
            std::fs::remove_dir_all(dir).map_err(Error::io(dir))?;
        }
        let base = pick_python(&say)?;
        cmd::run(Command::new(&base).args(["-m", "venv"]).arg(dir))?;
        cmd::run(
            venv.pip()
                .args(["install", "-q", "--disable-pip-version-check", "--no-deps", "-r"])
                .arg(requirements),
        )?;
        std::fs::write(dir.join(STAMP), format!("{stamp}\n"))
            .map_err(Error::io(dir.join(STAMP)))?;
        let version = cmd::stdout(
            venv.py().args(["-c", "import sys; print('Python', sys.version.split()[0])"]),
        )?;
        Ok((venv, format!("created with {}", version.trim())))
    }

    pub fn py(&self) -> Command {
        Command::new(&self.python)
    }

    /// `python -m pip`
    pub fn pip(&self) -> Command {
        let mut c = self.py();
        c.args(["-m", "pip"]);
        c
    }

    pub fn pip_argv(&self) -> Vec<String> {
        vec![self.python.to_string_lossy().into_owned(), "-m".into(), "pip".into()]
    }
}

/// A python3 >= 3.11 with venv and ensurepip: $CONSIDERATE_PYTHON, python3, /usr/bin/python3,
/// else Debian's python3-venv is installed.
fn pick_python(say: &impl Fn(&str)) -> Result<PathBuf> {
    let named = std::env::var("CONSIDERATE_PYTHON").ok().filter(|p| !p.is_empty());
    for py in named.iter().map(String::as_str).chain(["python3", "/usr/bin/python3"]) {
        if let Some(path) = cmd::which(py) {
            let check = "import sys, venv, ensurepip; sys.exit(sys.version_info < (3, 11))";
            if cmd::succeeds(Command::new(&path).args(["-c", check])) {
                return Ok(path);
            }
        }
    }
    say("no python3 >= 3.11 with venv; installing Debian's python3-venv");
    crate::apt::install_one("python3-venv")?;
    Ok(PathBuf::from("/usr/bin/python3"))
}
