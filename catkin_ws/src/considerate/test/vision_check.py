#!/usr/bin/python3
"""Rostest: labelled photos as a rosbag of Pepper camera frames, played through vision_perception.

Builds two bags (test/vision_bag.py) in a temporary folder and plays them with `rosbag play
--clock` into a real vision_perception (the real ONNX models) and a real verbal_perception (the
Human database on a fresh copy of maps/household_people.yaml). Between the bags a person is
enrolled (Algorithm 3-1's Initialization) and given a schedule; the second bag must then
recognise her, localize her in the living room, write that to the database, and remind her of
her schedule exactly once on /instructions, sending it again until this test (standing in for
the task planner) acknowledges it on /considerate/accepted. Bad frames (wrong encoding, mismatched sizes, missing depth, stale) are skipped and
counted, and the node stays up.
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import rospkg
import rospy
import rostest
from considerate_msgs.msg import BoundingBoxes, PersonPercepts, Skeletons, VisionStatus
from considerate_msgs.msg import Instruction
from considerate_msgs.srv import EnrolPerson, ListHumans, RegisterHuman, RegisterHumanRequest
from sensor_msgs.msg import Image

PKG = rospkg.RosPack().get_path("considerate")
sys.path.insert(0, os.path.join(PKG, "test"))
import vision_bag  # noqa: E402
from planner_common import Recorder, wait_until  # noqa: E402


def iou(a, b):
    w = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    h = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    u = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - w * h
    return w * h / u if u > 0 else 0.0


class VisionBag(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        try:
            cls.set_up()
        except BaseException:
            cls.tearDownClass()  # unittest skips it when setUpClass fails: stop the nodes
            raise

    @classmethod
    def set_up(cls):
        rospy.init_node("vision_check")
        cls.folder = tempfile.mkdtemp(prefix="vision-check-")
        cls.logs, cls.procs = [], []
        db = os.path.join(cls.folder, "people.yaml")
        cls.procs = []
        cls.procs += [
            cls.start("verbal_perception", ["_people:=" + db,
                                            "_initial_people:=" + os.path.join(PKG, "maps", "household_people.yaml"),
                                            "_graph:=" + os.path.join(PKG, "maps", "household_graph.yaml"),
                                            "_id_file:=" + os.path.join(cls.folder, "verbal_next_id")]),
            cls.start("vision_perception", ["_rooms:=" + os.path.join(PKG, "maps", "household_rooms.yaml"),
                                            "_graph:=" + os.path.join(PKG, "maps", "household_graph.yaml"),
                                            "_time_of_day:=14:10", "_stable_frames:=2",
                                            "_id_file:=" + os.path.join(cls.folder, "vision_next_id")]),
        ]
        # The task planner's side of /instructions: the first copy of each instruction goes
        # unanswered (a lost acknowledgement), the second is accepted.
        cls.received = []
        cls.accepted_pub = rospy.Publisher("/considerate/accepted", Instruction, queue_size=10)
        cls.instr_sub = rospy.Subscriber("/instructions", Instruction, cls.on_instruction, queue_size=100)
        cls.status = Recorder("/considerate/vision/status", VisionStatus)
        cls.people = Recorder("/considerate/vision/people", PersonPercepts)
        cls.skeletons = Recorder("/considerate/vision/skeletons", Skeletons)
        cls.boxes = Recorder("/considerate/vision/detections", BoundingBoxes)
        cls.image = Recorder("/considerate/vision/image", Image)
        wait_until(lambda: any(s.seeing for s in cls.status.get()), 60, "vision_perception to load its models", poll=0.1)
        rospy.wait_for_service("/considerate/list_humans", timeout=30)

        truth = vision_bag.load_truth()
        folder = os.path.join(vision_bag.models_dir(), "eval_images")
        frame = lambda name: vision_bag.Frame(truth[name], os.path.join(folder, name))
        cls.person, bus, group, coffee = (frame(n) for n in ("darknet_person.jpg", "ultralytics_bus.jpg",
                                                             "faceapi_sample1.jpg", "skimage_coffee.png"))
        part_a = [(cls.person, None)] * 4
        part_b = ([(bus, None)] * 3 + [(group, None)] * 3 +
                  [(cls.person, bad) for bad in ("encoding", "sizes", "no_depth", "stale")] +
                  [(coffee, None)] * 2 + [(cls.person, None)] * 5)
        cls.bag_a, cls.bag_b = os.path.join(cls.folder, "a.bag"), os.path.join(cls.folder, "b.bag")
        cls.written_a = vision_bag.build(cls.bag_a, part_a, start=10.0)
        cls.written_b = vision_bag.build(cls.bag_b, part_b, start=10.0 + 0.5 * len(part_a) + 1.0)
        cls.bad_frames = sum(1 for _, _, bad in cls.written_b if bad)

        cls.play(cls.bag_a)
        wait_until(lambda: len(cls.people.get()) >= 3, 30, "percepts of the first bag", poll=0.1)
        enrol = rospy.ServiceProxy("/considerate/vision/enrol", EnrolPerson)
        cls.enrolled = enrol(name="Frida", device_address="10.0.0.99", gender=False, age=30)
        # Give her a schedule: 14:00 nap (the node's clock says 14:10).
        humans = rospy.ServiceProxy("/considerate/list_humans", ListHumans)()
        frida = [h for h in humans.people if h.name == "Frida"]
        if frida:
            h = frida[0]
            h.schedules = ["14:00 nap"]
            rospy.ServiceProxy("/considerate/register_human", RegisterHuman)(
                RegisterHumanRequest(human=h, room=RegisterHumanRequest.ROOM_UNKNOWN, activity=""))
        time.sleep(6.0)  # the vision node refreshes its copy of the database every 5 s
        cls.people_before_b = len(cls.people.get())
        cls.status_before_b = len(cls.status.get())
        cls.play(cls.bag_b)
        time.sleep(3.0)

    @classmethod
    def start(cls, name, args):
        log = open(os.path.join(cls.folder, name + ".log"), "w")
        cls.logs.append(log)
        return subprocess.Popen([os.path.join(PKG, "bin", name), "__name:=" + name] + args,
                                stdout=log, stderr=subprocess.STDOUT)

    @classmethod
    def play(cls, bag):
        out = subprocess.run(["rosbag", "play", "--clock", "-q", bag], capture_output=True, text=True, timeout=120)
        if out.returncode != 0:
            raise AssertionError("rosbag play %s: %s" % (bag, out.stderr))

    @classmethod
    def on_instruction(cls, m):
        cls.received.append(m)
        if sum(1 for x in cls.received if x.id == m.id) == 2:
            m.state = Instruction.PENDING
            cls.accepted_pub.publish(m)

    @classmethod
    def tearDownClass(cls):
        for p in getattr(cls, "procs", []):
            p.terminate()
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
        for log in getattr(cls, "logs", []):
            log.close()
        if os.environ.get("KEEP_VISION_CHECK"):
            print("vision_check: logs and bags kept in", cls.folder)
        else:
            shutil.rmtree(cls.folder, ignore_errors=True)

    def matched(self, msgs, person):
        best = None
        for m in msgs:
            for p in m.people:
                b = p.box
                v = iou([b.xmin, b.ymin, b.xmax, b.ymax], person["box"])
                if v >= 0.5 and (best is None or v > best[0]):
                    best = (v, p)
        return best[1] if best else None

    def test_01_the_node_sees_and_skips_bad_frames(self):
        last = self.status.get()[-1]
        self.assertTrue(last.seeing, last.reason)
        good = len(self.written_a) + sum(1 for _, _, bad in self.written_b if not bad)
        self.assertGreaterEqual(last.frames, good - 2, "frames processed of %d good ones" % good)
        self.assertGreaterEqual(last.skipped, self.bad_frames, "each bad frame is skipped and counted")
        reasons = " | ".join(sorted({s.reason for s in self.status.get() if s.reason}))
        for word in ("yuv422", "mismatched sizes", "depth image", "stale"):
            self.assertIn(word, reasons)
        self.assertGreater(last.fps, 0.0)
        self.assertGreater(last.detect_ms, 0.0)
        for p in self.procs:
            self.assertIsNone(p.poll(), "a node died")

    def test_02_localization_identity_and_activity(self):
        expected = self.person.people[0]
        msgs_a = self.people.get()[:self.people_before_b]
        msgs_b = self.people.get()[self.people_before_b:]
        for msgs, name in ((msgs_a, ""), (msgs_b[-4:], "Frida")):
            p = self.matched(msgs, expected)
            self.assertIsNotNone(p, "the person of darknet_person.jpg is detected")
            self.assertTrue(p.localized)
            ex, ey = expected["expected"]
            err = math.hypot(p.position.x - ex, p.position.y - ey)
            self.assertLess(err, 0.25, "localization error %.3f m" % err)
            self.assertEqual(p.room, "living_room")
            self.assertIn(p.location, (4, 8))
            self.assertEqual(p.activity, "standing")
            self.assertEqual(len(p.activity_probabilities), 12)
            self.assertEqual(len(p.shirt_color), 9)
            if name:
                self.assertEqual(p.name, name, "recognised after enrolment")
                self.assertLess(p.identity_distance, 200.0)
        self.assertTrue(self.enrolled.ok, self.enrolled.reason)
        self.assertEqual(len(self.enrolled.shirt_color), 9)
        # Before enrolment she was unknown.
        self.assertTrue(all(p.name == "" for m in msgs_a for p in m.people))

    def test_03_other_photos(self):
        bus = vision_bag.Frame(vision_bag.load_truth()["ultralytics_bus.jpg"],
                               os.path.join(vision_bag.models_dir(), "eval_images", "ultralytics_bus.jpg"))
        msgs = self.people.get()[self.people_before_b:]
        found = [self.matched(msgs, p) for p in bus.people]
        self.assertGreaterEqual(sum(f is not None for f in found), 2, "people of the bus photo")
        errors = [math.hypot(f.position.x - p["expected"][0], f.position.y - p["expected"][1])
                  for f, p in zip(found, bus.people) if f is not None and f.localized and p["expected"]]
        self.assertTrue(errors)
        self.assertLess(sorted(errors)[len(errors) // 2], 0.3, "median localization error %s" % errors)
        # The coffee photo has no person: some frames with no people at all.
        self.assertTrue(any(len(m.people) == 0 for m in msgs))
        sk = self.skeletons.get()
        self.assertTrue(sk)
        for m in sk:
            for s in m.skeletons:
                self.assertEqual((len(s.x), len(s.y), len(s.score)), (18, 18, 18))
        boxes = self.boxes.get()
        self.assertTrue(any(b.Class == "person" and 0 < b.probability <= 1 for m in boxes for b in m.bounding_boxes))
        img = self.image.get()[-1]
        self.assertEqual((img.width, img.height, img.encoding), (320, 480, "rgb8"))

    def test_04_database_and_self_generated_reminder(self):
        humans = rospy.ServiceProxy("/considerate/list_humans", ListHumans)()
        i = [h.name for h in humans.people].index("Frida")
        self.assertIn(humans.people[i].location, (4, 8))
        self.assertEqual(humans.activities[i], "standing")
        wait_until(lambda: len([x for x in self.received if x.function == "remind"]) >= 2, 20,
                   "the unanswered reminder to be sent again", poll=0.1)
        time.sleep(4.0)  # accepted now: no more copies
        reminders = [x for x in self.received if x.function == "remind"]
        self.assertEqual(len({x.id for x in reminders}), 1, "one reminder, rate-limited: %s" % reminders)
        self.assertEqual(len(reminders), 2, "sent, re-sent without an answer, then accepted")
        r = reminders[0]
        self.assertEqual((r.target, r.type, r.gamma, r.beta, r.source), ("Frida", r.TYPE_ROBOT, 1.0, 0.9, "robot"))
        self.assertGreaterEqual(r.id, 1000000000)
        self.assertIn(r.destination, (4, 8))
        self.assertIn("nap", r.status)


    def test_05_without_the_database_and_shutdown(self):
        """verbal_perception gone: frames still flow at the bag's rate; SIGINT ends the node."""
        verbal, vision = self.procs
        verbal.terminate()
        verbal.wait(10)
        before = self.status.get()[-1].frames
        bag = os.path.join(self.folder, "c.bag")
        last_t = self.written_b[-1][0]
        vision_bag.build(bag, [(self.person, None)] * 6, start=last_t + 1.0)
        self.play(bag)
        wait_until(lambda: self.status.get()[-1].frames >= before + 5, 15, "frames without verbal_perception", poll=0.1)
        vision.send_signal(2)  # SIGINT, as roslaunch stops a node
        try:
            vision.wait(10)
        except subprocess.TimeoutExpired:
            self.fail("vision_perception did not exit within 10 s of SIGINT")

if __name__ == "__main__":
    rostest.rosrun("considerate", "vision_check", VisionBag)
