//! The crate's integration tests, one binary (ripgrep's layout): each module covers one
//! area, `common` holds the shared fixtures (`tests/data`).

mod bad_input;
mod common;
mod eval_sets;
mod human_db;
mod sentences;
