#!/usr/bin/python3
"""rostest node for test/planner_peer.test: a Python client drives the task planner
through its services, the planner drives a move_base served by Debian's python3-actionlib,
and the results come back on the planner's topics."""
import unittest

import rospy
import rostest
from considerate_msgs.msg import Instruction, PlannerStatus
from std_msgs.msg import String

from planner_common import Recorder, connected, instruction, services, wait_until


class PlannerPeer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("planner_peer_check")
        cls.add, cls.cancel, cls.list = services()
        cls.completed = Recorder("/considerate/completed", Instruction)
        cls.say = Recorder("/considerate/say", String)
        cls.status = Recorder("/considerate/status", PlannerStatus)
        connected([cls.completed, cls.say, cls.status])

    def test_1_bad_instructions_are_rejected_with_reasons(self):
        self.assertTrue(self.add(instruction(1, 4, duration=2.0)).accepted)
        cases = [
            (instruction(1, 3), "duplicate id 1"),
            (instruction(2, 42), "unknown node id 42"),
            (instruction(3, 4, previous_id=77), "unknown instruction id 77"),
            (instruction(-4, 4), "instruction.id"),
        ]
        nan = instruction(5, 4)
        nan.gamma = float("nan")
        cases.append((nan, "instruction.gamma"))
        neg = instruction(6, 4)
        neg.gamma = -1.0
        cases.append((neg, "instruction.gamma"))
        for beta in (1.0, 0.0, 1.5):
            b = instruction(7, 4)
            b.beta = beta
            cases.append((b, "instruction.beta"))
        dur = instruction(8, 4, duration=-3.0)
        cases.append((dur, "instruction.duration"))
        for m, want in cases:
            r = self.add(m)
            self.assertFalse(r.accepted, "accepted %s" % m)
            self.assertIn(want, r.reason)
        wait_until(lambda: self.status.get() and "rejected" in self.status.get()[-1].last_error, 20,
                   "the status to report the last rejection")
        wait_until(lambda: any(c.id == 1 for c in self.completed.get()), 60, "instruction 1 to complete")

    def test_2_chains_complete_in_order_and_cancel_cascades(self):
        # The caregiver asks to check Bob's status: check Bob, then report to the caregiver.
        self.assertTrue(self.add(instruction(10, 4, function="check_status", source="carol", target="bob")).accepted)
        self.assertTrue(self.add(instruction(11, 8, previous_id=10, function="report", source="carol", target="carol")).accepted)
        self.assertTrue(self.add(instruction(12, 0, priority="self_generated", function="remind")).accepted)
        self.assertTrue(self.add(instruction(13, 0, previous_id=12, priority="self_generated", function="remind")).accepted)
        r = self.cancel(12, "changed plans")
        self.assertTrue(r.cancelled, r.reason)
        self.assertFalse(self.cancel(99, "").cancelled)
        wait_until(lambda: {10, 11} <= {c.id for c in self.completed.get()}, 120, "the chain to complete")
        done = {c.id: c for c in self.completed.get()}
        self.assertLessEqual(done[10].completed_at, done[11].completed_at - done[11].duration + 1e-6)
        for c in done.values():
            self.assertEqual(c.state, Instruction.DONE)
            self.assertAlmostEqual(c.reward, c.gamma * c.beta ** (c.completed_at - c.start_time), places=9)
        listed = {m.id: m for m in self.list(True).instructions}
        self.assertEqual(listed[12].state, Instruction.CANCELLED)
        self.assertEqual(listed[13].state, Instruction.CANCELLED)
        self.assertIn("12", listed[13].reason)
        self.assertNotIn(12, done)
        self.assertTrue(any("bob" in s.data.lower() for s in self.say.get()), [s.data for s in self.say.get()])
        wait_until(lambda: self.status.get() and 11 in self.status.get()[-1].done, 10, "the status to show 11 done")
        st = self.status.get()[-1]
        self.assertAlmostEqual(st.accumulated_reward, sum(c.reward for c in done.values()), places=6)
        self.assertGreater(st.navigation_time, 0.0)
        self.assertGreater(st.processing_time, 0.0)
        self.assertGreater(st.time_ratio, 0.0)
        self.assertEqual(st.planner, "best")


if __name__ == "__main__":
    rostest.rosrun("considerate", "planner_peer", PlannerPeer)
