//! The networks in ONNX Runtime (through `ort`, library loaded at run time from the model
//! folder: Debian ships no ONNX Runtime): YOLOv3-tiny for objects, and for people either
//! MoveNet MultiPose (boxes and keypoints in one pass) with the YOLO persons too small for
//! it (the default), MultiPose alone, or YOLO's persons with MoveNet SinglePose on each (the
//! set before). One process holds one ONNX Runtime
//! environment; a failed load can be retried once the files are fetched, so a node can keep
//! running and try again.

use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

use ort::environment::Environment;
use ort::session::builder::GraphOptimizationLevel;
use ort::session::Session;
use ort::value::Tensor;

use crate::centernet;
use crate::detector::{self, Detection, Thresholds};
use crate::error::{Error, Result};
use crate::files::read_text;
use crate::geometry::BBox;
use crate::image::RgbImage;
use crate::models::{self, verified};
use crate::multipose;
use crate::pose;
use crate::second_look::SecondLooks;
use crate::skeleton::Skeleton;

/// A refined person's crop counts as unchanged while no cell of the thumbnail watched about
/// it (`second_look.rs`) moved by more than this (grey levels): then the last frame's second
/// look is reused.
const SECOND_LOOK_CHANGE: f32 = 4.0;

static ENV: Mutex<Option<Environment>> = Mutex::new(None);

fn environment(dir: &Path) -> Result<Environment> {
    let mut env =
        ENV.lock().map_err(|_| Error::runtime("ONNX Runtime environment", "lock poisoned"))?;
    if let Some(e) = env.as_ref() {
        return Ok(e.clone());
    }
    let lib = verified(dir, models::ORT_LIBRARY)?;
    let e = ort::init_from(&lib)
        .map_err(|e| Error::model_file(&lib, format!("cannot load ONNX Runtime: {e}")))?
        .with_name("considerate_vision")
        .build()
        .map_err(|e| Error::runtime("ONNX Runtime environment", e))?;
    *env = Some(e.clone());
    Ok(e)
}

/// Which networks find people and their keypoints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PeopleModel {
    /// MoveNet MultiPose Lightning: every person and their keypoints in one pass over the
    /// frame; YOLO runs for the other objects only
    MultiPose,
    /// YOLOv3-tiny's persons, then MoveNet SinglePose Lightning on each person's crop
    YoloMoveNet,
    /// MultiPose's people, and the object detector's persons too small for MultiPose's
    /// 256 x 256 view of the frame (`multipose::too_small`) that none of them overlaps, with
    /// SinglePose on each; the detector at the object rate, as with MultiPose (the pipeline
    /// keeps those persons in between). Only small ones: with every person YOLO found, the
    /// simulated day's large extra boxes (people cut by the frame's edge) gave worse
    /// positions and a wrong name; with small ones only the day is as good as MultiPose
    /// alone and people far off are found (docs/vision.md)
    MultiPoseDetector,
    /// MultiPoseDetector's people, and SinglePose run on each of MultiPose's people too (on
    /// its crop, as for the small ones): each keypoint from whichever of the two models
    /// scores it higher (`Skeleton::merge_surer`). The two see a person differently (the
    /// whole frame at 256 x 256 / the person alone at 192 x 192) and miss different joints;
    /// chosen on the development photos (PCK@0.1 0.943 -> 0.960 on the first labels, 0.954
    /// -> 0.960 on the relabelled shoulders and hips; activity of the labelled people 0.32 ->
    /// 0.46) for one SinglePose pass a person whose crop changed since the last frame
    /// (`second_look.rs`; docs/vision.md)
    #[default]
    MultiPoseRefined,
}

/// The variant of `all` called `s` (by `name`), or an error naming `what` and the choices.
fn by_name<T: Copy>(all: &[T], name: fn(&T) -> &'static str, what: &str, s: &str) -> Result<T> {
    all.iter().copied().find(|m| name(m) == s).ok_or_else(|| {
        let names: Vec<&str> = all.iter().map(name).collect();
        Error::invalid(what, format!("{s:?} is not one of {}", names.join(", ")))
    })
}

