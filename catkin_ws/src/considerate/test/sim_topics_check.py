#!/usr/bin/python3
"""rostest node for test/sim_topics.test: sim.launch (headless) serves the household map on
/map and the topological graph of maps/household_graph.yaml on /considerate/markers."""
import os
import unittest

import rospkg
import rospy
import rostest
import yaml
from nav_msgs.msg import OccupancyGrid
from visualization_msgs.msg import Marker, MarkerArray

PKG = rospkg.RosPack().get_path("considerate")


class SimTopics(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_topics_check")
        cls.graph = yaml.safe_load(open(os.path.join(PKG, "maps", "household_graph.yaml")))

    def test_household_map(self):
        m = rospy.wait_for_message("/map", OccupancyGrid, timeout=20)
        self.assertEqual((m.info.width, m.info.height), (156, 256))
        self.assertAlmostEqual(m.info.resolution, 0.05, places=6)
        self.assertEqual(m.header.frame_id, "map")
        self.assertEqual(set(m.data), {-1, 0, 100})

    def test_graph_markers_match_the_graph_file(self):
        msg = rospy.wait_for_message("/considerate/markers", MarkerArray, timeout=20)
        by_type = {}
        for mk in msg.markers:
            self.assertEqual(mk.ns, "graph")
            self.assertEqual(mk.header.frame_id, "map")
            by_type.setdefault(mk.type, []).append(mk)
        nodes = self.graph["nodes"]
        spheres = by_type[Marker.SPHERE_LIST][0].points
        self.assertEqual([(round(p.x, 2), round(p.y, 2)) for p in spheres],
                         [(n["x"], n["y"]) for n in nodes])
        lines = by_type[Marker.LINE_LIST][0].points
        self.assertEqual(len(lines), 2 * len(self.graph["edges"]))
        texts = sorted(t.text for t in by_type[Marker.TEXT_VIEW_FACING])
        want = sorted(["%d %s" % (n["id"], n["name"]) for n in nodes] +
                      ["%.1f m" % e["length"] for e in self.graph["edges"]])
        self.assertEqual(texts, want)


if __name__ == "__main__":
    rostest.rosrun("considerate", "sim_topics_check", SimTopics)
