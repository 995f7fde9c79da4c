//! map_server's topics and services over one map that `change_map` may replace: latched
//! `map` and `map_metadata`, `static_map` (nav_msgs/GetMap) and `change_map`
//! (nav_msgs/LoadMap). A map that cannot be loaded is refused with LoadMap's result code
//! and a warning naming the file and what is wrong; the map in use stays.
use crate::error::{Error, Result};
use crate::node::{advertise_latched, lock};
use crate::publish::SendLogged;
use crate::ros_grid;
use considerate_map::mapfile::{grid_from_image, load_image, load_map_yaml};
use considerate_map::MapError;
use rosrust_msg::nav_msgs;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

pub struct MapServer {
    map: Arc<Mutex<nav_msgs::OccupancyGrid>>,
    _services: Vec<rosrust::Service>,
}

struct Topics {
    map: rosrust::Publisher<nav_msgs::OccupancyGrid>,
    meta: rosrust::Publisher<nav_msgs::MapMetaData>,
}

impl Topics {
    fn send(&self, m: &nav_msgs::OccupancyGrid) {
        self.map.send_logged(m.clone());
        self.meta.send_logged(m.info.clone());
    }
}

impl MapServer {
    /// Serve `first` in `frame_id`.
    pub fn serve(first: nav_msgs::OccupancyGrid, frame_id: &str) -> Result<MapServer> {
        let topics = Topics {
            map: advertise_latched("map", 1)?,
            meta: advertise_latched("map_metadata", 1)?,
        };
        topics.send(&first);
        let map = Arc::new(Mutex::new(first));
        let m = map.clone();
        let static_map = rosrust::service::<nav_msgs::GetMap, _>("static_map", move |_| {
            Ok(nav_msgs::GetMapRes { map: lock(&m).clone() })
        })
        .map_err(|e| Error::ros("advertise service static_map", e))?;
        let (m, frame) = (map.clone(), frame_id.to_string());
        let change = rosrust::service::<nav_msgs::LoadMap, _>("change_map", move |req| {
            Ok(match load(&req.map_url) {
                Ok(grid) => {
                    let msg = ros_grid(&grid, &frame, rosrust::now());
                    *lock(&m) = msg.clone();
                    topics.send(&msg);
                    rosrust::ros_info!(
                        "map_server: changed to {} ({} x {} cells at {} m/cell)",
                        req.map_url,
                        grid.width,
                        grid.height,
                        grid.resolution
                    );
                    nav_msgs::LoadMapRes { map: msg, result: nav_msgs::LoadMapRes::RESULT_SUCCESS }
                }
                Err((result, e)) => {
                    rosrust::ros_warn!(
                        "map_server: change_map {}: {e}; the map in use stays",
                        req.map_url
                    );
                    nav_msgs::LoadMapRes { map: Default::default(), result }
                }
            })
        })
        .map_err(|e| Error::ros("advertise service change_map", e))?;
        Ok(MapServer { map, _services: vec![static_map, change] })
    }

    pub fn map(&self) -> nav_msgs::OccupancyGrid {
        lock(&self.map).clone()
    }
}

/// A map by its URL (a path, `file://PATH` or `package://PKG/PATH`), or LoadMap's result
/// code and why not.
fn load(url: &str) -> std::result::Result<considerate_map::OccupancyGrid, (u8, String)> {
    let missing = |why: String| (nav_msgs::LoadMapRes::RESULT_MAP_DOES_NOT_EXIST, why);
    let path = resolve(url).map_err(missing)?;
    if !path.is_file() {
        return Err(missing(format!("no such file: {}", path.display())));
    }
    let metadata = |e: MapError| (nav_msgs::LoadMapRes::RESULT_INVALID_MAP_METADATA, e.to_string());
    let data = |e: MapError| (nav_msgs::LoadMapRes::RESULT_INVALID_MAP_DATA, e.to_string());
    let meta = load_map_yaml(&path).map_err(metadata)?;
    let image = load_image(&path, &meta).map_err(data)?;
    Ok(grid_from_image(&image, &meta))
}

fn resolve(url: &str) -> std::result::Result<PathBuf, String> {
    if let Some(p) = url.strip_prefix("file://") {
        return Ok(PathBuf::from(p));
    }
    let Some(rest) = url.strip_prefix("package://") else { return Ok(PathBuf::from(url)) };
    let (package, inner) =
        rest.split_once('/').ok_or_else(|| format!("'{url}' names no file in the package"))?;
    let out = std::process::Command::new("rospack")
        .args(["find", package])
        .output()
        .map_err(|e| format!("rospack find {package}: {e}"))?;
    if !out.status.success() {
        return Err(format!("package '{package}' not found"));
    }
    Ok(PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()).join(inner))
}
