//! The photo evaluation run (shared by the `vision_eval` binary and the
//! regression test): every labelled photo through the detector, MoveNet and
//! the activity heuristic, scored by `eval`.

use std::fmt::Write as _;
use std::path::Path;

use crate::activity::{recognise_detected, AffordanceTable, SeenObject};
use crate::coco;
use crate::cv::{read_image, read_video_frames};
use crate::detector::Detection;
use crate::error::{Error, Result};
use crate::eval::*;
use crate::files::load_yaml;
use crate::image::RgbImage;
use crate::models;
use crate::pipeline::{Config, FrameResult, PersonResult};
use crate::runtime::{Networks, ObjectModel, PeopleModel};
use crate::skeleton::Skeleton;
use crate::stitch::Layout;

/// A labelled person's size in the photo (box height against the photo's): small under 30 %,
/// frame-filling from 80 % (a portrait, a face cut by the border), medium between.
pub const SIZE_BUCKETS: [&str; 3] = ["small", "medium", "frame-filling"];

pub fn size_bucket(box_height: f32, image_height: usize) -> usize {
    let share = box_height / image_height.max(1) as f32;
    if share < 0.3 {
        0
    } else if share < 0.8 {
        1
    } else {
        2
    }
}

/// The figures of one part of the set: the development part (looked at while choosing
/// models and thresholds) or the held-out part (never).
#[derive(Debug, Clone, Default)]
pub struct Figures {
    pub images: usize,
    pub people: Counts,
    /// labelled (not difficult) people found / labelled, by SIZE_BUCKETS
    pub by_size: [(usize, usize); 3],
    pub objects: Counts,
    /// keypoints within 0.1 / 0.05 of the box size, of `keypoints` labelled on found people
    pub pck10_ok: usize,
    pub pck05_ok: usize,
    pub keypoints: usize,
    /// labelled activities of found people, and how many the estimate agrees with
    pub activity_ok: usize,
    pub activity_n: usize,
}

impl Figures {
    pub fn pck10(&self) -> f64 {
        self.pck10_ok as f64 / self.keypoints.max(1) as f64
    }
    pub fn pck05(&self) -> f64 {
        self.pck05_ok as f64 / self.keypoints.max(1) as f64
    }
    pub fn activity(&self) -> f64 {
        self.activity_ok as f64 / self.activity_n.max(1) as f64
    }
}

/// The figures of one run, and the report in Markdown.
#[derive(Debug, Clone)]
pub struct Report {
    pub dev: Figures,
    pub held_out: Figures,
    pub cases_ok: usize,
    pub cases: usize,
    pub markdown: String,
}

