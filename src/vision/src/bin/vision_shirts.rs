//! The shirt colours the perception pipeline measures on the simulated
//! household's people (maps/household_people_sim.yaml): each person, in their
//! re-tinted anorak, is rendered by the simulated Pepper head from a clear
//! spot `--distance` metres away (several distances), and the real pipeline
//! (YOLO, MoveNet, Algorithm 3-1's colour sampling) reports the chest and
//! shoulder colours, the identity against the Human database seed and the
//! localization error. The colours measured at the first distance are
//! printed as the `shirt_color` lines of maps/household_people.yaml.
//!
//!   cargo run -p considerate_vision --bin vision_shirts -- [--people FILE] [--db FILE]
//!       [--distance D]... [--threads T] [--png DIR]

use std::path::PathBuf;

use considerate_vision::cv::{annotate, write_png};
use considerate_vision::identify::shirt_distance;
use considerate_vision::models;
use considerate_vision::pipeline::{Config, Perception};
use considerate_vision::runtime::{Networks, Options};
use considerate_vision::sim_localization::{photo_sprite, repo_path, Household, PHOTO_JACKET};
use considerate_vision::sim_people::{self, clearance, viewpoint};

fn usage() -> ! {
    eprintln!(
        "vision_shirts [--people FILE] [--db FILE] [--distance D]... [--threads T] [--png DIR]"
    );
    std::process::exit(2)
}

fn fail(e: impl std::fmt::Display) -> ! {
    eprintln!("vision_shirts: {e}");
    std::process::exit(1)
}

