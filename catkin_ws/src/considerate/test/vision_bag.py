#!/usr/bin/python3
"""Builds a rosbag of Pepper-shaped camera frames from the labelled photos.

Each photo is scaled to fit Pepper's stitched view (320x480: the top camera's 320x240 over the
bottom camera's 320x240) and split into /camera/front/image_raw and /camera/bottom/image_raw
(rgb8). A depth image (/camera/depth/image_raw, 16UC1 millimetres, aligned with the top camera)
puts each labelled person at a known distance in front of a 4 m background, so the people's map
positions are known exactly; camera_info for the three cameras and tf map ->
CameraDepth_optical_frame (the camera 1.1 m above the living-room floor, looking along map +x)
come with every frame. Optional bad frames exercise the node's input checks.

    test/vision_bag.py OUT.bag [IMAGE ...]       (default: every labelled image)

The rostest (vision.test) imports this module and builds its bags in a temporary folder.
"""
import math
import os
import sys

import numpy as np
import rosbag
import rospy
import yaml
from geometry_msgs.msg import TransformStamped
from PIL import Image as PilImage
from sensor_msgs.msg import CameraInfo, Image
from tf2_msgs.msg import TFMessage

HERE = os.path.dirname(os.path.abspath(__file__))
GROUND_TRUTH = os.path.join(HERE, "vision", "ground_truth.yaml")
W, H = 320, 240
HFOV_DEG = 57.2                      # Pepper's 2D cameras (the depth camera is close: 58)
FOCAL = W / 2 / math.tan(math.radians(HFOV_DEG) / 2)
CAMERA_XYZ = (0.6, 4.5, 1.1)         # map frame: west wall of the living room, looking east
BACKGROUND_M = 4.0
BODY_RADIUS_M = 0.12                 # the node's Config::body_radius: depth reads the front


def models_dir():
    return os.environ.get("CONSIDERATE_MODELS") or os.path.join(os.path.expanduser("~"), ".cache", "considerate", "models")


def load_truth():
    with open(GROUND_TRUTH) as f:
        # photos only: a video's labelled frames are for vision_eval
        return {im["file"]: im for im in yaml.safe_load(f)["images"] if "frame" not in im}


def camera_info(frame, stamp):
    m = CameraInfo()
    m.header.frame_id, m.header.stamp = frame, stamp
    m.width, m.height = W, H
    m.distortion_model = "plumb_bob"
    m.D = [0.0] * 5
    m.K = [FOCAL, 0.0, W / 2, 0.0, FOCAL, H / 2, 0.0, 0.0, 1.0]
    m.R = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
    m.P = [FOCAL, 0.0, W / 2, 0.0, 0.0, FOCAL, H / 2, 0.0, 0.0, 0.0, 1.0, 0.0]
    return m


def optical_tf(stamp):
    """map -> CameraDepth_optical_frame: optical z = map +x, optical x = map -y, optical y = map -z."""
    t = TransformStamped()
    t.header.frame_id, t.header.stamp, t.child_frame_id = "map", stamp, "CameraDepth_optical_frame"
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = CAMERA_XYZ
    # rotation matrix columns (optical axes in map): x=(0,-1,0) y=(0,0,-1) z=(1,0,0)
    t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = -0.5, 0.5, -0.5, 0.5
    # The synthetic depth is registered to the top camera: the two optical frames coincide.
    top = TransformStamped()
    top.header.frame_id, top.header.stamp, top.child_frame_id = "CameraDepth_optical_frame", stamp, "CameraTop_optical_frame"
    top.transform.rotation.w = 1.0
    return TFMessage(transforms=[t, top])


def to_map(u, v, d):
    """Top-camera pixel (u, v) at optical depth d -> map (x, y), the body's centre behind the surface."""
    x, y, z = (u - W / 2) / FOCAL * d, (v - H / 2) / FOCAL * d, d
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = (x + x / n * BODY_RADIUS_M, y + y / n * BODY_RADIUS_M, z + z / n * BODY_RADIUS_M)
    return CAMERA_XYZ[0] + z, CAMERA_XYZ[1] - x


