//! OpenCV at the edges: decoding photos, writing PNGs, and drawing the
//! annotated image rviz shows. The algorithms never see a Mat.

use opencv::core::{Mat, Point, Rect, Scalar, Vector, CV_8UC3};
use opencv::prelude::*;
use opencv::{imgcodecs, imgproc, videoio};

use crate::error::{Error, Result};
use crate::image::RgbImage;
use crate::pipeline::FrameResult;
use crate::skeleton::*;

/// Any image file OpenCV can decode, as RGB.
pub fn read_image(path: &std::path::Path) -> Result<RgbImage> {
    let bgr = imgcodecs::imread(path, imgcodecs::IMREAD_COLOR)?;
    if bgr.empty() {
        return Err(Error::invalid(path.display(), "not an image OpenCV can read"));
    }
    bgr_to_rgb(&bgr)
}

/// A decoded BGR Mat as our RGB image.
fn bgr_to_rgb(bgr: &Mat) -> Result<RgbImage> {
    let mut rgb = Mat::default();
    imgproc::cvt_color_def(bgr, &mut rgb, imgproc::COLOR_BGR2RGB)?;
    let (w, h) = (rgb.cols() as usize, rgb.rows() as usize);
    let data = rgb.data_bytes()?.to_vec();
    RgbImage::from_raw(w, h, data)
}

/// Frames `indices` (from 0, in any order) of a video file OpenCV can decode, as RGB, in the
/// order asked. Decoded once from the first frame on (seeking lands on key frames only in many
/// codecs), up to the last frame asked for.
pub fn read_video_frames(path: &std::path::Path, indices: &[usize]) -> Result<Vec<RgbImage>> {
    let mut video = videoio::VideoCapture::from_file(path, videoio::CAP_ANY)?;
    if !video.is_opened()? {
        return Err(Error::invalid(path.display(), "not a video OpenCV can read"));
    }
    let last = indices.iter().copied().max().unwrap_or(0);
    let mut frames: Vec<Option<RgbImage>> = vec![None; indices.len()];
    let mut bgr = Mat::default();
    for k in 0..=last {
        if !video.read(&mut bgr)? || bgr.empty() {
            return Err(Error::invalid(
                path.display(),
                format!("has {k} frames, frame {last} asked for"),
            ));
        }
        for (slot, _) in frames.iter_mut().zip(indices).filter(|(_, &i)| i == k) {
            *slot = Some(bgr_to_rgb(&bgr)?);
        }
    }
    Ok(frames.into_iter().map(|f| f.expect("every index up to the last was read")).collect())
}

/// With a Mat header over our own buffer (no copy).
fn with_mat<R>(img: &mut RgbImage, f: impl FnOnce(&mut Mat) -> opencv::Result<R>) -> Result<R> {
    // SAFETY: the Mat borrows img.data, which outlives it and has exactly
    // rows x cols x 3 bytes (checked by RgbImage's constructors).
    let mut m = unsafe {
        Mat::new_rows_cols_with_data_unsafe(
            img.height as i32,
            img.width as i32,
            CV_8UC3,
            img.data.as_mut_ptr().cast(),
            img.width * 3,
        )
    }?;
    Ok(f(&mut m)?)
}

pub fn write_png(path: &std::path::Path, img: &RgbImage) -> Result<()> {
    let mut copy = img.clone();
    with_mat(&mut copy, |m| {
        let mut bgr = Mat::default();
        imgproc::cvt_color_def(m, &mut bgr, imgproc::COLOR_RGB2BGR)?;
        imgcodecs::imwrite(path, &bgr, &Vector::new())
    })
    .and_then(|ok| {
        if ok {
            Ok(())
        } else {
            Err(Error::invalid(path.display(), "OpenCV could not write it"))
        }
    })
}

