//! sensor_msgs <-> considerate_vision types, and the perception messages.
//! Every conversion checks what it is given and says what is wrong, so the
//! node can skip a bad frame with a reason instead of misreading it.

use considerate_planning::priority::RewardModel;
use considerate_vision::activity::ACTIVITIES;
use considerate_vision::detector::Detection;
use considerate_vision::image::{DepthImage, RgbImage};
use considerate_vision::localize::Intrinsics;
use considerate_vision::pipeline::FrameResult;
use considerate_vision::selfgen::Suggestion;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use rosrust_msg::considerate_msgs::{
    BoundingBox, Instruction, PersonPercept, Skeleton as SkeletonMsg,
};
use rosrust_msg::{geometry_msgs, sensor_msgs, std_msgs};

fn check_layout(
    m: &sensor_msgs::Image,
    bytes_per_pixel: usize,
) -> Result<(usize, usize, usize), String> {
    let (w, h, step) = (m.width as usize, m.height as usize, m.step as usize);
    if w == 0 || h == 0 {
        return Err(format!("{}x{} image is empty", w, h));
    }
    if step < w * bytes_per_pixel {
        return Err(format!("step {step} is less than width {w} x {bytes_per_pixel} bytes"));
    }
    if m.data.len() < step * h {
        return Err(format!(
            "data has {} bytes, {}x{} with step {step} needs {}",
            m.data.len(),
            w,
            h,
            step * h
        ));
    }
    Ok((w, h, step))
}

/// rgb8, bgr8 and mono8 colour images; anything else is refused with its name.
pub fn rgb_from_msg(m: &sensor_msgs::Image) -> Result<RgbImage, String> {
    let (order, bpp): ([usize; 3], usize) = match m.encoding.as_str() {
        "rgb8" => ([0, 1, 2], 3),
        "bgr8" => ([2, 1, 0], 3),
        "rgba8" => ([0, 1, 2], 4),
        "bgra8" => ([2, 1, 0], 4),
        "mono8" => ([0, 0, 0], 1),
        e => return Err(format!("encoding {e:?} is not a colour encoding this node reads (rgb8, bgr8, rgba8, bgra8, mono8)")),
    };
    let (w, h, step) = check_layout(m, bpp)?;
    let mut out = RgbImage::new(w, h);
    for y in 0..h {
        let row = &m.data[y * step..y * step + w * bpp];
        for x in 0..w {
            let p = &row[x * bpp..];
            out.set(x, y, [p[order[0]], p[order[1]], p[order[2]]]);
        }
    }
    Ok(out)
}

/// 16UC1 (millimetres, as naoqi_driver and OpenNI publish) or 32FC1 (metres).
pub fn depth_from_msg(m: &sensor_msgs::Image) -> Result<DepthImage, String> {
    let big = m.is_bigendian != 0;
    match m.encoding.as_str() {
        "16UC1" | "mono16" => {
            let (w, h, step) = check_layout(m, 2)?;
            let mut d = DepthImage::new(w, h);
            for y in 0..h {
                for x in 0..w {
                    let b = [m.data[y * step + 2 * x], m.data[y * step + 2 * x + 1]];
                    let v = if big { u16::from_be_bytes(b) } else { u16::from_le_bytes(b) };
                    d.data[y * w + x] = v as f32 / 1000.0;
                }
            }
            Ok(d)
        }
        "32FC1" => {
            let (w, h, step) = check_layout(m, 4)?;
            let mut d = DepthImage::new(w, h);
            for y in 0..h {
                for x in 0..w {
                    let o = y * step + 4 * x;
                    let b = [m.data[o], m.data[o + 1], m.data[o + 2], m.data[o + 3]];
                    d.data[y * w + x] =
                        if big { f32::from_be_bytes(b) } else { f32::from_le_bytes(b) };
                }
            }
            Ok(d)
        }
        e => Err(format!("depth encoding {e:?} is neither 16UC1 (mm) nor 32FC1 (m)")),
    }
}

