#!/usr/bin/python3
"""rostest node for test/verbal_come.test: people's sentences on /speech, through
verbal_perception, the task planner and our navigation in the lockstep simulator.

1. "Could you come to the kitchen, please?" (Alex): one go_to instruction for the kitchen
   (node 7, neutral class), a reply naming the kitchen; the planner drives there and
   completes it, and the simulated robot stands at the kitchen node.
2. "go there" (Bob): no instruction; a clarifying question (SpeechResult.asking, a reply
   that asks where and lists the places). Bob's next sentence "the dining room" answers
   it: a go_to instruction for the dining room (node 5), driven to and completed.
3. "What time is it?" (Carol): answered at once from ~clock_start (10:00 at ROS time 0),
   nothing to drive to."""
import math
import re
import threading
import time
import unittest

import rospy
import rostest
import yaml
from considerate_msgs.msg import Instruction, SpeechResult, SpokenText
from nav_msgs.msg import Odometry

from planner_common import GRAPH, Recorder, connected, wait_until

ALEX, BOB, CAROL = "10.0.0.11", "10.0.0.12", "10.0.0.13"
NODES = {n["id"]: (n["x"], n["y"]) for n in yaml.safe_load(open(GRAPH))["nodes"]}
# Wall-clock bounds only: the simulated clock steps as fast as the stack answers.
ANSWER_S = 30.0
DRIVE_S = 240.0


class VerbalCome(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("verbal_come_check")
        cls.results = Recorder("/considerate/verbal/result", SpeechResult)
        cls.instructions = Recorder("/instructions", Instruction)
        cls.completed = Recorder("/considerate/completed", Instruction)
        cls.pose, cls.lock = None, threading.Lock()
        rospy.Subscriber("/base_pose_ground_truth", Odometry, cls._truth)
        cls.speech = rospy.Publisher("/speech", SpokenText, queue_size=10)
        connected([cls.results, cls.instructions, cls.completed], 60)
        wait_until(lambda: cls.speech.get_num_connections() > 0, 60, "verbal_perception listens on /speech")

    @classmethod
    def _truth(cls, m):
        with cls.lock:
            cls.pose = (m.pose.pose.position.x, m.pose.pose.position.y)

    def say(self, device, text):
        """Publish one sentence; its SpeechResult and the instructions it announced."""
        before = len(self.results.get())
        m = SpokenText()
        m.device_address, m.text = device, text
        self.speech.publish(m)
        wait_until(lambda: len(self.results.get()) > before, ANSWER_S, "an answer to %r" % text)
        r = self.results.get()[before]
        self.assertTrue(r.accepted, r.reason)
        wait_until(lambda: all(any(i.id == k for i in self.instructions.get()) for k in r.instruction_ids),
                   ANSWER_S, "the instructions of %r on /instructions" % text)
        return r, [i for k in r.instruction_ids for i in self.instructions.get() if i.id == k]

    def driven(self, x, node):
        """Wait until instruction x is completed; the robot is then at `node`."""
        wait_until(lambda: any(c.id == x.id and c.state == Instruction.DONE for c in self.completed.get()),
                   DRIVE_S, "instruction #%d (%s @%d) completed" % (x.id, x.function, x.destination))
        with self.lock:
            px, py = self.pose
        nx, ny = NODES[node]
        self.assertLess(math.hypot(px - nx, py - ny), 0.6, "the robot stands at node %d" % node)

    def test_1_come_to_a_room_is_driven_to_completion(self):
        r, xs = self.say(ALEX, "Could you come to the kitchen, please?")
        self.assertEqual([(x.function, x.destination, x.gamma, x.beta) for x in xs], [("go_to", 7, 3.0, 0.94)])
        self.assertFalse(r.asking)
        self.assertIn("kitchen", r.reply)
        self.driven(xs[0], 7)

    def test_2_a_clarifying_question_is_answered_in_the_next_sentence(self):
        r, xs = self.say(BOB, "go there")
        self.assertEqual(xs, [])
        self.assertTrue(r.asking, r.reply)
        self.assertTrue(r.reply.startswith("Where should I go, Bob?"), r.reply)
        self.assertIn("the dining room", r.reply)
        r, xs = self.say(BOB, "the dining room")
        self.assertFalse(r.asking, r.reply)
        self.assertEqual([(x.function, x.destination, x.source) for x in xs], [("go_to", 5, "Bob")])
        self.driven(xs[0], 5)

    def test_3_a_question_is_answered_at_once(self):
        r, xs = self.say(CAROL, "What time is it?")
        self.assertEqual(xs, [])
        self.assertEqual(list(r.answered), ["tell_time"])
        # 10:00 at ROS time 0; the test runs within the first simulated hour.
        self.assertRegex(r.reply, r"^It is 10:[0-5][0-9]\.$")


if __name__ == "__main__":
    rostest.rosrun("considerate", "verbal_come", VerbalCome)
