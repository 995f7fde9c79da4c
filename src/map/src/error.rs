use std::fmt;
use std::path::{Path, PathBuf};

/// A map, image or graph file problem: names the file, the field (when there is one) and
/// what is wrong, on one line.
#[derive(Debug, Clone, PartialEq)]
pub struct MapError {
    pub file: PathBuf,
    pub field: Option<String>,
    pub problem: String,
}

impl MapError {
    pub fn new(file: &Path, field: Option<&str>, problem: impl Into<String>) -> Self {
        MapError {
            file: file.to_path_buf(),
            field: field.map(str::to_string),
            problem: problem.into(),
        }
    }
    pub fn field(file: &Path, field: &str, problem: impl Into<String>) -> Self {
        Self::new(file, Some(field), problem)
    }
    pub fn file(file: &Path, problem: impl Into<String>) -> Self {
        Self::new(file, None, problem)
    }
}

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Keep it on one line whatever the underlying message contains.
        let problem = self.problem.replace('\n', " ");
        match &self.field {
            Some(field) => write!(f, "{}: field '{}': {}", self.file.display(), field, problem),
            None => write!(f, "{}: {}", self.file.display(), problem),
        }
    }
}

impl std::error::Error for MapError {}
