//! Detection, keypoint and activity figures on the hand-labelled photos, for each model set side
//! by side: `multipose_refined + yolov3_tiny` (the default: `multipose_detector` with SinglePose
//! on every person too, each keypoint from the surer of the two models),
//! `multipose_detector + yolov3_tiny` (MultiPose's people plus YOLO's persons too small for
//! MultiPose that none of them overlaps), MultiPose alone with
//! YOLOv3-tiny's objects, MultiPose with CenterNet's, and `yolo_movenet` (YOLO for people and
//! objects, SinglePose on each person: the set before).
//!
//!   cargo run --release -p considerate_vision --bin vision_eval -- [--markdown FILE] [--png DIR]
//!
//! Images: scripts/fetch_test_images.sh (sha256-checked again here); labels:
//! catkin_ws/src/considerate/test/vision/{ground_truth,activity_cases}.yaml. `--png`: every
//! model set's annotated photos, a folder each (DIR/movenet_multipose+yolov3_tiny, ...).

use std::fmt::Write as _;
use std::path::Path;

use considerate_vision::models;
use considerate_vision::photo_eval::{self, Figures, Report};
use considerate_vision::runtime::{Networks, ObjectModel, Options, PeopleModel};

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
    let dir = models::default_dir().join("eval_images");
    let mut reports: Vec<(String, Report)> = Vec::new();
    let sets = [
        (PeopleModel::MultiPoseRefined, ObjectModel::YoloV3Tiny),
        (PeopleModel::MultiPoseDetector, ObjectModel::YoloV3Tiny),
        (PeopleModel::MultiPose, ObjectModel::YoloV3Tiny),
        (PeopleModel::MultiPose, ObjectModel::CenterNet),
        (PeopleModel::YoloMoveNet, ObjectModel::YoloV3Tiny),
    ];
    for (people, objects) in sets {
        let o = Options { people, objects, ..Options::default() };
        let mut nets = Networks::load(&models::default_dir(), &o).unwrap_or_else(|e| {
            eprintln!("vision_eval: {e}");
            std::process::exit(2)
        });
        let png = png.as_ref().map(|d| d.join(o.set_name().replace(" + ", "+")));
        if let Some(d) = &png {
            if let Err(e) = std::fs::create_dir_all(d) {
                eprintln!("vision_eval: cannot create {}: {e}", d.display());
                std::process::exit(2)
            }
        }
        let report = photo_eval::run(&mut nets, &root, &dir, png.as_deref()).unwrap_or_else(|e| {
            eprintln!("vision_eval: {e}");
            std::process::exit(2)
        });
        reports.push((format!("`{}`", o.set_name()), report));
    }
    let mut out = String::new();
    let _ = writeln!(out, "# Visual perception on package-shipped photos\n");
    let _ = writeln!(
        out,
        "`cargo run --release -p considerate_vision --bin vision_eval`: the model sets on the same \
         photos and labels; the development part (the photos the models and thresholds were \
         chosen on), then the held-out part (never looked at while choosing).\n"
    );
    let names: Vec<String> = reports.iter().map(|(m, _)| m.clone()).collect();
    let _ =
        writeln!(out, "| figure | {} |\n|---{}|", names.join(" | "), "|---".repeat(names.len()));
    let row = |label: &str, f: &dyn Fn(&Report) -> String| {
        let cells: Vec<String> = reports.iter().map(|(_, r)| f(r)).collect();
        format!("| {label} | {} |\n", cells.join(" | "))
    };
    let counts = |c: &considerate_vision::eval::Counts| {
        format!("{:.3} / {:.3} ({} / {} / {})", c.precision(), c.recall(), c.tp, c.fp, c.fn_)
    };
    type Part = fn(&Report) -> &Figures;
    let parts: [(&str, Part); 2] = [("", |r| &r.dev), ("held out: ", |r| &r.held_out)];
    for (prefix, part) in parts {
        let label = |l: &str| format!("{prefix}{l}");
        out += &row(&label("persons: precision / recall (TP / FP / FN)"), &|r| {
            counts(&part(r).people)
        });
        out += &row(&label("persons found: small / medium / frame-filling"), &|r| {
            let v: Vec<String> =
                part(r).by_size.iter().map(|(f, n)| format!("{f} of {n}")).collect();
            v.join(" / ")
        });
        out += &row(&label("other objects: precision / recall (TP / FP / FN)"), &|r| {
            counts(&part(r).objects)
        });
        let pck = |f: &Figures, v: f64| {
            if f.keypoints == 0 {
                "- (no points labelled)".to_string()
            } else {
                format!("{v:.3}")
            }
        };
        out += &row(&label("keypoint PCK@0.1"), &|r| pck(part(r), part(r).pck10()));
        out += &row(&label("keypoint PCK@0.05"), &|r| pck(part(r), part(r).pck05()));
        out += &row(&label("activity accuracy"), &|r| format!("{:.3}", part(r).activity()));
    }
    out += &row("activity cases", &|r| format!("{} of {}", r.cases_ok, r.cases));
    out.push('\n');
    for (_, r) in &reports {
        out += &r.markdown;
        out.push('\n');
    }
    print!("{out}");
    if let Some(f) = markdown {
        std::fs::write(&f, &out).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
}
