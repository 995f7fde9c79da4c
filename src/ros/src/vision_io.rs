//! sensor_msgs <-> considerate_vision's images and camera models, and tf transforms. Every
//! conversion checks what it is given and says what is wrong, naming the message (`what`:
//! "top image", "depth camera_info", ...), so a node can skip a bad frame with a reason
//! instead of misreading it.

use considerate_vision::image::{DepthImage, RgbImage};
use considerate_vision::localize::Intrinsics;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use rosrust_msg::{geometry_msgs, sensor_msgs, std_msgs};

use crate::error::{Error, Result};

/// Width, height and row step of an image with `bytes_per_pixel`, checked against its data.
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

/// rgb8, bgr8, rgba8, bgra8 and mono8 colour images; anything else is refused with its name.
pub fn rgb_from_msg(m: &sensor_msgs::Image, what: &str) -> Result<RgbImage> {
    let (order, bpp): ([usize; 3], usize) = match m.encoding.as_str() {
        "rgb8" => ([0, 1, 2], 3),
        "bgr8" => ([2, 1, 0], 3),
        "rgba8" => ([0, 1, 2], 4),
        "bgra8" => ([2, 1, 0], 4),
        "mono8" => ([0, 0, 0], 1),
        e => {
            return Err(Error::message(
                what,
                format!("encoding {e:?} is not a colour encoding this node reads (rgb8, bgr8, rgba8, bgra8, mono8)"),
            ))
        }
    };
    let (w, h, step) = check_layout(m, bpp).map_err(|e| Error::message(what, e))?;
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
pub fn depth_from_msg(m: &sensor_msgs::Image, what: &str) -> Result<DepthImage> {
    let big = m.is_bigendian != 0;
    let layout = |bpp| check_layout(m, bpp).map_err(|e| Error::message(what, e));
    match m.encoding.as_str() {
        "16UC1" | "mono16" => {
            let (w, h, step) = layout(2)?;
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
            let (w, h, step) = layout(4)?;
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
        e => Err(Error::message(
            what,
            format!("depth encoding {e:?} is neither 16UC1 (mm) nor 32FC1 (m)"),
        )),
    }
}

/// The camera model of a camera_info, for the image size it names.
pub fn intrinsics(info: &sensor_msgs::CameraInfo, what: &str) -> Result<Intrinsics> {
    Intrinsics::from_k(&info.K, info.width as usize, info.height as usize)
        .map_err(|e| Error::message(what, e))
}

/// The K of `info`, rescaled when its image size differs from the image's
/// (a camera_info for 640x480 with a 320x240 image).
pub fn intrinsics_for(
    info: &sensor_msgs::CameraInfo,
    width: usize,
    height: usize,
    what: &str,
) -> Result<Intrinsics> {
    let k = intrinsics(info, what)?;
    if k.width == width && k.height == height {
        return Ok(k);
    }
    let (sx, sy) = (width as f64 / k.width as f64, height as f64 / k.height as f64);
    if (sx - sy).abs() > 0.02 {
        return Err(Error::message(
            what,
            format!(
                "camera_info is for {}x{}, the image is {}x{}: not the same aspect",
                k.width, k.height, width, height
            ),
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

/// How a depth image is published.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DepthEncoding {
    /// 16UC1: millimetres, 0 = no reading (as naoqi_driver publishes it).
    Millimetres,
    /// 32FC1: metres.
    Metres,
}

impl DepthEncoding {
    /// "16UC1" or "32FC1"; None for any other name.
    pub fn parse(name: &str) -> Option<DepthEncoding> {
        match name {
            "16UC1" => Some(DepthEncoding::Millimetres),
            "32FC1" => Some(DepthEncoding::Metres),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            DepthEncoding::Millimetres => "16UC1",
            DepthEncoding::Metres => "32FC1",
        }
    }
}

/// A depth image, little-endian. Readings beyond 65.535 m or not finite are no reading.
pub fn depth_to_msg(
    d: &DepthImage,
    encoding: DepthEncoding,
    header: std_msgs::Header,
) -> sensor_msgs::Image {
    let (bpp, data): (usize, Vec<u8>) = match encoding {
        DepthEncoding::Millimetres => (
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
        DepthEncoding::Metres => (
            4,
            d.data
                .iter()
                .flat_map(|&z| (if z.is_finite() { z } else { 0.0 }).to_le_bytes())
                .collect(),
        ),
    };
    image_msg(header, d.width, d.height, encoding.name(), bpp, data)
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

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> std_msgs::Header {
        std_msgs::Header {
            seq: 0,
            stamp: rosrust::Time { sec: 3, nsec: 0 },
            frame_id: "CameraDepth_optical_frame".into(),
        }
    }

    #[test]
    fn depth_and_camera_info_round_trip() {
        let mut d = DepthImage::new(4, 2);
        d.data = vec![0.0, 0.4, 1.2344, 8.0, f32::NAN, 70.0, -1.0, 2.0];
        let mm = depth_to_msg(&d, DepthEncoding::Millimetres, header());
        assert_eq!((mm.width, mm.height, mm.step, mm.data.len()), (4, 2, 8, 16));
        assert_eq!(mm.encoding, "16UC1");
        let back = depth_from_msg(&mm, "depth").unwrap();
        assert_eq!(back.data, vec![0.0, 0.4, 1.234, 8.0, 0.0, 0.0, 0.0, 2.0]);
        let m = depth_to_msg(&d, DepthEncoding::Metres, header());
        let back = depth_from_msg(&m, "depth").unwrap();
        assert_eq!(&back.data[..4], &d.data[..4]);
        assert_eq!(back.data[4], 0.0);
        assert_eq!(DepthEncoding::parse("32FC1"), Some(DepthEncoding::Metres));
        assert_eq!(DepthEncoding::parse("mono8"), None);
        let k = Intrinsics { fx: 290.0, fy: 292.0, cx: 160.0, cy: 120.0, width: 320, height: 240 };
        let info = camera_info_msg(&k, header());
        assert_eq!(intrinsics(&info, "info").unwrap(), k);
        assert_eq!(info.P[2], 160.0);
        let half = intrinsics_for(&info, 160, 120, "info").unwrap();
        assert_eq!((half.fx, half.cx, half.width), (145.0, 80.0, 160));
        let e = intrinsics_for(&info, 320, 120, "depth camera_info").unwrap_err().to_string();
        assert!(e.starts_with("depth camera_info: camera_info is for 320x240"), "{e}");
    }

    #[test]
    fn bad_images_are_refused_naming_the_message() {
        let img = rgb_to_msg(&RgbImage::new(4, 2), header());
        assert_eq!(rgb_from_msg(&img, "top image").unwrap(), RgbImage::new(4, 2));
        let yuv = sensor_msgs::Image { encoding: "yuv422".into(), ..img.clone() };
        let e = rgb_from_msg(&yuv, "top image").unwrap_err().to_string();
        assert!(e.starts_with("top image: encoding \"yuv422\""), "{e}");
        let short = sensor_msgs::Image { data: vec![0; 5], ..img };
        let e = rgb_from_msg(&short, "bottom image").unwrap_err().to_string();
        assert_eq!(e, "bottom image: data has 5 bytes, 4x2 with step 12 needs 24");
        let e = depth_from_msg(&yuv, "depth image").unwrap_err().to_string();
        assert!(e.contains("neither 16UC1"), "{e}");
    }

    #[test]
    fn transforms_are_checked() {
        let mut t = geometry_msgs::Transform::default();
        assert!(iso(&t).is_none(), "a zero quaternion is no rotation");
        t.rotation.w = 2.0;
        t.translation.x = 1.5;
        let x = iso(&t).unwrap();
        assert!((x.rotation.angle()).abs() < 1e-12 && x.translation.vector.x == 1.5);
        t.translation.y = f64::NAN;
        assert!(iso(&t).is_none());
    }
}
