#!/usr/bin/python3
"""A stand-in move_base served by Debian's python3-actionlib SimpleActionServer, as a peer
for the task planner's move_base client: it "drives" a point robot from goal to goal at
~speed m/s of ROS time (sim-time aware). Between two graph nodes joined by an edge the trip
takes the edge's length / speed, as in the planning core's model; otherwise the straight
distance / speed. It publishes feedback and /amcl_pose, honours preemption and cancel, and
aborts goals near any point of ~fail_points ([[x, y], ...]) with a reason."""
import math
import time

import actionlib
import rospy
import yaml
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseFeedback, MoveBaseResult


class FakeMoveBase:
    def __init__(self):
        self.speed = float(rospy.get_param("~speed", 0.35))
        self.fail_points = rospy.get_param("~fail_points", [])
        graph = yaml.safe_load(open(rospy.get_param("~graph")))
        self.nodes = {n["id"]: (n["x"], n["y"]) for n in graph["nodes"]}
        self.edges = {}
        for e in graph["edges"]:
            self.edges[(e["from"], e["to"])] = self.edges[(e["to"], e["from"])] = e["length"]
        start = rospy.get_param("~start_node", None)
        self.x, self.y = self.nodes[start] if start is not None else (0.0, 0.0)
        self.pose_pub = rospy.Publisher("/amcl_pose", PoseWithCovarianceStamped, queue_size=10, latch=True)
        self.publish_pose()
        self.goals = 0
        self.server = actionlib.SimpleActionServer("move_base", MoveBaseAction, execute_cb=self.execute, auto_start=False)
        self.server.start()

    def node_at(self, x, y):
        for i, (nx, ny) in self.nodes.items():
            if math.hypot(nx - x, ny - y) < 0.05:
                return i
        return None

    def publish_pose(self):
        m = PoseWithCovarianceStamped()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = "map"
        m.pose.pose.position.x, m.pose.pose.position.y = self.x, self.y
        m.pose.pose.orientation.w = 1.0
        self.pose_pub.publish(m)

    def execute(self, goal):
        self.goals += 1
        gx, gy = goal.target_pose.pose.position.x, goal.target_pose.pose.position.y
        if any(math.hypot(px - gx, py - gy) < 0.1 for px, py in self.fail_points):
            self.server.set_aborted(MoveBaseResult(), "fake move_base: the way to (%.2f, %.2f) is blocked" % (gx, gy))
            return
        a, b = self.node_at(self.x, self.y), self.node_at(gx, gy)
        straight = math.hypot(gx - self.x, gy - self.y)
        length = self.edges.get((a, b), straight)
        duration = length / self.speed
        sx, sy = self.x, self.y
        start = rospy.Time.now()
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                self.publish_pose()
                self.server.set_preempted(MoveBaseResult(), "fake move_base: preempted")
                return
            f = 1.0 if duration <= 0 else min(1.0, (rospy.Time.now() - start).to_sec() / duration)
            self.x, self.y = sx + f * (gx - sx), sy + f * (gy - sy)
            self.publish_pose()
            fb = MoveBaseFeedback()
            fb.base_position.header.frame_id = "map"
            fb.base_position.header.stamp = rospy.Time.now()
            fb.base_position.pose.position.x, fb.base_position.pose.position.y = self.x, self.y
            fb.base_position.pose.orientation.w = 1.0
            self.server.publish_feedback(fb)
            if f >= 1.0:
                break
            # 50 Hz of wall time whatever the clock's speed-up, so that a fast
            # simulated clock does not flood the planner with poses.
            time.sleep(0.02)
        self.server.set_succeeded(MoveBaseResult(), "fake move_base: reached")


if __name__ == "__main__":
    rospy.init_node("move_base")
    FakeMoveBase()
    rospy.spin()
