//! Navigation benchmark on the household: the 72 node-to-node goals, a tour of every room,
//! and the CPU time each component needs per simulated second.
//!
//! `cargo run --release -p considerate_nav --bin nav_bench [-- MAP_YAML GRAPH_YAML]`
//! (defaults: maps/household.yaml, maps/household_graph.yaml, relative to the current
//! directory).
use considerate_map::{graph, household, inflate, load_map};
use considerate_nav::closed_loop::{
    ClosedLoop, CpuTime, ErrorStats, LoopConfig, MapResources, ROOM_TOUR,
};
use considerate_nav::navigator::GoalStatus;
use considerate_nav::Pose2D;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let map_path = PathBuf::from(args.first().map(String::as_str).unwrap_or("maps/household.yaml"));
    let graph_path =
        PathBuf::from(args.get(1).map(String::as_str).unwrap_or("maps/household_graph.yaml"));
    let (_, grid) = match load_map(&map_path) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("nav_bench: {e}");
            return ExitCode::FAILURE;
        }
    };
    let g = match graph::load_graph(&graph_path) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("nav_bench: {e}");
            return ExitCode::FAILURE;
        }
    };
    let nodes: Vec<(String, Pose2D)> = match g
        .nodes
        .iter()
        .map(|n| Some((n.name.clone(), Pose2D::new(n.x?, n.y?, 0.0))))
        .collect()
    {
        Some(n) => n,
        None => {
            eprintln!("nav_bench: {}: every node needs x and y", graph_path.display());
            return ExitCode::FAILURE;
        }
    };
    let free = inflate::traversable(&grid, household::ROBOT_RADIUS);
    let cfg = LoopConfig::default();
    let res = MapResources::new(grid, &cfg.nav.costmap, &cfg.amcl);
    let wall = Instant::now();

    // every node to every other, each from a fresh start
    let (mut runs, mut ok, mut collided) = (0, 0, 0);
    let (mut ratios, mut times) = (vec![], vec![]);
    let mut cpu = CpuTime::default();
    let mut sim_time = 0.0;
    let mut min_clearance = f64::INFINITY;
    for (i, (from, a)) in nodes.iter().enumerate() {
        for (j, (to, b)) in nodes.iter().enumerate() {
            if i == j {
                continue;
            }
            runs += 1;
            let mut l = ClosedLoop::new(&res, cfg.clone(), *a);
            let r = l.drive_to(*b, 240.0);
            add(&mut cpu, &l.cpu);
            sim_time += l.time();
            min_clearance = min_clearance.min(l.sim.min_clearance());
            if !r.collisions.is_empty() {
                collided += 1;
            }
            match (&r.status, household::path_length(&res.grid, &free, (a.x, a.y), (b.x, b.y))) {
                (GoalStatus::Succeeded, Some(shortest)) if r.collisions.is_empty() => {
                    ok += 1;
                    ratios.push(r.travelled / shortest);
                    times.push(r.time);
                }
                (s, _) => {
                    println!("FAILED {from} -> {to}: {s:?}, {} collisions", r.collisions.len())
                }
            }
        }
    }

    // a tour of every room: localization against ground truth
    let order = ROOM_TOUR;
    let find = |n: &str| nodes.iter().find(|(name, _)| name == n).map(|(_, p)| *p);
    let mut tour_err = ErrorStats::default();
    let mut tour_ok = true;
    let mut tour_len = 0.0;
    if let Some(start) = find(order[0]) {
        let mut l = ClosedLoop::new(&res, cfg.clone(), start);
        for name in &order[1..] {
            match find(name) {
                Some(p) => tour_ok &= l.drive_to(p, 240.0).status == GoalStatus::Succeeded,
                None => tour_ok = false,
            }
        }
        tour_err = l.localization_error;
        tour_len = l.sim.travelled();
    }

    // kidnaps into every room, recovered by global_localization and one turn in place
    let spots = [
        (4.2, 10.2, -2.0),
        (1.5, 9.0, 1.0),
        (5.0, 1.4, 0.5),
        (5.2, 3.1, 3.0),
        (2.0, 1.5, -1.0),
        (4.0, 7.3, 0.0),
        (2.5, 5.2, 2.0),
    ];
    let (mut kidnaps, mut found) = (0, 0);
    if let Some(start) = find("living_room") {
        for seed in [1u64, 2, 3] {
            for &(x, y, a) in &spots {
                let mut c = cfg.clone();
                c.amcl.seed = seed;
                let mut l = ClosedLoop::new(&res, c, start);
                l.run_for(1.0);
                l.sim.teleport(Pose2D::new(x, y, a));
                l.localizer.global_localization();
                let _ = l.sim.set_cmd_vel(considerate_nav::Twist::new(0.0, 0.0, 0.6));
                l.run_for(12.0);
                let _ = l.sim.set_cmd_vel(considerate_nav::Twist::ZERO);
                l.run_for(1.0);
                let (e, h) = l.localizer.error_to(&l.sim.ground_truth());
                kidnaps += 1;
                found += (e < 0.15 && h < 0.15) as usize;
            }
        }
    }

    let stat = |v: &[f64]| -> (f64, f64) {
        (v.iter().sum::<f64>() / v.len().max(1) as f64, v.iter().cloned().fold(0.0, f64::max))
    };
    let (ratio_mean, ratio_max) = stat(&ratios);
    let (time_mean, time_max) = stat(&times);
    println!(
        "considerate_nav benchmark on {} ({} nodes), {} simulated s in {:.1} s wall",
        map_path.display(),
        nodes.len(),
        sim_time.round(),
        wall.elapsed().as_secs_f64()
    );
    println!(
        "success rate:        {ok}/{runs} goals ({:.1} %), {collided} runs with a collision",
        100.0 * ok as f64 / runs.max(1) as f64
    );
    println!("min clearance:       {min_clearance:.3} m (the footprint to the nearest obstacle over all {runs} runs; margin {:.2} m)", considerate_nav::pepper::SAFETY_MARGIN);
    println!("path length ratio:   mean {ratio_mean:.3}, max {ratio_max:.3} (driven / shortest drivable path)");
    println!("time to goal:        mean {time_mean:.1} s, max {time_max:.1} s");
    println!(
        "localization (tour): mean {:.3} m, max {:.3} m over {tour_len:.1} m ({} scans){}",
        tour_err.mean(),
        tour_err.max,
        tour_err.count,
        if tour_ok { "" } else { ", TOUR INCOMPLETE" }
    );
    println!("kidnap recovery:     {found}/{kidnaps} found within 0.15 m / 0.15 rad after global_localization and one turn (7 rooms x 3 seeds)");
    let per_s = |d: Duration| d.as_secs_f64() * 1000.0 / sim_time.max(1e-9);
    for (name, d) in
        [("simulator", cpu.simulator), ("localizer", cpu.localizer), ("navigator", cpu.navigator)]
    {
        // ms per simulated second / 10 = per cent of one core when running at 1x real time
        println!(
            "CPU {name:<10} {:6.2} ms per simulated s ({:.2} % of one core at 1x)",
            per_s(d),
            per_s(d) / 10.0
        );
    }
    if ok == runs && tour_ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

fn add(total: &mut CpuTime, c: &CpuTime) {
    total.simulator += c.simulator;
    total.localizer += c.localizer;
    total.navigator += c.navigator;
}