/// The labels under `root` (the considerate package folder) and the photos in
/// `dir`; `png`: write each photo annotated there.
pub fn run(nets: &mut Networks, root: &Path, dir: &Path, png: Option<&Path>) -> Result<Report> {
    let gt: GroundTruth = load_yaml(&root.join("test/vision/ground_truth.yaml"))?;
    let cases: Cases = load_yaml(&root.join("test/vision/activity_cases.yaml"))?;
    let table = AffordanceTable::load(&root.join("config/affordances.yaml"))?;
    let config = Config::default();
    let th = config.thresholds;

    let mut parts = [Figures::default(), Figures::default()];
    let mut rows = String::new();
    let mut activity_rows = String::new();
    let mut estimates: std::collections::HashMap<(String, usize), (String, bool)> =
        Default::default();
    let mut found_people: std::collections::HashMap<String, usize> = Default::default();
    // a video's labelled frames, decoded together on its first (each file hashed once)
    let mut checked: std::collections::HashSet<(&str, &str)> = Default::default();
    let mut video_frames: std::collections::HashMap<(&str, usize), RgbImage> = Default::default();
    for img in &gt.images {
        let name = img.name();
        let part = &mut parts[usize::from(img.held_out)];
        part.images += 1;
        let path = dir.join(&img.file);
        let not_labelled =
            |reason: String| Error::TestImage { path: path.display().to_string(), reason };
        if checked.insert((&img.file, &img.sha256)) {
            let sum = models::sha256_file(&path).map_err(|e| not_labelled(e.to_string()))?;
            if sum != img.sha256 {
                return Err(not_labelled(format!("sha256 {sum} is not the labelled image's")));
            }
        }
        let photo = match img.frame {
            Some(f) => {
                if !video_frames.contains_key(&(img.file.as_str(), f)) {
                    let wanted: Vec<usize> = gt
                        .images
                        .iter()
                        .filter(|o| o.file == img.file)
                        .filter_map(|o| o.frame)
                        .collect();
                    for (k, frame) in wanted.iter().zip(read_video_frames(&path, &wanted)?) {
                        video_frames.insert((img.file.as_str(), *k), frame);
                    }
                }
                video_frames.remove(&(img.file.as_str(), f)).expect("decoded above")
            }
            None => read_image(&path)?,
        };
        if (photo.width, photo.height) != (img.width, img.height) {
            return Err(Error::invalid(
                &name,
                format!(
                    "{}x{}, labelled as {}x{}",
                    photo.width, photo.height, img.width, img.height
                ),
            ));
        }
        let model = nets.people_model();
        // each photo on its own: nothing of the one before is reused
        nets.forget_frames();
        let seen = nets.see(
            &photo,
            &th,
            config.person_threshold(model),
            config.keypoint_score,
            true,
            &|_| {},
        )?;
        // the persons first, then the objects (a person under the threshold among them)
        let mut persons = seen.persons;
        persons.extend(seen.far_persons.unwrap_or_default());
        let n_persons = persons.len();
        let (mut dets, skeletons): (Vec<Detection>, Vec<Option<Skeleton>>) =
            persons.into_iter().unzip();
        dets.extend(seen.objects.unwrap_or_default());
        let persons: Vec<&Detection> = dets[..n_persons].iter().collect();
        let others: Vec<&Detection> = dets.iter().filter(|d| d.class_id != coco::PERSON).collect();
        let truth_p: Vec<_> =
            img.people.iter().map(|p| (bbox(&p.bbox), coco::PERSON, p.difficult)).collect();
        let (pm, pc) = match_boxes(&persons, &truth_p, 0.5);
        for (k, p) in img.people.iter().enumerate().filter(|(_, p)| !p.difficult) {
            let b = size_bucket(bbox(&p.bbox).height(), img.height);
            part.by_size[b].1 += 1;
            part.by_size[b].0 += pm[k].is_some() as usize;
        }
        let (_, oc) = match_boxes(&others, &truth_objects(img), 0.5);
        part.people.add(pc);
        part.objects.add(oc);
        found_people.insert(name.clone(), persons.len());
        let seen: Vec<SeenObject> = dets.iter().map(SeenObject::from).collect();
        // everyone found is related to the objects at once (who holds what)
        let activities = recognise_detected(&skeletons, &seen, &table);
        let mut img_pck = (0, 0);
        let mut drawn: Vec<PersonResult> = Vec::new();
        for (k, p) in img.people.iter().enumerate() {
            let Some(di) = pm[k] else { continue };
            let d = persons[di];
            let own = dets.iter().position(|x| std::ptr::eq(x, d));
            let s = skeletons[di].clone().unwrap_or_else(|| Skeleton::empty(1.0));
            let b = bbox(&p.bbox);
            let (ok10, n) = pck(&s, &p.keypoints, &b, 0.1);
            let (ok05, _) = pck(&s, &p.keypoints, &b, 0.05);
            part.pck10_ok += ok10;
            part.pck05_ok += ok05;
            part.keypoints += n;
            img_pck.0 += ok10;
            img_pck.1 += n;
            let e = activities[di].clone();
            if let Some(i) = own {
                drawn.push(PersonResult {
                    detection: i,
                    skeleton: Some(s.clone()),
                    shirt: None,
                    identity: None,
                    position: None,
                    place: None,
                    activity: e.clone(),
                });
            }
            estimates.insert((name.clone(), k), (e.label.clone(), e.detailed));
            if let Some(label) = &p.activity {
                part.activity_n += 1;
                let ok = activity_agrees(&e, label);
                part.activity_ok += ok as usize;
                let _ = writeln!(
                    activity_rows,
                    "| {name} | {k} | {label} | {} | {} |",
                    e.label,
                    if ok { "yes" } else { "no" }
                );
            }
        }
        if let Some(dir) = png {
            let layout = Layout { width: photo.width, top_height: photo.height, bottom_height: 0 };
            let r = FrameResult {
                image: photo.clone(),
                layout,
                detections: dets.clone(),
                people: drawn,
                times: Default::default(),
            };
            let stem = img.file.rsplit_once('.').map_or(img.file.as_str(), |x| x.0).to_string();
            let out = dir.join(match img.frame {
                Some(f) => format!("{stem}_{f:04}.png"),
                None => stem + ".png",
            });
            crate::cv::annotate(&r).and_then(|a| crate::cv::write_png(&out, &a))?;
        }
        let _ = writeln!(
            rows,
            "| {name}{} | {} | {} / {} / {} | {} / {} / {} | {} / {} |",
            if img.held_out { " (held out)" } else { "" },
            img.people.iter().filter(|p| !p.difficult).count(),
            pc.tp,
            pc.fp,
            pc.fn_,
            oc.tp,
            oc.fp,
            oc.fn_,
            img_pck.0,
            img_pck.1
        );
    }
    let mut case_rows = String::new();
    let (mut case_ok, mut case_n) = (0, 0);
    for c in &cases.cases {
        case_n += 1;
        let ok = if let Some(n) = c.expect_people {
            found_people.get(&c.image).copied() == Some(n)
        } else {
            let k = c.person.unwrap_or(0);
            match estimates.get(&(c.image.clone(), k)) {
                None => false, // the person was not detected
                Some((label, _)) => {
                    c.expect.as_ref().is_none_or(|x| {
                        x == label
                            || (matches!(x.as_str(), "standing" | "sitting" | "lying")
                                && label == "others")
                    }) && !c.expect_not.iter().any(|x| x == label)
                }
            }
        };
        case_ok += ok as usize;
        let got = match (c.expect_people, estimates.get(&(c.image.clone(), c.person.unwrap_or(0))))
        {
            (Some(_), _) => format!("{} people", found_people.get(&c.image).copied().unwrap_or(0)),
            (None, Some((l, _))) => l.clone(),
            (None, None) => "not detected".into(),
        };
        let want = c
            .expect_people
            .map(|n| format!("{n} people"))
            .or(c.expect.clone())
            .unwrap_or_else(|| format!("not {}", c.expect_not.join("/")));
        let _ = writeln!(
            case_rows,
            "| {} | {} | {want} | {got} | {} |",
            c.image,
            c.person.map_or("-".into(), |p| p.to_string()),
            if ok { "yes" } else { "no" }
        );
    }

    let mut out = String::new();
    let objects_by = match nets.object_model() {
        ObjectModel::CenterNet => format!("CenterNet at {0}x{0}", crate::centernet::INPUT),
        ObjectModel::YoloV3Tiny => "YOLOv3-tiny".to_string(),
    };
    let multipose_by = format!(
        "people and keypoints from MoveNet MultiPose at {0}x{0} (person score >= {1})",
        crate::multipose::INPUT,
        config.multipose_confidence
    );
    let people_by = match nets.people_model() {
        PeopleModel::MultiPose => format!("{multipose_by}, objects from {objects_by}"),
        PeopleModel::YoloMoveNet => format!(
            "people from YOLOv3-tiny (confidence >= {}), keypoints from MoveNet SinglePose on each",
            config.person_confidence
        ),
        PeopleModel::MultiPoseDetector => format!(
            "{multipose_by}, plus the persons of {objects_by} that overlap none of them, with MoveNet SinglePose on each; objects from {objects_by}"
        ),
        PeopleModel::MultiPoseRefined => format!(
            "{multipose_by}, plus the persons of {objects_by} that overlap none of them; MoveNet SinglePose on every person, each keypoint from whichever of the two scores it higher; objects from {objects_by}"
        ),
    };
    let _ = writeln!(
        out,
        "## People model `{}`, objects `{}`\n",
        nets.people_model().name(),
        nets.object_model().name()
    );
    let [dev, held_out] = &parts;
    let _ = writeln!(out, "{} hand-labelled photos and video frames (catkin_ws/src/considerate/test/vision/ground_truth.yaml), {} of them held out (never looked at while choosing models or thresholds); {people_by}. YOLOv3-tiny at 416x416, confidence >= {}, NMS IoU {}; CenterNet score >= {}. Matching at IoU >= 0.5; \"difficult\" boxes neither count nor are missed.\n", gt.images.len(), held_out.images, th.confidence, th.nms_iou, th.centernet);
    let _ = writeln!(
        out,
        "| figure | development part ({} images) | held-out part ({} images) |\n|---|---|---|",
        dev.images, held_out.images
    );
    let both = |f: &dyn Fn(&Figures) -> String| format!("{} | {}", f(dev), f(held_out));
    let counts = |c: &Counts| {
        format!("{:.3} / {:.3} ({} TP, {} FP, {} FN)", c.precision(), c.recall(), c.tp, c.fp, c.fn_)
    };
    let _ = writeln!(
        out,
        "| person detection: precision / recall | {} |",
        both(&|f| counts(&f.people))
    );
    let sizes = |f: &Figures| {
        let v: Vec<String> = f
            .by_size
            .iter()
            .zip(SIZE_BUCKETS)
            .map(|((found, n), name)| format!("{name} {found} of {n}"))
            .collect();
        v.join(", ")
    };
    let _ = writeln!(out, "| persons found by size (box height: small < 30 %, frame-filling >= 80 % of the photo) | {} |", both(&sizes));
    let _ = writeln!(
        out,
        "| other COCO objects: precision / recall | {} |",
        both(&|f| counts(&f.objects))
    );
    let _ = writeln!(
        out,
        "| keypoint PCK@0.1 (on detected people) | {} |",
        both(&|f| match f.keypoints {
            0 => "- (no points labelled)".to_string(),
            n => format!("{:.3} ({} of {n} labelled points)", f.pck10(), f.pck10_ok),
        })
    );
    let _ = writeln!(
        out,
        "| keypoint PCK@0.05 | {} |",
        both(&|f| if f.keypoints == 0 { "-".into() } else { format!("{:.3}", f.pck05()) })
    );
    let _ = writeln!(
        out,
        "| activity accuracy (labelled, detected people) | {} |",
        both(&|f| format!("{:.3} ({} of {})", f.activity(), f.activity_ok, f.activity_n))
    );
    let _ = writeln!(out, "| activity cases (activity_cases.yaml) | {case_ok} of {case_n} | |\n");
    let _ = writeln!(out, "| image | people | persons TP / FP / FN | objects TP / FP / FN | PCK@0.1 |\n|---|---|---|---|---|\n{rows}");
    let _ = writeln!(
        out,
        "| image | person | label | estimate | agrees |\n|---|---|---|---|---|\n{activity_rows}"
    );
    let _ = writeln!(
        out,
        "| case image | person | expected | got | ok |\n|---|---|---|---|---|\n{case_rows}"
    );
    let [dev, held_out] = parts;
    Ok(Report { dev, held_out, cases_ok: case_ok, cases: case_n, markdown: out })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn people_are_bucketed_by_their_share_of_the_photo_height() {
        assert_eq!(size_bucket(50.0, 480), 0);
        assert_eq!(size_bucket(144.0, 480), 1, "30 % is medium");
        assert_eq!(size_bucket(383.0, 480), 1);
        assert_eq!(size_bucket(384.0, 480), 2, "80 % fills the frame");
        assert_eq!(size_bucket(10.0, 0), 2, "no division by zero");
    }
}
