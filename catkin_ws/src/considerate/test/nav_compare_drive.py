#!/usr/bin/python3
"""The goal set of `cargo xtask nav-compare`, driven through whichever move_base runs: every
ordered pair of the household's graph nodes (72 legs, an Eulerian circuit) and then
`~random_goals` (30) random reachable poses (seeded by `~seed`), then `~kidnaps` (3)
kidnappings (the robot teleported, amcl's global_localization called, the robot turned in
place until the estimate is back within 0.3 m and 0.3 rad of the truth). Ground truth from
pepper_sim. Prints one line `NAVCOMPARE start` when the goals begin and `NAVCOMPARE {json}`
with every measurement at the end, then stays up 5 s (wall) so the CPU counters can be read
before roslaunch takes everything down. `~goals` (0: all) limits the goal count."""
import heapq
import json
import math
import random
import time

import numpy as np
import rospy
from geometry_msgs.msg import PoseWithCovarianceStamped, Twist
from nav_msgs.srv import GetMap
from std_srvs.srv import Empty

import nav_common
from nav_tour_check import tour

FOOTPRINT = 0.265   # Pepper's footprint disc about base_footprint (pepper::CIRCUMSCRIBED_RADIUS)
CLEARANCE = 0.45    # a random goal keeps this much from every wall (room to turn in)
XY_TOL, YAW_TOL = 0.25, 0.3  # the goal tolerance the comparison holds both backends to


class Grid:
    """The map with, per cell, the distance to the nearest non-free cell (m)."""

    def __init__(self, m):
        free = np.array(m.data, dtype=np.int16).reshape(m.info.height, m.info.width) == 0
        self._init(free, m.info.resolution, m.info.origin.position.x, m.info.origin.position.y)

    @classmethod
    def of_free(cls, free, res, ox, oy):
        """From a boolean free-cell array (row 0 at the bottom) instead of a map message."""
        g = cls.__new__(cls)
        g._init(free, res, ox, oy)
        return g

    def _init(self, free, res, ox, oy):
        self.h, self.w = free.shape
        self.res, self.ox, self.oy = res, ox, oy
        self.dist = self._distance(free)

    def _distance(self, free):
        # brushfire (8-neighbour Dijkstra from every non-free cell)
        d = np.full(free.shape, np.inf)
        heap = []
        for y, x in zip(*np.nonzero(~free)):
            d[y, x] = 0.0
            heap.append((0.0, int(y), int(x)))
        heapq.heapify(heap)
        while heap:
            dd, y, x = heapq.heappop(heap)
            if dd > d[y, x]:
                continue
            for dy, dx, c in ((0, 1, 1), (1, 0, 1), (0, -1, 1), (-1, 0, 1), (1, 1, 1.4142), (1, -1, 1.4142), (-1, 1, 1.4142), (-1, -1, 1.4142)):
                ny, nx = y + dy, x + dx
                if 0 <= ny < self.h and 0 <= nx < self.w and dd + c < d[ny, nx]:
                    d[ny, nx] = dd + c
                    heapq.heappush(heap, (dd + c, ny, nx))
        return d * self.res

    def cell(self, x, y):
        return int((y - self.oy) / self.res), int((x - self.ox) / self.res)

    def centre(self, cy, cx):
        return self.ox + (cx + 0.5) * self.res, self.oy + (cy + 0.5) * self.res

    def shortest(self, a, b):
        """Length of the shortest 8-connected path from a to b through cells the footprint
        fits in (None: unreachable)."""
        found = self.path(a, b, FOOTPRINT)
        return found[0] if found else None

    def path(self, a, b, clearance):
        """(length, [(x, y) cell centres]) of the shortest 8-connected path from a to b
        through cells at least `clearance` from every wall (None: unreachable)."""
        start, goal = self.cell(*a), self.cell(*b)
        ok = self.dist >= clearance
        ok[start] = ok[goal] = True
        best, came = {start: 0.0}, {}
        heap = [(0.0, start)]
        while heap:
            d, (y, x) = heapq.heappop(heap)
            if (y, x) == goal:
                cells = [goal]
                while cells[-1] != start:
                    cells.append(came[cells[-1]])
                return d * self.res, [self.centre(*c) for c in reversed(cells)]
            if d > best.get((y, x), math.inf):
                continue
            for dy, dx, c in ((0, 1, 1), (1, 0, 1), (0, -1, 1), (-1, 0, 1), (1, 1, 1.4142), (1, -1, 1.4142), (-1, 1, 1.4142), (-1, -1, 1.4142)):
                n = (y + dy, x + dx)
                if 0 <= n[0] < self.h and 0 <= n[1] < self.w and ok[n] and d + c < best.get(n, math.inf):
                    best[n] = d + c
                    came[n] = (y, x)
                    heapq.heappush(heap, (d + c, n))
        return None

    def random_poses(self, n, seed, reachable_from):
        rng = random.Random(seed)
        cells = list(zip(*np.nonzero(self.dist >= CLEARANCE)))
        out = []
        while len(out) < n:
            cy, cx = cells[rng.randrange(len(cells))]
            x, y = self.centre(cy, cx)
            if self.shortest(reachable_from, (x, y)) is not None:
                out.append((x, y, rng.uniform(-math.pi, math.pi)))
        return out


