//! A drawing surface for the generated homes: rectangles of wall, floor or unknown in map
//! cells, written out as a map_server PGM (rows top first).
use crate::error::MapError;
use crate::grid::OccupancyGrid;
use crate::mapfile::{grid_from_image, parse_map_yaml};
use crate::pnm::Image;
use std::path::Path;

pub const FREE: u8 = 254;
pub const OCCUPIED: u8 = 0;
pub const UNKNOWN: u8 = 205;

/// Cells of `resolution` metres; the map frame's (0, 0) is `margin` metres in from the
/// lower-left corner, so the house envelope [0, width] x [0, depth] has unknown space around it.
pub struct Canvas {
    pub w: usize,
    pub h: usize,
    pub resolution: f64,
    pub margin: f64,
    pub cells: Vec<u8>,
}

impl Canvas {
    /// An all-unknown canvas for a house of `width` x `depth` metres.
    pub fn new(width: f64, depth: f64, resolution: f64, margin: f64) -> Canvas {
        let w = ((width + 2.0 * margin) / resolution).round() as usize;
        let h = ((depth + 2.0 * margin) / resolution).round() as usize;
        Canvas { w, h, resolution, margin, cells: vec![UNKNOWN; w * h] }
    }
    fn to_cell(&self, v: f64) -> usize {
        ((v + self.margin) / self.resolution).round().max(0.0) as usize
    }
    /// fill the rectangle [x0, x1] x [y0, y1] (metres, map frame)
    pub fn rect(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, value: u8) {
        let (cx0, cx1) = (self.to_cell(x0), self.to_cell(x1).min(self.w));
        let (cy0, cy1) = (self.to_cell(y0), self.to_cell(y1).min(self.h));
        for y in cy0..cy1 {
            for x in cx0..cx1 {
                self.cells[y * self.w + x] = value;
            }
        }
    }
    pub fn wall(&mut self, x0: f64, y0: f64, x1: f64, y1: f64) {
        self.rect(x0, y0, x1, y1, OCCUPIED)
    }
    pub fn open(&mut self, x0: f64, y0: f64, x1: f64, y1: f64) {
        self.rect(x0, y0, x1, y1, FREE)
    }
    /// rows top first, as written to the PGM
    pub fn image_rows(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.cells.len());
        for y in (0..self.h).rev() {
            out.extend_from_slice(&self.cells[y * self.w..(y + 1) * self.w]);
        }
        out
    }
    /// The binary PGM file.
    pub fn pgm(&self) -> Vec<u8> {
        let mut pgm = format!("P5\n{} {}\n255\n", self.w, self.h).into_bytes();
        pgm.extend_from_slice(&self.image_rows());
        pgm
    }
    /// The map YAML for `pgm_name`, headed by `comment`.
    pub fn map_yaml(&self, comment: &str, pgm_name: &str) -> String {
        format!(
            "# {comment}\nimage: {pgm_name}\nresolution: {}\norigin: [{:.1}, {:.1}, 0.0]\nnegate: 0\n\
             occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n",
            self.resolution, -self.margin, -self.margin
        )
    }
    /// The grid exactly as map_server reads `map_yaml` + `pgm` back.
    pub fn grid(&self, yaml: &str, yaml_name: &str) -> Result<OccupancyGrid, MapError> {
        let meta = parse_map_yaml(Path::new(yaml_name), yaml)?;
        let img = Image { width: self.w, height: self.h, channels: 1, data: self.image_rows() };
        Ok(grid_from_image(&img, &meta))
    }
}
