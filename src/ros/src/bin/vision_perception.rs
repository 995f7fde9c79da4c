//! Visual perception node (thesis Section 3.2, Fig. 3-7): Pepper's top and
//! bottom camera images (naoqi_driver's names, remapped by pepper.launch), the
//! depth image and camera_info in; detections (darknet_ros-shaped), OpenPose-18
//! skeletons, per-person results (location, identity, activity) and an
//! annotated image out. Identified people's locations and activities go to the
//! Human database (verbal_perception owns it); the robot's own suggestions
//! (reading -> music, off schedule -> reminder) go to the task planner.
//!
//! Everything is checked: a bad frame is skipped with a warning naming why, a
//! missing or corrupt model leaves the node up, publishing `seeing: false` with
//! the reason on /considerate/vision/status and retrying. No image is written to disk unless
//! ~debug_image_dir is set.

use considerate_ros::node::fail;
use considerate_ros::publish::SendLogged;
use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use considerate_planning::graph::Graph;
use considerate_planning::priority::PriorityTable;
use considerate_ros::instruction_outbox::{outbox_path, Outbox};
use considerate_ros::nav_common::sec;
use considerate_ros::params::{param, param_f64};
use considerate_ros::persistent_ids::PersistentIds;
use considerate_ros::vision_io::*;
use considerate_ros::vision_people_db::{service_up, PeopleDb};
use considerate_vision::activity::AffordanceTable;
use considerate_vision::frames::FrameTree;
use considerate_vision::localize::DepthView;
use considerate_vision::models;
use considerate_vision::pipeline::{Config, FrameResult, Perception, StageTimes};
use considerate_vision::rooms::Rooms;
use considerate_vision::runtime::{Networks, Options};
use considerate_vision::schedule;
use considerate_vision::selfgen::{Generator, Policy};
use nalgebra::Isometry3;
use rosrust_msg::considerate_msgs::{
    BoundingBoxes, EnrolPerson, EnrolPersonRes, Human, PersonPercepts, RegisterHuman,
    RegisterHumanReq, Skeletons, UpdateHumanReq, VisionStatus,
};
use rosrust_msg::{sensor_msgs, std_msgs, tf2_msgs};

/// Self-generated instruction ids start here, apart from verbal perception's
/// clock-based ids; someone else's duplicate is retried with the next id.
const VISION_ID_BASE: i64 = 1_000_000_000;

/// The newest unrecognised face crop and when it was seen (what ~enrol names).
type LastUnknown = Arc<Mutex<Option<(Vec<u8>, Instant)>>>;

#[derive(Default)]
struct Inbox {
    top: Option<sensor_msgs::Image>,
    bottom: Option<sensor_msgs::Image>,
    depth: Option<sensor_msgs::Image>,
    top_info: Option<sensor_msgs::CameraInfo>,
    depth_info: Option<sensor_msgs::CameraInfo>,
    fresh: bool,
}

struct Settings {
    model_dir: PathBuf,
    threads: usize,
    max_age: f64,
    sync_slop: f64,
    require_depth: bool,
    map_frame: String,
    publish_image: bool,
    debug_image_dir: Option<PathBuf>,
    self_instructions: bool,
    schedule_window: u32,
    time_of_day: Option<u32>,
    suggestion_duration: f64,
}

/// A bad frame's reason, logged at most once per 5 s per reason.
struct Warnings(HashMap<String, Instant>);

impl Warnings {
    fn warn(&mut self, why: &str) {
        let key: String = why.chars().take(60).collect();
        if self.0.get(&key).is_none_or(|t| t.elapsed() > Duration::from_secs(5)) {
            rosrust::ros_warn!("vision_perception: frame skipped: {why}");
            self.0.insert(key, Instant::now());
        }
    }
}

