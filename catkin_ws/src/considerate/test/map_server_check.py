#!/usr/bin/python3
"""rostest node: the Rust map_server's /map, /map_metadata and static_map equal the image
cell by cell, computed here independently with ROS map_server's rules
(image_loader.cpp). Private params: ~yaml (the map YAML the server was given),
~frame_id (expected header frame)."""
import math
import os
import unittest

import rospy
import rostest
import yaml
from nav_msgs.msg import MapMetaData, OccupancyGrid
from nav_msgs.srv import GetMap


def read_pnm(path):
    data = open(path, "rb").read()
    tokens, pos = [], 2
    magic = data[:2]
    while len(tokens) < 3:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(int(data[start:pos]))
    pos += 1
    w, h, maxval = tokens
    assert maxval == 255 and magic in (b"P5", b"P6"), (magic, maxval)
    ch = 1 if magic == b"P5" else 3
    return w, h, ch, data[pos:pos + w * h * ch]


def expected(meta_file):
    meta = yaml.safe_load(open(meta_file))
    img = os.path.join(os.path.dirname(meta_file), meta["image"])
    w, h, ch, px = read_pnm(img)
    mode = meta.get("mode", "trinary")
    occ_th, free_th, negate = meta["occupied_thresh"], meta["free_thresh"], meta["negate"]
    grid = [0] * (w * h)
    for j in range(h):
        for i in range(w):
            p = px[(j * w + i) * ch:(j * w + i + 1) * ch]
            avg = sum(p) / float(ch)
            if negate:
                avg = 255 - avg
            if mode == "raw":
                value = int(avg)
            else:
                occ = (255 - avg) / 255.0
                if occ > occ_th:
                    value = 100
                elif occ < free_th:
                    value = 0
                elif mode == "trinary":
                    value = -1
                else:
                    value = int(1 + 98 * (occ - free_th) / (occ_th - free_th))
            value = value - 256 if value > 127 else value   # stored as int8
            grid[(h - j - 1) * w + i] = value               # row flip: (0,0) lower-left
    return meta, w, h, grid


class MapServerMatchesImage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("map_server_check", anonymous=True)
        cls.yaml = rospy.get_param("~yaml")
        cls.frame = rospy.get_param("~frame_id", "map")
        cls.meta, cls.w, cls.h, cls.grid = expected(cls.yaml)

    def check_info(self, info):
        self.assertEqual((info.width, info.height), (self.w, self.h))
        self.assertAlmostEqual(info.resolution, self.meta["resolution"], places=6)
        x, y, yaw = self.meta["origin"]
        o = info.origin
        self.assertAlmostEqual(o.position.x, x)
        self.assertAlmostEqual(o.position.y, y)
        self.assertAlmostEqual(o.orientation.z, math.sin(yaw / 2))
        self.assertAlmostEqual(o.orientation.w, math.cos(yaw / 2))

    def check_grid(self, msg):
        self.assertEqual(msg.header.frame_id, self.frame)
        self.check_info(msg.info)
        data = list(msg.data)
        self.assertEqual(len(data), len(self.grid))
        wrong = [(k % self.w, k // self.w, a, b) for k, (a, b) in enumerate(zip(data, self.grid)) if a != b]
        self.assertEqual(wrong[:10], [], "%d cells differ (x, y, got, want)" % len(wrong))

    def test_latched_map(self):
        self.check_grid(rospy.wait_for_message("map", OccupancyGrid, timeout=20))

    def test_latched_map_metadata(self):
        self.check_info(rospy.wait_for_message("map_metadata", MapMetaData, timeout=20))

    def test_static_map_service(self):
        rospy.wait_for_service("static_map", timeout=20)
        self.check_grid(rospy.ServiceProxy("static_map", GetMap)().map)


if __name__ == "__main__":
    rostest.rosrun("considerate", "map_server_check", MapServerMatchesImage)
