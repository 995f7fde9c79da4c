//! Minimal Netpbm support: read PGM (P2/P5) and PPM (P3/P6), write binary PGM (P5).
use crate::MapError;
use std::io::Write;
use std::path::Path;

/// A decoded image, top row first (image order), `channels` bytes per pixel, values 0..=255.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub channels: usize,
    pub data: Vec<u8>,
}

impl Image {
    pub fn pixel(&self, col: usize, row: usize) -> &[u8] {
        let start = (row * self.width + col) * self.channels;
        &self.data[start..start + self.channels]
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn skip_space_and_comments(&mut self) {
        while self.pos < self.bytes.len() {
            let c = self.bytes[self.pos];
            if c == b'#' {
                while self.pos < self.bytes.len() && self.bytes[self.pos] != b'\n' {
                    self.pos += 1;
                }
            } else if c.is_ascii_whitespace() {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    fn number(&mut self, what: &str) -> Result<usize, String> {
        self.skip_space_and_comments();
        let start = self.pos;
        while self.pos < self.bytes.len() && self.bytes[self.pos].is_ascii_digit() {
            self.pos += 1;
        }
        if start == self.pos {
            return Err(if self.pos >= self.bytes.len() {
                format!("file ends before the {what}")
            } else {
                format!("expected a number for the {what} at byte {}", self.pos)
            });
        }
        std::str::from_utf8(&self.bytes[start..self.pos])
            .unwrap()
            .parse::<usize>()
            .map_err(|e| format!("bad {what}: {e}"))
    }
}

/// Decode a PGM or PPM image from the bytes of `file` (named in the error). Samples with
/// maxval other than 255 are rescaled to 0..=255.
pub fn decode(bytes: &[u8], file: &Path) -> Result<Image, MapError> {
    decode_bytes(bytes).map_err(|problem| MapError::file(file, problem))
}

fn decode_bytes(bytes: &[u8]) -> Result<Image, String> {
    if bytes.len() < 2 || bytes[0] != b'P' {
        return Err("not a PGM/PPM image (the file does not start with P2, P3, P5 or P6)".into());
    }
    let (channels, binary) = match bytes[1] {
        b'2' => (1, false),
        b'5' => (1, true),
        b'3' => (3, false),
        b'6' => (3, true),
        other => {
            return Err(format!(
                "unsupported image type 'P{}' (only PGM P2/P5 and PPM P3/P6 are read)",
                other as char
            ))
        }
    };
    let mut r = Reader { bytes, pos: 2 };
    let width = r.number("image width")?;
    let height = r.number("image height")?;
    let maxval = r.number("maximum grey value")?;
    if width == 0 || height == 0 {
        return Err(format!("image is empty ({width} x {height} pixels)"));
    }
    if maxval == 0 || maxval > 65535 {
        return Err(format!("maximum grey value {maxval} is outside 1..=65535"));
    }
    let samples = width
        .checked_mul(height)
        .and_then(|n| n.checked_mul(channels))
        .ok_or("image size overflows")?;
    let scale = |v: usize| -> u8 {
        if maxval == 255 {
            v as u8
        } else {
            ((v.min(maxval) as f64) * 255.0 / maxval as f64).round() as u8
        }
    };
    let mut data = Vec::with_capacity(samples);
    if binary {
        // exactly one whitespace byte after maxval
        if r.pos >= bytes.len() || !bytes[r.pos].is_ascii_whitespace() {
            return Err("missing whitespace after the header".into());
        }
        r.pos += 1;
        let bps = if maxval < 256 { 1 } else { 2 };
        let need = samples * bps;
        let have = bytes.len() - r.pos;
        if have < need {
            return Err(format!(
                "truncated pixel data: {width} x {height} image needs {need} bytes, file has {have}"
            ));
        }
        let body = &bytes[r.pos..r.pos + need];
        if bps == 1 {
            data.extend(body.iter().map(|&b| scale(b as usize)));
        } else {
            data.extend(body.chunks(2).map(|c| scale(((c[0] as usize) << 8) | c[1] as usize)));
        }
    } else {
        for i in 0..samples {
            let v = r
                .number("pixel value")
                .map_err(|e| format!("truncated pixel data at sample {i} of {samples}: {e}"))?;
            data.push(scale(v));
        }
    }
    Ok(Image { width, height, channels, data })
}

/// Write a binary PGM (P5) with maxval 255; `pixels` are rows top first.
pub fn write_pgm(path: &Path, width: usize, height: usize, pixels: &[u8]) -> std::io::Result<()> {
    assert_eq!(pixels.len(), width * height);
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    write!(f, "P5\n{width} {height}\n255\n")?;
    f.write_all(pixels)?;
    f.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_binary_and_ascii_pgm() {
        let mut p5 = b"P5\n# comment\n3 2\n255\n".to_vec();
        p5.extend_from_slice(&[0, 128, 255, 1, 2, 3]);
        let img = decode(&p5, Path::new("t.pgm")).unwrap();
        assert_eq!((img.width, img.height, img.channels), (3, 2, 1));
        assert_eq!(img.data, vec![0, 128, 255, 1, 2, 3]);
        let p2 = b"P2 3 2 255\n0 128 255\n1 2 3\n";
        assert_eq!(decode(p2, Path::new("t.pgm")).unwrap(), img);
    }

    #[test]
    fn rescales_maxval_and_reads_ppm() {
        let img = decode(b"P2 2 1 15\n0 15\n", Path::new("t.pgm")).unwrap();
        assert_eq!(img.data, vec![0, 255]);
        let img = decode(b"P3 1 1 255\n10 20 30\n", Path::new("t.pgm")).unwrap();
        assert_eq!((img.channels, img.pixel(0, 0)), (3, &[10u8, 20, 30][..]));
    }

    #[test]
    fn rejects_bad_images() {
        assert!(decode(b"GIF89a", Path::new("t.pgm")).unwrap_err().problem.contains("not a PGM"));
        assert!(decode(b"P5\n3 2\n255\n\x00\x01", Path::new("t.pgm"))
            .unwrap_err()
            .problem
            .contains("truncated"));
        assert!(decode(b"P5\n3", Path::new("t.pgm")).unwrap_err().problem.contains("ends before"));
        assert!(decode(b"P4\n1 1\n", Path::new("t.pgm"))
            .unwrap_err()
            .problem
            .contains("unsupported"));
    }
}
