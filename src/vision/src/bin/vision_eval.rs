//! Detection, keypoint and activity figures on the hand-labelled photos.
//!
//!   cargo run --release -p considerate_vision --bin vision_eval -- [--markdown FILE] [--png DIR]
//!
//! Images: scripts/fetch_test_images.sh (sha256-checked again here); labels:
//! catkin_ws/src/considerate/test/vision/{ground_truth,activity_cases}.yaml.

use std::path::Path;

use considerate_vision::models;
use considerate_vision::photo_eval;
use considerate_vision::runtime::{Networks, Options};

fn main() {
    let mut markdown: Option<String> = None;
    let mut png: Option<std::path::PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--markdown" => markdown = args.next(),
            "--png" => png = args.next().map(Into::into),
            _ => {
                eprintln!("usage: vision_eval [--markdown FILE] [--png DIR]");
                std::process::exit(2);
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../catkin_ws/src/considerate");
    let mut nets =
        Networks::load(&models::default_dir(), &Options::default()).unwrap_or_else(|e| {
            eprintln!("vision_eval: {e}");
            std::process::exit(2)
        });
    let dir = models::default_dir().join("eval_images");
    let report = photo_eval::run(&mut nets, &root, &dir, png.as_deref()).unwrap_or_else(|e| {
        eprintln!("vision_eval: {e}");
        std::process::exit(2)
    });
    print!("{}", report.markdown);
    if let Some(f) = markdown {
        std::fs::write(&f, &report.markdown).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
}