struct Node {
    settings: Settings,
    config: Config,
    table: AffordanceTable,
    rooms: Option<Rooms>,
    graph: Option<Graph>,
    perception: Option<Perception>,
    model_error: Option<String>,
    last_load_try: Option<Instant>,
    tf: Arc<Mutex<FrameTree>>,
    people_db: PeopleDb,
    generator: Generator,
    outbox: Outbox,
    priorities: PriorityTable,
    frames: u32,
    skipped: u32,
    recent: VecDeque<Instant>,
    last_reason: String,
    warnings: Warnings,
    last_unknown: LastUnknown,
    last_times: StageTimes,
    warned_colocated: bool,
}

struct Pubs {
    detections: rosrust::Publisher<BoundingBoxes>,
    skeletons: rosrust::Publisher<Skeletons>,
    people: rosrust::Publisher<PersonPercepts>,
    image: rosrust::Publisher<sensor_msgs::Image>,
    status: rosrust::Publisher<VisionStatus>,
    say: rosrust::Publisher<std_msgs::String>,
}

impl Node {
    fn try_load(&mut self) {
        if self.perception.is_some()
            || self.last_load_try.is_some_and(|t| t.elapsed() < Duration::from_secs(10))
        {
            return;
        }
        self.last_load_try = Some(Instant::now());
        match Networks::load(&self.settings.model_dir, &Options { threads: self.settings.threads })
        {
            Ok(n) => {
                rosrust::ros_info!(
                    "vision_perception: models loaded from {} (sha256 verified)",
                    self.settings.model_dir.display()
                );
                self.perception = Some(Perception {
                    networks: n,
                    table: self.table.clone(),
                    rooms: self.rooms.clone(),
                    config: self.config.clone(),
                });
                self.model_error = None;
            }
            Err(e) => {
                if self.model_error.as_deref() != Some(e.as_str()) {
                    rosrust::ros_err!("vision_perception: cannot see: {e} (retrying every 10 s)");
                }
                self.model_error = Some(e);
            }
        }
    }

    fn status(&mut self, pubs: &Pubs, r: Option<&FrameResult>) {
        let now = Instant::now();
        while self.recent.front().is_some_and(|t| now.duration_since(*t) > Duration::from_secs(10))
        {
            self.recent.pop_front();
        }
        let fps = match (self.recent.front(), self.recent.len()) {
            (Some(first), n) if n >= 2 => {
                (n - 1) as f32 / now.duration_since(*first).as_secs_f32().max(1e-3)
            }
            _ => 0.0,
        };
        if let Some(r) = r {
            self.last_times = r.times;
        }
        let t = self.last_times;
        let reason = self.model_error.clone().unwrap_or_else(|| self.last_reason.clone());
        pubs.status.send_logged(VisionStatus {
            header: std_msgs::Header { seq: 0, stamp: rosrust::now(), frame_id: String::new() },
            seeing: self.perception.is_some() && self.model_error.is_none(),
            reason,
            frames: self.frames,
            skipped: self.skipped,
            fps,
            stitch_ms: t.stitch_ms as f32,
            detect_ms: t.detect_ms as f32,
            keypoints_ms: t.keypoints_ms as f32,
            heuristics_ms: t.heuristics_ms as f32,
            total_ms: t.total_ms() as f32,
        });
    }

    fn skip(&mut self, why: String) {
        self.skipped += 1;
        self.warnings.warn(&why);
        self.last_reason = why;
    }

