#!/usr/bin/python3
"""Both navigation backends have the same ROS interface.

Starts the simulated household (sim.launch rviz:=false) with nav_backend:=ros, lists every
topic (published and subscribed, with its type) and service (with its type) of map_server,
amcl and move_base from the master, exercises the interface as a client written for
upstream would (dynamic_reconfigure, NavfnROS/make_plan, current_goal, set_map,
change_map), shuts the launch down and checks that every node has left the master,
parameter subscriptions included (a dead node's port reused by a rosrust listener once
stopped that topic's connections); then the same with nav_backend:=considerate; then
compares the two listings and fails on any difference that is not one of the few listed in
ALLOWED, each with its reason.
"""
import math
import os
import time
import unittest

import dynamic_reconfigure.client
import rosgraph
import rosnode
import rospkg
import rospy
import rosservice
import rostest
import roslaunch
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid
from nav_msgs.srv import GetMap, GetPlan, LoadMap, SetMap, SetMapRequest

from master_probe import param_updates_to

PKG = rospkg.RosPack().get_path("considerate")
NODES = ["/map_server", "/amcl", "/move_base"]
TIMEOUT = 90.0

# (node, kind, name) that one backend has and the other has not, and why that is fine
ALLOWED = {
    # every roscpp node has these two; rosrust has no logger levels to set
    ("/map_server", "SRV", "/map_server/get_loggers"): "roscpp's logger services",
    ("/map_server", "SRV", "/map_server/set_logger_level"): "roscpp's logger services",
    ("/amcl", "SRV", "/amcl/get_loggers"): "roscpp's logger services",
    ("/amcl", "SRV", "/amcl/set_logger_level"): "roscpp's logger services",
    ("/move_base", "SRV", "/move_base/get_loggers"): "roscpp's logger services",
    ("/move_base", "SRV", "/move_base/set_logger_level"): "roscpp's logger services",
    # amcl reads odometry from tf odom -> base; ours from the odom topic the same driver
    # publishes (in lockstep it must know which step's odometry it has)
    ("/amcl", "SUB", "/tf"): "ours reads odometry from /odom",
    ("/amcl", "SUB", "/tf_static"): "ours reads odometry from /odom",
    ("/amcl", "SUB", "/odom"): "ours reads odometry from /odom",
    # costmap_2d subscribes its own footprint topic as geometry_msgs/Polygon while it
    # publishes geometry_msgs/PolygonStamped there; ours takes the footprint from the URDF
    ("/move_base", "SUB", "/move_base/global_costmap/footprint"): "upstream's type clash",
    ("/move_base", "SUB", "/move_base/local_costmap/footprint"): "upstream's type clash",
}


def interface():
    """{(node, kind, name): type} of NODES."""
    master = rosgraph.Master("/nav_interface_check")
    pubs, subs, srvs = master.getSystemState()
    types = dict(master.getTopicTypes())
    out = {}
    for kind, entries in (("PUB", pubs), ("SUB", subs)):
        for name, nodes in entries:
            for n in nodes:
                if n in NODES and name != "/rosout":
                    out[(n, kind, name)] = types.get(name, "?")
    for name, nodes in srvs:
        for n in nodes:
            if n in NODES:
                try:
                    out[(n, "SRV", name)] = rosservice.get_service_type(name) or "?"
                except Exception:  # a service that went away while listing
                    out[(n, "SRV", name)] = "?"
    return out


def pose(x, y, yaw, frame="map"):
    p = PoseStamped()
    p.header.frame_id = frame
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.z, p.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return p


def node_uris():
    """{node: XML-RPC URI} of every node on the master but /rosout and this test."""
    master = rosgraph.Master("/nav_interface_check")
    out = {}
    for n in rosnode.get_node_names():
        if n not in ("/rosout", rospy.get_name()):
            try:
                out[n] = master.lookupNode(n)
            except Exception:  # a node that went away while listing
                pass
    return out


class Backend:
    """sim.launch with one backend, started and stopped from this test."""

    def __init__(self, backend):
        self.backend = backend
        uuid = roslaunch.rlutil.get_or_generate_uuid(None, False)
        launch = os.path.join(PKG, "launch", "sim.launch")
        args = ["rviz:=false", "nav_backend:=" + backend]
        self.parent = roslaunch.parent.ROSLaunchParent(uuid, [(launch, args)])
        self.parent.start()

    def wait_ready(self):
        """Until move_base plans and the listing has not changed for 3 s."""
        deadline = time.time() + TIMEOUT
        # what each backend advertises last
        for service in ("/move_base/make_plan", "/move_base/set_parameters", "/amcl/set_parameters"):
            rospy.wait_for_service(service, timeout=TIMEOUT)
        last, since = None, time.time()
        while time.time() < deadline:
            now = interface()
            if now != last:
                last, since = now, time.time()
            elif time.time() - since > 3.0:
                return now
            time.sleep(0.5)
        return last

    def stop(self):
        self.parent.shutdown()


