//! The simulated household's people (`maps/household_people_sim.yaml`): who
//! stands where in the map and in which shirt colour. Everybody wears the
//! person of Debian's photo (`sim_localization::photo_sprite`) with her
//! anorak re-tinted to their own colour (`Sprite::retint`), so the camera
//! simulator shows people that the pipeline tells apart by shirt colour
//! (Algorithm 3-1), as it would tell apart the household's real people.
//! Used by the `sim_cameras` ROS node and the `vision_shirts` tool.

use std::path::Path;

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::files::{load_yaml, parse_yaml, read_text};
use crate::identify::{colors_from_flat, KnownShirt};
use crate::sim_camera::{Garment, Person, Pose2, Scene, Sprite};

/// One simulated person: name, where they stand (map frame, metres: the body
/// centre on the floor) and their shirt colour (RGB).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimPerson {
    pub name: String,
    pub x: f64,
    pub y: f64,
    pub shirt: [u8; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    people: Vec<SimPerson>,
}

/// `people: [{name, x, y, shirt: [r, g, b]}, ...]`; names must be unique
/// (case-insensitively) and not empty, positions finite. `origin` names the
/// file in errors.
pub fn from_yaml(origin: &str, text: &str) -> Result<Vec<SimPerson>> {
    let f: File = parse_yaml(origin, text)?;
    let bad = |reason: String| Err(Error::invalid(origin, reason));
    for (i, p) in f.people.iter().enumerate() {
        if p.name.trim().is_empty() {
            return bad(format!("people[{i}].name: must not be empty"));
        }
        if !(p.x.is_finite() && p.y.is_finite()) {
            return bad(format!("people[{i}] ({}): x and y must be finite", p.name));
        }
        if let Some(j) =
            f.people[..i].iter().position(|q| q.name.to_lowercase() == p.name.to_lowercase())
        {
            return bad(format!("people[{i}].name: {:?} is also people[{j}]", p.name));
        }
    }
    Ok(f.people)
}

pub fn load(path: &Path) -> Result<Vec<SimPerson>> {
    from_yaml(&path.display().to_string(), &read_text(path)?)
}

/// The `name` and `shirt_color` (flat RGB triples) of each person of a Human
/// database YAML (`maps/household_people.yaml`'s format; people without
/// shirt colours are left out): what vision_perception recognises people by.
pub fn database_shirts(path: &Path) -> Result<Vec<KnownShirt>> {
    let origin = path.display();
    let v: serde_yaml_ng::Value = load_yaml(path)?;
    let people = v
        .get("people")
        .and_then(|p| p.as_sequence())
        .ok_or_else(|| Error::invalid(&origin, "no people list"))?;
    let mut out = Vec::new();
    for (i, p) in people.iter().enumerate() {
        let Some(flat) = p.get("shirt_color") else { continue };
        let name = p
            .get("name")
            .and_then(|n| n.as_str())
            .ok_or_else(|| Error::invalid(&origin, format!("people[{i}]: no name")))?;
        let flat: Option<Vec<u8>> = flat.as_sequence().and_then(|s| {
            s.iter().map(|c| c.as_u64().and_then(|c| u8::try_from(c).ok())).collect()
        });
        let colors = flat.as_deref().and_then(colors_from_flat).ok_or_else(|| {
            Error::invalid(&origin, format!("people[{i}].shirt_color: not RGB triples 0..255"))
        })?;
        out.push(KnownShirt { name: name.to_string(), colors });
    }
    Ok(out)
}

/// Put `people` into the scene, each in `base` with `garment` re-tinted to
/// their shirt colour (one outfit per person, in the same order).
pub fn dress(
    scene: &mut Scene,
    base: &Sprite,
    garment: &Garment,
    people: &[SimPerson],
) -> Result<()> {
    let mut outfits = Vec::with_capacity(people.len());
    for p in people {
        outfits.push(base.retint(garment, p.shirt).map_err(|e| e.about(&p.name))?);
    }
    scene.outfits = outfits;
    scene.people = people
        .iter()
        .enumerate()
        .map(|(i, p)| Person { outfit: Some(i), ..Person::at(p.x, p.y) })
        .collect();
    Ok(())
}

/// Free floor around (x, y): the shortest free distance over 16 directions, up to `max` metres.
pub fn clearance(scene: &Scene, x: f64, y: f64, max: f64) -> f64 {
    (0..16)
        .map(|k| scene.free_distance(x, y, k as f64 * std::f64::consts::PI / 8.0, max))
        .fold(max, f64::min)
}

/// Free floor a simulated person should have around them, metres.
pub const MIN_CLEARANCE: f64 = 0.3;

/// The people standing less than MIN_CLEARANCE from a wall (or inside one), with their
/// clearance (up to 1 m).
pub fn too_near_walls<'a>(scene: &Scene, people: &'a [SimPerson]) -> Vec<(&'a SimPerson, f64)> {
    people
        .iter()
        .map(|p| (p, clearance(scene, p.x, p.y, 1.0)))
        .filter(|(_, c)| *c < MIN_CLEARANCE)
        .collect()
}

