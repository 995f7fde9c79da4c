//! The thesis's localization test (Section 5.2.1) in simulation: a person
//! walks the perimeter of a 1.2 m square whose front edge is 1.5 m in front
//! of the robot; each view is rendered by `sim_camera` and goes through the
//! real pipeline (YOLO on ONNX Runtime, depth window, pinhole, transform to
//! the map); the error is the horizontal distance between the person's map
//! position from the pipeline and the body centre placed in the scene.
//! Shared by the `vision_localization` binary and the integration test.

use std::path::{Path, PathBuf};
use std::time::Instant;

use nalgebra::Point3;

use crate::activity::AffordanceTable;
use crate::coco;
use crate::error::{Error, Result};
use crate::files::load_graph;
use crate::geometry::BBox;
use crate::pipeline::{FrameResult, Perception};
use crate::rooms::Rooms;
use crate::sim_camera::{Garment, Person, Pose2, Rig, Scene, Sprite, Views};

/// The thesis's figures: mean and maximum error over its square walk, metres.
pub const THESIS_MEAN_ERROR: f64 = 0.28;
pub const THESIS_MAX_ERROR: f64 = 0.58;

/// Debian's darknet package: a woman (with a dog and a horse) on a meadow.
pub const PHOTO: &str = "/usr/share/darknet/data/person.jpg";
/// The woman in the photo, hat top to soles (measured on the photo; YOLO finds
/// (189, 105, 276, 382)).
pub const PHOTO_PERSON: BBox = BBox { xmin: 190.0, ymin: 98.0, xmax: 277.0, ymax: 374.0 };
/// The dog's head, which touches her legs: not part of the cut-out.
pub const PHOTO_DOG: BBox = BBox { xmin: 150.0, ymin: 262.0, xmax: 204.0, ymax: 360.0 };
/// How the sprite is cut out: margin around PHOTO_PERSON (pixels) and the
/// background colour threshold (`Sprite::from_photo`).
pub const PHOTO_MARGIN: usize = 6;
pub const PHOTO_THRESHOLD: f64 = 45.0;
/// Her shirt area, seen from behind: a saturated blue anorak from the hood
/// (photo row 120) to the hem (row 247), sleeves down to the gloves (columns
/// 190 to 270), HSV hue 205..239 degrees (mean 217). The area also holds the
/// lower part of her black-and-white hat, a little skin at the neck, the grey
/// gloves and the top of her black trousers; the hue, saturation and value
/// tests leave those out.
pub const PHOTO_JACKET: Garment = Garment {
    area: BBox { xmin: 186.0, ymin: 116.0, xmax: 274.0, ymax: 250.0 },
    hue_deg: 217.0,
    hue_tolerance_deg: 30.0,
    min_saturation: 0.3,
    min_value: 0.12,
};

/// The person of Debian's photo as a sprite (PHOTO, PHOTO_PERSON, PHOTO_DOG).
pub fn photo_sprite() -> Result<Sprite> {
    let photo = crate::cv::read_image(Path::new(PHOTO))
        .map_err(|e| Error::NeedsPackage { package: "darknet", source: Box::new(e) })?;
    Sprite::from_photo(&photo, PHOTO_PERSON, PHOTO_MARGIN, &[PHOTO_DOG], PHOTO_THRESHOLD)
}

/// Where the robot stands: the living room's north-west part, looking
/// south-east across the room and through the opening to the dining room
/// (5.5 m free straight ahead, the walk's square clear of furniture).
pub const ROBOT: Pose2 = Pose2 { x: 1.5, y: 6.1, yaw: -40.0 * std::f64::consts::PI / 180.0 };

/// The square in the robot's frame (x ahead, y left), metres.
pub const SQUARE_NEAR: f64 = 1.5;
pub const SQUARE_SIDE: f64 = 1.2;

/// A path in the repository (the crate lives in src/vision).
pub fn repo_path(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(rel)
}

/// `n` points evenly spaced on the square's perimeter, robot frame, starting
/// at the front-right corner: the front edge right to left, the left edge
/// away from the robot, the back edge, the right edge back.
pub fn square(n: usize) -> Vec<(f64, f64)> {
    let (x0, x1, y0, y1) =
        (SQUARE_NEAR, SQUARE_NEAR + SQUARE_SIDE, -SQUARE_SIDE / 2.0, SQUARE_SIDE / 2.0);
    let corners = [(x0, y0), (x0, y1), (x1, y1), (x1, y0)];
    (0..n)
        .map(|i| {
            let s = i as f64 * 4.0 / n as f64; // in sides
            let k = (s.floor() as usize).min(3);
            let f = s - k as f64;
            let (a, b) = (corners[k], corners[(k + 1) % 4]);
            (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f)
        })
        .collect()
}

/// The household as the cameras see it, with what the pipeline needs beside.
pub struct Household {
    pub scene: Scene,
    pub rig: Rig,
    pub table: AffordanceTable,
    pub rooms: Rooms,
    pub graph: considerate_planning::graph::Graph,
}

