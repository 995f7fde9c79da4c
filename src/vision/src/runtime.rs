//! The two networks in ONNX Runtime (through `ort`, library loaded at run time
//! from the model folder: Debian ships no ONNX Runtime). One process holds one
//! ONNX Runtime environment; a failed load can be retried once the files are
//! fetched, so a node can keep running and try again.

use std::path::Path;
use std::sync::Mutex;

use ort::environment::Environment;
use ort::session::builder::GraphOptimizationLevel;
use ort::session::Session;
use ort::value::Tensor;

use crate::detector::{self, Detection, Thresholds};
use crate::geometry::BBox;
use crate::image::RgbImage;
use crate::models;
use crate::pose;
use crate::skeleton::Skeleton;

static ENV: Mutex<Option<Environment>> = Mutex::new(None);

fn environment(dir: &Path) -> Result<Environment, String> {
    let mut env = ENV.lock().map_err(|_| "ONNX Runtime environment lock poisoned".to_string())?;
    if let Some(e) = env.as_ref() {
        return Ok(e.clone());
    }
    let lib = models::verified(dir, models::ORT_LIBRARY)?;
    let e = ort::init_from(&lib)
        .map_err(|e| {
            format!("{}: cannot load ONNX Runtime: {e}; {}", lib.display(), models::FETCH_HINT)
        })?
        .with_name("considerate_vision")
        .build()
        .map_err(|e| format!("ONNX Runtime environment: {e}"))?;
    *env = Some(e.clone());
    Ok(e)
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Threads per network (intra-op); Pepper's head CPU has 4 cores.
    pub threads: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options { threads: 2 }
    }
}

pub struct Networks {
    detector: Session,
    keypoints: Session,
}

fn session(env: &Environment, path: &Path, o: &Options) -> Result<Session, String> {
    let fail = |e: String| format!("{}: {e}; {}", path.display(), models::FETCH_HINT);
    Session::builder(env)
        .map_err(|e| fail(e.to_string()))?
        .with_optimization_level(GraphOptimizationLevel::Level3)
        .map_err(|e| fail(e.to_string()))?
        .with_intra_threads(o.threads.max(1))
        .map_err(|e| fail(e.to_string()))?
        .commit_from_file(path)
        .map_err(|e| fail(e.to_string()))
}

impl Networks {
    /// Verify (sha256) and load everything from `dir`.
    pub fn load(dir: &Path, o: &Options) -> Result<Networks, String> {
        let names = models::verified(dir, models::CLASS_NAMES)?;
        let text =
            std::fs::read_to_string(&names).map_err(|e| format!("{}: {e}", names.display()))?;
        crate::coco::check_names(&text).map_err(|e| format!("{}: {e}", names.display()))?;
        let det = models::verified(dir, models::DETECTOR)?;
        let kp = models::verified(dir, models::KEYPOINTS)?;
        let env = environment(dir)?;
        Ok(Networks { detector: session(&env, &det, o)?, keypoints: session(&env, &kp, o)? })
    }

    /// YOLO on one image: boxes in its pixels after thresholds and NMS.
    pub fn detect(&mut self, img: &RgbImage, th: &Thresholds) -> Result<Vec<Detection>, String> {
        let (input, lb) = detector::letterbox(img);
        let t = Tensor::from_array(([1usize, 3, detector::INPUT, detector::INPUT], input))
            .map_err(|e| e.to_string())?;
        let out = self.detector.run(ort::inputs![t]).map_err(|e| format!("detector: {e}"))?;
        let (shape, rows) =
            out[0].try_extract_tensor::<f32>().map_err(|e| format!("detector output: {e}"))?;
        if shape.len() != 3 || shape[2] != 85 {
            return Err(format!("detector output has shape {shape:?}, expected [1, N, 85]"));
        }
        Ok(detector::decode(rows, &lb, img.width, img.height, th))
    }

    /// MoveNet on one person box.
    pub fn skeleton(
        &mut self,
        img: &RgbImage,
        person: &BBox,
        min_score: f32,
    ) -> Result<Option<Skeleton>, String> {
        let crop = pose::crop_for(person);
        let t = Tensor::from_array((
            [1usize, pose::INPUT, pose::INPUT, 3],
            pose::input_tensor(img, &crop),
        ))
        .map_err(|e| e.to_string())?;
        let out = self.keypoints.run(ort::inputs![t]).map_err(|e| format!("keypoints: {e}"))?;
        let (_, v) =
            out[0].try_extract_tensor::<f32>().map_err(|e| format!("keypoints output: {e}"))?;
        Ok(pose::decode(v, &crop, min_score))
    }
}