impl PeopleModel {
    pub const ALL: [PeopleModel; 4] = [
        PeopleModel::MultiPose,
        PeopleModel::YoloMoveNet,
        PeopleModel::MultiPoseDetector,
        PeopleModel::MultiPoseRefined,
    ];

    pub fn name(&self) -> &'static str {
        match self {
            PeopleModel::MultiPose => "movenet_multipose",
            PeopleModel::YoloMoveNet => "yolo_movenet",
            PeopleModel::MultiPoseDetector => "multipose_detector",
            PeopleModel::MultiPoseRefined => "multipose_refined",
        }
    }

    /// Whether the object detector must run on every frame (its persons are all the people).
    pub fn needs_objects_every_frame(&self) -> bool {
        matches!(self, PeopleModel::YoloMoveNet)
    }

    pub fn parse(s: &str) -> Result<PeopleModel> {
        by_name(&Self::ALL, Self::name, "people_model", s)
    }

    /// MultiPose finds the people (all but `yolo_movenet`).
    pub fn uses_multipose(&self) -> bool {
        !matches!(self, PeopleModel::YoloMoveNet)
    }

    /// The object pass's small persons join MultiPose's (`multipose_detector` and after).
    pub fn adds_far_persons(&self) -> bool {
        matches!(self, PeopleModel::MultiPoseDetector | PeopleModel::MultiPoseRefined)
    }
}

/// Which network finds the objects next to MultiPose's people (`yolo_movenet` is YOLO for
/// everything, the set before). YOLOv3-tiny by default: CenterNet finds more of the labelled
/// objects (precision / recall 0.50 / 0.45 against 0.35 / 0.27) but the activity cases fall to
/// 5 of 9 from 7 of 9 (docs/vision.md): the glasses it finds stand on tables next to hands that
/// do not hold them, which Algorithm 3-2's 2-D reach reads as drinking, and it misses the one
/// glass that is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ObjectModel {
    /// CenterNet with a MobileNetV3 backbone at 512x512, its decoding in the graph
    CenterNet,
    #[default]
    YoloV3Tiny,
}

impl ObjectModel {
    pub const ALL: [ObjectModel; 2] = [ObjectModel::CenterNet, ObjectModel::YoloV3Tiny];

    pub fn name(&self) -> &'static str {
        match self {
            ObjectModel::CenterNet => "centernet",
            ObjectModel::YoloV3Tiny => "yolov3_tiny",
        }
    }

    pub fn parse(s: &str) -> Result<ObjectModel> {
        by_name(&Self::ALL, Self::name, "object_model", s)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Threads per network (intra-op); Pepper's head CPU has 4 cores.
    pub threads: usize,
    pub people: PeopleModel,
    /// the objects' network with MultiPose (YoloMoveNet always uses YOLO)
    pub objects: ObjectModel,
    /// Whether a network's threads busy-wait for more work after its run (ONNX Runtime's
    /// default). Off: two or three networks take turns on the same few cores, and the
    /// threads of the one that just finished, spinning, took the cores from the next one
    /// (on the 2-core machine YOLOv3-tiny about 60 instead of 40 ms a frame). On only for the
    /// benchmark's measure of the pipeline as it was.
    pub spin_threads: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            threads: 2,
            people: PeopleModel::default(),
            objects: ObjectModel::default(),
            spin_threads: false,
        }
    }
}

impl Options {
    /// The objects' network these options run.
    pub fn object_model(&self) -> ObjectModel {
        if self.people.uses_multipose() {
            self.objects
        } else {
            ObjectModel::YoloV3Tiny
        }
    }

