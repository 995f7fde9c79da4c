#!/usr/bin/python3
"""rostest node for test/vision_sim.test: visual perception end to end in the simulator.

sim_cameras renders Pepper's head cameras from pepper_sim's true pose in the household with
the people of maps/household_people_sim.yaml; vision_perception runs the real models on them.
This node starts verbal_perception itself (the Human database, on a fresh copy of
maps/household_people.yaml in a temporary folder, as vision_check.py does) and checks:
the camera topics (encodings, sizes, frame ids, camera_info K, one stamp per frame, about
~camera_rate frames per second of wall clock); that the person ~person (2 m ahead of the
robot) is reported on /considerate/vision/people localized within 0.3 m of where the YAML
puts her, in her room, at that room's nearest graph node, with her name (recognised by shirt
colour); that nobody is given a wrong name; and that the Human database then holds that node
as her location (the seed has her elsewhere). Last, while the robot sways from side to side,
she is still placed within 0.25 m (0.12 m on average) of where she stands.
"""
import math
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from considerate_msgs.msg import PersonPercepts
from considerate_msgs.srv import ListHumans
from geometry_msgs.msg import Twist, Vector3
from sensor_msgs.msg import CameraInfo, Image

PKG = rospkg.RosPack().get_path("considerate")
MAPS = os.path.join(PKG, "maps")
CAMERAS = {  # topic prefix: (frame id, encodings)
    "/camera/front": ("CameraTop_optical_frame", ("rgb8",)),
    "/camera/bottom": ("CameraBottom_optical_frame", ("rgb8",)),
    "/camera/depth": ("CameraDepth_optical_frame", ("16UC1", "32FC1")),
}


def load(name):
    with open(os.path.join(MAPS, name)) as f:
        return yaml.safe_load(f)


def inside(poly, x, y):
    c = False
    for i in range(len(poly)):
        (ax, ay), (bx, by) = poly[i], poly[i - 1]
        if (ay > y) != (by > y) and x < (bx - ax) * (y - ay) / (by - ay) + ax:
            c = not c
    return c


class Recorder:
    def __init__(self, topic, kind):
        self.items, self.lock = [], threading.Lock()
        self.sub = rospy.Subscriber(topic, kind, self.add, queue_size=100)

    def add(self, m):
        with self.lock:
            self.items.append((time.monotonic(), m))

    def all(self):
        with self.lock:
            return list(self.items)


def wait(cond, timeout, what):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return
        time.sleep(0.2)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


