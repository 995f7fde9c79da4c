use std::path::{Path, PathBuf};

/// A map, image or graph file problem: names the file, the field (when there is one) and
/// what is wrong, on one line. The crate's one error type.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", one_line(.file, .field.as_deref(), .problem))]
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

/// One line whatever the underlying message contains.
fn one_line(file: &Path, field: Option<&str>, problem: &str) -> String {
    let problem = problem.replace('\n', " ");
    match field {
        Some(field) => format!("{}: field '{field}': {problem}", file.display()),
        None => format!("{}: {problem}", file.display()),
    }
}
