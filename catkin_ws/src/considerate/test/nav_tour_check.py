#!/usr/bin/python3
"""rostest node for test/nav_tour.test and test/nav_tour_ros.test: move_base (ours or
upstream's, driven through Debian's python3-actionlib SimpleActionClient) takes the simulated
Pepper round the household's semantic nodes. `~legs`: "all" (default) drives every ordered pair
once (an Eulerian circuit of the complete directed graph, 72 legs); "cycle" visits every node
once, in id order, and comes back. Every goal must succeed, end within 0.25 m of the node
(ground truth) and without a collision; the footprint must keep `~min_clearance` (default the
safety margin, 0.05 m) from every obstacle. `~retries` (default 0): a goal that move_base
aborts is sent again up to that many times, as the task planner's executive does
(`~max_retries`); every retry is logged and counted in the summary."""
import math
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

import nav_common


def cycle(ids):
    """Every node once, from the first, and back to it."""
    return list(ids) + [ids[0]]


def tour(ids):
    """Hierholzer on the complete directed graph: a closed walk using every ordered pair once."""
    out = {a: [b for b in ids if b != a] for a in ids}
    stack, walk = [ids[0]], []
    while stack:
        v = stack[-1]
        if out[v]:
            stack.append(out[v].pop())
        else:
            walk.append(stack.pop())
    return walk[::-1]


class Tour(unittest.TestCase):
    def test_every_node_to_every_other(self):
        rospy.init_node("nav_tour_check")
        nav = nav_common.Nav()
        nodes = nav_common.graph_nodes()
        ids = sorted(nodes)
        kind = rospy.get_param("~legs", "all")
        min_clearance = rospy.get_param("~min_clearance", 0.05)
        retries = rospy.get_param("~retries", 0)
        # start from the charging place (the robot stands next to it)
        order = [2] + [i for i in ids if i != 2]
        walk = {"all": tour, "cycle": cycle}[kind](order)
        legs = list(zip(walk, walk[1:]))
        n = len(ids) * (len(ids) - 1) if kind == "all" else len(ids)
        self.assertEqual(len(legs), n)
        self.assertEqual(len(set(legs)), n)
        _, x, y = nodes[2][0], nodes[2][1], nodes[2][2]
        state, text, _ = nav.drive(x, y, 0.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        failures, times, retried = [], [], []
        for a, b in legs:
            (_, ax, ay), (name, bx, by) = nodes[a], nodes[b]
            yaw = math.atan2(by - ay, bx - ax)
            before = len(nav.collisions)
            state, text, secs = nav.drive(bx, by, yaw)
            for _ in range(retries):
                if state != GoalStatus.ABORTED:
                    break
                retried.append("%d->%d: %s" % (a, b, text))
                rospy.logwarn("nav_tour: %d -> %d aborted after %.1f s (%s): sent again", a, b, secs, text)
                state, text, again = nav.drive(bx, by, yaw)
                secs += again
            px, py, _ = nav.pose()
            err = math.hypot(px - bx, py - by)
            times.append(secs)
            # the localizer's error there: a failed goal says whether it was lost
            loc = math.hypot(nav.amcl[0] - px, nav.amcl[1] - py) if nav.amcl else float("nan")
            rospy.loginfo("nav_tour: %d -> %d (%s): state %s in %.1f s, %.2f m off, at (%.9f, %.9f), "
                          "localization %.3f m off%s", a, b, name, state, secs, err, px, py, loc,
                          " " + text if text else "")
            if state != GoalStatus.SUCCEEDED or err > 0.25 or len(nav.collisions) != before:
                failures.append("%d->%d: state %s '%s', %.2f m off, localization %.3f m off, %d collisions" %
                                (a, b, state, text, err, loc, len(nav.collisions) - before))
        rospy.loginfo("nav_tour: %d goals, %d failed, %d sent again%s, time to goal mean %.1f s max %.1f s "
                      "(simulated)", len(legs), len(failures), len(retried),
                      " (" + "; ".join(retried) + ")" if retried else "", sum(times) / len(times), max(times))
        status = nav.sim_status(newer_than=rospy.get_time())
        rospy.loginfo("nav_tour: simulator: %d collisions, footprint clearance min %.3f m over %.1f m driven, "
                      "trajectory %s, lockstep %s, %d late answers, real-time factor %.1f",
                      status.collisions, status.min_clearance, status.distance_travelled, status.trajectory_digest,
                      status.lockstep, status.late_answers, status.real_time_factor)
        self.assertEqual(failures, [])
        self.assertEqual(nav.collisions, [])
        self.assertEqual(status.collisions, 0)
        # the configured safety margin (pepper::SAFETY_MARGIN) kept everywhere
        self.assertGreaterEqual(status.min_clearance, min_clearance)


if __name__ == "__main__":
    rostest.rosrun("considerate", "nav_tour_check", Tour)