/// Where the robot can stand `distance` metres from (x, y) looking straight
/// at it: the line of sight free, the robot's spot `robot_clearance` metres
/// clear of walls. Of 72 directions the one with the most free floor around
/// the robot (`clearance` up to 3 m; the first of equals); None when no
/// direction works.
pub fn viewpoint(
    scene: &Scene,
    x: f64,
    y: f64,
    distance: f64,
    robot_clearance: f64,
) -> Option<Pose2> {
    (0..72)
        .filter_map(|k| {
            let a = k as f64 * std::f64::consts::PI / 36.0;
            let (rx, ry) = (x + distance * a.cos(), y + distance * a.sin());
            let yaw = (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU);
            let yaw = if yaw > std::f64::consts::PI { yaw - std::f64::consts::TAU } else { yaw };
            let room = clearance(scene, rx, ry, 3.0);
            let sight = scene.free_distance(rx, ry, yaw, distance + 0.5);
            (room >= robot_clearance && sight >= distance + 0.3)
                .then_some((room, Pose2::new(rx, ry, yaw)))
        })
        .fold(
            None,
            |best: Option<(f64, Pose2)>, c| {
                if best.is_some_and(|b| b.0 >= c.0) {
                    best
                } else {
                    Some(c)
                }
            },
        )
        .map(|(_, p)| p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use considerate_map::OccupancyGrid;

    #[test]
    fn file_format_and_errors() {
        let p = from_yaml("t", "people:\n  - {name: Alex, x: 1.2, y: 10.5, shirt: [200, 30, 30]}\n  - {name: Bob, x: 1, y: 3, shirt: [0, 0, 255]}\n").unwrap();
        assert_eq!(p.len(), 2);
        assert_eq!(p[0], SimPerson { name: "Alex".into(), x: 1.2, y: 10.5, shirt: [200, 30, 30] });
        assert!(from_yaml("t", "people:\n  - {name: A, x: 1, y: 1, shirt: [300, 0, 0]}\n").is_err());
        assert!(from_yaml("t", "people:\n  - {name: A, x: 1, y: 1, shirt: [1, 2]}\n").is_err());
        assert!(from_yaml("t", "people:\n  - {name: A, x: 1, y: 1, shirt: [1, 2, 3], age: 4}\n")
            .is_err());
        let dup = from_yaml("t", "people:\n  - {name: Ann, x: 1, y: 1, shirt: [1, 2, 3]}\n  - {name: ann, x: 2, y: 1, shirt: [1, 2, 3]}\n");
        assert!(dup.unwrap_err().to_string().contains("people[1].name"));
        assert!(from_yaml("t", "people:\n  - {name: ' ', x: 1, y: 1, shirt: [1, 2, 3]}\n").is_err());
        assert!(
            from_yaml("t", "people:\n  - {name: A, x: .nan, y: 1, shirt: [1, 2, 3]}\n").is_err()
        );
    }

    #[test]
    fn dress_and_viewpoint() {
        // 6 m x 4 m room, walls around, origin at (0, 0).
        let mut g = OccupancyGrid::new(120, 80, 0.05, [0.0, 0.0, 0.0], 0);
        for i in 0..120 {
            for (x, y) in [(i, 0), (i, 79)] {
                let k = g.index(x, y);
                g.data[k] = 100;
            }
        }
        for i in 0..80 {
            for (x, y) in [(0, i), (119, i)] {
                let k = g.index(x, y);
                g.data[k] = 100;
            }
        }
        let mut scene = Scene::new(g);
        let people = from_yaml("t", "people:\n  - {name: A, x: 1.0, y: 2.0, shirt: [200, 30, 30]}\n  - {name: B, x: 5.0, y: 2.0, shirt: [30, 200, 30]}\n").unwrap();
        let base = Sprite::solid(10, 20, [5, 86, 206]);
        let jacket = Garment {
            area: crate::geometry::BBox::new(0.0, 5.0, 10.0, 12.0),
            hue_deg: 217.0,
            hue_tolerance_deg: 30.0,
            min_saturation: 0.4,
            min_value: 0.1,
        };
        dress(&mut scene, &base, &jacket, &people).unwrap();
        assert_eq!(scene.outfits.len(), 2);
        assert_eq!((scene.people[1].x, scene.people[1].outfit), (5.0, Some(1)));
        assert_eq!(scene.outfits[1].image.pixel(3, 8), [30, 200, 30]);
        assert_eq!(scene.outfits[1].image.pixel(3, 2), [5, 86, 206]);
        assert!((clearance(&scene, 1.0, 2.0, 3.0) - 0.95).abs() < 0.06);
        assert!(too_near_walls(&scene, &people).is_empty());
        let walled =
            from_yaml("t", "people:\n  - {name: W, x: 0.1, y: 2.0, shirt: [1, 2, 3]}\n").unwrap();
        assert_eq!(too_near_walls(&scene, &walled).len(), 1);
        // From 2 m the open side of A is east (x = 3, looking west).
        let v = viewpoint(&scene, 1.0, 2.0, 2.0, 0.5).unwrap();
        assert!((v.x - 3.0).abs() < 0.3 && (v.y - 2.0).abs() < 0.3, "{v:?}");
        let (ahead, left) = v.from_map(1.0, 2.0);
        assert!((ahead - 2.0).abs() < 1e-9 && left.abs() < 1e-9);
        assert!(viewpoint(&scene, 1.0, 2.0, 7.0, 0.5).is_none());
    }
}