fn main() {
    let mut people_file = repo_path("catkin_ws/src/considerate/maps/household_people_sim.yaml");
    let mut db = Some(repo_path("catkin_ws/src/considerate/maps/household_people.yaml"));
    let mut distances: Vec<f64> = Vec::new();
    let mut threads = 2usize;
    let mut png: Option<PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--people" => people_file = args.next().map(PathBuf::from).unwrap_or_else(|| usage()),
            "--db" => db = args.next().filter(|s| !s.is_empty()).map(PathBuf::from),
            "--distance" => distances.push(
                args.next()
                    .and_then(|v| v.parse().ok())
                    .filter(|d: &f64| *d > 0.5)
                    .unwrap_or_else(|| usage()),
            ),
            "--threads" => {
                threads = args.next().and_then(|v| v.parse().ok()).unwrap_or_else(|| usage())
            }
            "--png" => png = Some(args.next().map(PathBuf::from).unwrap_or_else(|| usage())),
            _ => usage(),
        }
    }
    if distances.is_empty() {
        distances = vec![2.0, 1.5, 3.0];
    }
    let people = sim_people::load(&people_file).unwrap_or_else(|e| fail(e));
    let known = match &db {
        Some(p) => sim_people::database_shirts(p).unwrap_or_else(|e| fail(e)),
        None => Vec::new(),
    };
    let mut house = Household::load().unwrap_or_else(|e| fail(e));
    let sprite = photo_sprite().unwrap_or_else(|e| fail(e));
    sim_people::dress(&mut house.scene, &sprite, &PHOTO_JACKET, &people)
        .unwrap_or_else(|e| fail(e));
    let networks =
        Networks::load(&models::default_dir(), &Options { threads, ..Options::default() })
            .unwrap_or_else(|e| fail(e));
    let mut perception = Perception::new(
        networks,
        house.table.clone(),
        Some(house.rooms.clone()),
        Config::default(),
    );
    if let Some(dir) = &png {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| fail(format!("{}: {e}", dir.display())));
        for (p, outfit) in people.iter().zip(&house.scene.outfits) {
            let path = dir.join(format!("sprite_{}.png", p.name.to_lowercase()));
            write_png(&path, &outfit.image).unwrap_or_else(|e| fail(e));
        }
    }
    println!(
        "{} known shirts from {}",
        known.len(),
        db.as_ref().map_or("nowhere".into(), |p| p.display().to_string())
    );
    let mut seeds = Vec::new();
    let mut failures = 0;
    for p in &people {
        let room = house.rooms.place(p.x, p.y, 0.0, |id| house.node_xy(id));
        println!(
            "{} at ({:.2}, {:.2}) in {} (node {}), {:.2} m clear of walls, shirt {:?}",
            p.name,
            p.x,
            p.y,
            room.as_ref().map_or("no room", |r| r.room.as_str()),
            room.as_ref().and_then(|r| r.node).map_or("-".into(), |n| n.to_string()),
            clearance(&house.scene, p.x, p.y, 1.0),
            p.shirt
        );
        for (k, &d) in distances.iter().enumerate() {
            let Some(pose) = viewpoint(&house.scene, p.x, p.y, d, 0.45) else {
                println!("    {d:.1} m: no clear spot for the robot");
                continue;
            };
            let views = house.scene.render(&house.rig, &pose);
            let node_xy = |id: i64| house.node_xy(id);
            let r = perception
                .process(&views.top, &views.bottom, Some(&views.depth_view()), &known, &node_xy)
                .unwrap_or_else(|e| fail(e));
            // The person nearest to where this one stands (of two boxes YOLO
            // may keep of one body, the recognised one).
            let seen = r
                .people
                .iter()
                .filter_map(|q| q.position.map(|pos| ((pos.x - p.x).hypot(pos.y - p.y), q)))
                .filter(|(e, _)| *e < 0.5)
                .min_by(|a, b| {
                    (a.1.identity.is_none(), a.0)
                        .partial_cmp(&(b.1.identity.is_none(), b.0))
                        .unwrap_or(std::cmp::Ordering::Equal)
                });
            let robot =
                format!("robot ({:.2}, {:.2}, {:.0} deg)", pose.x, pose.y, pose.yaw.to_degrees());
            match seen {
                Some((err, q)) => {
                    let who = q.identity.as_ref().map_or("unknown".to_string(), |id| {
                        format!("{} ({:.0})", id.name, id.distance)
                    });
                    println!(
                        "    {d:.1} m, {robot}: error {err:.3} m, {}, shirt {:?}, recognised as {who}",
                        q.place.as_ref().map_or("no room".to_string(), |pl| format!("{} node {}", pl.room, pl.node.unwrap_or(-1))),
                        q.shirt
                    );
                    if !known.is_empty()
                        && q.identity.as_ref().map(|id| id.name.as_str()) != Some(p.name.as_str())
                    {
                        failures += 1;
                    }
                    if k == 0 {
                        if let Some(s) = q.shirt {
                            seeds.push((p.name.clone(), s));
                        }
                    }
                }
                None => {
                    println!(
                        "    {d:.1} m, {robot}: not located ({} detections)",
                        r.detections.len()
                    );
                    failures += 1;
                }
            }
            if let Some(dir) = &png {
                let path = dir.join(format!("{}_{d:.1}m.png", p.name.to_lowercase()));
                write_png(&path, &annotate(&r).unwrap_or_else(|e| fail(e)))
                    .unwrap_or_else(|e| fail(e));
            }
        }
    }
    // The photo's own blue anorak (the vision rostest enrols her from the photo
    // and checks that nobody is recognised in her before): seen where the first
    // person stands, alone.
    if let Some(p) = people.first() {
        if let Some(pose) = viewpoint(&house.scene, p.x, p.y, distances[0], 0.45) {
            let mut alone = Household::load().unwrap_or_else(|e| fail(e));
            alone.scene.people = vec![considerate_vision::sim_camera::Person::at(p.x, p.y)];
            let views = alone.scene.render(&alone.rig, &pose);
            let node_xy = |id: i64| alone.node_xy(id);
            let r = perception
                .process(&views.top, &views.bottom, Some(&views.depth_view()), &[], &node_xy)
                .unwrap_or_else(|e| fail(e));
            match r.people.iter().find_map(|q| q.shirt) {
                Some(s) => {
                    println!("the photo's own anorak (untinted): shirt {s:?}");
                    seeds.push(("(photo)".to_string(), s));
                }
                None => println!("the photo's own anorak (untinted): no shirt colours seen"),
            }
        }
    }
    println!(
        "\nshirt_color (chest, right shoulder, left shoulder) measured at {:.1} m:",
        distances[0]
    );
    for (name, s) in seeds.iter().filter(|(n, _)| n != "(photo)") {
        let flat: Vec<String> = s.iter().flatten().map(|c| c.to_string()).collect();
        // How far this shirt is from everybody else's (Eq. 3-10; the same person is below 200).
        let nearest = seeds
            .iter()
            .filter(|(n, _)| n != name)
            .filter_map(|(n, o)| shirt_distance(s, o).map(|d| (d, n)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let other =
            nearest.map_or(String::new(), |(d, n)| format!("   # nearest other: {n}, {d:.0}"));
        println!("  {name}: shirt_color: [{}]{other}", flat.join(", "));
    }
    if failures > 0 {
        println!("{failures} views not recognised as the right person");
        std::process::exit(1);
    }
}
