//! Frames per second of the whole perception pipeline at Pepper's resolution:
//! two 320x240 colour images (stitched to 320x480) plus a 320x240 depth image,
//! through stitching, people and keypoints, objects and the heuristics, for five
//! model sets taking turns of 15 frames in the same run: the pipeline as issue 17 found it
//! (`yolo_movenet`: YOLOv3-tiny and MoveNet SinglePose on every person, every frame, with
//! ONNX Runtime's threads spinning after each run), the same set with today's threads,
//! `movenet_multipose` (one MultiPose pass, YOLOv3-tiny for objects when the scene changed or
//! every 5th frame), `multipose_detector` (the same, plus SinglePose on the persons too small
//! for MultiPose that only YOLO found) and `multipose_refined`, the default (the same, plus
//! SinglePose on every MultiPose person); then the ratios. The frames are
//! real photos (the evaluation images, or Debian's person.jpg) squeezed to Pepper's size,
//! each held for a few frames as a camera watching a scene sees it.
//!
//!   cargo run --release -p considerate_vision --bin vision_bench -- [--frames N] [--threads T] [--hold H] [--noise A] [IMAGE...]
//!
//! `--hold H` (default 3): frames each photo is shown for; 1 makes every frame a new scene
//! (the object detector then runs on every frame with either model). `--noise A` (default 0):
//! every pixel of every frame off by up to +-A grey levels, drawn anew each frame (a real
//! camera's held frames are never bit-identical); every set sees the same frames.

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

/// `img` with every channel value moved by up to +-`amp`, the same for the same `seed`.
fn noisy(img: &RgbImage, amp: u8, seed: u32) -> RgbImage {
    let mut out = img.clone();
    let mut state = seed.wrapping_mul(2654435761);
    let span = 2 * amp as u32 + 1;
    for v in out.data.iter_mut() {
        state = state.wrapping_mul(1664525).wrapping_add(1013904223);
        *v = (*v as i32 + ((state >> 8) % span) as i32 - amp as i32).clamp(0, 255) as u8;
    }
    out
}

fn main() {
    let mut frames = 60usize;
    let mut threads = 2usize;
    let mut hold = 3usize;
    let mut noise = 0u8;
    let mut images: Vec<PathBuf> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--frames" => frames = args.next().and_then(|v| v.parse().ok()).expect("--frames N"),
            "--threads" => threads = args.next().and_then(|v| v.parse().ok()).expect("--threads T"),
            "--hold" => hold = args.next().and_then(|v| v.parse().ok()).expect("--hold H"),
            "--noise" => {
                noise = args.next().and_then(|v| v.parse().ok()).expect("--noise A (0-255)")
            }
            "-h" | "--help" => {
                println!(
                    "vision_bench [--frames N] [--threads T] [--hold H] [--noise A] [IMAGE...]"
                );
                return;
            }
            _ => images.push(PathBuf::from(a)),
        }
    }
    if images.is_empty() {
        let eval = models::default_dir().join("eval_images");
        if let Ok(rd) = std::fs::read_dir(&eval) {
            // the photos (not the video whose frames are labelled too)
            let photo = |p: &Path| {
                let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
                ["jpg", "jpeg", "png"].contains(&ext.to_ascii_lowercase().as_str())
            };
            images = rd.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| photo(p)).collect();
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
    let set =
        |people, spin_threads| Options { threads, people, spin_threads, ..Options::default() };
    let sets = [
        set(PeopleModel::YoloMoveNet, true),
        set(PeopleModel::YoloMoveNet, false),
        set(PeopleModel::MultiPose, false),
        set(PeopleModel::MultiPoseDetector, false),
        set(PeopleModel::MultiPoseRefined, false),
    ];
    let mut runs: Vec<Run> = sets.iter().map(|o| Run::new(o, &table)).collect();
    for run in &mut runs {
        // warm-up: the first runs allocate and pick kernels
        for (a, b) in pairs.iter().take(3) {
            run.frame(a, b, false);
        }
    }
    // the sets take turns, BLOCK frames each, so a machine that slows down or speeds up (it
    // is shared) slows all of them alike and the ratios hold; turns of one frame would
    // measure the caches instead (three models evicting each other: MultiPose 62 ms a frame
    // against 38 ms alone)
    let hold = hold.max(1);
    for start in (0..frames).step_by(BLOCK) {
        for run in &mut runs {
            for i in start..(start + BLOCK).min(frames) {
                // each photo held for `hold` frames: a camera watching a scene, not a slide show
                let (a, b) = &pairs[(i / hold) % pairs.len()];
                if noise == 0 {
                    run.frame(a, b, true);
                } else {
                    let seed = i as u32 * 2 + 1;
                    run.frame(&noisy(a, noise, seed), &noisy(b, noise, seed + 1), true);
                }
            }
        }
    }
    let fps: Vec<f64> = runs.iter().map(|r| r.report(frames, hold, pairs.len(), threads)).collect();
    if noise > 0 {
        println!(
            "  every frame's pixels off by up to +-{noise} grey levels, drawn anew each frame"
        );
    }
    println!("  same run, same frames, in turns of {BLOCK} frames:");
    for (o, f) in sets.iter().zip(&fps).skip(2) {
        println!(
            "  ratio: {} {:.2} x the frame rate of the pipeline as issue 17 found it, {:.2} x yolo_movenet with the same threads",
            o.people.name(),
            f / fps[0],
            f / fps[1]
        );
    }
}