    /// The model set by name, as the evaluation and the benchmark print it.
    pub fn set_name(&self) -> String {
        if self.people.uses_multipose() {
            format!("{} + {}", self.people.name(), self.objects.name())
        } else {
            self.people.name().to_string()
        }
    }
}

pub struct Networks {
    people: PeopleModel,
    objects: ObjectModel,
    /// YOLOv3-tiny or CenterNet, by `objects`
    detector: Session,
    /// SinglePose (YoloMoveNet) or MultiPose, by `people`
    keypoints: Session,
    /// SinglePose beside MultiPose (MultiPoseDetector, MultiPoseRefined)
    single: Option<Session>,
    /// MultiPoseRefined's second looks of the last frame
    second_looks: SecondLooks,
}

/// What one look at a frame found.
#[derive(Debug, Clone, Default)]
pub struct Seen {
    /// the persons, each with its skeleton (None: no keypoints above the score)
    pub persons: Vec<(Detection, Option<Skeleton>)>,
    /// the other objects, when the detector ran on this frame
    pub objects: Option<Vec<Detection>>,
    /// with MultiPoseDetector / MultiPoseRefined, when the detector ran: its persons that none
    /// of `persons` overlaps, each with SinglePose's skeleton
    pub far_persons: Option<Vec<(Detection, Option<Skeleton>)>>,
    /// milliseconds in the object detector and in the people / keypoint networks
    pub detect_ms: f64,
    pub keypoints_ms: f64,
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1000.0
}

fn session(env: &Environment, path: &Path, o: &Options) -> Result<Session> {
    Session::builder(env)
        .map_err(|e| Error::model_file(path, e))?
        .with_optimization_level(GraphOptimizationLevel::Level3)
        .map_err(|e| Error::model_file(path, e))?
        .with_intra_threads(o.threads.max(1))
        .map_err(|e| Error::model_file(path, e))?
        .with_intra_op_spinning(o.spin_threads)
        .map_err(|e| Error::model_file(path, e))?
        .commit_from_file(path)
        .map_err(|e| Error::model_file(path, e))
}

impl Networks {
    /// Verify (sha256) and load everything from `dir`.
    pub fn load(dir: &Path, o: &Options) -> Result<Networks> {
        let names = verified(dir, models::CLASS_NAMES)?;
        crate::coco::check_names(&names.display().to_string(), &read_text(&names)?)?;
        let det = verified(
            dir,
            match o.object_model() {
                ObjectModel::YoloV3Tiny => models::DETECTOR,
                ObjectModel::CenterNet => models::CENTERNET,
            },
        )?;
        let kp = verified(
            dir,
            if o.people.uses_multipose() { models::MULTIPOSE } else { models::KEYPOINTS },
        )?;
        let single = if o.people.adds_far_persons() {
            Some(verified(dir, models::KEYPOINTS)?)
        } else {
            None
        };
        let env = environment(dir)?;
        Ok(Networks {
            people: o.people,
            objects: o.object_model(),
            detector: session(&env, &det, o)?,
            keypoints: session(&env, &kp, o)?,
            single: single.map(|p| session(&env, &p, o)).transpose()?,
            second_looks: SecondLooks::new(SECOND_LOOK_CHANGE),
        })
    }

    /// The next image is not the next frame of the same camera (a photo set): nothing seen
    /// so far is reused.
    pub fn forget_frames(&mut self) {
        self.second_looks.forget();
    }

    pub fn people_model(&self) -> PeopleModel {
        self.people
    }

    pub fn object_model(&self) -> ObjectModel {
        self.objects
    }