def path_length(track):
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(track, track[1:]))


class LocalizationError:
    """amcl_pose against the ground truth at each estimate."""

    def __init__(self, nav):
        self.nav, self.errors, self.paused = nav, [], False
        rospy.Subscriber("/amcl_pose", PoseWithCovarianceStamped, self._estimate)

    def _estimate(self, m):
        truth = self.nav.pose()
        if truth is None or self.paused:
            return
        p = m.pose.pose
        self.errors.append(math.hypot(p.position.x - truth[0], p.position.y - truth[1]))


def kidnap(nav, x, y, yaw, timeout=60.0):
    """Teleport, global localization, turn in place: simulated seconds until the estimate is
    within 0.3 m / 0.3 rad of the truth on three estimates in a row (None: not in `timeout`)."""
    cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
    nav.teleport(x, y, yaw)
    nav.sleep_sim(1.0)
    rospy.ServiceProxy("/global_localization", Empty)()
    t0, good = rospy.get_time(), 0
    turn = Twist()
    turn.angular.z = 0.6
    while rospy.get_time() - t0 < timeout and not rospy.is_shutdown():
        cmd.publish(turn)
        nav.sleep_sim(0.1)
        truth, est = nav.pose(), nav.amcl
        if truth and est:
            e = math.hypot(est[0] - truth[0], est[1] - truth[1])
            a = abs(math.atan2(math.sin(est[2] - truth[2]), math.cos(est[2] - truth[2])))
            good = good + 1 if e < 0.3 and a < 0.3 else 0
            if good >= 3:
                cmd.publish(Twist())
                return rospy.get_time() - t0
    cmd.publish(Twist())
    return None


def main():
    rospy.init_node("nav_compare_drive")
    nav = nav_common.Nav()
    loc = LocalizationError(nav)
    rospy.wait_for_service("/static_map")
    grid = Grid(rospy.ServiceProxy("/static_map", GetMap)().map)
    nodes = nav_common.graph_nodes()
    order = [2] + [i for i in sorted(nodes) if i != 2]
    walk = tour(order)
    goals = []
    for a, b in zip(walk, walk[1:]):
        (_, ax, ay), (name, bx, by) = nodes[a], nodes[b]
        goals.append(("%d->%d" % (a, b), bx, by, math.atan2(by - ay, bx - ax)))
    start = nodes[walk[-1]][1:]
    for k, (x, y, yaw) in enumerate(grid.random_poses(rospy.get_param("~random_goals", 30), rospy.get_param("~seed", 7), start)):
        goals.append(("random %d" % k, x, y, yaw))
    limit = rospy.get_param("~goals", 0)
    if limit > 0:
        goals = goals[:limit]
    # to the first node from where the simulator put the robot
    _, x, y = nodes[walk[0]]
    nav.drive(x, y, 0.0)
    print("NAVCOMPARE start", flush=True)
    t_start = rospy.get_time()
    status0 = nav.sim_status(newer_than=t_start)
    results = []
    for name, x, y, yaw in goals:
        here, k = nav.pose(), nav.len_track()
        shortest = grid.shortest(here[:2], (x, y))
        state, text, secs = nav.drive(x, y, yaw)
        truth = nav.pose()
        driven = path_length(nav.track_since(k))
        xy = math.hypot(truth[0] - x, truth[1] - y)
        dyaw = abs(math.atan2(math.sin(truth[2] - yaw), math.cos(truth[2] - yaw)))
        results.append({"goal": name, "state": state, "secs": secs, "xy": xy, "yaw": dyaw,
                        "driven": driven, "shortest": shortest, "text": text})
        rospy.loginfo("nav_compare: %s state %s in %.1f s, %.3f m / %.3f rad off, path %.2f m (shortest %s)",
                      name, state, secs, xy, dyaw, driven, "%.2f" % shortest if shortest else "-")
    status = nav.sim_status(newer_than=rospy.get_time())
    t_goals = rospy.get_time()
    loc.paused = True  # the kidnaps' errors are what they measure, not tracking
    recoveries = []
    rng = random.Random(rospy.get_param("~seed", 7) + 1)
    for x, y, yaw in grid.random_poses(rospy.get_param("~kidnaps", 3), rng.randrange(1 << 30), start):
        recoveries.append(kidnap(nav, x, y, yaw))
        if recoveries[-1] is None:  # put the estimate right for the next one
            p = PoseWithCovarianceStamped()
            p.header.frame_id = "map"
            t = nav.pose()
            p.pose.pose = nav_common.pose_stamped(*t).pose
            p.pose.covariance[0] = p.pose.covariance[7] = 0.01
            p.pose.covariance[35] = 0.01
            rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=1, latch=True).publish(p)
            nav.sleep_sim(2.0)
    summary = {
        "goals": results,
        "collisions": status.collisions - status0.collisions,
        "min_clearance": status.min_clearance,
        "loc_errors": loc.errors,
        "kidnap_recovery": recoveries,
        "sim_seconds_goals": t_goals - t_start,
        "sim_seconds": rospy.get_time() - t_start,
        "real_time_factor": status.real_time_factor,
    }
    print("NAVCOMPARE " + json.dumps(summary), flush=True)
    time.sleep(5.0)


if __name__ == "__main__":
    main()
