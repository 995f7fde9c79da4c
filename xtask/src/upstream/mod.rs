//! The upstream ROS 1 navigation stack (map_server, amcl, move_base with navfn and DWA,
//! costmap_2d, the recoveries) and slam_gmapping, built with catkin on Debian's ROS 1 into
//! a cache outside the checkout, for `nav_backend:=ros`. The cache folder is keyed by the
//! archives' commits, our patches and this recipe, so a second set-up is instant and a
//! changed patch rebuilds. `catkin_ws/upstream/README.md` says what is built and why.

mod sources;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use sha2::{Digest, Sha256};

use crate::error::{Error, Result};
use crate::file_lock::FileLock;
use crate::{cmd, paths};

pub use sources::ARCHIVES;

/// Where the patches are: `FOLDER.patch` applies to the archive whose top folder is FOLDER.
pub const PATCH_DIR: &str = "catkin_ws/upstream";
/// Written by the set-up: the devel space `catkin_ws/env.sh` sources (not tracked).
pub const DEVEL_LINK: &str = "catkin_ws/upstream/devel";

/// Packages of the archives that nothing here uses: left out of the build to save time.
const SKIPPED: [&str; 4] =
    ["carrot_planner", "fake_localization", "move_slow_and_clear", "global_planner"];

/// catkin_make's CMake options: with the patches and the commits, what the cache key hashes
/// (the job count changes no output, so it is not among them).
const CMAKE_ARGS: [&str; 3] = [
    "-DCMAKE_BUILD_TYPE=Release",
    "-DCATKIN_ENABLE_TESTING=OFF",
    "-DPYTHON_EXECUTABLE=/usr/bin/python3",
];

/// The CMake options as given to catkin_make, the skipped packages included.
fn cmake_args() -> Vec<String> {
    let mut args: Vec<String> = CMAKE_ARGS.map(String::from).to_vec();
    args.push(format!("-DCATKIN_BLACKLIST_PACKAGES={}", SKIPPED.join(";")));
    args
}

/// What the build needs from Debian 12 beyond the project's own packages (the vendor
/// README's list, plus Boost's program_options for slam_gmapping_replay).
pub const BUILD_PACKAGES: &[&str] = &[
    "catkin",
    "cmake",
    "g++",
    "libroscpp-dev",
    "pluginlib-dev",
    "libtf2-ros-dev",
    "libtf2-geometry-msgs-dev",
    "libtf2-sensor-msgs-dev",
    "liblaser-geometry-dev",
    "python3-dynamic-reconfigure",
    "libdynamic-reconfigure-config-init-mutex-dev",
    "libactionlib-dev",
    "libmap-msgs-dev",
    "libnav-msgs-dev",
    "libmove-base-msgs-dev",
    "libvisualization-msgs-dev",
    "libstd-srvs-dev",
    "libdiagnostic-updater-dev",
    "libangles-dev",
    "ros-cmake-modules",
    "libeigen3-dev",
    "libsdl1.2-dev",
    "libsdl-image1.2-dev",
    "libyaml-cpp-dev",
    "libbullet-dev",
    "libtf-dev",
    "libnodeletlib-dev",
    "librosbag-dev",
    "libmessage-filters-dev",
    "ros-message-generation",
    "python3-gencpp",
    "python3-genmsg",
    "libboost-program-options-dev",
    "curl",
    "patch",
];

fn say(text: &str) {
    println!("upstream: {text}");
}

/// The cache: $CONSIDERATE_UPSTREAM, else ~/.cache/considerate/upstream.
pub fn cache_dir() -> PathBuf {
    match std::env::var_os("CONSIDERATE_UPSTREAM").filter(|d| !d.is_empty()) {
        Some(d) => PathBuf::from(d),
        None => paths::home().join(".cache/considerate/upstream"),
    }
}

fn patches(root: &Path) -> Result<Vec<(String, PathBuf)>> {
    let dir = root.join(PATCH_DIR);
    let mut out = Vec::new();
    for e in std::fs::read_dir(&dir).map_err(Error::io(&dir))? {
        let p = e.map_err(Error::io(&dir))?.path();
        if p.extension().is_some_and(|x| x == "patch") {
            let folder = p.file_stem().unwrap_or_default().to_string_lossy().into_owned();
            if !ARCHIVES.iter().any(|a| a.folder == folder) {
                return Err(Error::failed(format!(
                    "{}: names no upstream archive (FOLDER.patch, FOLDER one of {})",
                    p.display(),
                    ARCHIVES.map(|a| a.folder).join(", ")
                )));
            }
            out.push((folder, p));
        }
    }
    out.sort();
    Ok(out)
}

/// The build's key: the commits, the patches' bytes and the recipe.
fn key(patches: &[(String, PathBuf)]) -> Result<String> {
    let mut h = Sha256::new();
    for a in &ARCHIVES {
        h.update(a.commit.as_bytes());
    }
    for (folder, p) in patches {
        h.update(folder.as_bytes());
        h.update(std::fs::read(p).map_err(Error::io(p))?);
    }
    for a in cmake_args() {
        h.update(a.as_bytes());
    }
    Ok(h.finalize().iter().take(8).map(|b| format!("{b:02x}")).collect())
}

