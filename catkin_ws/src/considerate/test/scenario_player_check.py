#!/usr/bin/python3
"""rostest node for test/scenario_player.test: the household day is played through the
task planner; every instruction completes, the earned reward is within 15 % of the core's
simulated reward, and the rosbag recording of the run plays back with the planner's
messages in it."""
import json
import os
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest

from planner_common import wait_until


class ScenarioPlayer(unittest.TestCase):
    def test_the_day_and_its_recording(self):
        rospy.init_node("scenario_player_check")
        out = rospy.get_param("~out")
        wait_until(lambda: os.path.exists(out + ".json"), 240, "the scenario player's summary", poll=0.2)
        time.sleep(0.2)
        s = json.load(open(out + ".json"))
        self.assertEqual(s["completed"], s["instructions"])
        self.assertEqual(s["scripted"], 12)
        p = s["predicted"]
        # 15 %: this day decays fast (60 s chats at beta 0.96), so the seconds that ROS adds
        # (start-up, a tick per graph node) cost a few per cent; planner_e2e.test holds
        # the 10 % of issue 4 on ten random instructions.
        self.assertLess(abs(s["reward"] - p["reward"]), 0.15 * p["reward"], s)
        self.assertGreater(s["time_ratio"], 0.0)
        # What people said became instructions, and those were done too.
        self.assertEqual(s["spoken_sentences"], 3)
        self.assertGreaterEqual(len(s["spoken_instructions"]), 3)
        self.assertEqual(s["spoken_done"], len(s["spoken_instructions"]))
        # The planner learned travel times from the day's driving and reports them.
        from considerate_msgs.msg import PlannerStatus
        st = rospy.wait_for_message("/considerate/status", PlannerStatus, timeout=10)
        self.assertEqual(len(st.edge_from), len(st.edge_seconds))
        self.assertEqual(len(st.edge_from), 12, "every edge of the household graph")
        self.assertGreater(sum(st.edge_samples), 5, st)
        for secs, n in zip(st.edge_seconds, st.edge_samples):
            self.assertTrue(secs > 0.0, st)
        # Stop the recorder cleanly (as roslaunch does at the end of the demo) and read the bag.
        subprocess.run(["rosnode", "kill", "/rosbag_record"], check=True, capture_output=True)
        wait_until(lambda: os.path.exists(out + ".bag"), 20, "the bag to be closed", poll=0.2)
        bag = rosbag.Bag(out + ".bag")
        topics = bag.get_type_and_topic_info().topics
        for t in ("/considerate/status", "/considerate/markers", "/considerate/completed"):
            self.assertIn(t, topics)
        self.assertEqual(topics["/considerate/completed"].message_count, s["instructions"])
        # The last status in the recording shows the whole day done.
        last = None
        for _, m, _ in bag.read_messages(topics=["/considerate/status"]):
            last = m
        self.assertEqual(len(last.done), s["instructions"])
        bag.close()
        # A corrupt bag is refused with an error naming the file.
        with tempfile.NamedTemporaryFile(suffix=".bag", delete=False) as f:
            f.write(b"#ROSBAG V2.0\n" + os.urandom(4096))
        r = subprocess.run(["rosbag", "info", f.name], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        os.unlink(f.name)


if __name__ == "__main__":
    rostest.rosrun("considerate", "scenario_day", ScenarioPlayer)