class Frame:
    """One photo as Pepper's two colour images and a depth image, with the expected results."""

    def __init__(self, truth, path):
        img = PilImage.open(path).convert("RGB")
        s = min(W / img.width, 2 * H / img.height)
        nw, nh = max(1, round(img.width * s)), max(1, round(img.height * s))
        ox, oy = (W - nw) // 2, (2 * H - nh) // 2
        canvas = PilImage.new("RGB", (W, 2 * H))
        canvas.paste(img.resize((nw, nh), PilImage.BILINEAR), (ox, oy))
        self.rgb = np.asarray(canvas, dtype=np.uint8)
        self.file = truth["file"]
        depth = np.full((H, W), BACKGROUND_M, dtype=np.float64)
        self.people = []  # dicts: box (stitched px), expected map (x, y) or None, distance
        people = sorted((p for p in truth.get("people", []) if not p.get("difficult")),
                        key=lambda p: (p["box"][2] - p["box"][0]) * (p["box"][3] - p["box"][1]))
        # Farther people first so nearer ones are painted over them; the largest box is nearest.
        for rank, p in enumerate(people):
            b = [p["box"][0] * s + ox, p["box"][1] * s + oy, p["box"][2] * s + ox, p["box"][3] * s + oy]
            d = 1.6 + 0.5 * (len(people) - 1 - rank)
            top = [b[0], b[1], b[2], min(b[3], H)]
            expected = None
            if top[3] - top[1] >= 2:
                x0, y0, x1, y1 = (int(max(0, math.floor(v))) for v in top)
                depth[y0:min(H, math.ceil(top[3])), x0:min(W, math.ceil(top[2]))] = d
                expected = to_map((top[0] + top[2]) / 2, (top[1] + top[3]) / 2, d)
            self.people.append({"box": b, "expected": expected, "distance": d, "activity": p.get("activity")})
        self.depth_mm = np.round(depth * 1000).astype("<u2")


def image_msg(arr, encoding, frame, stamp):
    m = Image()
    m.header.frame_id, m.header.stamp = frame, stamp
    m.height, m.width = arr.shape[0], arr.shape[1]
    m.encoding, m.is_bigendian = encoding, 0
    m.step = arr.strides[0]
    m.data = arr.tobytes()
    return m


def write_frame(bag, f, t, bad=None):
    """Writes one frame set at bag time t. bad: None, 'encoding', 'sizes', 'no_depth', 'stale'."""
    stamp = rospy.Time.from_sec(t)
    img_stamp = rospy.Time.from_sec(t - 5.0) if bad == "stale" else stamp
    top, bottom = f.rgb[:H], f.rgb[H:]
    bag.write("/tf", optical_tf(stamp), stamp)
    for topic, frame in (("/camera/front/camera_info", "CameraTop_optical_frame"),
                         ("/camera/bottom/camera_info", "CameraBottom_optical_frame"),
                         ("/camera/depth/camera_info", "CameraDepth_optical_frame")):
        bag.write(topic, camera_info(frame, img_stamp), stamp)
    if bad != "no_depth":
        bag.write("/camera/depth/image_raw", image_msg(f.depth_mm, "16UC1", "CameraDepth_optical_frame", img_stamp), stamp)
    bottom_img = bottom[:H // 2] if bad == "sizes" else bottom
    bag.write("/camera/bottom/image_raw", image_msg(np.ascontiguousarray(bottom_img), "rgb8", "CameraBottom_optical_frame", img_stamp), stamp)
    top_msg = image_msg(np.ascontiguousarray(top), "rgb8", "CameraTop_optical_frame", img_stamp)
    if bad == "encoding":
        top_msg.encoding = "yuv422"
    # the bottom image first: the node pairs each new top image with the latest bottom one
    bag.write("/camera/front/image_raw", top_msg, stamp + rospy.Duration(0, 1000))


def build(out, plan, start=1.0, period=0.5):
    """plan: list of (Frame, bad) in order. Returns the (t, Frame, bad) written."""
    written = []
    with rosbag.Bag(out, "w") as bag:
        for i, (f, bad) in enumerate(plan):
            t = start + i * period
            write_frame(bag, f, t, bad)
            written.append((t, f, bad))
    return written


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        sys.exit(2)
    truth = load_truth()
    names = sys.argv[2:] or sorted(truth)
    folder = os.path.join(models_dir(), "eval_images")
    plan = [(Frame(truth[n], os.path.join(folder, n)), None) for n in names for _ in range(3)]
    build(sys.argv[1], plan)
    print("vision_bag: %d frames of %d photos -> %s" % (len(plan), len(names), sys.argv[1]))


if __name__ == "__main__":
    main()