impl Household {
    /// The household map, the person photo and the project's configuration.
    pub fn load() -> Result<Household> {
        let map = repo_path("catkin_ws/src/considerate/maps/household.yaml");
        let (_, grid) = considerate_map::load_map(&map)?;
        let sprite = photo_sprite()?;
        let mut scene = Scene::new(grid);
        scene.sprite = Some(sprite);
        let table =
            AffordanceTable::load(&repo_path("catkin_ws/src/considerate/config/affordances.yaml"))?;
        let rooms = Rooms::load(&repo_path("catkin_ws/src/considerate/maps/household_rooms.yaml"))?;
        let gpath = repo_path("catkin_ws/src/considerate/maps/household_graph.yaml");
        let graph = load_graph(&gpath)?;
        Ok(Household { scene, rig: Rig::pepper(), table, rooms, graph })
    }

    pub fn node_xy(&self, id: i64) -> Option<(f64, f64)> {
        let i = self.graph.index(id)?;
        Some((self.graph.node(i).x?, self.graph.node(i).y?))
    }
}

/// One view of the walk.
#[derive(Debug, Clone)]
pub struct PointResult {
    /// Where the person stands: robot frame and map frame.
    pub robot_xy: (f64, f64),
    pub truth: (f64, f64),
    /// The pipeline's position of its most confident person, if any.
    pub estimate: Option<Point3<f64>>,
    pub confidence: Option<f32>,
    pub room: Option<String>,
    /// Persons the detector reported (above the pipeline's threshold).
    pub persons: usize,
    /// Horizontal error, metres.
    pub error: Option<f64>,
    pub render_ms: f64,
    pub process_ms: f64,
}

/// Render the view of one person at `robot_xy` (robot frame) and run the pipeline on it.
pub fn run_point(
    p: &mut Perception,
    h: &mut Household,
    pose: &Pose2,
    robot_xy: (f64, f64),
) -> Result<(PointResult, Views, FrameResult)> {
    let truth = pose.to_map(robot_xy.0, robot_xy.1);
    h.scene.people = vec![Person::at(truth.0, truth.1)];
    let t = Instant::now();
    let views = h.scene.render(&h.rig, pose);
    let render_ms = t.elapsed().as_secs_f64() * 1000.0;
    let t = Instant::now();
    let node_xy = |id: i64| h.node_xy(id);
    let r = p.process(&views.top, &views.bottom, Some(&views.depth_view()), &[], &node_xy)?;
    let process_ms = t.elapsed().as_secs_f64() * 1000.0;
    let best = r.people.iter().filter(|q| q.position.is_some()).max_by(|a, b| {
        r.detections[a.detection].confidence.total_cmp(&r.detections[b.detection].confidence)
    });
    let estimate = best.and_then(|q| q.position);
    let error = estimate.map(|e| (e.x - truth.0).hypot(e.y - truth.1));
    let res = PointResult {
        robot_xy,
        truth,
        estimate,
        confidence: best.map(|q| r.detections[q.detection].confidence),
        room: best.and_then(|q| q.place.as_ref().map(|pl| pl.room.clone())),
        persons: r.detections.iter().filter(|d| d.class_id == coco::PERSON).count(),
        error,
        render_ms,
        process_ms,
    };
    Ok((res, views, r))
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    pub points: usize,
    pub detected: usize,
    pub mean_error: f64,
    pub max_error: f64,
}

pub fn summarize(results: &[PointResult]) -> Summary {
    let errors: Vec<f64> = results.iter().filter_map(|r| r.error).collect();
    let mean_error =
        if errors.is_empty() { f64::NAN } else { errors.iter().sum::<f64>() / errors.len() as f64 };
    Summary {
        points: results.len(),
        detected: errors.len(),
        mean_error,
        max_error: errors.iter().copied().fold(f64::NAN, f64::max),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_perimeter() {
        let s = square(24);
        assert_eq!(s.len(), 24);
        assert_eq!(s[0], (1.5, -0.6));
        assert!((s[6].0 - 1.5).abs() < 1e-12 && (s[6].1 - 0.6).abs() < 1e-12);
        assert!((s[12].0 - 2.7).abs() < 1e-12 && (s[12].1 - 0.6).abs() < 1e-12);
        // Evenly spaced: 0.2 m apart along the perimeter.
        for i in 0..24 {
            let (a, b) = (s[i], s[(i + 1) % 24]);
            assert!(((a.0 - b.0).hypot(a.1 - b.1) - 0.2).abs() < 1e-9, "{i}");
        }
        let e = square(8);
        assert!(e.iter().all(|&(x, y)| (1.5..=2.7).contains(&x) && (-0.6..=0.6).contains(&y)));
    }

    #[test]
    fn robot_spot_is_open() {
        let (_, grid) =
            considerate_map::load_map(&repo_path("catkin_ws/src/considerate/maps/household.yaml"))
                .unwrap();
        let scene = Scene::new(grid);
        assert!(scene.free_distance(ROBOT.x, ROBOT.y, ROBOT.yaw, 10.0) >= 3.5);
        // The square and 0.25 m around each of its points is free floor.
        for (ax, ay) in square(48) {
            let (x, y) = ROBOT.to_map(ax, ay);
            for k in 0..16 {
                let a = k as f64 * std::f64::consts::PI / 8.0;
                assert!(scene.free_distance(x, y, a, 0.25) >= 0.25, "({x:.2}, {y:.2})");
            }
        }
    }
}
