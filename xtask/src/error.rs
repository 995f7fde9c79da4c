//! The one error type of xtask: every failure says what is wrong and, where there is one,
//! what to run about it.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// wrong command-line arguments (the usage is printed with it)
    #[error("{0}")]
    Usage(String),
    /// a check or a step that did not pass; the text names it and what to do
    #[error("{0}")]
    Failed(String),
    #[error("{program}: cannot start: {source}{}", hint(.program))]
    Spawn { program: String, source: std::io::Error },
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{what}: {message}")]
    Parse { what: String, message: String },
    #[error(transparent)]
    Lock(#[from] considerate_models_lock::Error),
    #[error("interrupted")]
    Interrupted,
    /// something optional that this machine cannot get (the text says what and why)
    #[error("{0}")]
    Unavailable(String),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub fn failed(message: impl Into<String>) -> Error {
        Error::Failed(message.into())
    }

    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Error {
        let path = path.into();
        move |source| Error::Io { path, source }
    }

    pub fn parse(what: impl Into<String>, message: impl ToString) -> Error {
        Error::Parse { what: what.into(), message: message.to_string() }
    }
}

fn hint(program: &str) -> &'static str {
    if program == "cargo" {
        " (install a Rust toolchain)"
    } else {
        " (run ./setup.sh)"
    }
}