class NavInterface(unittest.TestCase):
    listings = {}

    def exercise(self, backend):
        """What a client written for upstream does, on `backend`."""
        who = "[%s] " % backend
        # dynamic_reconfigure on move_base, its DWA planner, a costmap layer and amcl:
        # the reply and the parameter server say the new value
        for server, name, value in [
            ("/move_base", "planner_frequency", 0.5),
            ("/move_base/DWAPlannerROS", "max_vel_x", 0.3),
            ("/move_base/global_costmap/inflation_layer", "cost_scaling_factor", 15.0),
            ("/amcl", "update_min_d", 0.15),
        ]:
            client = dynamic_reconfigure.client.Client(server, timeout=30)
            config = client.update_configuration({name: value})
            self.assertAlmostEqual(config[name], value, 6, who + server)
            self.assertAlmostEqual(rospy.get_param(server + "/" + name), value, 6, who + server)
            client.close()
        # the global planner's own make_plan
        rospy.wait_for_service("/move_base/NavfnROS/make_plan", timeout=30)
        plan = rospy.ServiceProxy("/move_base/NavfnROS/make_plan", GetPlan)(
            pose(4.6, 7.1, 0.0), pose(2.6, 4.6, 0.0), 0.2
        ).plan
        self.assertGreater(len(plan.poses), 10, who + "NavfnROS/make_plan")
        # a goal shows on current_goal, with a normalised quaternion from a non-unit one
        got = []
        sub = rospy.Subscriber("/move_base/current_goal", PoseStamped, got.append)
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        g = pose(3.0, 7.35, math.pi)
        g.pose.orientation.z, g.pose.orientation.w = 2.0, 0.0  # length 2: a half turn
        deadline = time.time() + 30
        while not got and time.time() < deadline:
            g.header.stamp = rospy.Time.now()
            goal_pub.publish(g)
            time.sleep(1.0)
        sub.unregister()
        self.assertTrue(got, who + "no current_goal for a non-unit quaternion goal")
        q = got[-1].pose.orientation
        self.assertAlmostEqual(math.hypot(q.z, q.w), 1.0, 3, who + str(q))
        self.assertAlmostEqual(abs(q.z), 1.0, 3, who + str(q))
        # the costmaps come as OccupancyGrid on move_base's names
        grid = rospy.wait_for_message("/move_base/global_costmap/costmap", OccupancyGrid, timeout=30)
        self.assertGreater(grid.info.width * grid.info.height, 1000, who)
        rospy.wait_for_message("/move_base/local_costmap/costmap", OccupancyGrid, timeout=30)
        # amcl's diagnostics and set_map
        diag = rospy.wait_for_message("/diagnostics", DiagnosticArray, timeout=30)
        self.assertTrue(any("amcl" in s.name for s in diag.status), who + str(diag))
        the_map = rospy.ServiceProxy("/static_map", GetMap)().map
        req = SetMapRequest()
        req.map = the_map
        req.initial_pose.header.frame_id = "map"
        req.initial_pose.pose.pose = pose(4.6, 7.1, math.pi).pose
        req.initial_pose.pose.covariance[0] = req.initial_pose.pose.covariance[7] = 0.01
        req.initial_pose.pose.covariance[35] = 0.01
        self.assertTrue(rospy.ServiceProxy("/set_map", SetMap)(req).success, who + "set_map")
        # change_map: the same map by path succeeds, a missing one is refused
        change = rospy.ServiceProxy("/change_map", LoadMap)
        res = change(os.path.join(PKG, "maps", "household.yaml"))
        self.assertEqual(res.result, 0, who + "change_map")
        # upstream says UNDEFINED_FAILURE for every failure, ours which one (MAP_DOES_NOT_EXIST)
        self.assertNotEqual(change("/nonexistent/map.yaml").result, 0, who + "missing map")

    def run_backend(self, backend):
        b = Backend(backend)
        uris = {}
        try:
            listing = b.wait_ready()
            self.assertIsNotNone(listing)
            NavInterface.listings[backend] = listing
            self.exercise(backend)
            uris = node_uris()
        finally:
            b.stop()
        # every node of the launch is off the master
        deadline = time.time() + 20
        left = []
        while time.time() < deadline:
            left = [n for n in rosnode.get_node_names() if n not in ("/rosout", rospy.get_name())]
            if not left:
                break
            time.sleep(0.5)
        self.assertEqual(left, [], "[%s] still registered after shutdown" % backend)
        # nor subscribed to parameters
        calls, ports = param_updates_to(uris)
        self.assertGreater(ports, len(uris) // 2, "[%s] too few ports free to listen on" % backend)
        self.assertEqual(calls, [], "[%s] parameter subscriptions left after shutdown" % backend)

    def test_1_upstream(self):
        self.run_backend("ros")

    def test_2_ours(self):
        self.run_backend("considerate")

    def test_3_the_same_interface(self):
        ros, ours = self.listings.get("ros"), self.listings.get("considerate")
        self.assertTrue(ros and ours, "a backend's listing is missing")
        problems = []
        for key in sorted(set(ros) | set(ours)):
            if key in ALLOWED:
                continue
            if key not in ours:
                problems.append("ours lacks %s %s %s (%s)" % (key + (ros[key],)))
            elif key not in ros:
                problems.append("ours has extra %s %s %s (%s)" % (key + (ours[key],)))
            elif ros[key] != ours[key] and "?" not in (ros[key], ours[key]):
                problems.append("%s %s %s: %s upstream, %s ours" % (key + (ros[key], ours[key])))
        rospy.loginfo("nav_interface: %d upstream, %d ours, %d allowed differences",
                      len(ros), len(ours), sum(1 for k in ALLOWED if (k in ros) != (k in ours)))
        self.assertEqual(problems, [], "\n".join(problems))
        # every allowed difference is still a difference (the list must not go stale)
        stale = [k for k in ALLOWED if (k in ros) == (k in ours)]
        self.assertEqual(stale, [], "no longer a difference: %s" % stale)


if __name__ == "__main__":
    rospy.init_node("nav_interface_check")
    rostest.rosrun("considerate", "nav_interface_check", NavInterface)
