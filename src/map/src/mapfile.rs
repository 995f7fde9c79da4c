//! map_server-format maps: a YAML file naming an image plus its metadata.
//!
//! Semantics follow ROS map_server (image_loader.cpp): for every pixel the mean of its
//! colour channels is taken; with `negate` it becomes 255 - mean; `raw` mode stores that
//! value as is; otherwise occ = (255 - mean) / 255 and occ > occupied_thresh gives 100,
//! occ < free_thresh gives 0, anything between is -1 (trinary) or
//! 1 + 98 * (occ - free) / (occupied - free) (scale). Rows are flipped so that cell (0,0)
//! is the lower-left pixel. A relative image path is relative to the YAML's folder.
use crate::error::MapError;
use crate::grid::OccupancyGrid;
use crate::pnm::{self, Image};
use serde_yaml_ng::Value;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Trinary,
    Scale,
    Raw,
}

/// The contents of a map YAML, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct MapMeta {
    /// image path, already resolved against the YAML's folder
    pub image: PathBuf,
    pub resolution: f64,
    pub origin: [f64; 3],
    pub negate: bool,
    pub occupied_thresh: f64,
    pub free_thresh: f64,
    pub mode: Mode,
}

fn number(file: &Path, field: &str, v: &Value) -> Result<f64, MapError> {
    match v {
        Value::Number(n) => n.as_f64().ok_or_else(|| MapError::field(file, field, "not a number")),
        other => Err(MapError::field(
            file,
            field,
            format!("expected a number, found {}", describe(other)),
        )),
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Null => "nothing (null)".into(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => format!("the string '{s}'"),
        Value::Sequence(s) => format!("a list of {} items", s.len()),
        Value::Mapping(_) => "a mapping".into(),
        Value::Tagged(_) => "a tagged value".into(),
    }
}

/// Parse and validate a map YAML's text; `file` is used for error messages and to resolve
/// the image path.
pub fn parse_map_yaml(file: &Path, text: &str) -> Result<MapMeta, MapError> {
    let doc: Value = serde_yaml_ng::from_str(text)
        .map_err(|e| MapError::file(file, format!("not valid YAML: {e}")))?;
    let map = doc.as_mapping().ok_or_else(|| {
        MapError::file(file, format!("expected a mapping of map fields, found {}", describe(&doc)))
    })?;
    let get = |field: &str| -> Result<&Value, MapError> {
        map.get(field)
            .ok_or_else(|| MapError::field(file, field, "missing (required by map_server)"))
    };

    let image = match get("image")? {
        Value::String(s) if !s.trim().is_empty() => s.trim().to_string(),
        Value::String(_) => return Err(MapError::field(file, "image", "empty image path")),
        other => {
            return Err(MapError::field(
                file,
                "image",
                format!("expected a file name, found {}", describe(other)),
            ))
        }
    };
    let image_path = Path::new(&image);
    let image = if image_path.is_absolute() {
        image_path.to_path_buf()
    } else {
        file.parent().unwrap_or(Path::new("")).join(image_path)
    };

    let resolution = number(file, "resolution", get("resolution")?)?;
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(MapError::field(
            file,
            "resolution",
            format!("must be a positive number of metres per cell, found {resolution}"),
        ));
    }

    let origin = match get("origin")? {
        Value::Sequence(items) if items.len() == 3 => {
            let mut o = [0.0; 3];
            for (i, item) in items.iter().enumerate() {
                o[i] = number(file, &format!("origin[{i}]"), item)?;
                if !o[i].is_finite() {
                    return Err(MapError::field(file, &format!("origin[{i}]"), "must be finite"));
                }
            }
            o
        }
        other => {
            return Err(MapError::field(
                file,
                "origin",
                format!("expected [x, y, yaw], found {}", describe(other)),
            ))
        }
    };

    let negate = match get("negate")? {
        Value::Bool(b) => *b,
        Value::Number(n) if n.as_i64() == Some(0) => false,
        Value::Number(n) if n.as_i64() == Some(1) => true,
        other => {
            return Err(MapError::field(
                file,
                "negate",
                format!("expected 0 or 1, found {}", describe(other)),
            ))
        }
    };

    let thresh = |field: &str| -> Result<f64, MapError> {
        let v = number(file, field, get(field)?)?;
        if !(0.0..=1.0).contains(&v) {
            return Err(MapError::field(file, field, format!("must lie in [0, 1], found {v}")));
        }
        Ok(v)
    };
    let occupied_thresh = thresh("occupied_thresh")?;
    let free_thresh = thresh("free_thresh")?;
    if free_thresh > occupied_thresh {
        return Err(MapError::field(
            file,
            "free_thresh",
            format!("{free_thresh} is above occupied_thresh {occupied_thresh}"),
        ));
    }

    let mode = match map.get("mode") {
        None => Mode::Trinary,
        Some(Value::String(s)) => match s.as_str() {
            "trinary" => Mode::Trinary,
            "scale" => Mode::Scale,
            "raw" => Mode::Raw,
            other => {
                return Err(MapError::field(
                    file,
                    "mode",
                    format!("unknown mode '{other}' (trinary, scale or raw)"),
                ))
            }
        },
        Some(other) => {
            return Err(MapError::field(
                file,
                "mode",
                format!("expected trinary, scale or raw, found {}", describe(other)),
            ))
        }
    };

    Ok(MapMeta { image, resolution, origin, negate, occupied_thresh, free_thresh, mode })
}

