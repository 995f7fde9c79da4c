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
use crate::localize::{box_depth, DepthWindow, Intrinsics};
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
    /// Top colour optical frame -> depth optical frame (Pepper: about 4 cm
    /// apart; identity when the two are taken as one camera).
    pub top_to_depth: Isometry3<f64>,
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

/// The part of a stitched-image box that lies in the top camera; None when
/// the box is all in the bottom camera.
pub fn top_part(b: &BBox, layout: &Layout) -> Option<BBox> {
    let top = BBox::new(b.xmin, b.ymin, b.xmax, b.ymax.min(layout.top_height as f32));
    (top.height() >= 2.0).then_some(top)
}

/// A person's position from a box in the top camera: the depth camera sees
/// the box centre's ray at another pixel (it sits a few centimetres away), so
/// the depth is read where the ray's point at the current depth estimate
/// projects, twice over (the second pass moves it by well under a pixel).
/// Returns the point in the depth optical frame, the body radius added.
pub fn locate_in_depth(top_box: &BBox, v: &DepthView, window: &DepthWindow, radius: f64) -> Option<Point3<f64>> {
    let (cx, cy) = top_box.center();
    let scale = (v.depth_k.fx / v.top_k.fx) as f32;
    let (w, h) = (top_box.width() * scale, top_box.height() * scale);
    let at = |u: f64, vv: f64| BBox::new(u as f32 - w / 2.0, vv as f32 - h / 2.0, u as f32 + w / 2.0, vv as f32 + h / 2.0);
    let ray = v.top_k.deproject(cx as f64, cy as f64, 1.0); // z = 1 in the top frame
    let (mut u, mut vv) = v.top_k.to_other(cx as f64, cy as f64, &v.depth_k);
    let mut d = box_depth(v.depth, &at(u, vv), window)?.0;
    for _ in 0..2 {
        // The depth camera's z is close to the top camera's z: put the point on
        // the top ray at that depth, then see where the depth camera has it.
        let p = v.top_to_depth * Point3::from(ray.coords * d);
        let (nu, nv) = v.depth_k.project(&p)?;
        u = nu;
        vv = nv;
        d = box_depth(v.depth, &at(u, vv), window)?.0;
    }
    let surface = v.depth_k.deproject(u, vv, d);
    Some(surface + surface.coords.normalize() * radius)
}

/// Pepper's two colour cameras overlap by a few degrees, so the feet of a
/// person standing a few metres away show twice: at the bottom of the top
/// image and again at the top of the bottom image, where YOLO finds a second,
/// small "person". A person box that starts at the seam and lies under a
/// person box of the top image is merged into it.
pub fn merge_across_seam(dets: &mut Vec<Detection>, layout: &Layout) {
    let seam = layout.top_height as f32;
    let mut i = 0;
    while i < dets.len() {
        let d = &dets[i];
        let starts_at_seam = d.class_id == coco::PERSON && d.bbox.ymin >= seam - 2.0 && d.bbox.ymin <= seam + 0.1 * layout.bottom_height as f32;
        let above = starts_at_seam.then(|| {
            dets.iter().position(|t| {
                let overlap = (t.bbox.xmax.min(d.bbox.xmax) - t.bbox.xmin.max(d.bbox.xmin)).max(0.0);
                t.class_id == coco::PERSON && t.bbox.ymax <= seam + 2.0 && t.bbox.ymin < seam - 0.25 * layout.top_height as f32 && overlap >= 0.5 * d.bbox.width().min(t.bbox.width())
            })
        });
        if let Some(Some(k)) = above {
            let b = dets[i].bbox;
            let t = &mut dets[k].bbox;
            *t = BBox::new(t.xmin.min(b.xmin), t.ymin, t.xmax.max(b.xmax), t.ymax.max(b.ymax));
            dets.remove(i);
        } else {
            i += 1;
        }
    }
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
        let mut detections = self.networks.detect(&image, &self.config.thresholds)?;
        merge_across_seam(&mut detections, &layout);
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
                let b = top_part(&detections[i].bbox, &layout)?;
                let p = locate_in_depth(&b, v, &self.config.depth_window, self.config.body_radius)?;
                Some(v.optical_to_map * p)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::detector::Detection;
    use nalgebra::Translation3;

    fn person(b: [f32; 4]) -> Detection {
        Detection { class_id: 0, class: "person", confidence: 0.9, bbox: BBox::new(b[0], b[1], b[2], b[3]) }
    }

    #[test]
    fn feet_below_the_seam_join_their_body() {
        let layout = Layout { width: 320, top_height: 240, bottom_height: 240 };
        let mut d = vec![person([100.0, 40.0, 160.0, 238.0]), person([105.0, 241.0, 150.0, 290.0]), person([250.0, 245.0, 300.0, 400.0])];
        merge_across_seam(&mut d, &layout);
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!(d[0].bbox, BBox::new(100.0, 40.0, 160.0, 290.0));
        // Someone seen only by the bottom camera stays.
        assert_eq!(d[1].bbox.xmin, 250.0);
    }

    #[test]
    fn the_depth_camera_offset_is_taken_into_account() {
        // A flat wall 2 m ahead with a person-sized patch at 1.5 m, seen by a
        // depth camera 5 cm to the right of the colour camera.
        let k = Intrinsics::from_fov(320, 240, 57.2);
        let top_to_depth = Isometry3::from_parts(Translation3::new(-0.05, 0.0, 0.0), Default::default());
        let mut depth = DepthImage::new(320, 240);
        for y in 0..240 {
            for x in 0..320 {
                depth.data[y * 320 + x] = 2.0;
            }
        }
        // The person's front at 1.5 m spans x in [-0.2, 0.2] of the colour camera.
        for y in 60..200 {
            for x in 0..320usize {
                let xc = (x as f64 + 0.5 - k.cx) / k.fx * 1.5 + 0.05; // depth pixel -> colour frame x
                if xc.abs() <= 0.2 {
                    depth.data[y * 320 + x] = 1.5;
                }
            }
        }
        let u = |x: f64| (k.fx * x / 1.5 + k.cx) as f32;
        let top_box = BBox::new(u(-0.2), 60.0, u(0.2), 200.0);
        let v = DepthView { depth: &depth, depth_k: k, top_k: k, optical_to_map: Isometry3::identity(), top_to_depth };
        let p = locate_in_depth(&top_box, &v, &DepthWindow::default(), 0.0).unwrap();
        // In the depth frame the person's centre is 5 cm to the left (x = -0.05).
        assert!((p.z - 1.5).abs() < 1e-6 && (p.x + 0.05).abs() < 0.01, "{p}");
    }
}
