//! Python modules for considerate_msgs (what catkin's devel space would hold), so that rospy
//! test nodes, rostopic and rosservice know our types: genpy, as Debian ships it.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::cmd;
use crate::error::{Error, Result};

const PYTHON: &str = "/usr/bin/python3";
const MSG_PKG: &str = "catkin_ws/src/considerate_msgs";
const PY_OUT: &str = "catkin_ws/devel/lib/python3/dist-packages/considerate_msgs";

pub fn generate(root: &Path) -> Result<()> {
    let pkg = root.join(MSG_PKG);
    let out = root.join(PY_OUT);
    if out.exists() {
        std::fs::remove_dir_all(&out).map_err(Error::io(&out))?;
    }
    let includes = [
        format!("-Iconsiderate_msgs:{}", pkg.join("msg").display()),
        "-Istd_msgs:/usr/share/std_msgs/msg".to_string(),
        "-Igeometry_msgs:/usr/share/geometry_msgs/msg".to_string(),
    ];
    for (kind, generator) in [("msg", "genmsg_py.py"), ("srv", "gensrv_py.py")] {
        let dest = out.join(kind);
        std::fs::create_dir_all(&dest).map_err(Error::io(&dest))?;
        let tool = format!("/usr/lib/genpy/{generator}");
        let genpy = || {
            let mut c = Command::new(PYTHON);
            c.arg(&tool).args(["-p", "considerate_msgs", "-o"]).arg(&dest);
            c
        };
        cmd::run(genpy().args(&includes).args(definitions(&pkg.join(kind), kind)?))?;
        cmd::run(genpy().arg("--initpy"))?;
    }
    let init = out.join("__init__.py");
    std::fs::write(&init, "").map_err(Error::io(&init))
}

/// The `.msg` / `.srv` files of a folder, sorted (as a shell glob lists them).
fn definitions(dir: &Path, ext: &str) -> Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(Error::io(dir))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(Error::failed(format!("no .{ext} files in {}", dir.display())));
    }
    Ok(files)
}
