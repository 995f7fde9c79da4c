#!/usr/bin/python3
"""rostest node for test/planner_ros.test: the task planner end to end through upstream
move_base (nav_backend:=ros) on the simulated household. Five instructions, one of them the
second half of a chain (check Bob's status in the living room, then report to the caregiver)
and one arriving while the robot is on its way, must all be completed, each once, the chain in
order, and every goal the planner sent must have reached its node (no collision)."""
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatusArray
from considerate_msgs.msg import Instruction

import nav_common
from planner_common import Recorder, connected, instruction, wait_until


class PlannerOnUpstream(unittest.TestCase):
    def test_a_short_day_through_upstream_move_base(self):
        rospy.init_node("planner_ros_check")
        nav = nav_common.Nav()
        done = Recorder("/considerate/completed", Instruction)
        pub = rospy.Publisher("/instructions", Instruction, queue_size=100)
        wait_until(lambda: pub.get_num_connections() > 0, 60, "the planner to subscribe")
        connected([done])
        rospy.wait_for_message("/move_base/status", GoalStatusArray, timeout=120)
        t0 = rospy.get_time()
        day = [
            instruction(1, 3, "negative", 10.0, start_time=t0, function="chat"),
            instruction(2, 4, "neutral", 10.0, start_time=t0, function="check_status", source="caregiver", target="bob"),
            instruction(3, 8, "neutral", 5.0, previous_id=2, start_time=t0, function="report", source="caregiver",
                        target="caregiver"),
            instruction(4, 1, "self_generated", 10.0, start_time=t0, function="play_music", source="robot",
                        target="dana"),
        ]
        for m in day:
            pub.publish(m)
        # one more while the robot drives
        nav.sleep_sim(20.0)
        pub.publish(instruction(5, 6, "positive", 10.0, start_time=rospy.get_time(), function="welcome",
                                source="guest", target="guest"))
        wait_until(lambda: len(done.get()) >= 5, 900, "all five instructions to complete", poll=0.5)
        got = done.get()
        order = [m.id for m in got]
        rospy.loginfo("planner_ros: completed %s, reward %.3f, %d collisions", order, sum(m.reward for m in got),
                      len(nav.collisions))
        self.assertEqual(sorted(order), [1, 2, 3, 4, 5], "each exactly once")
        self.assertLess(order.index(2), order.index(3), "the chain is honoured")
        self.assertEqual(nav.collisions, [])


if __name__ == "__main__":
    rostest.rosrun("considerate", "planner_ros_check", PlannerOnUpstream)
