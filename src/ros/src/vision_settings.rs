//! vision_perception's parameters (docs/vision.md lists them) and the files they name (the
//! affordance table, the rooms, the graph), and the clock its schedules are read at.

use std::path::PathBuf;

use considerate_planning::graph::Graph;
use considerate_vision::activity::AffordanceTable;
use considerate_vision::files::load_graph;
use considerate_vision::frame_sync::SyncPolicy;
use considerate_vision::models;
use considerate_vision::pipeline::Config;
use considerate_vision::rooms::Rooms;
use considerate_vision::runtime::{ObjectModel, PeopleModel};
use considerate_vision::selfgen::Policy;

use crate::error::{Error, Result};
use crate::instruction_outbox::outbox_path;
use crate::node::ros_home;
use crate::params::{param, param_f64};

pub struct Settings {
    pub model_dir: PathBuf,
    /// ONNX Runtime threads per network.
    pub threads: usize,
    /// ~people_model: multipose_refined (default), multipose_detector, movenet_multipose or
    /// yolo_movenet
    pub people_model: PeopleModel,
    /// ~object_model (with the MultiPose sets): yolov3_tiny (default) or centernet
    pub object_model: ObjectModel,
    pub sync: SyncPolicy,
    pub map_frame: String,
    pub publish_image: bool,
    pub debug_image_dir: Option<PathBuf>,
    pub self_instructions: bool,
    pub schedule_window_min: u32,
    /// ~time_of_day as a minute of the day (None: the local clock's).
    pub time_of_day: Option<u32>,
    pub suggestion_duration: f64,
    pub suggestions: Policy,
    pub config: Config,
    /// The id counter of the suggestions ("": in memory only) and their outbox.
    pub id_file: String,
    pub outbox_file: Option<PathBuf>,
}

/// What the node knows of the household: the affordance table, the rooms and the graph.
pub struct Knowledge {
    pub table: AffordanceTable,
    pub rooms: Option<Rooms>,
    pub graph: Option<Graph>,
}

/// "HH:MM" as a minute of the day.
pub fn parse_hhmm(s: &str) -> Option<u32> {
    considerate_vision::schedule::parse(&format!("{s} x")).map(|e| e.minute)
}

/// The local clock's minute of the day (0..1440).
pub fn minute_of_day() -> u32 {
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as libc::time_t;
    // SAFETY: localtime_r writes only into `tm`.
    let mut tm: libc::tm = unsafe { std::mem::zeroed() };
    let ok = unsafe { !libc::localtime_r(&t, &mut tm).is_null() };
    if ok {
        (tm.tm_hour * 60 + tm.tm_min) as u32
    } else {
        ((t / 60) % 1440) as u32
    }
}

/// The pipeline's thresholds, each overridable by its parameter.
fn config() -> Config {
    let mut c = Config::default();
    c.identity_threshold = param_f64("~identity_threshold", c.identity_threshold);
    c.person_confidence = param_f64("~person_confidence", c.person_confidence as f64) as f32;
    c.multipose_confidence =
        param_f64("~multipose_confidence", c.multipose_confidence as f64) as f32;
    c.object_every = param("~object_every", c.object_every as i32).max(1) as usize;
    c.object_change = param_f64("~object_change", c.object_change as f64) as f32;
    c.thresholds.confidence = param_f64("~confidence", c.thresholds.confidence as f64) as f32;
    c.thresholds.nms_iou = param_f64("~nms_iou", c.thresholds.nms_iou as f64) as f32;
    c.thresholds.centernet =
        param_f64("~centernet_confidence", c.thresholds.centernet as f64) as f32;
    c.keypoint_score = param_f64("~keypoint_score", c.keypoint_score as f64) as f32;
    c
}

/// A path parameter, None when unset or empty.
fn path_param(name: &str) -> Option<PathBuf> {
    Some(PathBuf::from(param(name, String::new()))).filter(|p| !p.as_os_str().is_empty())
}

impl Settings {
    /// Every parameter, or the first bad one.
    pub fn read() -> Result<Settings> {
        let time_of_day: String = param("~time_of_day", String::new());
        let time_of_day = match time_of_day.as_str() {
            "" => None,
            t => Some(
                parse_hhmm(t)
                    .ok_or_else(|| Error::param("~time_of_day", format!("{t:?} is not HH:MM")))?,
            ),
        };
        let id_file: String =
            param("~id_file", format!("{}/considerate/vision_next_id", ros_home()));
        let outbox_file =
            outbox_path(param("~outbox_file", None::<String>), &id_file, &ros_home(), "vision");
        let people: String = param("~people_model", PeopleModel::default().name().to_string());
        let people_model =
            PeopleModel::parse(&people).map_err(|e| Error::param("~people_model", e))?;
        let objects: String = param("~object_model", ObjectModel::default().name().to_string());
        let object_model =
            ObjectModel::parse(&objects).map_err(|e| Error::param("~object_model", e))?;
        Ok(Settings {
            model_dir: path_param("~model_dir").unwrap_or_else(models::default_dir),
            threads: param("~threads", 2i32).max(1) as usize,
            people_model,
            object_model,
            sync: SyncPolicy {
                max_age: param_f64("~max_age", 1.0),
                sync_slop: param_f64("~sync_slop", 0.15),
                require_depth: param("~require_depth", true),
            },
            map_frame: param("~map_frame", "map".to_string()),
            publish_image: param("~publish_image", true),
            debug_image_dir: path_param("~debug_image_dir"),
            self_instructions: param("~self_instructions", true),
            schedule_window_min: param("~schedule_window_min", 60i32).max(1) as u32,
            time_of_day,
            suggestion_duration: param_f64("~suggestion_duration", 30.0),
            suggestions: Policy {
                stable_frames: param("~stable_frames", 3i32).max(1) as u32,
                min_interval_s: param_f64("~suggestion_interval", 600.0),
            },
            config: config(),
            id_file,
            outbox_file,
        })
    }

    /// The minute of the day the schedules are read at now.
    pub fn minute_now(&self) -> u32 {
        self.time_of_day.unwrap_or_else(minute_of_day)
    }
}

impl Knowledge {
    /// ~affordances (default: the package's table), ~rooms and ~graph (none when unset).
    pub fn load() -> Result<Knowledge> {
        let default_table = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../catkin_ws/src/considerate/config/affordances.yaml"
        );
        let table_file = path_param("~affordances").unwrap_or_else(|| default_table.into());
        let table =
            AffordanceTable::load(&table_file).map_err(|e| Error::param("~affordances", e))?;
        let rooms = match path_param("~rooms") {
            Some(p) => Some(Rooms::load(&p).map_err(|e| Error::param("~rooms", e))?),
            None => None,
        };
        let graph = match path_param("~graph") {
            Some(p) => Some(load_graph(&p).map_err(|e| Error::param("~graph", e))?),
            None => None,
        };
        Ok(Knowledge { table, rooms, graph })
    }

    /// Where graph node `id` is in the map (for the nearest node of a room).
    pub fn node_xy(&self, id: i64) -> Option<(f64, f64)> {
        let g = self.graph.as_ref()?;
        let n = g.node(g.index(id)?);
        Some((n.x?, n.y?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_times() {
        assert_eq!(parse_hhmm("07:30"), Some(450));
        assert_eq!(parse_hhmm("noon"), None);
        assert!(minute_of_day() < 1440);
    }
}
