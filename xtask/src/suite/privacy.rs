//! The robot's state folder ($ROS_HOME/considerate) holds personal data: after every rostest
//! it must be 0700 and everything in it private (folders 0700, files 0600), whichever node
//! made it first.

use crate::error::Error;
use std::os::unix::fs::PermissionsExt;
use std::path::Path;

/// Ok when private (or absent); otherwise what is open: the folder's mode, or "MODE PATH"
/// lines of the entries.
pub fn open_entries(folder: &Path) -> Result<(), Error> {
    let Ok(meta) = std::fs::metadata(folder) else { return Ok(()) };
    if !meta.is_dir() {
        return Ok(());
    }
    let mode = meta.permissions().mode() & 0o7777;
    if mode != 0o700 {
        return Err(Error::failed(format!("{} is {mode:o}, not 700", folder.display())));
    }
    let mut open = Vec::new();
    walk(folder, folder, &mut open);
    if open.is_empty() {
        Ok(())
    } else {
        Err(Error::failed(format!("not private in {}: {}", folder.display(), open.join("\n"))))
    }
}

fn walk(top: &Path, dir: &Path, open: &mut Vec<String>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<_> = entries.flatten().collect();
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let path = e.path();
        // links are not followed (as find does not)
        let Ok(meta) = std::fs::symlink_metadata(&path) else { continue };
        let mode = meta.permissions().mode() & 0o7777;
        let want = if meta.is_dir() {
            0o700
        } else if meta.is_file() {
            0o600
        } else {
            continue;
        };
        if mode != want {
            open.push(format!("{mode:o} {}", path.strip_prefix(top).unwrap_or(&path).display()));
        }
        if meta.is_dir() {
            walk(top, &path, open);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chmod(p: &Path, mode: u32) {
        std::fs::set_permissions(p, std::fs::Permissions::from_mode(mode)).unwrap();
    }

    #[test]
    fn folders_700_files_600() {
        let d = tempfile::tempdir().unwrap();
        let f = d.path().join("considerate");
        assert!(open_entries(&f).is_ok(), "absent is fine");
        std::fs::create_dir(&f).unwrap();
        chmod(&f, 0o755);
        assert_eq!(
            open_entries(&f).unwrap_err().to_string(),
            format!("{} is 755, not 700", f.display())
        );
        chmod(&f, 0o700);
        std::fs::create_dir(f.join("sub")).unwrap();
        chmod(&f.join("sub"), 0o700);
        std::fs::write(f.join("sub/people.yaml"), "x").unwrap();
        chmod(&f.join("sub/people.yaml"), 0o644);
        std::fs::write(f.join("ok.yaml"), "x").unwrap();
        chmod(&f.join("ok.yaml"), 0o600);
        let e = open_entries(&f).unwrap_err().to_string();
        assert!(e.ends_with(": 644 sub/people.yaml"), "{e}");
        chmod(&f.join("sub/people.yaml"), 0o600);
        assert!(open_entries(&f).is_ok());
    }
}
