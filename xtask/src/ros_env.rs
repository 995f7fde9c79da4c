//! The ROS environment of catkin_ws/env.sh (ROS_PACKAGE_PATH, PYTHONPATH, PATH, master URI,
//! host name) taken into xtask's own environment, so every program it starts has it. The
//! script stays the one place that says what the environment is: bash sources it and
//! prints the result.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use crate::cmd;
use crate::error::{Error, Result};

/// Variables bash sets for itself, not env.sh's.
const BASH_OWN: [&str; 4] = ["_", "SHLVL", "PWD", "OLDPWD"];

pub fn load(root: &Path) -> Result<()> {
    let script = root.join("catkin_ws/env.sh");
    let out = cmd::stdout(
        Command::new("bash").args(["-c", "source \"$0\" > /dev/null && env -0"]).arg(&script),
    )
    .map_err(|e| Error::failed(format!("cannot source {}: {e}", script.display())))?;
    for (k, v) in changed(&out, std::env::vars()) {
        std::env::set_var(k, v);
    }
    Ok(())
}

/// The variables of `env -0` output that differ from `current`.
fn changed(
    env0: &str,
    current: impl Iterator<Item = (String, String)>,
) -> BTreeMap<String, String> {
    let current: BTreeMap<String, String> = current.collect();
    env0.split('\0')
        .filter_map(|kv| kv.split_once('='))
        .filter(|(k, v)| !BASH_OWN.contains(k) && current.get(*k).map(String::as_str) != Some(*v))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_what_the_script_changed() {
        let now =
            [("PATH", "/usr/bin"), ("HOME", "/root")].map(|(k, v)| (k.to_string(), v.to_string()));
        let out = "PATH=/w/bin:/usr/bin\0HOME=/root\0SHLVL=2\0ROS_HOSTNAME=localhost\0";
        let c = changed(out, now.into_iter());
        assert_eq!(c.keys().collect::<Vec<_>>(), ["PATH", "ROS_HOSTNAME"]);
        assert_eq!(c["PATH"], "/w/bin:/usr/bin");
    }
}