pub fn intrinsics(info: &sensor_msgs::CameraInfo) -> Result<Intrinsics, String> {
    Intrinsics::from_k(&info.K, info.width as usize, info.height as usize)
}

/// The K of `info`, rescaled when its image size differs from the image's
/// (a camera_info for 640x480 with a 320x240 image).
pub fn intrinsics_for(
    info: &sensor_msgs::CameraInfo,
    width: usize,
    height: usize,
) -> Result<Intrinsics, String> {
    let k = intrinsics(info)?;
    if k.width == width && k.height == height {
        return Ok(k);
    }
    let (sx, sy) = (width as f64 / k.width as f64, height as f64 / k.height as f64);
    if (sx - sy).abs() > 0.02 {
        return Err(format!(
            "camera_info is for {}x{}, the image is {}x{}: not the same aspect",
            k.width, k.height, width, height
        ));
    }
    Ok(Intrinsics { fx: k.fx * sx, fy: k.fy * sy, cx: k.cx * sx, cy: k.cy * sy, width, height })
}

/// A little-endian, tightly packed sensor_msgs/Image.
fn image_msg(
    header: std_msgs::Header,
    width: usize,
    height: usize,
    encoding: &str,
    bytes_per_pixel: usize,
    data: Vec<u8>,
) -> sensor_msgs::Image {
    sensor_msgs::Image {
        header,
        height: height as u32,
        width: width as u32,
        encoding: encoding.into(),
        is_bigendian: 0,
        step: (width * bytes_per_pixel) as u32,
        data,
    }
}

pub fn rgb_to_msg(img: &RgbImage, header: std_msgs::Header) -> sensor_msgs::Image {
    image_msg(header, img.width, img.height, "rgb8", 3, img.data.clone())
}

/// A depth image as 16UC1 (millimetres, 0 = no reading, as naoqi_driver
/// publishes it) or 32FC1 (metres); little-endian. Readings beyond 65.535 m
/// or not finite are no reading.
pub fn depth_to_msg(
    d: &DepthImage,
    encoding: &str,
    header: std_msgs::Header,
) -> Result<sensor_msgs::Image, String> {
    let (bpp, data): (usize, Vec<u8>) = match encoding {
        "16UC1" => (
            2,
            d.data
                .iter()
                .flat_map(|&z| {
                    let mm = (z as f64 * 1000.0).round();
                    (if z.is_finite() && z > 0.0 && mm <= u16::MAX as f64 { mm as u16 } else { 0 })
                        .to_le_bytes()
                })
                .collect(),
        ),
        "32FC1" => (
            4,
            d.data
                .iter()
                .flat_map(|&z| (if z.is_finite() { z } else { 0.0 }).to_le_bytes())
                .collect(),
        ),
        e => return Err(format!("depth encoding {e:?} is neither 16UC1 (mm) nor 32FC1 (m)")),
    };
    Ok(image_msg(header, d.width, d.height, encoding, bpp, data))
}

/// camera_info of an ideal pinhole camera (no distortion, plumb_bob with zero
/// coefficients): K, P from the intrinsics, R identity.
pub fn camera_info_msg(k: &Intrinsics, header: std_msgs::Header) -> sensor_msgs::CameraInfo {
    sensor_msgs::CameraInfo {
        header,
        height: k.height as u32,
        width: k.width as u32,
        distortion_model: "plumb_bob".into(),
        D: vec![0.0; 5],
        K: [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0],
        R: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        P: [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0],
        ..Default::default()
    }
}

pub fn box_msg(d: &Detection) -> BoundingBox {
    BoundingBox {
        probability: d.confidence as f64,
        xmin: d.bbox.xmin.round() as i64,
        ymin: d.bbox.ymin.round() as i64,
        xmax: d.bbox.xmax.round() as i64,
        ymax: d.bbox.ymax.round() as i64,
        id: d.class_id as i16,
        Class: d.class.to_string(),
    }
}