/// Builds the stack unless the cache has this build; links it at `DEVEL_LINK`.
pub fn ensure(root: &Path) -> Result<PathBuf> {
    let patches = patches(root)?;
    let cache = cache_dir();
    std::fs::create_dir_all(&cache).map_err(Error::io(&cache))?;
    let _lock = FileLock::exclusive(&cache.join(".lock"))?;
    let ws = cache.join(key(&patches)?);
    let devel = ws.join("devel");
    let done = ws.join("BUILT");
    if done.is_file() {
        say(&format!("cached build {}", ws.display()));
    } else {
        let start = Instant::now();
        build(root, &cache, &ws, &patches)?;
        std::fs::write(&done, format!("catkin_make {}\n", cmake_args().join(" ")))
            .map_err(Error::io(&done))?;
        say(&format!("built in {} s into {}", start.elapsed().as_secs(), ws.display()));
        remove_other_builds(&cache, &ws);
    }
    let link = root.join(DEVEL_LINK);
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&devel, &link).map_err(Error::io(&link))?;
    Ok(devel)
}

fn build(root: &Path, cache: &Path, ws: &Path, patches: &[(String, PathBuf)]) -> Result<()> {
    if ws.exists() {
        say("removing an unfinished build");
        std::fs::remove_dir_all(ws).map_err(Error::io(ws))?;
    }
    let src = ws.join("src");
    let vendor = sources::vendor_dir(root);
    for a in &ARCHIVES {
        let (tarball, from) = sources::obtain(a, &vendor, &cache.join("downloads"))?;
        say(&format!("{} at {} ({from})", a.repo, &a.commit[..12]));
        let dir = src.join(a.folder);
        std::fs::create_dir_all(&dir).map_err(Error::io(&dir))?;
        cmd::run(
            Command::new("tar")
                .args(["-xzf"])
                .arg(&tarball)
                .args(["--strip-components=1", "-C"])
                .arg(&dir),
        )?;
    }
    for (folder, p) in patches {
        say(&format!("applying {}", p.display()));
        cmd::run(
            Command::new("patch")
                .args(["-p1", "--forward", "--batch", "--quiet", "-d"])
                .arg(src.join(folder))
                .arg("-i")
                .arg(p),
        )?;
    }
    let log = ws.join("build.log");
    say(&format!("catkin_make (about ten minutes of two cores; log {})", log.display()));
    let out = std::fs::File::create(&log).map_err(Error::io(&log))?;
    let err = out.try_clone().map_err(Error::io(&log))?;
    let mut c = Command::new("/usr/bin/catkin_make");
    c.arg("-C")
        .arg(ws)
        .args(cmake_args())
        .arg(format!("-j{}", std::env::var("CARGO_BUILD_JOBS").unwrap_or_else(|_| "2".into())))
        // catkin's CMake code runs `python3`: it must be Debian's, which has catkin_pkg
        .env("PATH", format!("/usr/bin:/bin:{}", std::env::var("PATH").unwrap_or_default()))
        .env_remove("PYTHONHOME")
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err);
    if let Err(e) = cmd::run(&mut c) {
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        let tail: Vec<&str> = text.lines().rev().take(30).collect();
        eprintln!("{}", tail.into_iter().rev().collect::<Vec<_>>().join("\n"));
        return Err(Error::failed(format!("{e}; the whole log is {}", log.display())));
    }
    // the devel space is all that is used; the build tree is most of the size
    let _ = std::fs::remove_dir_all(ws.join("build"));
    Ok(())
}

/// Older builds (another key) are never used again.
fn remove_other_builds(cache: &Path, keep: &Path) {
    let Ok(entries) = std::fs::read_dir(cache) else { return };
    for e in entries.flatten() {
        let p = e.path();
        let is_build = p.join("src").is_dir() || p.join("BUILT").is_file();
        if p != keep && p.is_dir() && is_build {
            say(&format!("removing the old build {}", p.display()));
            let _ = std::fs::remove_dir_all(&p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_changes_with_a_patch() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("slam_gmapping.patch");
        std::fs::write(&p, "a").unwrap();
        let one = key(&[("slam_gmapping".into(), p.clone())]).unwrap();
        assert_eq!(one, key(&[("slam_gmapping".into(), p.clone())]).unwrap());
        std::fs::write(&p, "b").unwrap();
        assert_ne!(one, key(&[("slam_gmapping".into(), p)]).unwrap());
        assert_eq!(one.len(), 16);
    }

    #[test]
    fn the_checkout_patches_name_archives() {
        let root = paths::repo_root();
        let p = patches(&root).unwrap();
        assert!(p.iter().any(|(f, _)| f == "slam_gmapping"), "{p:?}");
        assert!(p.iter().any(|(f, _)| f == "navigation"), "{p:?}");
    }
}
