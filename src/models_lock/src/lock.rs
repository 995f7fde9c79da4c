use serde_yaml_ng::Value;

use crate::{Error, Result};

/// One file of the lock.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    pub name: String,
    /// lower-case hex
    pub sha256: String,
    pub size: Option<u64>,
    /// the registry package and what was taken or converted from it
    pub source: Option<String>,
    pub licence: Option<String>,
}

/// The parsed lock: its entries in file order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Lock {
    pub files: Vec<Entry>,
}

impl Lock {
    /// Parses a lock. The entries may be a list (each with `name` or `file`) or a map of
    /// name -> entry, at the top or under `files:`; entries without a sha256 are left out.
    pub fn parse(text: &str) -> Result<Lock> {
        let v: Value = serde_yaml_ng::from_str(text)?;
        let v = v.get("files").cloned().unwrap_or(v);
        let files: Vec<Entry> = match &v {
            Value::Sequence(s) => s.iter().filter_map(|e| entry(None, e)).collect(),
            Value::Mapping(m) => m.iter().filter_map(|(k, e)| entry(k.as_str(), e)).collect(),
            _ => Vec::new(),
        };
        if files.is_empty() {
            return Err(Error::Empty);
        }
        Ok(Lock { files })
    }

    pub fn get(&self, name: &str) -> Option<&Entry> {
        self.files.iter().find(|e| e.name == name)
    }

    /// The lock's layout (also the cache's manifest.yaml): `header` (comment lines), then
    /// every entry with one key a line, text values quoted.
    pub fn render(&self, header: &str) -> String {
        let mut out = String::from(header.trim_end_matches('\n'));
        out.push_str("\nfiles:\n");
        for e in &self.files {
            out += &format!("  - name: {}\n    sha256: {}\n", e.name, e.sha256);
            if let Some(size) = e.size {
                out += &format!("    size: {size}\n");
            }
            for (key, value) in [("source", &e.source), ("licence", &e.licence)] {
                if let Some(v) = value {
                    out += &format!("    {key}: {}\n", quote(v));
                }
            }
        }
        out
    }
}

fn entry(key: Option<&str>, e: &Value) -> Option<Entry> {
    let text = |k: &str| e.get(k).and_then(Value::as_str).map(str::to_string);
    let name = key.map(str::to_string).or_else(|| text("name")).or_else(|| text("file"))?;
    Some(Entry {
        name,
        sha256: text("sha256")?.to_ascii_lowercase(),
        size: e.get("size").and_then(Value::as_u64),
        source: text("source"),
        licence: text("licence"),
    })
}

/// A YAML double-quoted scalar.
fn quote(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

#[cfg(test)]
mod tests {
    use super::*;

    const LOCK: &str = "# comment\nfiles:\n  - name: a.onnx\n    sha256: ABCD\n    size: 12\n    source: \"PyPI \\\"x\\\" 1.0\"\n    licence: \"MIT\"\n  - name: b.names\n    sha256: ef01\n";

    #[test]
    fn reads_the_list_layout() {
        let lock = Lock::parse(LOCK).unwrap();
        assert_eq!(lock.files.len(), 2);
        let a = lock.get("a.onnx").unwrap();
        assert_eq!((a.sha256.as_str(), a.size), ("abcd", Some(12)));
        assert_eq!(a.source.as_deref(), Some("PyPI \"x\" 1.0"));
        assert_eq!(lock.get("b.names").unwrap().size, None);
        assert!(lock.get("c").is_none());
    }

    #[test]
    fn reads_maps_and_the_file_key() {
        let alt = Lock::parse("a.onnx: {sha256: ABC}\n").unwrap();
        assert_eq!((alt.files[0].name.as_str(), alt.files[0].sha256.as_str()), ("a.onnx", "abc"));
        let file_key =
            Lock::parse("files:\n  - file: x\n    sha256: 00\n  - name: nohash\n").unwrap();
        assert_eq!(file_key.files.len(), 1);
        assert_eq!(file_key.files[0].name, "x");
    }

    #[test]
    fn refuses_an_empty_or_broken_lock() {
        assert!(matches!(Lock::parse("files: []"), Err(Error::Empty)));
        assert!(matches!(Lock::parse("files: [unclosed"), Err(Error::Yaml(_))));
        let e = Lock::parse("files: []").unwrap_err().to_string();
        assert!(e.contains("no files with a sha256"), "{e}");
    }

    #[test]
    fn render_reads_back_the_same() {
        let lock = Lock::parse(LOCK).unwrap();
        let text = lock.render("# header\n");
        assert!(
            text.starts_with("# header\nfiles:\n  - name: a.onnx\n    sha256: abcd\n"),
            "{text}"
        );
        assert_eq!(Lock::parse(&text).unwrap(), lock);
    }

    #[test]
    fn the_committed_lock_renders_as_it_is() {
        // `fetch-models --update-lock` rewrites the lock with render: unchanged files must
        // give the same bytes, so a re-run shows no diff
        let text = include_str!("../../vision/models.lock.yaml");
        let header: String =
            text.lines().take_while(|l| l.starts_with('#')).map(|l| format!("{l}\n")).collect();
        assert_eq!(Lock::parse(text).unwrap().render(&header), text);
    }
}