pub fn skeleton_msgs(r: &FrameResult) -> Vec<SkeletonMsg> {
    r.people
        .iter()
        .filter_map(|p| {
            let s = p.skeleton.as_ref()?;
            Some(SkeletonMsg {
                box_: p.detection as i32,
                x: s.joints.iter().map(|j| j.x).collect(),
                y: s.joints.iter().map(|j| j.y).collect(),
                score: s.joints.iter().map(|j| j.score).collect(),
            })
        })
        .collect()
}

pub fn percept_msgs(r: &FrameResult) -> Vec<PersonPercept> {
    r.people
        .iter()
        .map(|p| {
            let d = &r.detections[p.detection];
            let classes = |v: &[usize]| {
                v.iter().map(|&i| r.detections[i].class.to_string()).collect::<Vec<_>>()
            };
            let pos = p
                .position
                .map(|q| geometry_msgs::Point { x: q.x, y: q.y, z: q.z })
                .unwrap_or_default();
            PersonPercept {
                box_: box_msg(d),
                name: p.identity.as_ref().map(|i| i.name.clone()).unwrap_or_default(),
                identity_distance: p.identity.as_ref().map_or(-1.0, |i| i.distance as f32),
                shirt_color: p
                    .shirt
                    .map(|s| s.iter().flatten().copied().collect())
                    .unwrap_or_default(),
                localized: p.position.is_some(),
                position: pos,
                room: p.place.as_ref().map(|pl| pl.room.clone()).unwrap_or_default(),
                location: p.place.as_ref().and_then(|pl| pl.node).map_or(-1, |n| n as i32),
                activity: p.activity.label.clone(),
                detailed: p.activity.detailed,
                activity_labels: ACTIVITIES.iter().map(|a| a.to_string()).collect(),
                activity_probabilities: p
                    .activity
                    .probabilities
                    .iter()
                    .map(|&v| v as f32)
                    .collect(),
                near_hands: classes(&p.activity.relations.near_hands),
                in_sight: classes(&p.activity.relations.in_sight),
                looking_at_hands: p.activity.relations.looking_at_hands,
            }
        })
        .collect()
}

/// The local clock's minute of the day (0..1440).
pub fn minute_of_day() -> u32 {
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as libc::time_t;
    // SAFETY: localtime_r writes only into `tm`.
    let mut tm: libc::tm = unsafe { std::mem::zeroed() };
    let ok = unsafe { !libc::localtime_r(&t, &mut tm).is_null() };
    if ok {
        (tm.tm_hour * 60 + tm.tm_min) as u32
    } else {
        ((t / 60) % 1440) as u32
    }
}

/// "HH:MM" as a minute of the day.
pub fn parse_hhmm(s: &str) -> Option<u32> {
    considerate_vision::schedule::parse(&format!("{s} x")).map(|e| e.minute)
}

/// A tf transform as an isometry; None when it is not finite or its quaternion is zero.
pub fn iso(t: &geometry_msgs::Transform) -> Option<Isometry3<f64>> {
    let q = &t.rotation;
    let q = Quaternion::new(q.w, q.x, q.y, q.z);
    if !(q.norm() > 1e-9)
        || ![t.translation.x, t.translation.y, t.translation.z].iter().all(|v| v.is_finite())
    {
        return None;
    }
    Some(Isometry3::from_parts(
        Translation3::new(t.translation.x, t.translation.y, t.translation.z),
        UnitQuaternion::from_quaternion(q),
    ))
}