const BONES: [(usize, usize); 17] = [
    (NECK, R_SHOULDER),
    (R_SHOULDER, R_ELBOW),
    (R_ELBOW, R_WRIST),
    (NECK, L_SHOULDER),
    (L_SHOULDER, L_ELBOW),
    (L_ELBOW, L_WRIST),
    (NECK, R_HIP),
    (R_HIP, R_KNEE),
    (R_KNEE, R_ANKLE),
    (NECK, L_HIP),
    (L_HIP, L_KNEE),
    (L_KNEE, L_ANKLE),
    (NECK, NOSE),
    (NOSE, R_EYE),
    (R_EYE, R_EAR),
    (NOSE, L_EYE),
    (L_EYE, L_EAR),
];

fn rgb(c: [f64; 3]) -> Scalar {
    Scalar::new(c[0], c[1], c[2], 0.0) // our buffer is RGB
}

/// Boxes with class and confidence, skeletons, and for each person
/// "name: activity" (what rviz's image display shows).
pub fn annotate(result: &FrameResult) -> Result<RgbImage> {
    let mut img = result.image.clone();
    with_mat(&mut img, |m| {
        let y = result.layout.top_height as i32;
        imgproc::line(
            m,
            Point::new(0, y),
            Point::new(result.layout.width as i32, y),
            rgb([90.0, 90.0, 90.0]),
            1,
            imgproc::LINE_8,
            0,
        )?;
        for d in &result.detections {
            let person = d.class_id == crate::coco::PERSON;
            let c = if person { [255.0, 200.0, 0.0] } else { [0.0, 220.0, 255.0] };
            let b = d.bbox;
            let r = Rect::new(
                b.xmin as i32,
                b.ymin as i32,
                b.width().max(1.0) as i32,
                b.height().max(1.0) as i32,
            );
            imgproc::rectangle(m, r, rgb(c), 1, imgproc::LINE_8, 0)?;
            let label = format!("{} {:.2}", d.class, d.confidence);
            imgproc::put_text(
                m,
                &label,
                Point::new(r.x + 2, (r.y + 10).max(10)),
                imgproc::FONT_HERSHEY_SIMPLEX,
                0.33,
                rgb(c),
                1,
                imgproc::LINE_AA,
                false,
            )?;
        }
        for p in &result.people {
            if let Some(s) = &p.skeleton {
                for (a, b) in BONES {
                    if let (Some(pa), Some(pb)) = (s.get(a), s.get(b)) {
                        imgproc::line(
                            m,
                            Point::new(pa.0 as i32, pa.1 as i32),
                            Point::new(pb.0 as i32, pb.1 as i32),
                            rgb([60.0, 255.0, 60.0]),
                            1,
                            imgproc::LINE_AA,
                            0,
                        )?;
                    }
                }
                for i in 0..COUNT {
                    if let Some(q) = s.get(i) {
                        imgproc::circle(
                            m,
                            Point::new(q.0 as i32, q.1 as i32),
                            2,
                            rgb([255.0, 40.0, 40.0]),
                            -1,
                            imgproc::LINE_AA,
                            0,
                        )?;
                    }
                }
            }
            let d = &result.detections[p.detection];
            let who = p.identity.as_ref().map(|i| i.name.as_str()).unwrap_or("?");
            let room = p.place.as_ref().map(|pl| format!(" @{}", pl.room)).unwrap_or_default();
            let text = format!("{who}: {}{room}", p.activity.label);
            let y = (d.bbox.ymax as i32 - 4).max(12);
            imgproc::put_text(
                m,
                &text,
                Point::new(d.bbox.xmin as i32 + 2, y),
                imgproc::FONT_HERSHEY_SIMPLEX,
                0.38,
                rgb([255.0, 255.0, 255.0]),
                1,
                imgproc::LINE_AA,
                false,
            )?;
        }
        Ok(())
    })?;
    Ok(img)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_round_trip_and_bad_files() {
        let dir = tempfile::tempdir().unwrap();
        let mut im = RgbImage::new(7, 5);
        im.set(3, 2, [250, 10, 20]);
        let p = dir.path().join("x.png");
        write_png(&p, &im).unwrap();
        assert_eq!(read_image(&p).unwrap(), im);
        std::fs::write(dir.path().join("bad.jpg"), b"garbage").unwrap();
        assert!(read_image(&dir.path().join("bad.jpg"))
            .unwrap_err()
            .to_string()
            .contains("not an image"));
    }
}