    /// People with skeletons, and the other objects when `objects` is asked for (always with
    /// YoloMoveNet, whose detector pass is the one that finds the people). `merge` is applied to
    /// the detector's boxes before any skeleton is made.
    pub fn see(
        &mut self,
        img: &RgbImage,
        th: &Thresholds,
        min_person: f32,
        min_keypoint: f32,
        objects: bool,
        merge: &dyn Fn(&mut Vec<Detection>),
    ) -> Result<Seen> {
        let mut seen = Seen::default();
        self.second_looks.next_frame();
        match self.people {
            PeopleModel::YoloMoveNet => {
                let t = Instant::now();
                let mut dets = self.detect(img, th)?;
                merge(&mut dets);
                seen.detect_ms = ms(t);
                let t = Instant::now();
                // a person below the threshold stays an object, as before MultiPose
                let (persons, others): (Vec<Detection>, Vec<Detection>) = dets
                    .into_iter()
                    .partition(|d| d.class_id == crate::coco::PERSON && d.confidence >= min_person);
                for d in persons {
                    let s = self.skeleton(img, &d.bbox, min_keypoint)?;
                    seen.persons.push((d, s));
                }
                seen.keypoints_ms = ms(t);
                seen.objects = Some(others);
            }
            PeopleModel::MultiPose => {
                if objects {
                    let t = Instant::now();
                    let mut dets = self.object_pass(img, th, merge)?;
                    dets.retain(|d| d.class_id != crate::coco::PERSON);
                    seen.detect_ms = ms(t);
                    seen.objects = Some(dets);
                }
                let t = Instant::now();
                // one centre per person: the feet YOLO sees twice across the cameras' seam
                // are not a second person here, so nothing needs merging
                let people = self.multipose(img, min_person, min_keypoint)?;
                seen.persons = people.into_iter().map(|(d, s)| (d, Some(s))).collect();
                seen.keypoints_ms = ms(t);
            }
            PeopleModel::MultiPoseDetector | PeopleModel::MultiPoseRefined => {
                let t = Instant::now();
                let people = self.multipose(img, min_person, min_keypoint)?;
                let second_look = self.people == PeopleModel::MultiPoseRefined;
                seen.persons = Vec::with_capacity(people.len());
                for (d, s) in people {
                    let single = if second_look {
                        self.second_look(img, &d.bbox, min_keypoint)?
                    } else {
                        None
                    };
                    let s = match single {
                        Some(single) => s.merge_surer(&single),
                        None => s,
                    };
                    seen.persons.push((d, Some(s)));
                }
                seen.keypoints_ms = ms(t);
                if objects {
                    let t = Instant::now();
                    let dets = self.object_pass(img, th, merge)?;
                    let (persons, others): (Vec<Detection>, Vec<Detection>) =
                        dets.into_iter().partition(|d| d.class_id == crate::coco::PERSON);
                    seen.objects = Some(others);
                    seen.detect_ms = ms(t);
                    let t = Instant::now();
                    let boxes: Vec<BBox> = seen.persons.iter().map(|(d, _)| d.bbox).collect();
                    let mut far = Vec::new();
                    let size = (img.width, img.height);
                    for d in persons.into_iter().filter(|d| {
                        multipose::too_small(&d.bbox, size) && !overlaps_any(&d.bbox, &boxes)
                    }) {
                        let s = self.skeleton(img, &d.bbox, min_keypoint)?;
                        far.push((d, s));
                    }
                    seen.far_persons = Some(far);
                    seen.keypoints_ms += ms(t);
                }
            }
        }
        Ok(seen)
    }

    /// The object detector (YOLOv3-tiny or CenterNet) on the image, `merge` applied.
    fn object_pass(
        &mut self,
        img: &RgbImage,
        th: &Thresholds,
        merge: &dyn Fn(&mut Vec<Detection>),
    ) -> Result<Vec<Detection>> {
        let mut dets = match self.objects {
            ObjectModel::YoloV3Tiny => self.detect(img, th)?,
            ObjectModel::CenterNet => self.centernet(img, th.centernet)?,
        };
        merge(&mut dets);
        Ok(dets)
    }