class VisionSim(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("vision_sim_check")
        cls.t0 = time.monotonic()
        cls.folder = tempfile.mkdtemp(prefix="vision-sim-check-")
        cls.log = open(os.path.join(cls.folder, "verbal_perception.log"), "w")
        cls.verbal = subprocess.Popen(
            [os.path.join(PKG, "bin", "verbal_perception"), "__name:=verbal_perception",
             "_people:=" + os.path.join(cls.folder, "people.yaml"),
             "_initial_people:=" + os.path.join(MAPS, "household_people.yaml"),
             "_graph:=" + os.path.join(MAPS, "household_graph.yaml"),
             "_id_file:=" + os.path.join(cls.folder, "verbal_next_id")],
            stdout=cls.log, stderr=subprocess.STDOUT)
        name = rospy.get_param("~person")
        cls.person = [p for p in load("household_people_sim.yaml")["people"] if p["name"] == name][0]
        cls.seed = [h for h in load("household_people.yaml")["people"] if h["name"] == name][0]
        # Where she is: the room whose polygon holds her and its nearest graph node, computed here.
        nodes = {n["id"]: (n["x"], n["y"]) for n in load("household_graph.yaml")["nodes"]}
        x, y = cls.person["x"], cls.person["y"]
        room = [r for r in load("household_rooms.yaml")["rooms"] if inside(r["polygon"], x, y)][0]
        cls.room = room["name"]
        cls.node = min(room["nodes"], key=lambda n: math.hypot(nodes[n][0] - x, nodes[n][1] - y))
        cls.images = {t: Recorder(t + "/image_raw", Image) for t in CAMERAS}
        cls.infos = {t: Recorder(t + "/camera_info", CameraInfo) for t in CAMERAS}
        cls.people = Recorder("/considerate/vision/people", PersonPercepts)
        rospy.wait_for_service("/considerate/list_humans", timeout=30)
        cls.list_humans = rospy.ServiceProxy("/considerate/list_humans", ListHumans)

    @classmethod
    def tearDownClass(cls):
        cls.verbal.terminate()
        try:
            cls.verbal.wait(10)
        except subprocess.TimeoutExpired:
            cls.verbal.kill()
        cls.log.close()
        print("vision_sim_check: %.1f s from start to the end of the checks" % (time.monotonic() - cls.t0))
        if os.environ.get("KEEP_VISION_CHECK"):
            print("vision_sim_check: logs kept in", cls.folder)
        else:
            shutil.rmtree(cls.folder, ignore_errors=True)

    def recognised(self):
        """(error, percept) of the first percepts naming the person, localized near her."""
        x, y = self.person["x"], self.person["y"]
        for _, m in self.people.all():
            for p in m.people:
                if p.name == self.person["name"] and p.localized:
                    return math.hypot(p.position.x - x, p.position.y - y), p, m
        return None

    def test_1_camera_topics(self):
        wait(lambda: all(len(r.all()) >= 8 for r in self.images.values()), 40, "8 frames of each camera")
        stamps = {}
        for topic, (frame, encodings) in CAMERAS.items():
            got = self.images[topic].all()
            m = got[-1][1]
            self.assertEqual((m.width, m.height), (320, 240), topic)
            self.assertIn(m.encoding, encodings, topic)
            self.assertEqual(m.header.frame_id, frame, topic)
            self.assertEqual(len(m.data), m.step * m.height)
            info = self.infos[topic].all()[-1][1]
            self.assertEqual(info.header.frame_id, frame)
            self.assertEqual((info.width, info.height), (320, 240))
            fx, cx, fy, cy = info.K[0], info.K[2], info.K[4], info.K[5]
            hfov = math.degrees(2 * math.atan(cx / fx))
            self.assertAlmostEqual(hfov, 58.0 if topic == "/camera/depth" else 57.2, places=3)
            self.assertAlmostEqual(cx, 160.0)
            self.assertAlmostEqual(cy, 120.0)
            stamps[topic] = {s.header.stamp for _, s in got}
            # ~camera_rate (2 Hz) of wall clock, give or take a frame.
            t = [w for w, _ in got[-8:]]
            rate = (len(t) - 1) / (t[-1] - t[0])
            self.assertGreater(rate, 1.5, topic)
            self.assertLess(rate, 2.5, topic)
        # One stamp for the three images of a frame.
        common = stamps["/camera/front"] & stamps["/camera/bottom"] & stamps["/camera/depth"]
        self.assertGreaterEqual(len(common), 6)
        # The depth image sees the room: most pixels have a reading, in metres 0.4..8.
        d = self.images["/camera/depth"].all()[-1][1]
        if d.encoding == "16UC1":
            vals = [d.data[i] | (d.data[i + 1] << 8) for i in range(0, len(d.data), 2)]
            ok = sum(1 for v in vals if 400 <= v <= 8000)
            self.assertGreater(ok, 0.9 * len(vals))

    def test_2_person_localized_and_recognised(self):
        wait(lambda: self.recognised() is not None, 60, "%s named on /considerate/vision/people" % self.person["name"])
        err, p, m = self.recognised()
        print("vision_sim_check: %s at (%.3f, %.3f), %.3f m from (%.2f, %.2f), %s node %d, colour metric %.1f, %.1f s after start"
              % (p.name, p.position.x, p.position.y, err, self.person["x"], self.person["y"], p.room, p.location,
                 p.identity_distance, time.monotonic() - self.t0))
        self.assertLess(err, 0.3, "localization error %.3f m" % err)
        self.assertEqual(m.header.frame_id, "map")
        self.assertEqual(p.room, self.room)
        self.assertEqual(p.location, self.node)
        self.assertGreaterEqual(p.identity_distance, 0.0)
        self.assertLess(p.identity_distance, 200.0)
        self.assertEqual(len(p.shirt_color), 9)
        self.assertEqual(p.activity, "standing")
        # Nobody is given a wrong name: every named, localized percept stands where the YAML puts that name.
        where = {q["name"]: (q["x"], q["y"]) for q in load("household_people_sim.yaml")["people"]}
        for _, msg in self.people.all():
            for q in msg.people:
                if q.name and q.localized:
                    self.assertIn(q.name, where)
                    wx, wy = where[q.name]
                    self.assertLess(math.hypot(q.position.x - wx, q.position.y - wy), 0.5,
                                    "%s seen at (%.2f, %.2f)" % (q.name, q.position.x, q.position.y))

    def test_3_database_gets_the_location(self):
        self.assertNotEqual(self.seed.get("location"), self.node, "the seed must have her elsewhere for this test")

        def location():
            r = self.list_humans()
            return [h.location for h in r.people if h.name == self.person["name"]][0]
        wait(lambda: location() == self.node, 30, "%s at node %d in the Human database" % (self.person["name"], self.node))
        r = self.list_humans()
        i = [h.name for h in r.people].index(self.person["name"])
        self.assertEqual(r.activities[i], "standing")
        self.assertIsNone(self.verbal.poll(), "verbal_perception died")

    def test_4_localized_where_the_robot_saw_her_while_it_turns(self):
        """The robot sways about its start heading (up to 0.7 rad/s) while she stays in view:
        each frame must place her where the cameras saw her from, i.e. the camera pose at
        the image's stamp, not the newer one when the frame is processed."""
        pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        x, y = self.person["x"], self.person["y"]
        start = len(self.people.all())
        t0 = time.monotonic()
        rate = rospy.Rate(20)
        while time.monotonic() - t0 < 12.0 and not rospy.is_shutdown():
            t = time.monotonic() - t0
            pub.publish(Twist(angular=Vector3(z=0.7 * math.sin(2 * math.pi * t / 2.5))))
            rate.sleep()
        for _ in range(5):
            pub.publish(Twist())
            rate.sleep()
        errors = [math.hypot(p.position.x - x, p.position.y - y)
                  for _, m in self.people.all()[start:] for p in m.people
                  if p.name == self.person["name"] and p.localized]
        print("vision_sim_check: while turning, %d sightings, error mean %.3f m, max %.3f m"
              % (len(errors), sum(errors) / max(1, len(errors)), max(errors or [0.0])))
        self.assertGreaterEqual(len(errors), 6, "she was seen too rarely while the robot turned")
        self.assertLess(sum(errors) / len(errors), 0.12)
        self.assertLess(max(errors), 0.25)


if __name__ == "__main__":
    rostest.rosrun("considerate", "vision_sim_check", VisionSim)
