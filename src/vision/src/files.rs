//! Reading the crate's text files (configuration, labels, the people files) with errors
//! that name the file.

use std::path::Path;

use serde::de::DeserializeOwned;

use crate::error::{Error, Result};

/// The whole file as text.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::read(path, e))
}

/// A YAML document as `T`; `origin` names it in the error.
pub fn parse_yaml<T: DeserializeOwned>(origin: &str, text: &str) -> Result<T> {
    serde_yaml_ng::from_str(text)
        .map_err(|source| Error::Yaml { origin: origin.to_string(), source })
}

/// A YAML file as `T`.
pub fn load_yaml<T: DeserializeOwned>(path: &Path) -> Result<T> {
    parse_yaml(&path.display().to_string(), &read_text(path)?)
}

/// A semantic graph file (`considerate_planning`'s YAML format).
pub fn load_graph(path: &Path) -> Result<considerate_planning::graph::Graph> {
    considerate_planning::graph::Graph::from_yaml_str(&read_text(path)?)
        .map_err(|source| Error::Graph { path: path.display().to_string(), source })
}
