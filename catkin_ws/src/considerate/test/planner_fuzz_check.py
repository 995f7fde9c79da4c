#!/usr/bin/python3
"""rostest node for test/planner_fuzz.test: 10,000 random and malformed instructions on
/instructions. The planner must not crash, must accept every valid one and reject every
invalid one with a reason on /considerate/rejected."""
import random
import unittest

import rospy
import rostest
from considerate_msgs.msg import Instruction

from planner_common import Recorder, answers_flow, instruction, services, wait_until

N = 10000
WINDOW = 6


def malformed(rng, m, valid_ids):
    """Break one field of m; returns what the reason must mention."""
    kind = rng.randrange(11)
    if kind == 0:
        m.gamma = float("nan"); return "gamma"
    if kind == 1:
        m.gamma = -rng.random() * 10; return "gamma"
    if kind == 2:
        m.beta = rng.choice([1.0, 0.0, -0.5, 1.7, float("nan"), float("inf")]); return "beta"
    if kind == 3:
        m.duration = -1 - rng.random() * 100; return "duration"
    if kind == 4:
        m.destination = rng.choice([9, 42, -3, 2 ** 31 - 1]); return "destination"
    if kind == 5:
        m.previous_id = 10 ** 8 + rng.randrange(1000); return "previous_id"
    if kind == 6 and valid_ids:
        m.id = rng.choice(valid_ids); return "duplicate"
    if kind == 7:
        m.type = rng.randrange(2, 256); return "type"
    if kind == 8:
        m.id = -rng.randrange(1, 1000); return "instruction.id"
    if kind == 9:
        m.start_time = rng.choice([float("nan"), -5.0, float("inf")]); return "start_time"
    m.previous_id = -rng.randrange(2, 100); return "previous_id"


class PlannerFuzz(unittest.TestCase):
    def test_ten_thousand_random_and_malformed(self):
        rospy.init_node("planner_fuzz_check")
        add, _, listing = services()
        rejected = Recorder("/considerate/rejected", Instruction)
        accepted = Recorder("/considerate/accepted", Instruction)
        pub = rospy.Publisher("/instructions", Instruction, queue_size=N)
        wait_until(lambda: pub.get_num_connections() > 0, 30, "the planner to subscribe")
        # Every answer must be seen: the window below waits on them.
        probes = answers_flow(add, accepted, rejected)
        rng = random.Random(2019)
        valid, invalid, renamed = [], {}, set()

        def unanswered(sent):
            """What went missing: a valid one the planner holds lost its answer, one it lacks was lost on the way in."""
            missing = sorted(set(valid) - {m.id for m in accepted.get()})
            held = {m.id for m in listing(True).instructions}
            refused = {m.id for m in rejected.get()}
            lost = [100000 + j for j in invalid if j < sent and 100000 + j not in refused and j not in renamed]
            return ("%d of %d sent answered (%d rejections of %d); valid ones unanswered: %s, of those the planner holds %s;"
                    " invalid ones unanswered: %s"
                    % (len(accepted.get()) + len(rejected.get()), sent, len(rejected.get()), len(invalid),
                       missing[:20], sorted(set(missing) & held)[:20], lost[:20]))
        for k in range(N):
            m = instruction(100000 + k, rng.randrange(9), rng.choice(["physical", "negative", "neutral", "positive", "self_generated"]),
                            duration=float(rng.randint(0, 30)))
            m.gamma *= 0.5 + rng.random()
            if valid and rng.random() < 0.1:
                m.previous_id = rng.choice(valid)
            if rng.random() < 0.7:
                invalid[k] = malformed(rng, m, valid)
                if m.id != 100000 + k:
                    renamed.add(k)
            else:
                valid.append(m.id)
            # At most WINDOW unanswered messages in flight: rosrust's TCP reader
            # keeps only 8 unread messages per connection and silently drops the
            # rest when its dispatcher thread is late (docs/ros.md), so an
            # unpaced burst would lose messages before the planner sees them.
            try:
                wait_until(lambda: k - len(accepted.items) - len(rejected.items) < WINDOW, 30, "answers to catch up")
            except AssertionError:
                self.fail(unanswered(k))
            pub.publish(m)

        try:
            wait_until(lambda: len(accepted.get()) + len(rejected.get()) >= N, 60, "an answer to every message")
        except AssertionError:
            self.fail(unanswered(N))
        got = rejected.get()
        self.assertEqual(len(got), len(invalid), "no valid one was rejected, no invalid one accepted")
        self.assertEqual(sorted(m.id for m in accepted.get()), sorted(valid))
        for r in got:
            self.assertEqual(r.state, Instruction.REJECTED)
            self.assertTrue(r.reason, "a reason is given")
        listed = {m.id for m in listing(True).instructions}
        self.assertEqual(listed, set(valid) | set(probes), "every valid one is in the buffer")
        # Still alive and answering.
        self.assertTrue(add(instruction(99, 4)).accepted)


if __name__ == "__main__":
    rostest.rosrun("considerate", "planner_fuzz", PlannerFuzz)
