#!/usr/bin/python3
"""rostest node for test/nav_behaviour.test: our localizer (amcl's interface) and navigator
(move_base's interface) on the simulated Pepper, through the ROS interfaces only:
Debian's python3-actionlib SimpleActionClient drives move_base (goal, feedback, result,
cancel), a new goal preempts the active one, bad goals (inside a wall, unknown frame, NaN,
invalid quaternion) are aborted with a reason while the node keeps running, an obstacle
dropped into the alley is driven around, ~make_plan and ~clear_costmaps answer, NaN on
cmd_vel is refused, and the localizer converges from a wrong initial pose and recovers from
a kidnap through global_localization. The tests run in name order on one robot."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from geometry_msgs.msg import PoseArray, PoseWithCovarianceStamped, Twist
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.srv import GetPlan, GetPlanRequest
from std_srvs.srv import Empty

import nav_common
from nav_common import goal, pose_stamped, ys_at

NODES = nav_common.graph_nodes()


def node_xy(name):
    for n, x, y in NODES.values():
        if n == name:
            return x, y
    raise KeyError(name)


class Behaviour(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("nav_behaviour_check")
        cls.nav = nav_common.Nav()
        cls.cmd_pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        cls.init_pub = rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=1, latch=True)
        cls.status = []
        rospy.Subscriber("/move_base/status", GoalStatusArray, lambda m: cls.status.append(m))

    def amcl_error(self, fresh=True):
        # /amcl_pose against ground truth; amcl publishes only when the filter runs (after
        # update_min_d / update_min_a of motion), so first ask for an update without motion
        # and wait for the estimate it publishes
        if fresh:
            before = self.nav.amcl
            rospy.ServiceProxy("/request_nomotion_update", Empty)()
            deadline = time.monotonic() + 10
            while self.nav.amcl is before and time.monotonic() < deadline:
                time.sleep(0.01)
            self.assertIsNot(self.nav.amcl, before, "a fresh /amcl_pose after request_nomotion_update")
        t = self.nav.pose()
        a = self.nav.amcl
        return math.hypot(t[0] - a[0], t[1] - a[1]), abs(math.atan2(math.sin(t[2] - a[2]), math.cos(t[2] - a[2])))

    def drive_ok(self, name, yaw=0.0):
        x, y = node_xy(name)
        state, text, secs = self.nav.drive(x, y, yaw)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "%s: %s" % (name, text))
        p = self.nav.pose()
        self.assertLess(math.hypot(p[0] - x, p[1] - y), 0.25)
        return secs

    def turn(self, secs, wz=0.6):
        end = rospy.get_time() + secs
        while rospy.get_time() < end:
            t = Twist()
            t.angular.z = wz
            self.cmd_pub.publish(t)
            self.nav.sleep_sim(0.1)
        self.cmd_pub.publish(Twist())
        self.nav.sleep_sim(1.0)

    def test_1_localizer_converges_from_a_wrong_initial_pose(self):
        # latched outputs are there from the start
        cloud = rospy.wait_for_message("/particlecloud", PoseArray, timeout=30)
        self.assertEqual(cloud.header.frame_id, "map")
        self.assertGreater(len(cloud.poses), 50)
        self.drive_ok("alley")
        # rviz's 2D Pose Estimate, 0.3 m and 0.15 rad off, with amcl's initial covariance
        t = self.nav.pose()
        m = PoseWithCovarianceStamped()
        m.header.frame_id = "map"
        m.header.stamp = rospy.Time.now()
        m.pose.pose = pose_stamped(t[0] + 0.2, t[1] - 0.22, t[2] + 0.15).pose
        m.pose.covariance = [0.0] * 36
        m.pose.covariance[0] = m.pose.covariance[7] = 0.25
        m.pose.covariance[35] = (math.pi / 12) ** 2
        before = self.nav.amcl
        self.init_pub.publish(m)
        # amcl answers an initial pose with the estimate it resets to; read that one (a filter
        # update a moment later may already pull it back towards the truth)
        deadline = time.monotonic() + 10
        while self.nav.amcl is before and time.monotonic() < deadline:
            time.sleep(0.005)
        e, _ = self.amcl_error(fresh=False)
        self.assertGreater(e, 0.2, "the initial pose was taken")
        # as amcl users do: one turn in place lets the filter settle before driving
        self.turn(6.0)
        e, a = self.amcl_error()
        self.assertLess(e, 0.15, "after one turn: position error %.3f m" % e)
        self.assertLess(a, 0.15, "after one turn: heading error %.3f rad" % a)
        self.drive_ok("living_room", -math.pi / 2)
        self.drive_ok("caregiver_place")
        e, a = self.amcl_error()
        self.assertLess(e, 0.15, "position error %.3f m" % e)
        self.assertLess(a, 0.15, "heading error %.3f rad" % a)
        self.assertEqual(self.nav.collisions, [])

    def test_2_bad_goals_are_aborted_with_a_reason(self):
        # the wall between the living and the dining room (x = 3.8 .. 3.9)
        state, text, _ = self.nav.drive(3.85, 3.0, 0.0, timeout=20)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("inside an obstacle", text)
        state, text, _ = self.nav.drive(40.0, 3.0, 0.0, timeout=20)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("off the map", text)
        # unknown frame
        self.nav.client.send_goal(goal(2.6, 4.6, 0.0, frame="kitchen_table"))
        self.assertTrue(self.nav.client.wait_for_result(rospy.Duration(20)))
        self.assertEqual(self.nav.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("kitchen_table", self.nav.client.get_goal_status_text())
        # NaN and a zero quaternion
        g = goal(float("nan"), 4.6, 0.0)
        self.nav.client.send_goal(g)
        self.assertTrue(self.nav.client.wait_for_result(rospy.Duration(20)))
        self.assertEqual(self.nav.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("non-finite", self.nav.client.get_goal_status_text())
        g = goal(2.6, 4.6, 0.0)
        g.target_pose.pose.orientation.w = 0.0
        self.nav.client.send_goal(g)
        self.assertTrue(self.nav.client.wait_for_result(rospy.Duration(20)))
        self.assertEqual(self.nav.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("invalid quaternion", self.nav.client.get_goal_status_text())
        # NaN on cmd_vel: pepper_sim refuses it and the base does not move
        before = self.nav.pose()
        t = Twist()
        t.linear.x = float("nan")
        self.cmd_pub.publish(t)
        self.nav.sleep_sim(1.0)
        after = self.nav.pose()
        self.assertLess(math.hypot(after[0] - before[0], after[1] - before[1]), 0.01)
        # everybody keeps running: the next goal succeeds
        self.drive_ok("living_room")

    def test_3_make_plan_and_clear_costmaps(self):
        rospy.wait_for_service("/move_base/make_plan", 20)
        make_plan = rospy.ServiceProxy("/move_base/make_plan", GetPlan)
        req = GetPlanRequest()
        req.start = pose_stamped(*node_xy("living_room"), 0.0)
        req.goal = pose_stamped(*node_xy("kitchen"), 0.0)
        plan = make_plan(req).plan
        self.assertEqual(plan.header.frame_id, "map")
        self.assertGreater(len(plan.poses), 20)
        end = plan.poses[-1].pose.position
        self.assertLess(math.hypot(end.x - 5.0, end.y - 1.6), 0.1)
        length = sum(math.hypot(b.pose.position.x - a.pose.position.x, b.pose.position.y - a.pose.position.y)
                     for a, b in zip(plan.poses, plan.poses[1:]))
        # longer than the straight line, shorter than 1.5 x the graph's path through the
        # dining room (3.12 + 1.72 m; laser marks in the costmap may bend it)
        self.assertGreater(length, math.hypot(5.0 - 2.6, 1.6 - 4.6))
        self.assertLess(length, 1.5 * (3.12 + 1.72))
        # a goal in a wall: an empty plan
        req.goal = pose_stamped(3.85, 3.0, 0.0)
        self.assertEqual(len(make_plan(req).plan.poses), 0)
        rospy.wait_for_service("/move_base/clear_costmaps", 20)
        rospy.ServiceProxy("/move_base/clear_costmaps", Empty)()

    def test_4_feedback_and_cancel(self):
        self.nav.feedback = []
        x, y = node_xy("kitchen")
        self.nav.client.send_goal(goal(x, y, 0.0), feedback_cb=lambda fb: self.nav.feedback.append(fb))
        deadline = time.monotonic() + 30
        while len(self.nav.feedback) < 10 and time.monotonic() < deadline:
            time.sleep(0.01)
        self.assertGreaterEqual(len(self.nav.feedback), 10)
        fb = self.nav.feedback[-1].base_position
        self.assertEqual(fb.header.frame_id, "map")
        t = self.nav.pose()
        self.assertLess(math.hypot(fb.pose.position.x - t[0], fb.pose.position.y - t[1]), 0.3)
        self.assertEqual(self.nav.client.get_state(), GoalStatus.ACTIVE)
        self.nav.client.cancel_goal()
        self.assertTrue(self.nav.client.wait_for_result(rospy.Duration(10)))
        self.assertEqual(self.nav.client.get_state(), GoalStatus.PREEMPTED)
        # the base stops (ramping down under its acceleration limits)
        self.nav.sleep_sim(2.0)
        a = self.nav.pose()
        self.nav.sleep_sim(2.0)
        b = self.nav.pose()
        self.assertLess(math.hypot(a[0] - b[0], a[1] - b[1]), 0.02)
        # the status list reported the goal with actionlib's codes
        codes = {s.status for m in self.status for s in m.status_list}
        self.assertTrue({GoalStatus.ACTIVE, GoalStatus.PREEMPTED, GoalStatus.SUCCEEDED, GoalStatus.ABORTED} <= codes, codes)

    def test_5_a_new_goal_preempts_the_active_one(self):
        other = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self.assertTrue(other.wait_for_server(rospy.Duration(30)))
        x, y = node_xy("welcome_place")
        self.nav.client.send_goal(goal(x, y, 0.0))
        self.nav.sleep_sim(3.0)
        self.assertEqual(self.nav.client.get_state(), GoalStatus.ACTIVE)
        x, y = node_xy("caregiver_place")
        other.send_goal(goal(x, y, 0.0))
        self.assertTrue(self.nav.client.wait_for_result(rospy.Duration(10)))
        self.assertEqual(self.nav.client.get_state(), GoalStatus.PREEMPTED)
        self.assertTrue(other.wait_for_result(rospy.Duration(120)))
        self.assertEqual(other.get_state(), GoalStatus.SUCCEEDED)
        p = self.nav.pose()
        self.assertLess(math.hypot(p[0] - x, p[1] - y), 0.25)
        self.assertEqual(self.nav.collisions, [])

    def test_6_an_obstacle_dropped_into_the_alley_is_driven_around(self):
        self.drive_ok("alley")
        x, y = node_xy("charging_place")
        self.nav.client.send_goal(goal(x, y, 0.0))
        self.nav.sleep_sim(1.0)
        # a 0.3 m box on the straight line along the alley (y = 7.35)
        self.nav.add_obstacle(1, 4.2, 7.6, size=(0.3, 0.3))
        start = self.nav.len_track()
        before = len(self.nav.collisions)
        self.assertTrue(self.nav.client.wait_for_result(rospy.Duration(150)))
        self.assertEqual(self.nav.client.get_state(), GoalStatus.SUCCEEDED, self.nav.client.get_goal_status_text())
        self.assertEqual(len(self.nav.collisions), before)
        crossings = ys_at(self.nav.track_since(start), 4.2)
        self.assertTrue(crossings, "the robot never passed x = 4.2")
        # every pass beside the box, not through it (box from y = 7.45, Pepper 0.24 m wide each side)
        self.assertLess(max(crossings), 7.45 - 0.24, "passed the box at y = %s" % ["%.2f" % y for y in crossings])
        self.nav.remove_obstacles()

    def test_7_kidnap_recovered_through_global_localization(self):
        self.drive_ok("caregiver_place")
        self.nav.teleport(4.2, 10.2, -2.0)  # into the bedroom; odometry does not notice
        self.nav.sleep_sim(1.0)
        e, _ = self.amcl_error(fresh=False)
        self.assertGreater(e, 5.0)
        rospy.wait_for_service("/global_localization", 20)
        # global localization with Pepper's 3 m, 240 degree laser finds the right room in
        # about 9 of 10 kidnaps with one turn (nav_bench: 19/21); as an operator would, call
        # it again when the estimate is still spread out or wrong, at most three times
        tries = []
        for attempt in range(3):
            rospy.ServiceProxy("/global_localization", Empty)()
            if attempt == 0:
                cloud = rospy.wait_for_message("/particlecloud", PoseArray, timeout=30)
                self.assertGreater(len(cloud.poses), 1000)
            self.turn(12.0)
            e, a = self.amcl_error()
            tries.append((round(e, 3), round(a, 3)))
            if e < 0.15 and a < 0.15:
                break
        rospy.loginfo("nav_behaviour: kidnap: error after each global localization %s", tries)
        e, a = self.amcl_error()
        self.assertLess(e, 0.15, tries)
        self.assertLess(a, 0.15, tries)
        # localized again: it can navigate
        self.drive_ok("alley")
        e, _ = self.amcl_error()
        self.assertLess(e, 0.15)
        self.assertEqual(self.nav.collisions, [])


if __name__ == "__main__":
    rostest.rosrun("considerate", "nav_behaviour_check", Behaviour)
