use std::path::PathBuf;

/// What can be wrong with the lock file or with a model file checked against it.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("models.lock.yaml: {0}")]
    Yaml(#[from] serde_yaml_ng::Error),
    #[error("models.lock.yaml lists no files with a sha256")]
    Empty,
    #[error("{0}: not listed in models.lock.yaml")]
    NotListed(String),
    #[error("{}: model file missing", .0.display())]
    Missing(PathBuf),
    #[error("{}: cannot read: {source}", path.display())]
    Unreadable { path: PathBuf, source: std::io::Error },
    #[error("{}: sha256 {got} is not the expected {want} (corrupt or a different version)", path.display())]
    Mismatch { path: PathBuf, got: String, want: String },
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
