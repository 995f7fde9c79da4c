//! The thesis's human-localization test (Section 5.2.1) in simulation: the
//! robot stands in the household's living room, a person walks the perimeter
//! of a 1.2 m square 1.5 m to 2.7 m in front of it, and every view rendered
//! by the simulated Pepper head goes through the real perception pipeline.
//! Prints the error of each point and the mean and maximum beside the
//! thesis's 0.28 m / 0.58 m.
//!
//!   cargo run --release -p considerate_vision --bin vision_localization -- \
//!       [--points N] [--pose X,Y,YAW_DEG] [--threads T] [--png DIR]

use std::path::PathBuf;

use considerate_vision::cv::{annotate, write_png};
use considerate_vision::models;
use considerate_vision::pipeline::{Config, Perception};
use considerate_vision::runtime::{Networks, Options};
use considerate_vision::sim_camera::{depth_to_grey, Pose2};
use considerate_vision::sim_localization::*;
use considerate_vision::stitch::stitch;

fn usage() -> ! {
    eprintln!("vision_localization [--points N] [--pose X,Y,YAW_DEG] [--threads T] [--png DIR]");
    std::process::exit(2)
}

fn fail(e: impl std::fmt::Display) -> ! {
    eprintln!("vision_localization: {e}");
    std::process::exit(1)
}

fn main() {
    let mut points = 24usize;
    let mut pose = ROBOT;
    let mut threads = Options::default().threads;
    let mut png: Option<PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--points" => {
                points = args
                    .next()
                    .and_then(|v| v.parse().ok())
                    .filter(|&n| n > 0)
                    .unwrap_or_else(|| usage())
            }
            "--threads" => {
                threads = args.next().and_then(|v| v.parse().ok()).unwrap_or_else(|| usage())
            }
            "--png" => png = Some(args.next().map(PathBuf::from).unwrap_or_else(|| usage())),
            "--pose" => {
                let v: Vec<f64> = args
                    .next()
                    .unwrap_or_else(|| usage())
                    .split(',')
                    .filter_map(|s| s.trim().parse().ok())
                    .collect();
                if v.len() != 3 {
                    usage();
                }
                pose = Pose2::new(v[0], v[1], v[2].to_radians());
            }
            _ => usage(),
        }
    }
    let mut house = Household::load().unwrap_or_else(|e| fail(e));
    let networks =
        Networks::load(&models::default_dir(), &Options { threads, ..Options::default() })
            .unwrap_or_else(|e| fail(e));
    let table = house.table.clone();
    let rooms = Some(house.rooms.clone());
    let mut perception = Perception::new(networks, table, rooms, Config::default());
    if let Some(dir) = &png {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| fail(format!("{}: {e}", dir.display())));
    }

    let free = house.scene.free_distance(pose.x, pose.y, pose.yaw, 20.0);
    println!(
        "robot at ({:.2}, {:.2}) yaw {:.0} deg in the map ({}), {:.2} m free straight ahead",
        pose.x,
        pose.y,
        pose.yaw.to_degrees(),
        house
            .rooms
            .place(pose.x, pose.y, 0.4, |id| house.node_xy(id))
            .map_or("no room".to_string(), |p| p.room),
        free
    );
    if free < SQUARE_NEAR + SQUARE_SIDE + 0.8 {
        eprintln!("warning: less than 3.5 m free ahead");
    }
    println!(
        "person 1.70 m tall walks {points} points on a {SQUARE_SIDE:.1} m square, {SQUARE_NEAR:.1} to {:.1} m ahead, -0.6 to +0.6 m left",
        SQUARE_NEAR + SQUARE_SIDE
    );
    println!(
        "{:>3} {:>6} {:>6}   {:>6} {:>6}   {:>6} {:>6}   {:>6} {:>7} {:>7} {:>5} {:>4}  room",
        "#",
        "ahead",
        "left",
        "map x",
        "map y",
        "est x",
        "est y",
        "error",
        "d_ahead",
        "d_left",
        "conf",
        "pers"
    );
    // One warm-up frame: the first run allocates and picks kernels.
    run_point(&mut perception, &mut house, &pose, square(1)[0]).unwrap_or_else(|e| fail(e));
    let mut results = Vec::new();
    let mut bias = (0.0f64, 0.0f64);
    let pts = square(points);
    let shots: Vec<usize> = (0..4).map(|k| k * points / 4).collect();
    for (i, &xy) in pts.iter().enumerate() {
        let (r, views, frame) =
            run_point(&mut perception, &mut house, &pose, xy).unwrap_or_else(|e| fail(e));
        let (ex, ey, da, dl) = match r.estimate {
            Some(e) => {
                let (a, l) = pose.from_map(e.x, e.y);
                bias.0 += a - xy.0;
                bias.1 += l - xy.1;
                (
                    format!("{:6.2}", e.x),
                    format!("{:6.2}", e.y),
                    format!("{:+7.3}", a - xy.0),
                    format!("{:+7.3}", l - xy.1),
                )
            }
            None => ("-".into(), "-".into(), "-".into(), "-".into()),
        };
        println!(
            "{:>3} {:6.2} {:6.2}   {:6.2} {:6.2}   {ex:>6} {ey:>6}   {:>6} {da:>7} {dl:>7} {:>5} {:>4}  {}",
            i,
            xy.0,
            xy.1,
            r.truth.0,
            r.truth.1,
            r.error.map_or("-".into(), |e| format!("{e:.3}")),
            r.confidence.map_or("-".into(), |c| format!("{c:.2}")),
            r.persons,
            r.room.as_deref().unwrap_or("-")
        );
        if let (Some(dir), true) = (&png, shots.contains(&i)) {
            let (stitched, _) = stitch(&views.top, &views.bottom).unwrap_or_else(|e| fail(e));
            let ann = annotate(&frame).unwrap_or_else(|e| fail(e));
            for (name, img) in [
                ("view", &stitched),
                ("annotated", &ann),
                ("depth", &depth_to_grey(&views.depth, 6.0)),
            ] {
                let path = dir.join(format!("point{i:02}_{name}.png"));
                write_png(&path, img).unwrap_or_else(|e| fail(e));
                println!("    wrote {}", path.display());
            }
        }
        results.push(r);
    }
    let s = summarize(&results);
    let n = results.len() as f64;
    let render = results.iter().map(|r| r.render_ms).sum::<f64>() / n;
    let process = results.iter().map(|r| r.process_ms).sum::<f64>() / n;
    println!();
    println!("                      simulation   thesis (5.2.1)");
    println!("mean error (m)        {:10.3}   {THESIS_MEAN_ERROR:10.2}", s.mean_error);
    println!("max error (m)         {:10.3}   {THESIS_MAX_ERROR:10.2}", s.max_error);
    println!("detected              {:>7}/{:<2}", s.detected, s.points);
    if s.detected > 0 {
        let k = s.detected as f64;
        println!(
            "mean offset (robot frame): {:+.3} m ahead, {:+.3} m left",
            bias.0 / k,
            bias.1 / k
        );
    }
    println!("time per frame: render {render:.1} ms (3 cameras), pipeline {process:.1} ms ({threads} threads)");
}
