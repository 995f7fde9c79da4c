//! One frame, end to end (Fig. 3-7): stitch, detect, skeletons, then for each
//! person the location, identity and activity. Stage times are measured here so
//! the node and the benchmark report the same figures.

use std::time::Instant;

use nalgebra::{Isometry3, Point3};

use crate::activity::{recognise, ActivityEstimate, AffordanceTable, SeenObject};
use crate::coco;
use crate::detector::{Detection, Thresholds};
use crate::geometry::BBox;
use crate::identify::{recall_all, shirt_colors, Identity, KnownShirt};
use crate::image::{DepthImage, RgbImage};
use crate::localize::{locate, DepthWindow, Intrinsics};
use crate::rooms::{Place, Rooms};
use crate::runtime::Networks;
use crate::skeleton::Skeleton;
use crate::stitch::{stitch, Layout};

#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub thresholds: Thresholds,
    /// Persons below this detector confidence get no skeleton and no result.
    pub person_confidence: f32,
    pub keypoint_score: f32,
    pub identity_threshold: f64,
    pub depth_window: DepthWindow,
    /// Metres from the body's front surface to its centre (the depth reads the surface).
    pub body_radius: f64,
    /// A position in no room polygon takes the nearest room within this, metres.
    pub room_tolerance: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            thresholds: Thresholds::default(),
            person_confidence: 0.25,
            keypoint_score: 0.2,
            identity_threshold: crate::identify::DEFAULT_THRESHOLD,
            depth_window: DepthWindow::default(),
            body_radius: 0.12,
            room_tolerance: 0.4,
        }
    }
}

/// The depth camera and where it is: enough to turn a box into a map position.
pub struct DepthView<'a> {
    pub depth: &'a DepthImage,
    pub depth_k: Intrinsics,
    /// The top colour camera's intrinsics (the box is found in its pixels).
    pub top_k: Intrinsics,
    /// Depth optical frame -> map (tf at the image's stamp).
    pub optical_to_map: Isometry3<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PersonResult {
    /// Index into FrameResult::detections.
    pub detection: usize,
    pub skeleton: Option<Skeleton>,
    pub shirt: Option<[[u8; 3]; 3]>,
    pub identity: Option<Identity>,
    pub position: Option<Point3<f64>>,
    pub place: Option<Place>,
    pub activity: ActivityEstimate,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageTimes {
    pub stitch_ms: f64,
    pub detect_ms: f64,
    pub keypoints_ms: f64,
    pub heuristics_ms: f64,
}

impl StageTimes {
    pub fn total_ms(&self) -> f64 {
        self.stitch_ms + self.detect_ms + self.keypoints_ms + self.heuristics_ms
    }
}

#[derive(Debug, Clone)]
pub struct FrameResult {
    pub image: RgbImage,
    pub layout: Layout,
    pub detections: Vec<Detection>,
    pub people: Vec<PersonResult>,
    pub times: StageTimes,
}

pub struct Perception {
    pub networks: Networks,
    pub table: AffordanceTable,
    pub rooms: Option<Rooms>,
    pub config: Config,
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1000.0
}

/// The part of a stitched-image box that lies in the top camera, in the depth
/// image's pixels; None when the box is all in the bottom camera.
pub fn box_in_depth(b: &BBox, layout: &Layout, top_k: &Intrinsics, depth_k: &Intrinsics) -> Option<BBox> {
    let top = BBox::new(b.xmin, b.ymin, b.xmax, b.ymax.min(layout.top_height as f32));
    if top.height() < 2.0 {
        return None;
    }
    let (x0, y0) = top_k.to_other(top.xmin as f64, top.ymin as f64, depth_k);
    let (x1, y1) = top_k.to_other(top.xmax as f64, top.ymax as f64, depth_k);
    Some(BBox::new(x0 as f32, y0 as f32, x1 as f32, y1 as f32).clip(depth_k.width as f32, depth_k.height as f32))
}

impl Perception {
    /// `node_xy` gives graph node positions (for the nearest node of a room).
    pub fn process(
        &mut self,
        top: &RgbImage,
        bottom: &RgbImage,
        depth: Option<&DepthView>,
        known: &[KnownShirt],
        node_xy: &dyn Fn(i64) -> Option<(f64, f64)>,
    ) -> Result<FrameResult, String> {
        let mut times = StageTimes::default();
        let t = Instant::now();
        let (image, layout) = stitch(top, bottom)?;
        times.stitch_ms = ms(t);

        let t = Instant::now();
        let detections = self.networks.detect(&image, &self.config.thresholds)?;
        times.detect_ms = ms(t);

        let t = Instant::now();
        let persons: Vec<usize> = (0..detections.len())
            .filter(|&i| detections[i].class_id == coco::PERSON && detections[i].confidence >= self.config.person_confidence)
            .collect();
        let mut skeletons = Vec::with_capacity(persons.len());
        for &i in &persons {
            skeletons.push(self.networks.skeleton(&image, &detections[i].bbox, self.config.keypoint_score)?);
        }
        times.keypoints_ms = ms(t);

        let t = Instant::now();
        let objects: Vec<SeenObject> =
            detections.iter().map(|d| SeenObject { class: d.class.to_string(), confidence: d.confidence, bbox: d.bbox }).collect();
        let shirts: Vec<Option<[[u8; 3]; 3]>> = skeletons.iter().map(|s| s.as_ref().and_then(|s| shirt_colors(&image, s))).collect();
        let identities = recall_all(&shirts, known, self.config.identity_threshold);
        let mut people = Vec::with_capacity(persons.len());
        for (k, &i) in persons.iter().enumerate() {
            let skeleton = skeletons[k].clone();
            let activity = match &skeleton {
                Some(s) => recognise(s, &objects, Some(i), &self.table),
                None => recognise(&Skeleton::empty(1.0), &[], None, &self.table),
            };
            let position = depth.and_then(|v| {
                let b = box_in_depth(&detections[i].bbox, &layout, &v.top_k, &v.depth_k)?;
                locate(v.depth, &v.depth_k, &b, &self.config.depth_window, &v.optical_to_map, self.config.body_radius)
            });
            let place = match (&self.rooms, position) {
                (Some(r), Some(p)) => r.place(p.x, p.y, self.config.room_tolerance, node_xy),
                _ => None,
            };
            people.push(PersonResult { detection: i, skeleton, shirt: shirts[k], identity: identities[k].clone(), position, place, activity });
        }
        times.heuristics_ms = ms(t);
        Ok(FrameResult { image, layout, detections, people, times })
    }
}
