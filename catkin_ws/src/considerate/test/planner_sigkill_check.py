#!/usr/bin/python3
"""rostest node for test/planner_sigkill.test: the task planner is killed with SIGKILL in
the middle of its work; roslaunch respawns it, it reloads its task buffer, and every
instruction is still completed exactly once; and the master has dropped the parameter
subscription the killed run left (it does when a node of the same name registers)."""
import subprocess
import time
import unittest

import rosgraph
import rospy
import rostest
from considerate_msgs.msg import Instruction

from master_probe import param_updates_to
from planner_common import Recorder, connected, instruction, services, wait_until


class PlannerSigkill(unittest.TestCase):
    def test_kill_mid_run(self):
        rospy.init_node("planner_sigkill_check")
        add, _, listing = services()
        done = Recorder("/considerate/completed", Instruction)
        connected([done])
        for k in range(1, 9):
            prev = k - 1 if k in (4, 7) else Instruction.NONE
            self.assertTrue(add(instruction(k, (k * 3) % 9, duration=4.0, previous_id=prev)).accepted)
        wait_until(lambda: len(done.get()) >= 2, 120, "two completions before the kill")
        killed_uri = rosgraph.Master(rospy.get_name()).lookupNode("/task_planner")
        killed = subprocess.run(["pkill", "-KILL", "-f", "__name:=task_planner"]).returncode
        self.assertEqual(killed, 0, "a task_planner process was found and killed")
        time.sleep(0.5)
        # It comes back (respawn) with its buffer and finishes the rest.
        add, _, listing = services(timeout=60)
        calls, ports = param_updates_to({"/task_planner": killed_uri})
        self.assertEqual(ports, 1, "the killed run's port is free to listen on")
        self.assertEqual(calls, [], "the killed run's parameter subscription is gone")

        def all_done():
            try:
                return all(m.state == Instruction.DONE for m in listing(True).instructions) and len(listing(True).instructions) == 8
            except rospy.ServiceException:
                return False

        wait_until(all_done, 180, "all eight to be done after the restart")
        ids = [m.id for m in done.get()]
        self.assertEqual(len(ids), len(set(ids)), "no instruction completed twice: %s" % ids)
        final = {m.id: m for m in listing(True).instructions}
        self.assertEqual(sorted(final), list(range(1, 9)))
        self.assertLess(final[3].completed_at, final[4].completed_at)
        self.assertLess(final[6].completed_at, final[7].completed_at)


if __name__ == "__main__":
    rostest.rosrun("considerate", "planner_sigkill", PlannerSigkill)
