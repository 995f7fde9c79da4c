//! The rostest results: rosunit-*.xml files (JUnit), summed.

use std::path::Path;

use crate::error::{Error, Result};

/// Test cases run and failed (failures + errors), summed over documents.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Totals {
    pub tests: u64,
    pub failed: u64,
}

/// One JUnit document: a `<testsuite>` or a `<testsuites>` of them.
fn totals(xml: &str) -> std::result::Result<Totals, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let suites: Vec<_> = if root.has_tag_name("testsuite") {
        vec![root]
    } else {
        root.children().filter(|n| n.has_tag_name("testsuite")).collect()
    };
    let mut t = Totals::default();
    for s in suites {
        let count = |attr: &str| -> std::result::Result<u64, String> {
            s.attribute(attr).map_or(Ok(0), |v| {
                v.trim().parse().map_err(|_| format!("{attr}=\"{v}\" is not a count"))
            })
        };
        t.tests += count("tests")?;
        t.failed += count("failures")? + count("errors")?;
    }
    Ok(t)
}

/// The sum over `dir/rosunit-*.xml` (none: zero).
pub fn sum_dir(dir: &Path) -> Result<Totals> {
    let mut sum = Totals::default();
    let Ok(entries) = std::fs::read_dir(dir) else { return Ok(sum) };
    for e in entries.flatten() {
        let path = e.path();
        let name = e.file_name().to_string_lossy().into_owned();
        if !(name.starts_with("rosunit-") && name.ends_with(".xml")) {
            continue;
        }
        let text = std::fs::read_to_string(&path).map_err(Error::io(&path))?;
        let t = totals(&text).map_err(|m| Error::parse(path.display().to_string(), m))?;
        sum.tests += t.tests;
        sum.failed += t.failed;
    }
    Ok(sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_suite_or_many() {
        let one = r#"<?xml version="1.0"?><testsuite name="a" tests="3" failures="1" errors="1"><testcase name="x"/></testsuite>"#;
        assert_eq!(totals(one).unwrap(), Totals { tests: 3, failed: 2 });
        let many = r#"<testsuites><testsuite tests="2" failures="0"/><testsuite tests="5" errors="0" failures="0"/><other tests="9"/></testsuites>"#;
        assert_eq!(totals(many).unwrap(), Totals { tests: 7, failed: 0 });
        assert!(totals("<testsuite tests=\"x\"/>").unwrap_err().contains("not a count"));
        assert!(totals("<testsuite").is_err());
    }

    #[test]
    fn a_folder_of_results() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(
            d.path().join("rosunit-a.xml"),
            r#"<testsuite tests="4" failures="0" errors="0"/>"#,
        )
        .unwrap();
        std::fs::write(
            d.path().join("rosunit-b.xml"),
            r#"<testsuite tests="1" failures="1" errors="0"/>"#,
        )
        .unwrap();
        std::fs::write(d.path().join("other.xml"), r#"<testsuite tests="100"/>"#).unwrap();
        assert_eq!(sum_dir(d.path()).unwrap(), Totals { tests: 5, failed: 1 });
        assert_eq!(sum_dir(&d.path().join("none")).unwrap(), Totals::default());
    }
}