/// Frames a model set runs before the next one takes its turn.
const BLOCK: usize = 15;

/// One model set through the pipeline, and its times so far.
struct Run {
    name: String,
    load_ms: f64,
    perception: Perception,
    depth: DepthImage,
    /// stitch, objects, people + keypoints, heuristics (ms, summed), and the wall time (s)
    sum: [f64; 4],
    wall: f64,
    people_seen: usize,
    detections: usize,
    object_passes: usize,
}

impl Run {
    fn new(o: &Options, table: &AffordanceTable) -> Run {
        let t = Instant::now();
        let networks = Networks::load(&models::default_dir(), o).unwrap_or_else(|e| {
            eprintln!("vision_bench: {e}");
            std::process::exit(2)
        });
        let load_ms = t.elapsed().as_secs_f64() * 1000.0;
        let mut depth = DepthImage::new(320, 240);
        depth.data.iter_mut().for_each(|d| *d = 2.0);
        Run {
            name: if o.spin_threads {
                format!("{} (threads spinning, as issue 17 found it)", o.set_name())
            } else {
                o.set_name()
            },
            load_ms,
            perception: Perception::new(networks, table.clone(), None, Config::default()),
            depth,
            sum: [0.0; 4],
            wall: 0.0,
            people_seen: 0,
            detections: 0,
            object_passes: 0,
        }
    }

    /// One frame; `count`: into the figures (false while warming up).
    fn frame(&mut self, top: &RgbImage, bottom: &RgbImage, count: bool) {
        let k = Intrinsics::from_fov(320, 240, 57.2);
        let view = DepthView {
            depth: &self.depth,
            depth_k: Intrinsics::from_fov(320, 240, 58.0),
            top_k: k,
            optical_to_map: Isometry3::identity(),
            top_to_depth: Isometry3::identity(),
        };
        let t = Instant::now();
        let r = self.perception.process(top, bottom, Some(&view), &[], &|_| None).unwrap();
        if !count {
            return;
        }
        self.wall += t.elapsed().as_secs_f64();
        self.sum[0] += r.times.stitch_ms;
        self.sum[1] += r.times.detect_ms;
        self.sum[2] += r.times.keypoints_ms;
        self.sum[3] += r.times.heuristics_ms;
        self.object_passes += (r.times.detect_ms > 0.0) as usize;
        self.people_seen += r.people.len();
        self.detections += r.detections.len();
    }

    /// Prints the figures; the frames per second.
    fn report(&self, frames: usize, hold: usize, photos: usize, threads: usize) -> f64 {
        let n = frames as f64;
        let fps = n / self.wall;
        let sum = &self.sum;
        println!("vision_bench `{}`: {frames} frames of 2 x 320x240 colour + 320x240 depth from {photos} photo(s), each held {hold} frames, {threads} ONNX Runtime threads", self.name);
        println!("  model load + sha256 check: {:.0} ms", self.load_ms);
        println!("  per frame: stitch {:.2} ms | objects (on {:.0} % of frames) {:.1} ms | people + keypoints ({:.1} people) {:.1} ms | heuristics {:.2} ms", sum[0] / n, 100.0 * self.object_passes as f64 / n, sum[1] / n, self.people_seen as f64 / n, sum[2] / n, sum[3] / n);
        println!("  detections per frame: {:.1}", self.detections as f64 / n);
        println!("  throughput: {fps:.2} fps ({:.1} ms per frame; target >= 5 fps, Pepper's cameras ran at 4 fps in the thesis)", self.wall * 1000.0 / n);
        fps
    }
}
