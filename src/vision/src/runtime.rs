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
use crate::error::{Error, Result};
use crate::files::read_text;
use crate::geometry::BBox;
use crate::image::RgbImage;
use crate::models::{self, verified};
use crate::pose;
use crate::skeleton::Skeleton;

static ENV: Mutex<Option<Environment>> = Mutex::new(None);

fn environment(dir: &Path) -> Result<Environment> {
    let mut env =
        ENV.lock().map_err(|_| Error::runtime("ONNX Runtime environment", "lock poisoned"))?;
    if let Some(e) = env.as_ref() {
        return Ok(e.clone());
    }
    let lib = verified(dir, models::ORT_LIBRARY)?;
    let e = ort::init_from(&lib)
        .map_err(|e| Error::model_file(&lib, format!("cannot load ONNX Runtime: {e}")))?
        .with_name("considerate_vision")
        .build()
        .map_err(|e| Error::runtime("ONNX Runtime environment", e))?;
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

fn session(env: &Environment, path: &Path, o: &Options) -> Result<Session> {
    Session::builder(env)
        .map_err(|e| Error::model_file(path, e))?
        .with_optimization_level(GraphOptimizationLevel::Level3)
        .map_err(|e| Error::model_file(path, e))?
        .with_intra_threads(o.threads.max(1))
        .map_err(|e| Error::model_file(path, e))?
        .commit_from_file(path)
        .map_err(|e| Error::model_file(path, e))
}

impl Networks {
    /// Verify (sha256) and load everything from `dir`.
    pub fn load(dir: &Path, o: &Options) -> Result<Networks> {
        let names = verified(dir, models::CLASS_NAMES)?;
        crate::coco::check_names(&names.display().to_string(), &read_text(&names)?)?;
        let det = verified(dir, models::DETECTOR)?;
        let kp = verified(dir, models::KEYPOINTS)?;
        let env = environment(dir)?;
        Ok(Networks { detector: session(&env, &det, o)?, keypoints: session(&env, &kp, o)? })
    }

    /// YOLO on one image: boxes in its pixels after thresholds and NMS.
    pub fn detect(&mut self, img: &RgbImage, th: &Thresholds) -> Result<Vec<Detection>> {
        let (input, lb) = detector::letterbox(img);
        let t = Tensor::from_array(([1usize, 3, detector::INPUT, detector::INPUT], input))
            .map_err(|e| Error::runtime("detector input", e))?;
        let out = self.detector.run(ort::inputs![t]).map_err(|e| Error::runtime("detector", e))?;
        let (shape, rows) =
            out[0].try_extract_tensor::<f32>().map_err(|e| Error::runtime("detector output", e))?;
        if shape.len() != 3 || shape[2] != 85 {
            return Err(Error::runtime(
                "detector output",
                format!("shape {shape:?}, expected [1, N, 85]"),
            ));
        }
        Ok(detector::decode(rows, &lb, img.width, img.height, th))
    }

    /// MoveNet on one person box.
    pub fn skeleton(
        &mut self,
        img: &RgbImage,
        person: &BBox,
        min_score: f32,
    ) -> Result<Option<Skeleton>> {
        let crop = pose::crop_for(person);
        let t = Tensor::from_array((
            [1usize, pose::INPUT, pose::INPUT, 3],
            pose::input_tensor(img, &crop),
        ))
        .map_err(|e| Error::runtime("keypoints input", e))?;
        let out =
            self.keypoints.run(ort::inputs![t]).map_err(|e| Error::runtime("keypoints", e))?;
        let (_, v) = out[0]
            .try_extract_tensor::<f32>()
            .map_err(|e| Error::runtime("keypoints output", e))?;
        Ok(pose::decode(v, &crop, min_score))
    }
}
