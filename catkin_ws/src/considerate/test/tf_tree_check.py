#!/usr/bin/python3
"""rostest node for test/urdf_tf.test: the URDF loads, robot_state_publisher (fed by our
joint_states node), pepper_sim (odom -> base_footprint) and the localizer (map -> odom) give
a complete REP 105 tf tree map -> odom -> base_footprint -> base_link, and Pepper has its
published dimensions in it."""
import unittest
import xml.etree.ElementTree as ET

import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

REQUIRED = [
    "map", "odom", "base_link", "base_footprint", "torso", "Hip", "Pelvis", "Tibia", "Neck", "Head",
    "CameraTop_frame", "CameraTop_optical_frame", "CameraBottom_frame", "CameraBottom_optical_frame",
    "CameraDepth_frame", "CameraDepth_optical_frame",
    "SurroundingFrontLaser_frame", "SurroundingLeftLaser_frame", "SurroundingRightLaser_frame",
    "WheelFL_link", "WheelFR_link", "WheelB_link",
]


class TfTree(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("tf_tree_check")
        cls.urdf = ET.fromstring(rospy.get_param("/robot_description"))
        cls.buf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buf)
        # every parent each frame was published with, on /tf and /tf_static
        cls.parents = {}

        def edges(msg):
            for t in msg.transforms:
                cls.parents.setdefault(t.child_frame_id.lstrip("/"), set()).add(t.header.frame_id.lstrip("/"))
        cls.subs = [rospy.Subscriber("/tf", TFMessage, edges), rospy.Subscriber("/tf_static", TFMessage, edges)]

    def z_of(self, frame, parent="base_footprint"):
        t = self.buf.lookup_transform(parent, frame, rospy.Time(0), rospy.Duration(20))
        return t.transform.translation

    def test_urdf_has_every_required_link(self):
        links = {l.get("name") for l in self.urdf.findall("link")}
        missing = [f for f in REQUIRED if f not in links and f not in ("map", "odom")]
        self.assertEqual(missing, [])
        self.assertEqual(self.urdf.get("name"), "pepper")

    def test_urdf_is_rooted_at_base_footprint(self):
        children = {j.find("child").get("link") for j in self.urdf.findall("joint")}
        links = [l.get("name") for l in self.urdf.findall("link")]
        roots = [l for l in links if l not in children]
        self.assertEqual(roots, ["base_footprint"])
        self.assertEqual(links.count("base_footprint"), 1)
        parent_of = {j.find("child").get("link"): j.find("parent").get("link") for j in self.urdf.findall("joint")}
        self.assertEqual(parent_of["base_link"], "base_footprint")
        # the leg chain stays for the look and ends at Tibia, not in a second footprint
        self.assertEqual(parent_of["Tibia"], "Pelvis")
        self.assertNotIn("base_footprint", parent_of)

    def test_rep105_chain(self):
        # map -> odom (localizer), odom -> base_footprint (pepper_sim), base_footprint -> base_link (URDF)
        self.buf.lookup_transform("map", "odom", rospy.Time(0), rospy.Duration(20))
        self.buf.lookup_transform("odom", "base_footprint", rospy.Time(0), rospy.Duration(20))
        self.assertEqual(self.parents.get("base_footprint"), {"odom"})
        self.assertEqual(self.parents.get("odom"), {"map"})
        self.assertEqual(self.parents.get("base_link"), {"base_footprint"})
        # the robot stands where sim.launch put it (start pose 4.6, 7.1)
        t = self.buf.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(20)).transform.translation
        self.assertAlmostEqual(t.x, 4.6, delta=0.15)
        self.assertAlmostEqual(t.y, 7.1, delta=0.15)

    def test_joint_states_name_every_movable_joint(self):
        movable = {j.get("name") for j in self.urdf.findall("joint")
                   if j.get("type") in ("revolute", "continuous", "prismatic")}
        msg = rospy.wait_for_message("/joint_states", JointState, timeout=20)
        self.assertEqual(set(msg.name), movable)
        self.assertEqual(len(msg.position), len(msg.name))

    def test_every_link_reaches_map(self):
        links = [l.get("name") for l in self.urdf.findall("link")]
        unreachable = []
        for f in links + ["odom"]:
            try:
                self.buf.lookup_transform("map", f, rospy.Time(0), rospy.Duration(20))
            except tf2_ros.TransformException as e:
                unreachable.append("%s (%s)" % (f, e))
        self.assertEqual(unreachable, [])

    def test_pepper_dimensions(self):
        self.assertAlmostEqual(self.z_of("base_link").z, 0.82, places=3)
        self.assertAlmostEqual(self.z_of("base_footprint", "map").z, 0.0, places=3)
        self.assertAlmostEqual(self.z_of("CameraTop_frame").z, 1.15, delta=0.02)
        self.assertAlmostEqual(self.z_of("CameraDepth_frame").z, 1.11, delta=0.02)
        for w in ("WheelFL_link", "WheelFR_link", "WheelB_link"):
            self.assertAlmostEqual(self.z_of(w).z, 0.07, places=3)
        for l in ("SurroundingFrontLaser_frame", "SurroundingLeftLaser_frame", "SurroundingRightLaser_frame"):
            self.assertAlmostEqual(self.z_of(l).z, 0.0, places=3)

    def test_optical_frames_look_forward(self):
        # optical z axis (viewing direction) must be the camera frame's x axis
        t = self.buf.lookup_transform("CameraTop_frame", "CameraTop_optical_frame", rospy.Time(0), rospy.Duration(20))
        q = t.transform.rotation
        # rotate (0, 0, 1) by q
        x = 2 * (q.x * q.z + q.w * q.y)
        y = 2 * (q.y * q.z - q.w * q.x)
        z = 1 - 2 * (q.x * q.x + q.y * q.y)
        self.assertAlmostEqual(x, 1.0, places=5)
        self.assertAlmostEqual(y, 0.0, places=5)
        self.assertAlmostEqual(z, 0.0, places=5)


if __name__ == "__main__":
    rostest.rosrun("considerate", "tf_tree_check", TfTree)