    /// Check and convert one frame set; Err = skip it with this reason.
    fn frame(&mut self, inbox: &Inbox) -> Result<FrameResult, String> {
        let top_m = inbox.top.as_ref().ok_or("no top camera image")?;
        let bottom_m = inbox.bottom.as_ref().ok_or("no bottom camera image yet")?;
        let stamp = sec(&top_m.header.stamp);
        let now = sec(&rosrust::now());
        if self.settings.max_age > 0.0 && now - stamp > self.settings.max_age {
            return Err(format!(
                "stale frame: the top image is {:.2} s old (~max_age {:.2} s)",
                now - stamp,
                self.settings.max_age
            ));
        }
        let dt = (sec(&bottom_m.header.stamp) - stamp).abs();
        if dt > self.settings.sync_slop {
            return Err(format!(
                "top and bottom images are {dt:.3} s apart (~sync_slop {:.3} s)",
                self.settings.sync_slop
            ));
        }
        let top = rgb_from_msg(top_m).map_err(|e| format!("top image: {e}"))?;
        let bottom = rgb_from_msg(bottom_m).map_err(|e| format!("bottom image: {e}"))?;
        if top.width != bottom.width || top.height != bottom.height {
            return Err(format!(
                "top image is {}x{}, bottom {}x{}: mismatched sizes",
                top.width, top.height, bottom.width, bottom.height
            ));
        }
        let top_info = inbox.top_info.as_ref().ok_or("no camera_info for the top camera")?;
        let top_k = intrinsics_for(top_info, top.width, top.height)
            .map_err(|e| format!("top camera_info: {e}"))?;
        let depth_parts = match (&inbox.depth, &inbox.depth_info) {
            (Some(dm), Some(di)) => {
                let ddt = (sec(&dm.header.stamp) - stamp).abs();
                if ddt > self.settings.sync_slop {
                    Err(format!(
                        "depth image is {ddt:.3} s from the colour images (~sync_slop {:.3} s)",
                        self.settings.sync_slop
                    ))
                } else {
                    let depth = depth_from_msg(dm).map_err(|e| format!("depth image: {e}"))?;
                    let dk = intrinsics_for(di, depth.width, depth.height)
                        .map_err(|e| format!("depth camera_info: {e}"))?;
                    let frame = if dm.header.frame_id.is_empty() {
                        di.header.frame_id.clone()
                    } else {
                        dm.header.frame_id.clone()
                    };
                    let tree = self.tf.lock().map_err(|_| "tf lock")?;
                    // Where the camera was when the depth image was taken, not where it is now.
                    let (tf, _) = tree
                        .lookup_at(&self.settings.map_frame, &frame, Some(sec(&dm.header.stamp)))
                        .map_err(|e| {
                            format!("depth frame {frame:?} to {:?}: {e}", self.settings.map_frame)
                        })?;
                    // The top camera's pose relative to the depth camera (the URDF's ~4 cm);
                    // without it the two are taken as one camera, said once.
                    let top_to_depth = match tree.lookup(&frame, &top_m.header.frame_id) {
                        Ok((t, _)) => t,
                        Err(e) => {
                            if !self.warned_colocated {
                                rosrust::ros_warn!("vision_perception: {e}; taking the top and depth cameras as one");
                                self.warned_colocated = true;
                            }
                            Isometry3::identity()
                        }
                    };
                    Ok((depth, dk, tf, top_to_depth))
                }
            }
            (None, _) => Err("no depth image".to_string()),
            (_, None) => Err("no camera_info for the depth camera".to_string()),
        };
        let depth_parts = match depth_parts {
            Ok(p) => Some(p),
            Err(e) if self.settings.require_depth => return Err(e),
            Err(_) => None,
        };
        let view = depth_parts.as_ref().map(|(d, dk, tf, tt)| DepthView {
            depth: d,
            depth_k: *dk,
            top_k,
            optical_to_map: *tf,
            top_to_depth: *tt,
        });
        let graph = self.graph.as_ref();
        let node_xy = |id: i64| {
            graph
                .and_then(|g| g.index(id))
                .and_then(|i| Some((graph?.node(i).x?, graph?.node(i).y?)))
        };
        let p = self.perception.as_mut().ok_or("models not loaded")?;
        p.process(&top, &bottom, view.as_ref(), &self.people_db.shirts, &node_xy)
    }

