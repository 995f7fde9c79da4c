//! A recorded mapping run (exported by `bench/slam_export.py`) through the SLAM mapper alone,
//! without ROS: the same ATE and RPE as `bench/slam_bench.py` gives for our `slam` node on that
//! bag, in seconds instead of the bag's length, for trying the matcher's settings.
//!
//!   cargo run --release -p considerate_nav --example slam_replay -- FILE [--loops [--list-loops]] [--sigma M] [--odom-noise A] [--stt A] [--skip N] [--map-out BASE]
//!
//! `--loops`: the pose graph's loop closure on (config/slam.yaml ships it off); `--list-loops`:
//! every loop edge with how far its measured motion is from the truth's; `--sigma`: the beams'
//! `sigma`; `--odom-noise`: all four of `srr`, `srt`, `str`, `stt`; `--stt`: that one alone;
//! `--skip`: start N scans into the bag (a run as alike as can be: the matches branch on small
//! differences, so one replay is one sample); `--map-out`: the final map as BASE.pgm /
//! BASE.yaml, for `bench/slam_map_score.py`.

use considerate_nav::geometry::normalize_angle;
use considerate_nav::slam::{Mapper, SlamParams};
use considerate_nav::{LaserScan, Pose2D};

struct Recording {
    truth: Vec<(f64, Pose2D)>,
    scans: Vec<(f64, Pose2D, LaserScan)>,
}

fn fail(msg: String) -> ! {
    eprintln!("slam_replay: {msg}");
    std::process::exit(2)
}

fn read(path: &str) -> Recording {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("{path}: {e}")));
    let mut rec = Recording { truth: Vec::new(), scans: Vec::new() };
    for (i, line) in text.lines().enumerate() {
        let v: Vec<&str> = line.split_whitespace().collect();
        let num = |k: usize| -> f64 {
            v.get(k)
                .and_then(|s| s.parse().ok())
                .unwrap_or_else(|| fail(format!("{path}:{}: field {k} is not a number", i + 1)))
        };
        match v.first() {
            Some(&"G") => rec.truth.push((num(1), Pose2D::new(num(2), num(3), num(4)))),
            Some(&"S") => {
                let n = num(9) as usize;
                let ranges = (0..n).map(|k| num(10 + k) as f32).collect();
                let scan = LaserScan {
                    angle_min: num(5),
                    angle_increment: num(6),
                    range_min: num(7),
                    range_max: num(8),
                    ranges,
                };
                rec.scans.push((num(1), Pose2D::new(num(2), num(3), num(4)), scan));
            }
            _ => fail(format!("{path}:{}: not a G or S line", i + 1)),
        }
    }
    rec
}

/// RMSE of the positions after the best rigid 2-D alignment of `est` onto `truth`.
fn ate(truth: &[Pose2D], est: &[Pose2D]) -> f64 {
    let n = truth.len() as f64;
    let mean = |p: &[Pose2D]| p.iter().fold((0.0, 0.0), |a, q| (a.0 + q.x / n, a.1 + q.y / n));
    let (g, e) = (mean(truth), mean(est));
    let (mut dot, mut cross) = (0.0, 0.0);
    for (a, b) in truth.iter().zip(est) {
        let (gx, gy, ex, ey) = (a.x - g.0, a.y - g.1, b.x - e.0, b.y - e.1);
        dot += ex * gx + ey * gy;
        cross += ex * gy - ey * gx;
    }
    let (s, c) = cross.atan2(dot).sin_cos();
    let sum: f64 = truth
        .iter()
        .zip(est)
        .map(|(a, b)| {
            let (ex, ey) = (b.x - e.0, b.y - e.1);
            (c * ex - s * ey + g.0 - a.x).powi(2) + (s * ex + c * ey + g.1 - a.y).powi(2)
        })
        .sum();
    (sum / n).sqrt()
}

/// The heading error of the estimate in the map frame, which is the start pose (what no
/// alignment takes out: a map turned as a whole against the home): mean |error| and the
/// largest, in degrees.
fn anchored_heading(start: &Pose2D, truth: &[Pose2D], est: &[Pose2D]) -> (f64, f64) {
    let errors: Vec<f64> = truth
        .iter()
        .zip(est)
        .map(|(t, e)| normalize_angle(e.theta - start.relative(t).theta).to_degrees().abs())
        .collect();
    let n = errors.len().max(1) as f64;
    (errors.iter().sum::<f64>() / n, errors.iter().cloned().fold(0.0, f64::max))
}

