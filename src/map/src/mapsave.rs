//! Saving a grid as map_saver does (map_server's map_saver.cpp): NAME.pgm with 0 for occupied
//! cells (value >= `occupied`), 254 for free ones (0 <= value <= `free`), 205 for the rest,
//! top row first, and NAME.yaml naming it with the grid's resolution and origin, negate 0,
//! occupied_thresh 0.65, free_thresh 0.196. map_server reads such a pair back into the same
//! occupied, free and unknown cells (a round-trip test below).
use crate::error::MapError;
use crate::grid::OccupancyGrid;
use crate::pnm::write_pgm;
use std::path::{Path, PathBuf};

/// map_saver's default thresholds on the cell values.
pub const OCCUPIED: i8 = 65;
pub const FREE: i8 = 25;

/// Write `base`.pgm and `base`.yaml (`base` without extension; its folder must exist);
/// returns the YAML's path. `occupied` / `free`: cell thresholds (map_saver's --occ/--free).
pub fn save_map(
    grid: &OccupancyGrid,
    base: &Path,
    occupied: i8,
    free: i8,
) -> Result<PathBuf, MapError> {
    if let Some(d) = grid.defect() {
        return Err(MapError::file(base, format!("cannot save this map: {d}")));
    }
    if !(0 <= free && free < occupied) {
        return Err(MapError::file(
            base,
            format!("thresholds must satisfy 0 <= free < occupied, got free {free}, occupied {occupied}"),
        ));
    }
    let name = base
        .file_name()
        .and_then(|n| n.to_str())
        .filter(|n| !n.is_empty())
        .ok_or_else(|| MapError::file(base, "no file name to save the map as"))?;
    let (w, h) = (grid.width as usize, grid.height as usize);
    let mut pixels = Vec::with_capacity(w * h);
    for row in (0..h).rev() {
        for col in 0..w {
            let v = grid.data[row * w + col];
            pixels.push(if v >= occupied {
                0
            } else if (0..=free).contains(&v) {
                254
            } else {
                205
            });
        }
    }
    let pgm = base.with_file_name(format!("{name}.pgm"));
    let yaml = base.with_file_name(format!("{name}.yaml"));
    let io = |p: &Path, e: std::io::Error| MapError::file(p, format!("cannot write: {e}"));
    write_pgm(&pgm, w, h, &pixels).map_err(|e| io(&pgm, e))?;
    let [x, y, yaw] = grid.origin;
    let text = format!(
        "image: {name}.pgm\nresolution: {}\norigin: [{x}, {y}, {yaw}]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n",
        grid.resolution
    );
    std::fs::write(&yaml, text).map_err(|e| io(&yaml, e))?;
    Ok(yaml)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mapfile::load_map;

    #[test]
    fn map_server_reads_back_what_was_saved() {
        let mut g = OccupancyGrid::new(5, 3, 0.05, [-1.5, 2.25, 0.0], -1);
        g.data = vec![0, 0, 100, -1, 10, 25, 26, 64, 65, 99, -1, 0, 100, 0, 0];
        let dir = std::env::temp_dir().join(format!("considerate_mapsave_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let yaml = save_map(&g, &dir.join("home"), OCCUPIED, FREE).unwrap();
        assert_eq!(yaml, dir.join("home.yaml"));
        let (meta, back) = load_map(&yaml).unwrap();
        assert_eq!((back.width, back.height, back.resolution), (5, 3, 0.05));
        assert_eq!(meta.origin, [-1.5, 2.25, 0.0]);
        let expect: Vec<i8> = g
            .data
            .iter()
            .map(|&v| {
                if v >= OCCUPIED {
                    100
                } else if (0..=FREE).contains(&v) {
                    0
                } else {
                    -1
                }
            })
            .collect();
        assert_eq!(back.data, expect);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bad_input_is_named() {
        let g = OccupancyGrid::new(2, 2, 0.05, [0.0, 0.0, 0.0], 0);
        let x = std::env::temp_dir().join("considerate_mapsave_never_written");
        let e = save_map(&g, &x, 20, 30).unwrap_err();
        assert!(e.to_string().contains("free < occupied"), "{e}");
        let e = save_map(&g, Path::new("/nonexistent-dir/x"), OCCUPIED, FREE).unwrap_err();
        assert!(e.to_string().contains("cannot write"), "{e}");
        let mut broken = g.clone();
        broken.data.pop();
        assert!(save_map(&broken, &x, OCCUPIED, FREE).is_err());
        assert!(!x.with_extension("yaml").exists());
    }
}