    fn act(&mut self, r: &FrameResult, pubs: &Pubs) {
        let now_ros = sec(&rosrust::now());
        let minute = self.settings.time_of_day.unwrap_or_else(minute_of_day);
        let mut biggest_unknown: Option<(f32, Vec<u8>)> = None;
        for p in &r.people {
            let Some(id) = &p.identity else {
                if let Some(s) = p.shirt {
                    let area = r.detections[p.detection].bbox.area();
                    if biggest_unknown.as_ref().is_none_or(|(a, _)| area > *a) {
                        biggest_unknown = Some((area, s.iter().flatten().copied().collect()));
                    }
                }
                continue;
            };
            let loc = p
                .place
                .as_ref()
                .and_then(|pl| pl.node)
                .map_or(UpdateHumanReq::LOCATION_KEEP, |n| n as i32);
            self.people_db.report(&id.name, loc, &p.activity.label);
            if !self.settings.self_instructions {
                continue;
            }
            let entry = self
                .people_db
                .schedule(&id.name)
                .and_then(|s| schedule::current(s, minute, self.settings.schedule_window));
            for s in self.generator.observe(now_ros, &id.name, &p.activity.label, entry.as_ref()) {
                let Some(node) = p.place.as_ref().and_then(|pl| pl.node) else {
                    rosrust::ros_warn!(
                        "vision_perception: {} for {}: the person is in no known room; not sent",
                        s.function(),
                        s.person()
                    );
                    continue;
                };
                let id_n = match self.outbox.next_id() {
                    Ok(i) => i,
                    Err(e) => {
                        rosrust::ros_err!("vision_perception: {e}");
                        continue;
                    }
                };
                let msg = suggestion_msg(
                    &s,
                    id_n,
                    node,
                    now_ros,
                    self.priorities.self_generated,
                    self.settings.suggestion_duration,
                );
                rosrust::ros_info!(
                    "vision_perception: suggestion {} for {} ({})",
                    s.function(),
                    s.person(),
                    msg.status
                );
                let queued = self.outbox.push(msg);
                if let Err(e) = queued {
                    rosrust::ros_err!(
                        "vision_perception: suggestion {} for {} not queued: {e}",
                        s.function(),
                        s.person()
                    );
                }
            }
        }
        if let Some((_, colours)) = biggest_unknown {
            let mut last = self.last_unknown.lock().unwrap_or_else(|e| e.into_inner());
            let greet = last.as_ref().is_none_or(|(_, t)| t.elapsed() > Duration::from_secs(60));
            *last = Some((colours, Instant::now()));
            if greet {
                pubs.say.send_logged(std_msgs::String {
                    data: "Hello! I don't think we have met. What is your name?".into(),
                });
            }
        }
        self.outbox.flush();
    }

    fn publish(&mut self, r: &FrameResult, header: &std_msgs::Header, pubs: &Pubs) {
        let det_header =
            std_msgs::Header { seq: 0, stamp: header.stamp, frame_id: header.frame_id.clone() };
        pubs.detections.send_logged(BoundingBoxes {
            header: det_header.clone(),
            image_header: header.clone(),
            bounding_boxes: r.detections.iter().map(box_msg).collect(),
        });
        pubs.skeletons.send_logged(Skeletons { header: det_header, skeletons: skeleton_msgs(r) });
        pubs.people.send_logged(PersonPercepts {
            header: std_msgs::Header {
                seq: 0,
                stamp: header.stamp,
                frame_id: self.settings.map_frame.clone(),
            },
            people: percept_msgs(r),
        });
        if self.settings.publish_image || self.settings.debug_image_dir.is_some() {
            match considerate_vision::cv::annotate(r) {
                Ok(img) => {
                    if self.settings.publish_image {
                        pubs.image.send_logged(rgb_to_msg(&img, header.clone()));
                    }
                    if let Some(dir) = &self.settings.debug_image_dir {
                        let path = dir.join(format!("frame_{:06}.png", self.frames));
                        if let Err(e) = considerate_vision::cv::write_png(&path, &img) {
                            self.warnings.warn(&format!("~debug_image_dir: {e}"));
                        }
                    }
                }
                Err(e) => self.warnings.warn(&format!("annotated image: {e}")),
            }
        }
    }
}

/// Every message of the newest top frame is here (within the sync slop).
fn complete(g: &Inbox, slop: f64) -> bool {
    let Some(top) = &g.top else { return false };
    let t = sec(&top.header.stamp);
    let near = |h: &std_msgs::Header| (sec(&h.stamp) - t).abs() <= slop;
    g.bottom.as_ref().is_some_and(|m| near(&m.header))
        && g.depth.as_ref().is_some_and(|m| near(&m.header))
        && g.top_info.is_some()
        && g.depth_info.is_some()
}

