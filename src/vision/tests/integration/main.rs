//! The crate's integration tests, one test binary (ripgrep's layout): the real networks
//! through ONNX Runtime on real photos and on the simulated household. They need the
//! set-up's models, the labelled photos and Debian's darknet photo, and fail (never skip)
//! without them, saying how to fetch them.

mod localization_sim;
mod networks;
mod people_sim;
mod photos;
