"""Shared pieces of the navigation rostests (imported by the nav_*_check.py nodes): the
household's graph nodes, a SimpleActionClient on our move_base, ground truth and collision
recording, and pepper_sim's obstacle and teleport topics."""
import math
import os
import threading
import time

import actionlib
import rospkg
import rospy
import yaml
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from visualization_msgs.msg import Marker
from considerate_msgs.msg import SimStatus

PKG = rospkg.RosPack().get_path("considerate")
GRAPH = os.path.join(PKG, "maps", "household_graph.yaml")


def graph_nodes():
    with open(GRAPH) as f:
        return {n["id"]: (n["name"], n["x"], n["y"]) for n in yaml.safe_load(f)["nodes"]}


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def pose_stamped(x, y, yaw, frame="map"):
    p = PoseStamped()
    p.header.frame_id = frame
    p.header.stamp = rospy.Time.now()
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.z, p.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return p


def goal(x, y, yaw, frame="map"):
    g = MoveBaseGoal()
    g.target_pose = pose_stamped(x, y, yaw, frame)
    return g


class Nav:
    """What a test needs from the running stack."""

    def __init__(self):
        # rospy's clock is 0 until the first /clock message
        while rospy.get_time() == 0 and not rospy.is_shutdown():
            time.sleep(0.01)
        self.lock = threading.Lock()
        self.truth = None
        self.track, self.track_dropped = [], 0
        self.amcl = None
        self.collisions = []
        self.feedback = []
        self.status = None
        self.moving = True
        rospy.Subscriber("/pepper_sim/status", SimStatus, self._status)
        rospy.Subscriber("/base_pose_ground_truth", Odometry, self._truth)
        rospy.Subscriber("/amcl_pose", PoseWithCovarianceStamped, self._amcl)
        rospy.Subscriber("/pepper_sim/collision", PoseStamped, self._collision)
        self.obstacle_pub = rospy.Publisher("/pepper_sim/obstacle", Marker, queue_size=10)
        self.teleport_pub = rospy.Publisher("/pepper_sim/teleport", PoseStamped, queue_size=1)
        self.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        if not self.client.wait_for_server(rospy.Duration(600)):
            raise RuntimeError("move_base action server did not come up")
        deadline = time.monotonic() + 60
        while (self.truth is None or self.obstacle_pub.get_num_connections() == 0
               or self.teleport_pub.get_num_connections() == 0):
            if time.monotonic() > deadline:
                raise RuntimeError("pepper_sim topics did not connect")
            time.sleep(0.05)

    def _status(self, m):
        with self.lock:
            self.status = m

    def sim_status(self, newer_than=None):
        """pepper_sim's ~status (considerate_msgs/SimStatus); with `newer_than` (simulated s),
        waits (60 s wall at most) for one stamped after it."""
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                s = self.status
            if s is not None and (newer_than is None or s.header.stamp.to_sec() > newer_than):
                return s
            time.sleep(0.05)
        raise RuntimeError("no /pepper_sim/status")

    def _truth(self, m):
        p = m.pose.pose
        with self.lock:
            self.truth = (p.position.x, p.position.y, yaw_of(p.orientation))
            t = m.twist.twist
            self.moving = (t.linear.x, t.linear.y, t.angular.z) != (0.0, 0.0, 0.0)
            # every ground-truth pose, not just the newest: a test that polls can
            # be starved for longer than the robot takes to cross a spot
            self.track.append(self.truth[:2])
            if len(self.track) > 20000:
                # keep indices absolute (len_track/track_since) while dropping the oldest
                self.track_dropped += len(self.track) - 20000
                del self.track[:-20000]

    def _amcl(self, m):
        p = m.pose.pose
        with self.lock:
            self.amcl = (p.position.x, p.position.y, yaw_of(p.orientation))

    def _collision(self, m):
        with self.lock:
            self.collisions.append((m.pose.position.x, m.pose.position.y))

    def pose(self):
        with self.lock:
            return self.truth

    def track_since(self, k):
        """The ground-truth (x, y) positions from index k on (see len_track); the
        oldest are dropped beyond 20000."""
        with self.lock:
            return list(self.track[max(0, k - self.track_dropped):])

    def len_track(self):
        """How many ground-truth poses have arrived so far."""
        with self.lock:
            return self.track_dropped + len(self.track)

    def drive(self, x, y, yaw, timeout=150.0):
        """Send a goal, wait for the result; (state, status text, simulated seconds)."""
        t0 = rospy.get_time()
        self.client.send_goal(goal(x, y, yaw), feedback_cb=lambda fb: self.feedback.append(fb))
        if not self.client.wait_for_result(rospy.Duration(timeout)):
            self.client.cancel_goal()
            self.client.wait_for_result(rospy.Duration(10))
            return ("timeout", self.client.get_goal_status_text(), rospy.get_time() - t0)
        result = (self.client.get_state(), self.client.get_goal_status_text(), rospy.get_time() - t0)
        self.wait_at_rest()
        # and a little longer than the collision monitor remembers laser points (1 s) plus a
        # scan, so the next goal starts from a state that does not depend on this test's speed
        self.sleep_sim(1.5)
        return result

    def wait_at_rest(self, timeout=3.0):
        """Wait (simulated seconds) until the base stands still: move_base reports success
        below its stopped velocities, and a goal sent while the base still slows down would
        start from a state that depends on when this test got the result."""
        end = rospy.get_time() + timeout
        while rospy.get_time() < end and not rospy.is_shutdown():
            with self.lock:
                if not self.moving:
                    return True
            time.sleep(0.002)
        return False

    def add_obstacle(self, id, x, y, radius=None, size=None, yaw=0.0):
        m = Marker()
        m.header.frame_id = "map"
        m.id = id
        m.action = Marker.ADD
        m.pose.position.x, m.pose.position.y = x, y
        m.pose.orientation.z, m.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        if radius is not None:
            m.type = Marker.CYLINDER
            m.scale.x = m.scale.y = 2 * radius
        else:
            m.type = Marker.CUBE
            m.scale.x, m.scale.y = size
        m.scale.z = 0.8
        self.obstacle_pub.publish(m)

    def remove_obstacles(self):
        m = Marker()
        m.action = Marker.DELETEALL
        self.obstacle_pub.publish(m)

    def teleport(self, x, y, yaw):
        self.teleport_pub.publish(pose_stamped(x, y, yaw))

    def sleep_sim(self, secs):
        end = rospy.get_time() + secs
        while rospy.get_time() < end and not rospy.is_shutdown():
            time.sleep(0.005)


def ys_at(track, x0):
    """y wherever the path crosses (or touches) x = x0, interpolated between
    consecutive positions."""
    ys = []
    for (xa, ya), (xb, yb) in zip(track, track[1:]):
        if xa == x0:
            ys.append(ya)
        elif (xa - x0) * (xb - x0) < 0:
            ys.append(ya + (yb - ya) * (x0 - xa) / (xb - xa))
    return ys