fn load_or_fail<T>(what: &str, path: &str, f: impl Fn(&Path) -> Result<T, String>) -> Option<T> {
    if path.is_empty() {
        return None;
    }
    Some(f(Path::new(path)).unwrap_or_else(|e| fail(format!("{what}: {e}"))))
}

fn main() {
    rosrust::init("vision_perception");
    let ros_home = std::env::var("ROS_HOME").unwrap_or_else(|_| {
        format!("{}/.ros", std::env::var("HOME").unwrap_or_else(|_| ".".into()))
    });
    let model_dir: String = param("~model_dir", String::new());
    let affordances: String = param("~affordances", String::new());
    let debug_dir: String = param("~debug_image_dir", String::new());
    let time_of_day: String = param("~time_of_day", String::new());
    let settings = Settings {
        model_dir: if model_dir.is_empty() {
            models::default_dir()
        } else {
            PathBuf::from(model_dir)
        },
        threads: param("~threads", 2i32).max(1) as usize,
        max_age: param_f64("~max_age", 1.0),
        sync_slop: param_f64("~sync_slop", 0.15),
        require_depth: param("~require_depth", true),
        map_frame: param("~map_frame", "map".to_string()),
        publish_image: param("~publish_image", true),
        debug_image_dir: (!debug_dir.is_empty()).then(|| PathBuf::from(&debug_dir)),
        self_instructions: param("~self_instructions", true),
        schedule_window: param("~schedule_window_min", 60i32).max(1) as u32,
        time_of_day: if time_of_day.is_empty() {
            None
        } else {
            Some(
                parse_hhmm(&time_of_day)
                    .unwrap_or_else(|| fail(format!("~time_of_day: {time_of_day:?} is not HH:MM"))),
            )
        },
        suggestion_duration: param_f64("~suggestion_duration", 30.0),
    };
    if let Some(d) = &settings.debug_image_dir {
        std::fs::create_dir_all(d)
            .unwrap_or_else(|e| fail(format!("~debug_image_dir {}: {e}", d.display())));
        rosrust::ros_warn!(
            "vision_perception: ~debug_image_dir is set: annotated camera frames are written to {}",
            d.display()
        );
    }
    let default_aff = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../catkin_ws/src/considerate/config/affordances.yaml"
    );
    let table = AffordanceTable::load(Path::new(if affordances.is_empty() {
        default_aff
    } else {
        &affordances
    }))
    .unwrap_or_else(|e| fail(format!("~affordances: {e}")));
    let rooms = load_or_fail("~rooms", &param("~rooms", String::new()), Rooms::load);
    let graph = load_or_fail("~graph", &param("~graph", String::new()), |p| {
        let text = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
        Graph::from_yaml_str(&text).map_err(|e| format!("{}: {e}", p.display()))
    });
    let mut config = Config::default();
    config.identity_threshold = param_f64("~identity_threshold", config.identity_threshold);
    config.person_confidence =
        param_f64("~person_confidence", config.person_confidence as f64) as f32;
    config.thresholds.confidence =
        param_f64("~confidence", config.thresholds.confidence as f64) as f32;
    config.thresholds.nms_iou = param_f64("~nms_iou", config.thresholds.nms_iou as f64) as f32;
    config.keypoint_score = param_f64("~keypoint_score", config.keypoint_score as f64) as f32;
    let id_file: String = param("~id_file", format!("{ros_home}/considerate/vision_next_id"));
    let unix = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let ids = PersistentIds::open(
        if id_file.is_empty() { None } else { Some(PathBuf::from(&id_file)) },
        unix,
    )
    .unwrap_or_else(|e| fail(e));
    let outbox_file =
        outbox_path(param("~outbox_file", None::<String>), &id_file, &ros_home, "vision");
    let policy = Policy {
        stable_frames: param("~stable_frames", 3i32).max(1) as u32,
        min_interval_s: param_f64("~suggestion_interval", 600.0),
    };

    let pubs = Pubs {
        detections: rosrust::publish("/considerate/vision/detections", 10)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/vision/detections: {e}"))),
        skeletons: rosrust::publish("/considerate/vision/skeletons", 10)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/vision/skeletons: {e}"))),
        people: rosrust::publish("/considerate/vision/people", 10)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/vision/people: {e}"))),
        image: rosrust::publish("/considerate/vision/image", 2)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/vision/image: {e}"))),
        status: rosrust::publish("/considerate/vision/status", 10)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/vision/status: {e}"))),
        say: rosrust::publish("/considerate/say", 10)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/say: {e}"))),
    };
    let mut status_pub = pubs.status.clone();
    status_pub.set_latching(true);

    let inbox = Arc::new((Mutex::new(Inbox::default()), Condvar::new()));
    let tf = Arc::new(Mutex::new(FrameTree::default()));
    let mut subs = Vec::new();
    macro_rules! sub {
        ($topic:expr, $ty:ty, $field:ident, $wake:expr) => {{
            let ib = Arc::clone(&inbox);
            subs.push(
                rosrust::subscribe($topic, 2, move |m: $ty| {
                    let (lock, cv) = &*ib;
                    let mut g = lock.lock().unwrap_or_else(|e| e.into_inner());
                    g.$field = Some(m);
                    if $wake {
                        g.fresh = true;
                    }
                    cv.notify_one();
                })
                .unwrap_or_else(|e| fail(format!("subscribe {}: {e}", $topic))),
            );
        }};
    }
    sub!("/camera/front/image_raw", sensor_msgs::Image, top, true);
    sub!("/camera/bottom/image_raw", sensor_msgs::Image, bottom, false);
    sub!("/camera/depth/image_raw", sensor_msgs::Image, depth, false);
    sub!("/camera/front/camera_info", sensor_msgs::CameraInfo, top_info, false);
    sub!("/camera/depth/camera_info", sensor_msgs::CameraInfo, depth_info, false);
    for (topic, is_static) in [("/tf", false), ("/tf_static", true)] {
        let t = Arc::clone(&tf);
        subs.push(
            rosrust::subscribe(topic, 100, move |m: tf2_msgs::TFMessage| {
                let mut tree = t.lock().unwrap_or_else(|e| e.into_inner());
                for x in &m.transforms {
                    if let Some(i) = iso(&x.transform) {
                        tree.set(
                            &x.header.frame_id,
                            &x.child_frame_id,
                            i,
                            sec(&x.header.stamp),
                            is_static,
                        );
                    }
                }
            })
            .unwrap_or_else(|e| fail(format!("subscribe {topic}: {e}"))),
        );
    }

    let last_unknown: LastUnknown = Arc::new(Mutex::new(None));
    let lu = Arc::clone(&last_unknown);
    let _enrol = rosrust::service::<EnrolPerson, _>("/considerate/vision/enrol", move |req| {
        let refuse = |reason: String| Ok(EnrolPersonRes { ok: false, reason, shirt_color: Vec::new() });
        if req.name.trim().is_empty() {
            return refuse("name is empty".into());
        }
        let seen = lu.lock().unwrap_or_else(|e| e.into_inner()).clone();
        let Some((colours, _)) = seen.filter(|(_, t)| t.elapsed() < Duration::from_secs(10)) else {
            return refuse("no unknown person with visible shoulders and chest in the last 10 s".into());
        };
        let device = if req.device_address.is_empty() { format!("enrolled:{}", req.name.trim().to_lowercase()) } else { req.device_address.clone() };
        let human = Human {
            name: req.name.trim().to_string(),
            device_address: device,
            gender: req.gender,
            age: req.age.max(0),
            shirt_color: colours.clone(),
            location: Human::LOCATION_UNKNOWN,
            activity: Human::ACTIVITY_UNKNOWN,
            schedules: Vec::new(),
        };
        let reg = RegisterHumanReq { human, room: RegisterHumanReq::ROOM_UNKNOWN, activity: String::new() };
        if !service_up("/considerate/register_human") {
            return refuse("/considerate/register_human is not available (verbal_perception owns the Human database)".into());
        }
        match rosrust::client::<RegisterHuman>("/considerate/register_human").map(|c| c.req(&reg)) {
            Ok(Ok(Ok(r))) if r.ok => Ok(EnrolPersonRes { ok: true, reason: String::new(), shirt_color: colours }),
            Ok(Ok(Ok(r))) => refuse(format!("register_human refused: {}", r.reason)),
            Ok(Ok(Err(e))) => refuse(format!("register_human: {e}")),
            Ok(Err(e)) => refuse(format!("register_human is not reachable: {e}")),
            Err(e) => refuse(format!("register_human is not reachable: {e}")),
        }
    })
    .unwrap_or_else(|e| fail(format!("advertise /considerate/vision/enrol: {e}")));

    let mut node = Node {
        settings,
        config,
        table,
        rooms,
        graph,
        perception: None,
        model_error: None,
        last_load_try: None,
        tf,
        people_db: PeopleDb::default(),
        generator: Generator::new(policy),
        outbox: Outbox::new(ids, VISION_ID_BASE, outbox_file, "vision_perception")
            .unwrap_or_else(|e| fail(e)),
        priorities: PriorityTable::default(),
        frames: 0,
        skipped: 0,
        recent: VecDeque::new(),
        last_reason: String::new(),
        warnings: Warnings(HashMap::new()),
        last_unknown,
        last_times: StageTimes::default(),
        warned_colocated: false,
    };
    let pubs = Pubs { status: status_pub, ..pubs };
    node.try_load();
    node.status(&pubs, None);
    rosrust::ros_info!(
        "vision_perception: ready ({}), models {}",
        if node.perception.is_some() { "seeing" } else { "not seeing" },
        node.settings.model_dir.display()
    );

    let (lock, cv) = &*inbox;
    let mut last_status = Instant::now();
    while rosrust::is_ok() {
        let snapshot = {
            let g = lock.lock().unwrap_or_else(|e| e.into_inner());
            let (g, _) = cv
                .wait_timeout_while(g, Duration::from_millis(500), |g| !g.fresh)
                .unwrap_or_else(|e| e.into_inner());
            // The frame's other messages come on other connections and may still be on
            // their way: give them a moment before judging the frame incomplete.
            let slop = node.settings.sync_slop;
            let (mut g, _) = cv
                .wait_timeout_while(g, Duration::from_millis(300), |g| {
                    g.fresh && !complete(g, slop)
                })
                .unwrap_or_else(|e| e.into_inner());
            if !g.fresh {
                None
            } else {
                g.fresh = false;
                Some(Inbox {
                    top: g.top.clone(),
                    bottom: g.bottom.clone(),
                    depth: g.depth.clone(),
                    top_info: g.top_info.clone(),
                    depth_info: g.depth_info.clone(),
                    fresh: false,
                })
            }
        };
        node.try_load();
        node.people_db.refresh();
        if let Some(frame) = snapshot {
            if node.perception.is_none() {
                node.skipped += 1;
            } else {
                match node.frame(&frame) {
                    Ok(r) => {
                        node.frames += 1;
                        node.recent.push_back(Instant::now());
                        node.last_reason.clear();
                        let header =
                            frame.top.as_ref().map(|m| m.header.clone()).unwrap_or_default();
                        node.publish(&r, &header, &pubs);
                        node.act(&r, &pubs);
                        node.status(&pubs, Some(&r));
                        last_status = Instant::now();
                    }
                    Err(why) => {
                        node.skip(why);
                        node.status(&pubs, None);
                        last_status = Instant::now();
                    }
                }
            }
        }
        if last_status.elapsed() > Duration::from_secs(2) {
            node.outbox.flush();
            node.status(&pubs, None);
            last_status = Instant::now();
        }
    }
}
