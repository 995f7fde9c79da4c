//! One frame, end to end (Fig. 3-7): stitch, people with their skeletons and the objects
//! (`runtime::Networks::see`; with MultiPose the objects only when `object_rate` says the
//! scene may have changed, the last ones kept in between), then for each person the location,
//! identity and activity. Stage times are measured here so the node and the benchmark report
//! the same figures.

use std::time::Instant;

use nalgebra::Point3;

use crate::activity::{recognise_detected, ActivityEstimate, AffordanceTable, SeenObject};
use crate::coco;
use crate::detector::{Detection, Thresholds};
use crate::error::Result;
use crate::geometry::BBox;
use crate::identify::{recall_all, shirt_colors, Identity, KnownShirt};
use crate::image::RgbImage;
use crate::localize::{locate_in_depth, DepthView, DepthWindow};
use crate::object_rate::ObjectRate;
use crate::rooms::{Place, Rooms};
use crate::runtime::{overlaps_any, Networks, PeopleModel};
use crate::skeleton::Skeleton;
use crate::stitch::{stitch, Layout};

#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    pub thresholds: Thresholds,
    /// Persons below this detector confidence get no skeleton and no result.
    pub person_confidence: f32,
    /// The same for MoveNet MultiPose's person score (another scale than YOLO's).
    pub multipose_confidence: f32,
    /// With MultiPose: objects at least every this many frames, and on any frame whose
    /// thumbnail changed by more than `object_change` grey levels (object_rate.rs).
    pub object_every: usize,
    pub object_change: f32,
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
            multipose_confidence: 0.2,
            object_every: 5,
            object_change: 6.0,
            keypoint_score: 0.2,
            identity_threshold: crate::identify::DEFAULT_THRESHOLD,
            depth_window: DepthWindow::default(),
            body_radius: 0.12,
            room_tolerance: 0.4,
        }
    }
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

