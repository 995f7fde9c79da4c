#!/usr/bin/python3
"""A slam_bench bag as plain text, for replaying it through the mapper without ROS:

    source catkin_ws/env.sh && bench/slam_export.py ~/.cache/considerate/slam_bags/flat.bag flat.txt
    cargo run --release -p considerate_nav --example slam_replay -- flat.txt [--loops]

Lines: `G t x y yaw` (ground truth, world frame), then `S t odom_x odom_y odom_yaw angle_min
angle_increment range_min range_max N r1 .. rN` (a scan with the odometry odom -> base_footprint
interpolated to its stamp, as the slam node looks it up in tf). Scans outside the odometry's
time span are left out."""
import bisect
import math
import sys

import rosbag


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    bag, out = sys.argv[1], sys.argv[2]
    odom, scans, truth = [], [], []
    with rosbag.Bag(bag) as b:
        for topic, m, _ in b.read_messages(topics=["/tf", "/scan", "/base_pose_ground_truth"]):
            if topic == "/tf":
                for t in m.transforms:
                    if t.header.frame_id.strip("/") == "odom" and t.child_frame_id.strip("/") == "base_footprint":
                        r = t.transform
                        odom.append((t.header.stamp.to_sec(), r.translation.x, r.translation.y, yaw_of(r.rotation)))
            elif topic == "/scan":
                scans.append((m.header.stamp.to_sec(), m.angle_min, m.angle_increment, m.range_min, m.range_max,
                              m.ranges))
            else:
                p = m.pose.pose
                truth.append((m.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation)))
    if not odom or not scans:
        sys.exit("slam_export: %s has no odom -> base_footprint tf or no /scan" % bag)
    odom.sort()
    stamps = [o[0] for o in odom]

    def odom_at(t):
        i = bisect.bisect_left(stamps, t)
        if i == 0 or i == len(odom):
            return None
        a, b = odom[i - 1], odom[i]
        f = (t - a[0]) / max(1e-9, b[0] - a[0])
        turn = math.atan2(math.sin(b[3] - a[3]), math.cos(b[3] - a[3]))
        return (a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), a[3] + f * turn)

    written = 0
    with open(out, "w") as f:
        for t, x, y, yaw in truth:
            f.write("G %.6f %.6f %.6f %.6f\n" % (t, x, y, yaw))
        for t, amin, inc, rmin, rmax, ranges in scans:
            o = odom_at(t)
            if o is None:
                continue
            written += 1
            f.write("S %.6f %.6f %.6f %.6f %.6f %.6f %.4f %.4f %d %s\n" % (
                t, o[0], o[1], o[2], amin, inc, rmin, rmax, len(ranges), " ".join("%.4f" % r for r in ranges)))
    print("slam_export: %d scans, %d truth poses -> %s" % (written, len(truth), out))


if __name__ == "__main__":
    main()
