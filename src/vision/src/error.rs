//! The vision crate's one error type. Each message names what it is about (a file, a model,
//! a camera frame, a tf link) and what is wrong, on one line: a node logs it as it is (and
//! keeps running), a tool prints it and stops.

use crate::models::FETCH_HINT;

/// What went wrong in visual perception.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read.
    #[error("{path}: cannot read: {source}")]
    Read {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A YAML document does not have the expected shape.
    #[error("{origin}: {source}")]
    Yaml {
        origin: String,
        #[source]
        source: serde_yaml_ng::Error,
    },
    /// A document was read but says something it must not (`origin` names it).
    #[error("{origin}: {reason}")]
    Invalid { origin: String, reason: String },
    /// A model file is missing, corrupt or cannot be loaded: fetching it again helps.
    #[error("{path}: {reason}; {FETCH_HINT}")]
    ModelFile { path: String, reason: String },
    /// What `models` says about the lock file and the model folder, in its own words.
    #[error("{0}")]
    Models(String),
    /// ONNX Runtime or one of the networks failed.
    #[error("{what}: {reason}")]
    Runtime { what: &'static str, reason: String },
    /// OpenCV failed to decode, draw or write.
    #[error("OpenCV: {0}")]
    OpenCv(#[from] opencv::Error),
    /// An RGB buffer whose length is not its size's.
    #[error("{width}x{height} RGB needs {needed} bytes, got {got}")]
    ImageSize { width: usize, height: usize, needed: usize, got: usize },
    /// A camera image with no pixels.
    #[error("an empty camera image")]
    EmptyImage,
    /// Top and bottom images of different widths.
    #[error("top image is {top} px wide, bottom {bottom} px: cannot stitch")]
    StitchWidths { top: usize, bottom: usize },
    /// Top and bottom images of different sizes.
    #[error("top image is {}x{}, bottom {}x{}: mismatched sizes", top.0, top.1, bottom.0, bottom.1)]
    SizeMismatch { top: (usize, usize), bottom: (usize, usize) },
    /// A message of the frame set has not come (`what`: "top camera image", ...).
    #[error("no {0}")]
    Missing(&'static str),
    /// The top image is older than `~max_age`.
    #[error("stale frame: the top image is {age:.2} s old (~max_age {max_age:.2} s)")]
    Stale { age: f64, max_age: f64 },
    /// Top and bottom images further apart than `~sync_slop`.
    #[error("top and bottom images are {dt:.3} s apart (~sync_slop {slop:.3} s)")]
    ColourOutOfSync { dt: f64, slop: f64 },
    /// The depth image further from the colour images than `~sync_slop`.
    #[error("depth image is {dt:.3} s from the colour images (~sync_slop {slop:.3} s)")]
    DepthOutOfSync { dt: f64, slop: f64 },
    /// A camera calibration that cannot project.
    #[error("{0}")]
    Calibration(String),
    /// A tf lookup at a stamp older than the link's history.
    #[error("tf: {parent}->{child} at {stamp:.3} is older than its history ({oldest:.3} .. {newest:.3})")]
    TfTooOld { parent: String, child: String, stamp: f64, oldest: f64, newest: f64 },
    /// The tf tree has a loop above this frame.
    #[error("tf: a loop above frame {0:?}")]
    TfLoop(String),
    /// Two frames in different tf trees.
    #[error("tf: {from:?} (tree rooted at {from_root:?}) and {to:?} (rooted at {to_root:?}) are not connected")]
    TfNotConnected { from: String, from_root: String, to: String, to_root: String },
    /// The robot description does not parse.
    #[error("URDF: {0}")]
    Urdf(#[from] urdf_rs::UrdfError),
    /// A frame the robot description does not connect to the root.
    #[error("URDF: frame {frame:?} is not below {root:?} (stopped at {stopped_at:?})")]
    UrdfFrame { frame: String, root: String, stopped_at: String },
    /// The robot description has a loop above this frame.
    #[error("URDF: a loop above {0:?}")]
    UrdfLoop(String),
    /// A person sprite that cannot be cut out or re-tinted.
    #[error("sprite: {0}")]
    Sprite(String),
    /// An enrolment that cannot be made.
    #[error("{0}")]
    Enrolment(&'static str),
    /// A labelled photo of the evaluation that is not the one labelled.
    #[error("{path}: {reason}; run scripts/fetch_test_images.sh")]
    TestImage { path: String, reason: String },
    #[error(transparent)]
    Map(#[from] considerate_map::MapError),
    /// A graph file that does not load.
    #[error("{path}: {source}")]
    Graph {
        path: String,
        #[source]
        source: considerate_planning::PlanError,
    },
    /// Another error, with what it happened to (a person, a file).
    #[error("{what}: {source}")]
    About {
        what: String,
        #[source]
        source: Box<Error>,
    },
    /// Another error that installing a Debian package cures.
    #[error("{source} (apt install {package})")]
    NeedsPackage {
        package: &'static str,
        #[source]
        source: Box<Error>,
    },
}

impl Error {
    pub fn read(path: &std::path::Path, source: std::io::Error) -> Self {
        Error::Read { path: path.display().to_string(), source }
    }
    pub fn invalid(origin: impl std::fmt::Display, reason: impl std::fmt::Display) -> Self {
        Error::Invalid { origin: origin.to_string(), reason: reason.to_string() }
    }
    pub fn model_file(path: &std::path::Path, reason: impl std::fmt::Display) -> Self {
        Error::ModelFile { path: path.display().to_string(), reason: reason.to_string() }
    }
    pub fn runtime(what: &'static str, reason: impl std::fmt::Display) -> Self {
        Error::Runtime { what, reason: reason.to_string() }
    }
    /// This error, said to be about `what` ("Carol: ...").
    pub fn about(self, what: impl std::fmt::Display) -> Self {
        Error::About { what: what.to_string(), source: Box::new(self) }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