/// The instruction for one of the robot's own suggestions (4.2.1): priority
/// "self-generated" (`model`), TYPE_ROBOT, at the room node where the person is.
pub fn suggestion_msg(
    s: &Suggestion,
    id: i32,
    node: i64,
    now: f64,
    model: RewardModel,
    duration: f64,
) -> Instruction {
    let status = match s {
        Suggestion::OfferMusic { .. } => "reading".to_string(),
        Suggestion::Remind { observed, entry, .. } => format!(
            "{observed}; schedule: {:02}:{:02} {}",
            entry.minute / 60,
            entry.minute % 60,
            entry.text
        ),
    };
    Instruction {
        id,
        previous_id: Instruction::NONE,
        gamma: model.gamma,
        beta: model.beta,
        type_: Instruction::TYPE_ROBOT,
        start_time: now,
        duration,
        source: "robot".into(),
        target: s.person().to_string(),
        status,
        function: s.function().to_string(),
        destination: node as i32,
        ..Default::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_and_camera_info_round_trip() {
        let mut d = DepthImage::new(4, 2);
        d.data = vec![0.0, 0.4, 1.2344, 8.0, f32::NAN, 70.0, -1.0, 2.0];
        let h = std_msgs::Header {
            seq: 0,
            stamp: rosrust::Time { sec: 3, nsec: 0 },
            frame_id: "CameraDepth_optical_frame".into(),
        };
        let mm = depth_to_msg(&d, "16UC1", h.clone()).unwrap();
        assert_eq!((mm.width, mm.height, mm.step, mm.data.len()), (4, 2, 8, 16));
        let back = depth_from_msg(&mm).unwrap();
        assert_eq!(back.data, vec![0.0, 0.4, 1.234, 8.0, 0.0, 0.0, 0.0, 2.0]);
        let m = depth_to_msg(&d, "32FC1", h.clone()).unwrap();
        let back = depth_from_msg(&m).unwrap();
        assert_eq!(&back.data[..4], &d.data[..4]);
        assert_eq!(back.data[4], 0.0);
        assert!(depth_to_msg(&d, "mono8", h.clone()).is_err());
        let k = Intrinsics { fx: 290.0, fy: 292.0, cx: 160.0, cy: 120.0, width: 320, height: 240 };
        let info = camera_info_msg(&k, h);
        assert_eq!(intrinsics(&info).unwrap(), k);
        assert_eq!(info.P[2], 160.0);
    }

    #[test]
    fn suggestions_become_self_generated_robot_instructions() {
        use considerate_vision::schedule::ScheduleEntry;
        let model = RewardModel { gamma: 1.0, beta: 0.9 };
        let m = suggestion_msg(
            &Suggestion::OfferMusic { person: "Alex".into() },
            1_000_000_007,
            0,
            50.0,
            model,
            30.0,
        );
        assert_eq!(
            (m.id, m.previous_id, m.type_, m.destination),
            (1_000_000_007, Instruction::NONE, Instruction::TYPE_ROBOT, 0)
        );
        assert_eq!(
            (m.function.as_str(), m.status.as_str(), m.target.as_str(), m.source.as_str()),
            ("play_music", "reading", "Alex", "robot")
        );
        assert_eq!((m.gamma, m.beta, m.start_time, m.duration), (1.0, 0.9, 50.0, 30.0));
        let entry = ScheduleEntry { minute: 14 * 60, text: "nap".into(), activity: Some("sleep") };
        let r = suggestion_msg(
            &Suggestion::Remind { person: "Dana".into(), observed: "standing".into(), entry },
            9,
            1,
            0.0,
            model,
            30.0,
        );
        assert_eq!(
            (r.function.as_str(), r.status.as_str(), r.destination),
            ("remind", "standing; schedule: 14:00 nap", 1)
        );
    }

    #[test]
    fn transforms_and_clock_times_are_checked() {
        let mut t = geometry_msgs::Transform::default();
        assert!(iso(&t).is_none(), "a zero quaternion is no rotation");
        t.rotation.w = 2.0;
        t.translation.x = 1.5;
        let x = iso(&t).unwrap();
        assert!((x.rotation.angle()).abs() < 1e-12 && x.translation.vector.x == 1.5);
        t.translation.y = f64::NAN;
        assert!(iso(&t).is_none());
        assert_eq!(parse_hhmm("07:30"), Some(450));
        assert_eq!(parse_hhmm("noon"), None);
        assert!(minute_of_day() < 1440);
    }
}
