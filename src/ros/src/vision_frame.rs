//! One frame's messages checked (`frame_sync`, in its order) and converted into what the
//! pipeline takes: the two colour images, the top camera's model and, when the depth image
//! is there and in sync, the depth image, its camera model and where the depth camera was
//! when the image was taken (tf at its stamp).

use considerate_vision::frame_sync::{check_sizes, SyncPolicy};
use considerate_vision::image::{DepthImage, RgbImage};
use considerate_vision::localize::{DepthView, Intrinsics};
use considerate_vision::Error as VisionError;
use nalgebra::Isometry3;

use crate::error::Result;
use crate::nav_common::sec;
use crate::vision_inbox::{Frame, TfListener};
use crate::vision_io::{depth_from_msg, intrinsics_for, rgb_from_msg};

struct Depth {
    image: DepthImage,
    k: Intrinsics,
    optical_to_map: Isometry3<f64>,
    top_to_depth: Isometry3<f64>,
}

/// A frame ready for `Perception::process`.
pub struct Images {
    pub top: RgbImage,
    pub bottom: RgbImage,
    pub top_k: Intrinsics,
    depth: Option<Depth>,
}

impl Images {
    /// The depth camera's view, when the frame has one.
    pub fn depth_view(&self) -> Option<DepthView<'_>> {
        self.depth.as_ref().map(|d| DepthView {
            depth: &d.image,
            depth_k: d.k,
            top_k: self.top_k,
            optical_to_map: d.optical_to_map,
            top_to_depth: d.top_to_depth,
        })
    }
}

/// Where the frame's cameras look from.
pub struct Frames<'a> {
    pub tf: &'a TfListener,
    pub map_frame: &'a str,
    /// Whether "taking the top and depth cameras as one" was said already.
    pub said_colocated: &'a mut bool,
}

/// The frame at `now` (the ROS clock), or why it is skipped.
pub fn images(f: &Frame, sync: &SyncPolicy, now: f64, frames: Frames) -> Result<Images> {
    let stamps = f.stamps();
    sync.check_colour(&stamps, now)?;
    let (Some(top_m), Some(bottom_m)) = (&f.top, &f.bottom) else {
        return Err(VisionError::Missing("top camera image").into()); // checked just above
    };
    let top = rgb_from_msg(top_m, "top image")?;
    let bottom = rgb_from_msg(bottom_m, "bottom image")?;
    check_sizes((top.width, top.height), (bottom.width, bottom.height))?;
    let top_info =
        f.top_info.as_ref().ok_or(VisionError::Missing("camera_info for the top camera"))?;
    let top_k = intrinsics_for(top_info, top.width, top.height, "top camera_info")?;
    let depth = sync.check_depth(&stamps).map_err(Into::into).and_then(|()| depth(f, frames));
    Ok(Images { top, bottom, top_k, depth: sync.depth_or_skip(depth)? })
}

/// The depth part of a frame whose depth messages are there and in sync.
fn depth(f: &Frame, frames: Frames) -> Result<Depth> {
    let (Some(top_m), Some(m), Some(info)) = (&f.top, &f.depth, &f.depth_info) else {
        return Err(VisionError::Missing("depth image").into()); // checked by check_depth
    };
    let image = depth_from_msg(m, "depth image")?;
    let k = intrinsics_for(info, image.width, image.height, "depth camera_info")?;
    let frame =
        if m.header.frame_id.is_empty() { &info.header.frame_id } else { &m.header.frame_id };
    let tree = frames.tf.tree();
    // Where the camera was when the depth image was taken, not where it is now.
    let (optical_to_map, _) =
        tree.lookup_at(frames.map_frame, frame, Some(sec(&m.header.stamp)))
            .map_err(|e| e.about(format!("depth frame {frame:?} to {:?}", frames.map_frame)))?;
    // The top camera's pose relative to the depth camera (the URDF's ~4 cm); without it
    // the two are taken as one camera, said once.
    let top_to_depth = match tree.lookup(frame, &top_m.header.frame_id) {
        Ok((t, _)) => t,
        Err(e) => {
            if !*frames.said_colocated {
                rosrust::ros_warn!(
                    "vision_perception: {e}; taking the top and depth cameras as one"
                );
                *frames.said_colocated = true;
            }
            Isometry3::identity()
        }
    };
    Ok(Depth { image, k, optical_to_map, top_to_depth })
}
