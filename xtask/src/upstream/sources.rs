//! The upstream sources: three `git archive` snapshots at pinned commits. They are read
//! from the vendor folder when it is there (sha256 and commit checked), otherwise fetched
//! from the upstream repositories at the same commits (the commit id that `git archive`
//! writes into the tarball is checked). Nothing upstream is ever copied into the checkout.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use considerate_models_lock::sha256_file;

use crate::cmd;
use crate::error::{Error, Result};

/// One upstream repository at one commit.
pub struct Archive {
    /// the archive's file name in the vendor folder
    pub file: &'static str,
    /// its top folder, which catkin's source space holds (and patches are named after)
    pub folder: &'static str,
    pub repo: &'static str,
    pub commit: &'static str,
    /// of the vendor folder's archive; a fetched one is checked by its commit id instead
    pub sha256: &'static str,
}

pub const ARCHIVES: [Archive; 3] = [
    Archive {
        file: "navigation-9ad644198e13.tar.gz",
        folder: "navigation",
        repo: "ros-planning/navigation",
        commit: "9ad644198e132d0e950579a3bc72c29da46e60b0",
        sha256: "c14b311c76e1ffc03c17a23fdfcb393cddbb1b41e244c9a2ff6c5907662451a9",
    },
    Archive {
        file: "openslam_gmapping-5105476edb12.tar.gz",
        folder: "openslam_gmapping",
        repo: "ros-perception/openslam_gmapping",
        commit: "5105476edb125bd3e05df3583b5817c486238dec",
        sha256: "363fa1cdf40ae8e5ff4d983ad5294345f5fb40f144b5a199b561492f6870557d",
    },
    Archive {
        file: "slam_gmapping-0835d19c69da.tar.gz",
        folder: "slam_gmapping",
        repo: "ros-perception/slam_gmapping",
        commit: "0835d19c69dae36c98b8fa337f4cc2162bdbaf0c",
        sha256: "0a57439ba9f5a2cec804f9fe167f18ff842e42a7a9f2e96ee2658c574468debd",
    },
];

/// Where the archives are looked for: $CONSIDERATE_VENDOR_DIR, else the shared vendor
/// folder beside the checkout (`../shared/vendor/ros1-navigation`).
pub fn vendor_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CONSIDERATE_VENDOR_DIR").filter(|d| !d.is_empty()) {
        Some(d) => PathBuf::from(d),
        None => root.join("../shared/vendor/ros1-navigation"),
    }
}

/// The commit id `git archive` recorded in a .tar.gz (its pax header), if any.
fn tar_commit(path: &Path) -> Result<Option<String>> {
    let file = std::fs::File::open(path).map_err(Error::io(path))?;
    let mut gunzip = Command::new("gzip");
    gunzip.args(["-dc"]).stdin(file).stdout(Stdio::piped());
    let mut child = cmd::spawn(&mut gunzip)?;
    let stdout = child.stdout.take().ok_or_else(|| Error::failed("gzip: no output"))?;
    let out = Command::new("git")
        .arg("get-tar-commit-id")
        .stdin(stdout)
        .output()
        .map_err(|source| Error::Spawn { program: "git get-tar-commit-id".into(), source })?;
    // git stops reading after the header: gzip may end on a broken pipe, which is fine
    let _ = child.wait();
    let id = String::from_utf8_lossy(&out.stdout).trim().to_string();
    Ok((out.status.success() && !id.is_empty()).then_some(id))
}

fn check_commit(a: &Archive, path: &Path) -> Result<()> {
    match tar_commit(path)? {
        Some(id) if id == a.commit => Ok(()),
        Some(id) => Err(Error::failed(format!(
            "{}: is commit {id} of {}, not the pinned {}",
            path.display(),
            a.repo,
            a.commit
        ))),
        None => Err(Error::failed(format!(
            "{}: no commit id in the archive (not made by git archive?)",
            path.display()
        ))),
    }
}

/// The archive as a checked local file: the vendor folder's, or a download in `downloads`.
pub fn obtain(a: &Archive, vendor: &Path, downloads: &Path) -> Result<(PathBuf, &'static str)> {
    let local = vendor.join(a.file);
    if local.is_file() {
        let sha = sha256_file(&local).map_err(Error::io(&local))?;
        if sha != a.sha256 {
            return Err(Error::failed(format!(
                "{}: sha256 {sha}, expected {} (a changed vendor archive)",
                local.display(),
                a.sha256
            )));
        }
        check_commit(a, &local)?;
        return Ok((local, "vendor folder"));
    }
    let got = downloads.join(format!("{}-{}.tar.gz", a.folder, a.commit));
    if got.is_file() && check_commit(a, &got).is_ok() {
        return Ok((got, "downloaded before"));
    }
    std::fs::create_dir_all(downloads).map_err(Error::io(downloads))?;
    let url = format!("https://github.com/{}/archive/{}.tar.gz", a.repo, a.commit);
    let part = got.with_extension("part");
    cmd::run(Command::new("curl").args(["-fsSL", "--retry", "3", "-o"]).arg(&part).arg(&url))
        .map_err(|e| {
            Error::Unavailable(format!(
                "{e}: {} is not in {} and could not be fetched from {url}; set \
                 CONSIDERATE_VENDOR_DIR to a folder holding it",
                a.file,
                vendor.display()
            ))
        })?;
    check_commit(a, &part)?;
    std::fs::rename(&part, &got).map_err(Error::io(&got))?;
    Ok((got, "fetched"))
}
