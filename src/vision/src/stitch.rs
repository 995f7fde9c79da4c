//! Section 3.2.1: Pepper's two head cameras look the same way, one above the
//! other; their images are concatenated vertically (top over bottom) so the
//! detectors see a whole body. Rows [0, top_height) come from the top camera.

use crate::error::{Error, Result};
use crate::image::RgbImage;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Camera {
    Top,
    Bottom,
}

/// Where a stitched pixel came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub width: usize,
    pub top_height: usize,
    pub bottom_height: usize,
}

impl Layout {
    /// (camera, row in that camera) of a stitched row.
    pub fn source(&self, y: f32) -> (Camera, f32) {
        if y < self.top_height as f32 {
            (Camera::Top, y)
        } else {
            (Camera::Bottom, y - self.top_height as f32)
        }
    }
}

pub fn stitch(top: &RgbImage, bottom: &RgbImage) -> Result<(RgbImage, Layout)> {
    if top.width != bottom.width {
        return Err(Error::StitchWidths { top: top.width, bottom: bottom.width });
    }
    if top.width == 0 || top.height == 0 || bottom.height == 0 {
        return Err(Error::EmptyImage);
    }
    let mut data = Vec::with_capacity(top.data.len() + bottom.data.len());
    data.extend_from_slice(&top.data);
    data.extend_from_slice(&bottom.data);
    let img = RgbImage { width: top.width, height: top.height + bottom.height, data };
    Ok((img, Layout { width: top.width, top_height: top.height, bottom_height: bottom.height }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_over_bottom() {
        let mut a = RgbImage::new(2, 1);
        a.set(1, 0, [1, 2, 3]);
        let mut b = RgbImage::new(2, 2);
        b.set(0, 1, [7, 8, 9]);
        let (s, l) = stitch(&a, &b).unwrap();
        assert_eq!((s.width, s.height), (2, 3));
        assert_eq!((s.pixel(1, 0), s.pixel(0, 2)), ([1, 2, 3], [7, 8, 9]));
        assert_eq!(l.source(0.5), (Camera::Top, 0.5));
        assert_eq!(l.source(2.0), (Camera::Bottom, 1.0));
        assert!(stitch(&a, &RgbImage::new(3, 1)).unwrap_err().to_string().contains("wide"));
    }
}