    /// MoveNet MultiPose on the whole image.
    fn multipose(
        &mut self,
        img: &RgbImage,
        min_person: f32,
        min_keypoint: f32,
    ) -> Result<Vec<(Detection, Skeleton)>> {
        let (input, scale) = multipose::input_tensor(img);
        let t = Tensor::from_array(([1usize, multipose::INPUT, multipose::INPUT, 3], input))
            .map_err(|e| Error::runtime("people input", e))?;
        let out = self.keypoints.run(ort::inputs![t]).map_err(|e| Error::runtime("people", e))?;
        let (shape, v) =
            out[0].try_extract_tensor::<f32>().map_err(|e| Error::runtime("people output", e))?;
        if shape.len() != 3 || shape[2] as usize != multipose::STRIDE {
            return Err(Error::runtime(
                "people output",
                format!("shape {shape:?}, expected [1, 6, {}]", multipose::STRIDE),
            ));
        }
        Ok(multipose::decode(v, scale, (img.width, img.height), min_person, min_keypoint))
    }

    /// CenterNet on one image: boxes in its pixels, one class per object.
    fn centernet(&mut self, img: &RgbImage, min_score: f32) -> Result<Vec<Detection>> {
        let (input, scale) = centernet::input_tensor(img);
        let t = Tensor::from_array(([1usize, centernet::INPUT, centernet::INPUT, 3], input))
            .map_err(|e| Error::runtime("objects input", e))?;
        let out = self.detector.run(ort::inputs![t]).map_err(|e| Error::runtime("objects", e))?;
        let (shape, rows) =
            out[0].try_extract_tensor::<f32>().map_err(|e| Error::runtime("objects output", e))?;
        if shape.len() != 3 || shape[2] as usize != centernet::STRIDE {
            return Err(Error::runtime(
                "objects output",
                format!("shape {shape:?}, expected [1, N, {}]", centernet::STRIDE),
            ));
        }
        Ok(centernet::decode(rows, scale, (img.width, img.height), min_score))
    }

    /// YOLO on one image: boxes in its pixels after thresholds and NMS (YOLO loaded only).
    pub fn detect(&mut self, img: &RgbImage, th: &Thresholds) -> Result<Vec<Detection>> {
        if self.objects != ObjectModel::YoloV3Tiny {
            return Err(Error::runtime(
                "detector",
                "YOLOv3-tiny is not loaded (object model CenterNet)",
            ));
        }
        let (input, lb) = detector::letterbox(img);
        let t = Tensor::from_array(([1usize, 3, detector::INPUT, detector::INPUT], input))
            .map_err(|e| Error::runtime("detector input", e))?;
        let out = self.detector.run(ort::inputs![t]).map_err(|e| Error::runtime("detector", e))?;
        let (shape, rows) =
            out[0].try_extract_tensor::<f32>().map_err(|e| Error::runtime("detector output", e))?;
        if shape.len() != 3 || shape[2] != 85 {
            return Err(Error::runtime(
                "detector output",
                format!("shape {shape:?}, expected [1, N, 85]"),
            ));
        }
        Ok(detector::decode(rows, &lb, img.width, img.height, th))
    }

    /// SinglePose on a MultiPose person, or the last frame's result on the same pixels.
    fn second_look(
        &mut self,
        img: &RgbImage,
        person: &BBox,
        min_score: f32,
    ) -> Result<Option<Skeleton>> {
        let crop = pose::crop_for(person);
        let mut looks = std::mem::replace(&mut self.second_looks, SecondLooks::new(0.0));
        let single = looks.get(img, &crop, || self.skeleton(img, person, min_score));
        self.second_looks = looks;
        single
    }