/// Read and validate a map YAML file.
pub fn load_map_yaml(file: &Path) -> Result<MapMeta, MapError> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| MapError::file(file, format!("cannot read map YAML: {e}")))?;
    parse_map_yaml(file, &text)
}

/// Read the image named by `meta`; errors name the YAML file and its `image` field.
pub fn load_image(yaml: &Path, meta: &MapMeta) -> Result<Image, MapError> {
    let bytes = std::fs::read(&meta.image).map_err(|e| {
        MapError::field(yaml, "image", format!("cannot read '{}': {e}", meta.image.display()))
    })?;
    pnm::decode(&bytes, &meta.image).map_err(|e| {
        MapError::field(yaml, "image", format!("'{}': {}", meta.image.display(), e.problem))
    })
}

/// Convert an image to an occupancy grid with map_server's rules.
pub fn grid_from_image(img: &Image, meta: &MapMeta) -> OccupancyGrid {
    let (w, h) = (img.width as u32, img.height as u32);
    let mut grid = OccupancyGrid::new(w, h, meta.resolution, meta.origin, -1);
    for row in 0..img.height {
        for col in 0..img.width {
            let px = img.pixel(col, row);
            let sum: f64 = px.iter().map(|&v| v as f64).sum();
            let mut color_avg = sum / px.len() as f64;
            if meta.negate {
                color_avg = 255.0 - color_avg;
            }
            let value: i32 = if meta.mode == Mode::Raw {
                color_avg as i32
            } else {
                let occ = (255.0 - color_avg) / 255.0;
                if occ > meta.occupied_thresh {
                    100
                } else if occ < meta.free_thresh {
                    0
                } else if meta.mode == Mode::Trinary {
                    -1
                } else {
                    let ratio =
                        (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
                    (1.0 + 98.0 * ratio) as i32
                }
            };
            let y = h - 1 - row as u32;
            let idx = grid.index(col as u32, y);
            // map_server stores the int into an int8 array: raw values above 127 wrap.
            grid.data[idx] = value as u8 as i8;
        }
    }
    grid
}

/// Load a map YAML and its image into an occupancy grid.
pub fn load_map(yaml: &Path) -> Result<(MapMeta, OccupancyGrid), MapError> {
    let meta = load_map_yaml(yaml)?;
    let img = load_image(yaml, &meta)?;
    let grid = grid_from_image(&img, &meta);
    Ok((meta, grid))
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = "image: m.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

    fn meta(mode: Mode, negate: bool) -> MapMeta {
        let mut m = parse_map_yaml(Path::new("dir/a.yaml"), GOOD).unwrap();
        m.mode = mode;
        m.negate = negate;
        m
    }

    #[test]
    fn parses_and_resolves_relative_image() {
        let m = parse_map_yaml(Path::new("dir/a.yaml"), GOOD).unwrap();
        assert_eq!(m.image, Path::new("dir/m.pgm"));
        assert_eq!(m.origin, [-1.0, -2.0, 0.0]);
        assert_eq!(m.mode, Mode::Trinary);
        assert!(!m.negate);
    }

    #[test]
    fn errors_name_file_and_field() {
        let f = Path::new("x.yaml");
        let e = parse_map_yaml(f, &GOOD.replace("image: m.pgm\n", "")).unwrap_err();
        assert_eq!(e.to_string(), "x.yaml: field 'image': missing (required by map_server)");
        let e = parse_map_yaml(f, &GOOD.replace("0.05", "-0.05")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("resolution"));
        let e = parse_map_yaml(f, &GOOD.replace("0.05", "fine")).unwrap_err();
        assert!(e
            .to_string()
            .contains("field 'resolution': expected a number, found the string 'fine'"));
        let e = parse_map_yaml(f, &format!("{GOOD}mode: fancy\n")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("mode"));
        let e = parse_map_yaml(f, &GOOD.replace("[-1.0, -2.0, 0.0]", "[1, 2]")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("origin"));
        let e = parse_map_yaml(f, &GOOD.replace("negate: 0", "negate: 2")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("negate"));
        let e =
            parse_map_yaml(f, &GOOD.replace("free_thresh: 0.196", "free_thresh: 0.9")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("free_thresh"));
    }

    #[test]
    fn pixel_rules_match_map_server() {
        // one row, top row first: black, 205 grey, 128 grey, white
        let img = Image { width: 4, height: 1, channels: 1, data: vec![0, 205, 128, 254] };
        assert_eq!(grid_from_image(&img, &meta(Mode::Trinary, false)).data, vec![100, -1, -1, 0]);
        // scale: occ(205) = 50/255 = 0.196..; occ(128) = 0.498 -> 1 + 98 * (0.498-0.196)/(0.65-0.196)
        let s = grid_from_image(&img, &meta(Mode::Scale, false)).data;
        assert_eq!(s[0], 100);
        assert_eq!(s[3], 0);
        let occ128 = (255.0 - 128.0) / 255.0;
        assert_eq!(s[2] as i32, (1.0 + 98.0 * (occ128 - 0.196) / (0.65 - 0.196)) as i32);
        assert_eq!(grid_from_image(&img, &meta(Mode::Trinary, true)).data, vec![0, 100, -1, 100]);
        // raw keeps the value; above 127 wraps like map_server's int8 store
        assert_eq!(
            grid_from_image(&img, &meta(Mode::Raw, false)).data,
            vec![0, 205u8 as i8, 128u8 as i8, 254u8 as i8]
        );
    }

    #[test]
    fn rows_are_flipped() {
        // top row black, bottom row white: cell (0,0) (lower-left) is free
        let img = Image { width: 2, height: 2, channels: 1, data: vec![0, 0, 255, 255] };
        let g = grid_from_image(&img, &meta(Mode::Trinary, false));
        assert_eq!(g.data, vec![0, 0, 100, 100]);
    }

    #[test]
    fn colour_pixels_are_averaged() {
        let img = Image { width: 1, height: 1, channels: 3, data: vec![255, 255, 0] }; // mean 170
        let g = grid_from_image(&img, &meta(Mode::Raw, false));
        assert_eq!(g.data, vec![170u8 as i8]);
    }
}
