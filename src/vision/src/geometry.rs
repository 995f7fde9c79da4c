//! Boxes and points in pixel coordinates.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BBox {
    pub xmin: f32,
    pub ymin: f32,
    pub xmax: f32,
    pub ymax: f32,
}

impl BBox {
    pub fn new(xmin: f32, ymin: f32, xmax: f32, ymax: f32) -> BBox {
        BBox { xmin, ymin, xmax, ymax }
    }
    pub fn width(&self) -> f32 {
        (self.xmax - self.xmin).max(0.0)
    }
    pub fn height(&self) -> f32 {
        (self.ymax - self.ymin).max(0.0)
    }
    pub fn area(&self) -> f32 {
        self.width() * self.height()
    }
    pub fn center(&self) -> (f32, f32) {
        ((self.xmin + self.xmax) / 2.0, (self.ymin + self.ymax) / 2.0)
    }
    /// Area of the overlap with `o` (0 when apart).
    pub fn intersection(&self, o: &BBox) -> f32 {
        let w = (self.xmax.min(o.xmax) - self.xmin.max(o.xmin)).max(0.0);
        let h = (self.ymax.min(o.ymax) - self.ymin.max(o.ymin)).max(0.0);
        w * h
    }
    pub fn iou(&self, o: &BBox) -> f32 {
        let inter = self.intersection(o);
        let union = self.area() + o.area() - inter;
        if union <= 0.0 {
            0.0
        } else {
            inter / union
        }
    }
    pub fn clip(&self, width: f32, height: f32) -> BBox {
        BBox {
            xmin: self.xmin.clamp(0.0, width),
            ymin: self.ymin.clamp(0.0, height),
            xmax: self.xmax.clamp(0.0, width),
            ymax: self.ymax.clamp(0.0, height),
        }
    }
}

pub fn distance(a: (f32, f32), b: (f32, f32)) -> f32 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

/// Angle in radians between the vectors from `origin` to `a` and to `b`;
/// None when either vector has zero length.
pub fn angle_at(origin: (f32, f32), a: (f32, f32), b: (f32, f32)) -> Option<f32> {
    let (ux, uy) = (a.0 - origin.0, a.1 - origin.1);
    let (vx, vy) = (b.0 - origin.0, b.1 - origin.1);
    let n = (ux * ux + uy * uy).sqrt() * (vx * vx + vy * vy).sqrt();
    if n <= f32::EPSILON {
        return None;
    }
    Some(((ux * vx + uy * vy) / n).clamp(-1.0, 1.0).acos())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iou_and_angles() {
        let a = BBox::new(0.0, 0.0, 10.0, 10.0);
        let b = BBox::new(5.0, 0.0, 15.0, 10.0);
        assert!((a.iou(&b) - 50.0 / 150.0).abs() < 1e-6);
        assert_eq!(a.iou(&BBox::new(20.0, 20.0, 30.0, 30.0)), 0.0);
        let right = angle_at((0.0, 0.0), (1.0, 0.0), (0.0, 2.0)).unwrap();
        assert!((right - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert!(angle_at((0.0, 0.0), (0.0, 0.0), (1.0, 1.0)).is_none());
    }
}