/// Kuemmerle's relative error of the motions `gap` samples apart: mean translation (m) and
/// rotation (deg).
fn rpe(truth: &[Pose2D], est: &[Pose2D], gap: usize) -> (f64, f64) {
    let (mut t, mut r, mut n) = (0.0, 0.0, 0usize);
    for i in 0..truth.len().saturating_sub(gap) {
        let d = truth[i].relative(&truth[i + gap]).relative(&est[i].relative(&est[i + gap]));
        t += d.x.hypot(d.y);
        r += d.theta.abs().to_degrees();
        n += 1;
    }
    (t / n.max(1) as f64, r / n.max(1) as f64)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mut path = None;
    let mut params = SlamParams { loop_closure: false, ..SlamParams::default() };
    let mut list_loops = false;
    let mut map_out: Option<String> = None;
    let mut skip = 0usize;
    while let Some(a) = args.next() {
        let mut value = |name: &str| -> f64 {
            args.next()
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| fail(format!("{name} needs a number")))
        };
        match a.as_str() {
            "--loops" => params.loop_closure = true,
            "--list-loops" => list_loops = true,
            "--map-out" => {
                map_out = Some(args.next().unwrap_or_else(|| fail("--map-out needs a path".into())))
            }
            "--sigma" => params.sigma = value("--sigma"),
            "--skip" => skip = value("--skip") as usize,
            "--stt" => params.stt = value("--stt"),
            "--odom-noise" => {
                let v = value("--odom-noise");
                (params.srr, params.srt, params.str, params.stt) = (v, v, v, v);
            }
            _ if path.is_none() && !a.starts_with("--") => path = Some(a),
            _ => fail(format!("unknown argument {a}; usage: slam_replay FILE [--loops [--list-loops]] [--sigma M] [--odom-noise A] [--stt A] [--skip N] [--map-out BASE]")),
        }
    }
    let path = path.unwrap_or_else(|| {
        fail("usage: slam_replay FILE [--loops [--list-loops]] [--sigma M] [--odom-noise A] [--stt A] [--skip N] [--map-out BASE]".into())
    });
    let rec = read(&path);
    if rec.scans.is_empty() || rec.truth.is_empty() {
        fail(format!("{path}: no scans or no ground truth"));
    }
    let mut mapper = Mapper::new(params);
    let started = std::time::Instant::now();
    // every 5th scan (0.5 s at Pepper's 10 Hz, slam_bench's spacing): the truth at or before
    // its stamp, the mapper's pose after it (what the node then publishes), the odometry
    let (mut truth, mut est, mut odom) = (Vec::new(), Vec::new(), Vec::new());
    // the truth when each graph node was made
    let mut node_truth: Vec<Pose2D> = Vec::new();
    for (k, (t, o, scan)) in rec.scans.iter().enumerate().skip(skip) {
        mapper.add_scan(*t, *o, scan);
        let i = rec.truth.partition_point(|(s, _)| s <= t);
        while node_truth.len() < mapper.graph().nodes().len() {
            node_truth.push(rec.truth[i.max(1) - 1].1);
        }
        if k % 5 == 0 && i > 0 {
            truth.push(rec.truth[i - 1].1);
            est.push(mapper.pose());
            odom.push(*o);
        }
    }
    let ms = started.elapsed().as_secs_f64() * 1000.0 / rec.scans.len() as f64;
    let (rt, rr) = rpe(&truth, &est, 2);
    // the map frame is the odometry's, which starts at the truth of the bag's first scan (also
    // when the replay skips scans)
    let first = rec.truth.partition_point(|(s, _)| *s <= rec.scans[0].0).max(1) - 1;
    let (heading_mean, heading_max) = anchored_heading(&rec.truth[first].1, &truth, &est);
    println!(
        "slam_replay: {} scans; ATE {:.4} m (odometry alone {:.4}), RPE {:.4} m {:.3} deg, heading in the start frame off by {heading_mean:.2} deg mean, {heading_max:.2} max, {} loops closed, {ms:.2} ms per scan",
        rec.scans.len(),
        ate(&truth, &est),
        ate(&truth, &odom),
        rt,
        rr,
        mapper.loops_closed()
    );
    if list_loops {
        print_loops(&mapper, &node_truth);
    }
    if let Some(base) = map_out {
        let grid = mapper.grid().to_occupancy();
        let (occupied, free) = (considerate_map::mapsave::OCCUPIED, considerate_map::mapsave::FREE);
        match considerate_map::mapsave::save_map(&grid, std::path::Path::new(&base), occupied, free)
        {
            Ok(path) => println!("slam_replay: the map in {}", path.display()),
            Err(e) => fail(format!("{base}: {e}")),
        }
    }
}

/// Every loop edge of the graph: the nodes, the path between them, the inliers, how far the
/// match moved the new node, and the edge's error against the truth's motion.
fn print_loops(mapper: &Mapper, node_truth: &[Pose2D]) {
    println!("old new path_m inliers corr_m corr_deg err_m err_deg");
    let edges = mapper.graph().edges().iter().filter(|e| e.to != e.from + 1);
    for (e, l) in edges.zip(mapper.loops()) {
        let truth = node_truth[e.from].relative(&node_truth[e.to]);
        let err = truth.relative(&e.measured);
        println!(
            "{} {} {:.1} {:.2} {:.3} {:.2} {:.3} {:.2}",
            e.from,
            e.to,
            l.path_between,
            l.inliers,
            l.correction.x.hypot(l.correction.y),
            l.correction.theta.to_degrees(),
            err.x.hypot(err.y),
            err.theta.to_degrees()
        );
    }
}