    /// MoveNet SinglePose on one person box (all but MultiPose).
    pub fn skeleton(
        &mut self,
        img: &RgbImage,
        person: &BBox,
        min_score: f32,
    ) -> Result<Option<Skeleton>> {
        let session = match (self.people, self.single.as_mut()) {
            (PeopleModel::YoloMoveNet, _) => &mut self.keypoints,
            (PeopleModel::MultiPoseDetector | PeopleModel::MultiPoseRefined, Some(single)) => {
                single
            }
            _ => {
                return Err(Error::runtime(
                    "keypoints",
                    "SinglePose is not loaded (people model MultiPose)",
                ))
            }
        };
        let crop = pose::crop_for(person);
        let t = Tensor::from_array((
            [1usize, pose::INPUT, pose::INPUT, 3],
            pose::input_tensor(img, &crop),
        ))
        .map_err(|e| Error::runtime("keypoints input", e))?;
        let out = session.run(ort::inputs![t]).map_err(|e| Error::runtime("keypoints", e))?;
        let (_, v) = out[0]
            .try_extract_tensor::<f32>()
            .map_err(|e| Error::runtime("keypoints output", e))?;
        Ok(pose::decode(v, &crop, min_score))
    }
}

/// Overlap that makes a YOLO person one of MultiPose's people: IoU above 0.3, or most of the
/// YOLO box inside one of theirs (a person's upper body, a box cut by the other's).
const SAME_PERSON_IOU: f32 = 0.3;
const SAME_PERSON_INSIDE: f32 = 0.6;

pub fn overlaps_any(b: &BBox, others: &[BBox]) -> bool {
    others
        .iter()
        .any(|o| b.iou(o) > SAME_PERSON_IOU || b.intersection(o) > SAME_PERSON_INSIDE * b.area())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn people_models_by_name_and_a_bad_name_says_which_there_are() {
        for m in PeopleModel::ALL {
            assert_eq!(PeopleModel::parse(m.name()).unwrap(), m);
        }
        assert_eq!(PeopleModel::default(), PeopleModel::MultiPoseRefined);
        let e = PeopleModel::parse("openpose").unwrap_err().to_string();
        assert!(e.contains("openpose") && e.contains("movenet_multipose, yolo_movenet"), "{e}");
        for m in ObjectModel::ALL {
            assert_eq!(ObjectModel::parse(m.name()).unwrap(), m);
        }
        assert!(ObjectModel::parse("nanodet").unwrap_err().to_string().contains("centernet"));
        // the set before issue 17 is YOLO for everything, whatever `objects` says
        let old = Options { people: PeopleModel::YoloMoveNet, ..Options::default() };
        assert_eq!(old.object_model(), ObjectModel::YoloV3Tiny);
        assert_eq!(Options::default().object_model(), ObjectModel::YoloV3Tiny);
        let both = Options { people: PeopleModel::MultiPoseDetector, ..Options::default() };
        assert_eq!(both.object_model(), ObjectModel::YoloV3Tiny);
        let centernet = Options { objects: ObjectModel::CenterNet, ..both };
        assert_eq!(centernet.object_model(), ObjectModel::CenterNet);
        assert!(!both.people.needs_objects_every_frame());
        assert!(PeopleModel::YoloMoveNet.needs_objects_every_frame());
    }

    #[test]
    fn a_yolo_person_inside_or_over_a_multipose_person_is_that_person() {
        let mp = [BBox::new(100.0, 100.0, 200.0, 400.0)];
        // the same person, a little off
        assert!(overlaps_any(&BBox::new(105.0, 110.0, 210.0, 390.0), &mp));
        // only the upper body: IoU 0.3, but wholly inside
        assert!(overlaps_any(&BBox::new(110.0, 100.0, 190.0, 200.0), &mp));
        // someone beside them, touching
        assert!(!overlaps_any(&BBox::new(190.0, 120.0, 280.0, 400.0), &mp));
        // a small person far off, and none found by MultiPose at all
        assert!(!overlaps_any(&BBox::new(400.0, 50.0, 420.0, 100.0), &mp));
        assert!(!overlaps_any(&BBox::new(400.0, 50.0, 420.0, 100.0), &[]));
    }
}
