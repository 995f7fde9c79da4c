//! The simulated household's people (maps/household_people_sim.yaml), each in
//! a re-tinted anorak, are told apart by the real pipeline: seen from 1.5, 2
//! and 3 m (where the robot has room), each is recognised by shirt colour
//! (Algorithm 3-1 at the default threshold 200) against the Human database
//! seed (maps/household_people.yaml), localized within 0.3 m and placed in
//! the room the file puts them in; and the photo's own blue anorak matches
//! nobody (the vision rostest enrols her as a stranger).
//! Needs the set-up's models and Debian's darknet photo; fails (never skips)
//! without them.

use considerate_vision::identify::shirt_distance;
use considerate_vision::models;
use considerate_vision::pipeline::{Config, Perception};
use considerate_vision::runtime::{Networks, Options};
use considerate_vision::sim_camera::Person;
use considerate_vision::sim_localization::{photo_sprite, repo_path, Household, PHOTO_JACKET};
use considerate_vision::sim_people::{self, clearance, viewpoint};

#[test]
fn simulated_people_are_recognised_by_shirt_colour() {
    let people =
        sim_people::load(&repo_path("catkin_ws/src/considerate/maps/household_people_sim.yaml"))
            .unwrap_or_else(|e| panic!("{e}"));
    let known = sim_people::database_shirts(&repo_path(
        "catkin_ws/src/considerate/maps/household_people.yaml",
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(people.len() >= 3);
    let mut house = Household::load().unwrap_or_else(|e| panic!("{e}"));
    let sprite = photo_sprite().unwrap_or_else(|e| panic!("{e}"));
    sim_people::dress(&mut house.scene, &sprite, &PHOTO_JACKET, &people)
        .unwrap_or_else(|e| panic!("{e}"));
    let networks = Networks::load(&models::default_dir(), &Options::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let mut p = Perception::new(
        networks,
        house.table.clone(),
        Some(house.rooms.clone()),
        Config::default(),
    );
    let threshold = p.config.identity_threshold;
    for person in &people {
        assert!(
            known.iter().any(|k| k.name == person.name),
            "{} has no shirt_color in household_people.yaml",
            person.name
        );
        assert!(
            clearance(&house.scene, person.x, person.y, 1.0) >= 0.45,
            "{} stands too near a wall",
            person.name
        );
        let room = house
            .rooms
            .place(person.x, person.y, 0.0, |id| house.node_xy(id))
            .unwrap_or_else(|| panic!("{} is in no room", person.name));
        let mut views = 0;
        for d in [1.5, 2.0, 3.0] {
            let Some(pose) = viewpoint(&house.scene, person.x, person.y, d, 0.45) else { continue };
            views += 1;
            let v = house.scene.render(&house.rig, &pose);
            let node_xy = |id: i64| house.node_xy(id);
            let r = p
                .process(&v.top, &v.bottom, Some(&v.depth_view()), &known, &node_xy)
                .unwrap_or_else(|e| panic!("{e}"));
            // YOLO sometimes keeps a second, smaller box of the same body (NMS
            // at IoU 0.45); the recognition goes to one of them: take the
            // recognised one among those located near the person.
            let near: Vec<(f64, &considerate_vision::pipeline::PersonResult)> = r
                .people
                .iter()
                .filter_map(|q| {
                    q.position.map(|pos| ((pos.x - person.x).hypot(pos.y - person.y), q))
                })
                .filter(|(e, _)| *e < 0.5)
                .collect();
            assert!(!near.is_empty(), "{} not located from {d} m ({pose:?})", person.name);
            for (_, q) in &near {
                if let Some(id) = &q.identity {
                    assert_eq!(id.name, person.name, "from {d} m: somebody else's name");
                }
            }
            let &(err, seen) =
                near.iter().find(|(_, q)| q.identity.is_some()).unwrap_or_else(|| {
                    panic!(
                        "{} from {d} m: not recognised (shirts {:?})",
                        person.name,
                        near.iter().map(|(_, q)| q.shirt).collect::<Vec<_>>()
                    )
                });
            let id = seen.identity.as_ref().unwrap();
            eprintln!(
                "{} from {d} m: {} at {:.0}, error {err:.3} m, shirt {:?} ({} boxes near)",
                person.name,
                id.name,
                id.distance,
                seen.shirt,
                near.len()
            );
            assert!(id.distance < threshold);
            assert!(err < 0.3, "{} from {d} m: {err:.3} m off", person.name);
            assert_eq!(
                seen.place.as_ref().map(|pl| (pl.room.as_str(), pl.node)),
                Some((room.room.as_str(), room.node)),
                "{} from {d} m",
                person.name
            );
        }
        assert!(
            views >= 2,
            "{}: the robot has room to look from only {views} of 3 distances",
            person.name
        );
    }
    // The photo's own anorak, alone in the first person's place: nobody.
    let first = &people[0];
    house.scene.people = vec![Person::at(first.x, first.y)];
    let pose = viewpoint(&house.scene, first.x, first.y, 2.0, 0.45).unwrap();
    let v = house.scene.render(&house.rig, &pose);
    let node_xy = |id: i64| house.node_xy(id);
    let r = p
        .process(&v.top, &v.bottom, Some(&v.depth_view()), &known, &node_xy)
        .unwrap_or_else(|e| panic!("{e}"));
    let shirt = r.people.iter().find_map(|q| q.shirt).expect("the photo's shirt colours");
    assert!(
        r.people.iter().all(|q| q.identity.is_none()),
        "the untinted photo was recognised: {:?}",
        r.people.iter().map(|q| &q.identity).collect::<Vec<_>>()
    );
    let nearest = known
        .iter()
        .filter_map(|k| shirt_distance(&shirt, &k.colors))
        .fold(f64::INFINITY, f64::min);
    assert!(nearest > threshold + 25.0, "the photo's anorak is {nearest:.0} from a database shirt");
}
