//! Frames per second of the whole perception pipeline at Pepper's resolution:
//! two 320x240 colour images (stitched to 320x480) plus a 320x240 depth image,
//! through stitching, people and keypoints, objects and the heuristics, for both
//! model sets one after the other in the same run (`yolo_movenet`: YOLOv3-tiny
//! and MoveNet SinglePose on every person, every frame; the default: one MultiPose
//! pass, CenterNet for objects when the scene changed or every 5th frame), and the
//! ratio. The frames are real photos (the evaluation images, or Debian's
//! person.jpg) squeezed to Pepper's size, each held for a few frames as a camera
//! watching a scene sees it.
//!
//!   cargo run --release -p considerate_vision --bin vision_bench -- [--frames N] [--threads T] [--hold H] [IMAGE...]
//!
//! `--hold H` (default 3): frames each photo is shown for; 1 makes every frame a new scene
//! (the object detector then runs on every frame with either model).

use std::path::{Path, PathBuf};
use std::time::Instant;

use considerate_vision::activity::AffordanceTable;
use considerate_vision::cv::read_image;
use considerate_vision::image::{DepthImage, RgbImage};
use considerate_vision::localize::{DepthView, Intrinsics};
use considerate_vision::models;
use considerate_vision::pipeline::{Config, Perception};
use considerate_vision::runtime::{Networks, Options, PeopleModel};
use nalgebra::Isometry3;

fn main() {
    let mut frames = 60usize;
    let mut threads = 2usize;
    let mut hold = 3usize;
    let mut images: Vec<PathBuf> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--frames" => frames = args.next().and_then(|v| v.parse().ok()).expect("--frames N"),
            "--threads" => threads = args.next().and_then(|v| v.parse().ok()).expect("--threads T"),
            "--hold" => hold = args.next().and_then(|v| v.parse().ok()).expect("--hold H"),
            "-h" | "--help" => {
                println!("vision_bench [--frames N] [--threads T] [--hold H] [IMAGE...]");
                return;
            }
            _ => images.push(PathBuf::from(a)),
        }
    }
    if images.is_empty() {
        let eval = models::default_dir().join("eval_images");
        if let Ok(rd) = std::fs::read_dir(&eval) {
            images = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
            images.sort();
        }
        if images.is_empty() {
            images.push(PathBuf::from("/usr/share/darknet/data/person.jpg"));
        }
    }
    let pairs: Vec<(RgbImage, RgbImage)> = images
        .iter()
        .map(|p| {
            let img = read_image(p).unwrap_or_else(|e| panic!("{e}")).resize(320, 480);
            (img.crop(0, 0, 320, 240), img.crop(0, 240, 320, 480))
        })
        .collect();
    let aff = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../catkin_ws/src/considerate/config/affordances.yaml");
    let table = AffordanceTable::load(&aff).unwrap_or_else(|e| panic!("{e}"));
    let mut fps = Vec::new();
    for people_model in [PeopleModel::YoloMoveNet, PeopleModel::MultiPose] {
        fps.push(bench(people_model, threads, frames, hold.max(1), &pairs, &table));
    }
    println!(
        "  ratio: {:.2} x the frame rate of yolo_movenet (the set before issue 17), same run, same frames",
        fps[1] / fps[0]
    );
}

/// One people model through the pipeline; its frames per second.
fn bench(
    people: PeopleModel,
    threads: usize,
    frames: usize,
    hold: usize,
    pairs: &[(RgbImage, RgbImage)],
    table: &AffordanceTable,
) -> f64 {
    let t = Instant::now();
    let o = Options { threads, people, ..Options::default() };
    let networks = Networks::load(&models::default_dir(), &o).unwrap_or_else(|e| {
        eprintln!("vision_bench: {e}");
        std::process::exit(2)
    });
    let load_ms = t.elapsed().as_secs_f64() * 1000.0;
    let mut p = Perception::new(networks, table.clone(), None, Config::default());
    let mut depth = DepthImage::new(320, 240);
    depth.data.iter_mut().for_each(|d| *d = 2.0);
    let k = Intrinsics::from_fov(320, 240, 57.2);
    let view = DepthView {
        depth: &depth,
        depth_k: Intrinsics::from_fov(320, 240, 58.0),
        top_k: k,
        optical_to_map: Isometry3::identity(),
        top_to_depth: Isometry3::identity(),
    };
    // Warm-up: the first runs allocate and pick kernels.
    for (a, b) in pairs.iter().take(3) {
        p.process(a, b, Some(&view), &[], &|_| None).unwrap();
    }
    let mut sum = [0.0f64; 4];
    let (mut people_seen, mut objects, mut object_passes) = (0usize, 0usize, 0usize);
    let t = Instant::now();
    for i in 0..frames {
        // each photo held for `hold` frames: a camera watching a scene, not a slide show
        let (a, b) = &pairs[(i / hold) % pairs.len()];
        let r = p.process(a, b, Some(&view), &[], &|_| None).unwrap();
        sum[0] += r.times.stitch_ms;
        sum[1] += r.times.detect_ms;
        sum[2] += r.times.keypoints_ms;
        sum[3] += r.times.heuristics_ms;
        object_passes += (r.times.detect_ms > 0.0) as usize;
        people_seen += r.people.len();
        objects += r.detections.len();
    }
    let wall = t.elapsed().as_secs_f64();
    let n = frames as f64;
    let fps = n / wall;
    println!("vision_bench `{}`: {frames} frames of 2 x 320x240 colour + 320x240 depth from {} photo(s), each held {hold} frames, {threads} ONNX Runtime threads", o.set_name(), pairs.len());
    println!("  model load + sha256 check: {load_ms:.0} ms");
    println!("  per frame: stitch {:.2} ms | objects (on {:.0} % of frames) {:.1} ms | people + keypoints ({:.1} people) {:.1} ms | heuristics {:.2} ms", sum[0] / n, 100.0 * object_passes as f64 / n, sum[1] / n, people_seen as f64 / n, sum[2] / n, sum[3] / n);
    println!("  detections per frame: {:.1}", objects as f64 / n);
    println!("  throughput: {fps:.2} fps ({:.1} ms per frame; target >= 5 fps, Pepper's cameras ran at 4 fps in the thesis)", wall * 1000.0 / n);
    fps
}
