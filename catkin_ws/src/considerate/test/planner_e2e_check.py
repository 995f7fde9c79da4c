#!/usr/bin/python3
"""rostest node for test/planner_e2e.test: ten random instructions, one chain, arriving
over (simulated) time, are published on /instructions. All must be completed, in the order
the planning core plans for the same inputs (`considerate plan`), with the earned reward
within 10 % of the core's simulated reward."""
import json
import os
import random
import subprocess
import tempfile
import unittest

import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatusArray
from considerate_msgs.msg import Instruction

from planner_common import GRAPH, PRIORITIES, REPO, Recorder, connected, instruction, wait_until

SPEED = 0.35
START_NODE = 2


def scenario(seed):
    rng = random.Random(seed)
    nodes = [n["id"] for n in yaml.safe_load(open(GRAPH))["nodes"]]
    t, out = 0.0, []
    for k in range(1, 11):
        if k > 1:
            t += round(rng.expovariate(1 / 12.0), 1)
        prio = rng.choice(sorted(PRIORITIES))
        prev = 3 if k == 6 else Instruction.NONE
        out.append(dict(id=k, destination=rng.choice(nodes), priority=prio, duration=float(rng.randint(3, 12)),
                        previous_id=prev, start=t))
    return out


def core_plan(items):
    graph = yaml.safe_load(open(GRAPH))
    doc = {"graph": graph, "robot": {"start_node": START_NODE, "speed": SPEED}, "instructions": []}
    for it in items:
        g, b = PRIORITIES[it["priority"]]
        doc["instructions"].append({"id": it["id"], "previous_id": None if it["previous_id"] < 0 else it["previous_id"],
                                    "gamma": g, "beta": b, "start_time": it["start"], "duration": it["duration"],
                                    "destination": it["destination"]})
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        yaml.safe_dump(doc, f)
    binary = os.path.join(REPO, "target", "debug", "considerate")
    out = subprocess.run([binary, "plan", "--scenario", f.name, "--json"], check=True, capture_output=True, text=True)
    os.unlink(f.name)
    return json.loads(out.stdout)


class PlannerEndToEnd(unittest.TestCase):
    def test_ten_dynamic_instructions_with_a_chain(self):
        rospy.init_node("planner_e2e_check")
        done = Recorder("/considerate/completed", Instruction)
        pub = rospy.Publisher("/instructions", Instruction, queue_size=100)
        wait_until(lambda: pub.get_num_connections() > 0, 30, "the planner to subscribe")
        connected([done])
        # the day starts with the navigation up (on the 10x clock a late move_base costs minutes)
        rospy.wait_for_message("/move_base/status", GoalStatusArray, timeout=60)
        items = scenario(int(rospy.get_param("~seed", 7)))
        t0 = rospy.get_time() + 1.0
        for it in items:
            while rospy.get_time() < t0 + it["start"]:
                rospy.sleep(0.01)
            pub.publish(instruction(it["id"], it["destination"], it["priority"], it["duration"], it["previous_id"],
                                    start_time=t0 + it["start"]))
        wait_until(lambda: len(done.get()) == 10, 240, "all ten instructions to complete")
        got = done.get()
        order = [m.id for m in got]
        self.assertEqual(sorted(order), list(range(1, 11)), "each exactly once")
        at = {m.id: m.completed_at for m in got}
        self.assertLess(at[3], at[6], "the chain is honoured")
        core = core_plan(items)
        rospy.loginfo("e2e: ROS order %s reward %.4f; core order %s reward %.4f", order, sum(m.reward for m in got),
                      core["order"], core["total_reward"])
        self.assertEqual(order, core["order"], "completion order equals the core's plan")
        reward = sum(m.reward for m in got)
        self.assertLess(abs(reward - core["total_reward"]), 0.10 * core["total_reward"])


if __name__ == "__main__":
    rostest.rosrun("considerate", "planner_e2e", PlannerEndToEnd)
