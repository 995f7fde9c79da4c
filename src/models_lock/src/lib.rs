//! The perception models' lock file, `src/vision/models.lock.yaml`: which model files the
//! set-up puts into the model cache, with the sha256 and size each must have.
//!
//! One parser for everyone who reads the lock: the vision crate refuses a model file whose
//! hash is not the locked one, and `cargo xtask fetch-models` keeps, re-creates or checks
//! the cache with it. Pure Rust without system libraries, so xtask can build it on a machine
//! where nothing (ROS, OpenCV) is installed yet.

mod check;
mod error;
mod lock;

pub use check::{sha256_file, verify, Mismatch};
pub use error::{Error, Result};
pub use lock::{Entry, Lock};