impl Config {
    /// The person threshold of the networks that find people.
    pub fn person_threshold(&self, model: PeopleModel) -> f32 {
        if model.uses_multipose() {
            self.multipose_confidence
        } else {
            self.person_confidence
        }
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
    object_rate: ObjectRate,
    /// the objects of the last object pass (MultiPose between passes)
    objects: Vec<Detection>,
    /// the far persons of the last object pass (MultiPoseDetector / MultiPoseRefined between passes)
    far_persons: Vec<(Detection, Option<Skeleton>)>,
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
        let starts_at_seam = d.class_id == coco::PERSON
            && d.bbox.ymin >= seam - 2.0
            && d.bbox.ymin <= seam + 0.1 * layout.bottom_height as f32;
        let above = starts_at_seam.then(|| {
            dets.iter().position(|t| {
                let overlap =
                    (t.bbox.xmax.min(d.bbox.xmax) - t.bbox.xmin.max(d.bbox.xmin)).max(0.0);
                t.class_id == coco::PERSON
                    && t.bbox.ymax <= seam + 2.0
                    && t.bbox.ymin < seam - 0.25 * layout.top_height as f32
                    && overlap >= 0.5 * d.bbox.width().min(t.bbox.width())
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
    pub fn new(
        networks: Networks,
        table: AffordanceTable,
        rooms: Option<Rooms>,
        config: Config,
    ) -> Perception {
        let object_rate = ObjectRate::new(config.object_every, config.object_change);
        Perception {
            networks,
            table,
            rooms,
            config,
            object_rate,
            objects: Vec::new(),
            far_persons: Vec::new(),
        }
    }

    /// `node_xy` gives graph node positions (for the nearest node of a room).
    pub fn process(
        &mut self,
        top: &RgbImage,
        bottom: &RgbImage,
        depth: Option<&DepthView>,
        known: &[KnownShirt],
        node_xy: &dyn Fn(i64) -> Option<(f64, f64)>,
    ) -> Result<FrameResult> {
        let mut times = StageTimes::default();
        let t = Instant::now();
        let (image, layout) = stitch(top, bottom)?;
        times.stitch_ms = ms(t);

        let model = self.networks.people_model();
        // the set that finds all its people with the object detector runs it on every frame
        let want_objects = model.needs_objects_every_frame() || self.object_rate.due(&image);
        let seen = self.networks.see(
            &image,
            &self.config.thresholds,
            self.config.person_threshold(model),
            self.config.keypoint_score,
            want_objects,
            &|d| merge_across_seam(d, &layout),
        )?;
        times.detect_ms = seen.detect_ms;
        times.keypoints_ms = seen.keypoints_ms;
        if let Some(objects) = seen.objects {
            self.objects = objects;
        }
        let mut persons = seen.persons;
        if let Some(far) = seen.far_persons {
            self.far_persons = far;
        }
        // kept between object passes, unless MultiPose now finds that person itself
        let found: Vec<BBox> = persons.iter().map(|(d, _)| d.bbox).collect();
        persons.extend(
            self.far_persons.iter().filter(|(d, _)| !overlaps_any(&d.bbox, &found)).cloned(),
        );
        // the persons first (person i is detection i), then the objects
        let (mut detections, skeletons): (Vec<Detection>, Vec<Option<Skeleton>>) =
            persons.into_iter().unzip();
        detections.extend(self.objects.iter().cloned());

        let t = Instant::now();
        let objects: Vec<SeenObject> = detections.iter().map(SeenObject::from).collect();
        let shirts: Vec<Option<[[u8; 3]; 3]>> =
            skeletons.iter().map(|s| s.as_ref().and_then(|s| shirt_colors(&image, s))).collect();
        let identities = recall_all(&shirts, known, self.config.identity_threshold);
        let activities = recognise_detected(&skeletons, &objects, &self.table);
        let mut people = Vec::with_capacity(skeletons.len());
        for ((i, skeleton), activity) in skeletons.into_iter().enumerate().zip(activities) {
            let position = depth.and_then(|v| {
                let b = top_part(&detections[i].bbox, &layout)?;
                let p = locate_in_depth(&b, v, &self.config.depth_window, self.config.body_radius)?;
                Some(v.optical_to_map * p)
            });
            let place = match (&self.rooms, position) {
                (Some(r), Some(p)) => r.place(p.x, p.y, self.config.room_tolerance, node_xy),
                _ => None,
            };
            people.push(PersonResult {
                detection: i,
                skeleton,
                shirt: shirts[i],
                identity: identities[i].clone(),
                position,
                place,
                activity,
            });
        }
        times.heuristics_ms = ms(t);
        Ok(FrameResult { image, layout, detections, people, times })
    }
}

/// Frames made up for the tests of what the node does with them.
#[cfg(test)]
pub(crate) mod testing {
    use super::*;
    use crate::activity::Relations;
    use crate::identify::Identity;

    /// One person of a made-up frame.
    pub struct Seen<'a> {
        pub bbox: BBox,
        pub name: Option<&'a str>,
        pub shirt: Option<[[u8; 3]; 3]>,
        pub node: Option<i64>,
        pub activity: &'a str,
    }

    pub fn frame(people: &[Seen]) -> FrameResult {
        let detections = people
            .iter()
            .map(|p| Detection { class_id: 0, class: "person", confidence: 0.9, bbox: p.bbox })
            .collect();
        let people = people
            .iter()
            .enumerate()
            .map(|(i, p)| PersonResult {
                detection: i,
                skeleton: None,
                shirt: p.shirt,
                identity: p.name.map(|n| Identity { name: n.into(), distance: 50.0 }),
                position: None,
                place: Some(Place { room: "living_room".into(), node: p.node }),
                activity: ActivityEstimate {
                    label: p.activity.into(),
                    probabilities: [0.0; 12],
                    p_hand: [0.0; 12],
                    p_eye: [0.0; 12],
                    detailed: false,
                    posture: None,
                    relations: Relations::default(),
                },
            })
            .collect();
        FrameResult {
            image: RgbImage::new(4, 4),
            layout: Layout { width: 4, top_height: 2, bottom_height: 2 },
            detections,
            people,
            times: StageTimes::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::detector::Detection;

    fn person(b: [f32; 4]) -> Detection {
        Detection {
            class_id: 0,
            class: "person",
            confidence: 0.9,
            bbox: BBox::new(b[0], b[1], b[2], b[3]),
        }
    }

    #[test]
    fn feet_below_the_seam_join_their_body() {
        let layout = Layout { width: 320, top_height: 240, bottom_height: 240 };
        let mut d = vec![
            person([100.0, 40.0, 160.0, 238.0]),
            person([105.0, 241.0, 150.0, 290.0]),
            person([250.0, 245.0, 300.0, 400.0]),
        ];
        merge_across_seam(&mut d, &layout);
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!(d[0].bbox, BBox::new(100.0, 40.0, 160.0, 290.0));
        // Someone seen only by the bottom camera stays.
        assert_eq!(d[1].bbox.xmin, 250.0);
    }
}
