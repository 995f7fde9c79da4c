#!/usr/bin/python3
"""rostest node for test/mapping.test and test/mapping_ros.test: the SLAM node (ours, or
upstream slam_gmapping with nav_backend:=ros; both named slam_gmapping) maps the simulated
household while Pepper is driven round every semantic node
the way a person maps a new home, by remote control: this node plays the person, steering on
/cmd_vel along shortest paths of the true map by ground truth (so the test measures the map,
not a planner on a half-built map). At each node the robot turns once on the spot.

The SLAM map frame is where the robot started (pepper_sim's odometry starts at the origin),
so its map is compared with the true one (maps/household.yaml, read with map_server's rules)
through the start pose (see `compare`): the agreement anchored at the start must be at least
`~min_agreement` (0.85), after the best small rigid shift `~min_aligned_agreement` (0.92),
the share of the true floor mapped `~min_coverage` (0.75); every node reached, nothing hit.
The map is then saved with the backend's map_saver (`~map_saver_pkg`: considerate, or
map_server for upstream's) and served back by its map_server: the same grid and cells.
Prints `MAPPING {json}` with the figures."""
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np
import rospy
import tf2_ros
import rostest
import yaml
from nav_msgs.srv import GetMap

import lockstep_member
import nav_common
from nav_compare_drive import FOOTPRINT, Grid

MAX_V, MAX_W = 0.3, 0.8     # below Pepper's limits (0.35 m/s, 1 rad/s): a careful driver
LOOKAHEAD = 0.2             # m along the path the driver steers for
PATH_CLEARANCE = 0.5        # m from walls the driver keeps where the house allows


def true_map(path=os.path.join(nav_common.PKG, "maps", "household.yaml")):
    """(free, occupied, resolution, origin) of a map (default maps/household.yaml) by
    map_server's rules (row 0 at the bottom, as in an OccupancyGrid)."""
    with open(path) as f:
        meta = yaml.safe_load(f)
    with open(os.path.join(os.path.dirname(path), meta["image"]), "rb") as f:
        data = f.read()
    parts = data.split(maxsplit=4)
    assert parts[0] == b"P5", "%s: a binary PGM expected" % path
    w, h, maxval = int(parts[1]), int(parts[2]), int(parts[3])
    pixels = np.frombuffer(parts[4][: w * h], dtype=np.uint8).reshape(h, w).astype(float)
    occ = ((maxval - pixels) / maxval)[::-1]
    return occ < meta["free_thresh"], occ > meta["occupied_thresh"], meta["resolution"], meta["origin"]


def near(mask, cells):
    """`mask` grown by `cells` in every direction."""
    out = mask.copy()
    for dy in range(-cells, cells + 1):
        for dx in range(-cells, cells + 1):
            out |= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
    return out


def known_cells(slam):
    """The SLAM map's decided cells: their centres (x, y in the SLAM's map frame) and whether
    each is free (else occupied)."""
    info = slam.info
    grid = np.array(slam.data, dtype=np.int16).reshape(info.height, info.width)
    ys, xs = np.nonzero((grid == 0) | (grid >= 65))
    gx = info.origin.position.x + (xs + 0.5) * info.resolution
    gy = info.origin.position.y + (ys + 0.5) * info.resolution
    return gx, gy, grid[ys, xs] == 0


def true_cells(gx, gy, start, origin, res, dyaw=0.0, dx=0.0, dy=0.0):
    """Cells of the true map (column, row) under SLAM map points (gx, gy): the SLAM frame put
    on the true one at the start pose, turned by dyaw and shifted by (dx, dy) metres."""
    sx, sy, syaw = start
    c, s = math.cos(syaw + dyaw), math.sin(syaw + dyaw)
    mx, my = sx + c * gx - s * gy + dx, sy + s * gx + c * gy + dy
    return np.floor((mx - origin[0]) / res).astype(int), np.floor((my - origin[1]) / res).astype(int)


def compare(slam, start, truth):
    """The SLAM map against the true one: of the cells it knows, the share whose
    free/occupied state agrees (an occupied cell agrees when the true map has a wall within one
    cell, the walls' drawn edge), in the SLAM frame as anchored at the start pose, and after
    the rigid shift (within 4 degrees, 0.3 m) that agrees best: that one measures the map's own
    consistency, the first also where it put the home. Coverage: the share of the true floor
    mapped free (anchored at the start)."""
    free, occupied, res, origin = truth
    th, tw = free.shape
    near_wall = near(occupied, 1)
    gx, gy, slam_free = known_cells(slam)

    def shifted(dyaw):
        return true_cells(gx, gy, start, origin, res, dyaw)

    def agreement(cx, cy):
        inside = (cx >= 0) & (cy >= 0) & (cx < tw) & (cy < th)
        cxi, cyi, f = cx[inside], cy[inside], slam_free[inside]
        ok = np.where(f, free[cyi, cxi], near_wall[cyi, cxi])
        return ok.sum() / max(1, len(slam_free))

    cx, cy = shifted(0.0)
    anchored = agreement(cx, cy)
    best = (anchored, 0.0, 0, 0)
    shift = int(round(0.3 / res))
    for dyaw in np.radians(np.arange(-4.0, 4.01, 0.5)):
        ax, ay = shifted(dyaw)
        for dx in range(-shift, shift + 1):
            for dy in range(-shift, shift + 1):
                a = agreement(ax + dx, ay + dy)
                if a > best[0]:
                    best = (a, math.degrees(dyaw), dx * res, dy * res)
    inside = (cx >= 0) & (cy >= 0) & (cx < tw) & (cy < th) & slam_free
    mapped_free = np.zeros_like(free)
    mapped_free[cy[inside], cx[inside]] = True
    return {"known_cells": int(len(slam_free)), "agreement": float(anchored),
            "aligned_agreement": float(best[0]),
            "alignment": {"yaw_deg": best[1], "x_m": best[2], "y_m": best[3]},
            "coverage": float((mapped_free & free).sum() / max(1, free.sum()))}


def save_and_load_back(pkg):
    """The map as the backend's map_saver saves it (`rosrun PKG map_saver -f DIR/home`), then as
    the backend's map_server serves the saved YAML back (under /saved/...)."""
    with tempfile.TemporaryDirectory() as d:
        base = os.path.join(d, "home")
        subprocess.run(["rosrun", pkg, "map_saver", "-f", base, "__name:=mapping_check_saver"],
                       check=True, timeout=120, stdout=subprocess.DEVNULL)
        return served(base + ".yaml", pkg)


def served(yaml_path, pkg="considerate"):
    """A saved map as the backend's map_server (`rosrun PKG map_server`) serves it, under
    /saved/..."""
    server = subprocess.Popen(["rosrun", pkg, "map_server", yaml_path, "__name:=saved_map_server",
                               "map:=/saved/map", "map_metadata:=/saved/map_metadata",
                               "static_map:=/saved/static_map"], stdout=subprocess.DEVNULL)
    try:
        rospy.wait_for_service("/saved/static_map", timeout=60)
        return rospy.ServiceProxy("/saved/static_map", GetMap)().map
    finally:
        server.terminate()
        server.wait(timeout=20)


def as_saved(values):
    """map_saver's thresholds as map_server reads them back: >= 65 occupied, 0..25 free."""
    v = np.array(values, dtype=np.int16)
    return np.where(v >= 65, 100, np.where((v >= 0) & (v <= 25), 0, -1))


def widest_path(grid, a, b):
    """The shortest path from a to b among those keeping the most clearance from the walls
    (up to PATH_CLEARANCE): through a narrow door it goes down the middle."""
    clearance = PATH_CLEARANCE
    while clearance > FOOTPRINT:
        found = grid.path(a, b, clearance)
        if found:
            return found
        clearance -= 0.025
    raise AssertionError("no path from %s to %s in the true map" % (a, b))


def slam_pose_error(tf_buffer, start, truth):
    """Distance between the SLAM pose of the base (tf map -> base_footprint) and the true
    one in the SLAM frame (None: no transform)."""
    try:
        t = tf_buffer.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(1.0)).transform
    except tf2_ros.TransformException:
        return None
    sx, sy, syaw = start
    dx, dy = truth[0] - sx, truth[1] - sy
    c, s = math.cos(syaw), math.sin(syaw)
    return math.hypot(t.translation.x - (c * dx + s * dy), t.translation.y - (-s * dx + c * dy))


def angle(a):
    return math.atan2(math.sin(a), math.cos(a))


def follower(path):
    """The person's hand on the remote control along `path` [(x, y)] on Pepper's
    omnidirectional base: a step(pose) that steers towards the point a lookahead ahead on the
    path (so corners are cut by little more than a cell), turning to face the way it goes (the
    laser looks ahead); None (done) when at its end within 0.1 m."""
    end, at = path[-1], [0]

    def step(pose):
        x, y, yaw = pose
        if math.hypot(end[0] - x, end[1] - y) < 0.1:
            return None
        # the nearest path point ahead, then the first one a lookahead beyond it
        i = at[0]
        while i + 1 < len(path) and math.hypot(path[i + 1][0] - x, path[i + 1][1] - y) <= math.hypot(path[i][0] - x, path[i][1] - y):
            i += 1
        at[0] = j = i
        while j + 1 < len(path) and math.hypot(path[j][0] - x, path[j][1] - y) < LOOKAHEAD:
            j += 1
        dx, dy = path[j][0] - x, path[j][1] - y
        d = math.hypot(dx, dy)
        heading = angle(math.atan2(dy, dx) - yaw)
        # slow while the heading is far off, so the laser sees where the base goes
        speed = min(MAX_V, 2.0 * d) * max(0.2, math.cos(heading))
        return speed * math.cos(heading), speed * math.sin(heading), max(-MAX_W, min(MAX_W, 2.0 * heading))
    return step


def one_turn():
    """A step(pose) for one full turn on the spot (the laser sees the whole room)."""
    turned, last = [0.0], [None]

    def step(pose):
        if last[0] is not None:
            turned[0] += abs(angle(pose[2] - last[0]))
        last[0] = pose[2]
        return None if turned[0] >= 2 * math.pi else (0.0, 0.0, MAX_W)
    return step


class Mapping(unittest.TestCase):
    def test_slam_maps_the_household(self):
        rospy.init_node("mapping_check")
        # in lockstep this node is a member (before Nav: the clock waits for its hello)
        lockstep = rospy.get_param("/lockstep", False)
        driver = lockstep_member.LockstepDriver() if lockstep else None
        nav = nav_common.Nav()
        driver = driver or lockstep_member.FreeDriver(nav)
        truth = true_map()
        free, _, res, origin = truth
        grid = Grid.of_free(free, res, origin[0], origin[1])
        start = nav.pose()
        nodes = nav_common.graph_nodes()
        tf_buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf_buffer)
        t0 = rospy.get_time()
        unreached, driven, slam_errors = [], 0.0, []
        for b in sorted(nodes):
            name, bx, by = nodes[b]
            here = driver.pose()
            length, path = widest_path(grid, here[:2], (bx, by))
            ok = driver.drive(follower(path), timeout=60.0 + 4.0 * length / MAX_V)
            if not ok:
                unreached.append(name)
            driver.drive(one_turn(), timeout=30.0)
            driven += length
            slam_errors.append(slam_pose_error(tf_buffer, start, driver.pose()))
            rospy.loginfo("mapping: %s %s (%.1f m)", name, "reached" if ok else "NOT reached", length)
        rospy.wait_for_service("/dynamic_map", timeout=60)
        # one map update after the last scan: the map comes every map_update_interval
        driver.wait(rospy.get_param("/slam_gmapping/map_update_interval", 2.0) + 1.0)
        driver.release()
        slam = rospy.ServiceProxy("/dynamic_map", GetMap)().map
        # saved and served back by the backend's own map_saver and map_server
        saver = rospy.get_param("~map_saver_pkg", "considerate")
        saved = save_and_load_back(saver)
        same_grid = (saved.info.width, saved.info.height) == (slam.info.width, slam.info.height) \
            and abs(saved.info.resolution - slam.info.resolution) < 1e-6 \
            and abs(saved.info.origin.position.x - slam.info.origin.position.x) < 1e-6 \
            and abs(saved.info.origin.position.y - slam.info.origin.position.y) < 1e-6
        same_cells = same_grid and bool((as_saved(saved.data) == as_saved(slam.data)).all())
        figures = compare(slam, start, truth)
        if os.environ.get("MAPPING_DUMP"):  # for a look at the map: np.load(...)
            np.savez(os.environ["MAPPING_DUMP"], data=np.array(slam.data, dtype=np.int16),
                     w=slam.info.width, h=slam.info.height, res=slam.info.resolution,
                     ox=slam.info.origin.position.x, oy=slam.info.origin.position.y,
                     start=np.array(start), track=np.array(nav.track_since(0)))
        figures.update({"driven_m": driven, "sim_s": rospy.get_time() - t0,
                        "slam_pose_error_m": slam_errors, "collisions": nav.collisions,
                        "unreached": unreached})
        print("MAPPING " + json.dumps(figures), flush=True)
        summary = ("slam: %d known cells, %.1f %% agree with the true map (%.1f %% aligned), %.1f %% of the true floor mapped"
                   % (figures["known_cells"], 100 * figures["agreement"], 100 * figures["aligned_agreement"], 100 * figures["coverage"]))
        rospy.loginfo(summary)
        self.assertTrue(same_grid, "%s map_saver + map_server: %s, not the SLAM map's %s" % (saver, saved.info, slam.info))
        self.assertTrue(same_cells, "%s map_saver + map_server changed cells of the map" % saver)
        self.assertEqual(unreached, [])
        self.assertEqual(nav.collisions, [])
        self.assertGreaterEqual(figures["aligned_agreement"], rospy.get_param("~min_aligned_agreement", 0.92), summary)
        self.assertGreaterEqual(figures["agreement"], rospy.get_param("~min_agreement", 0.85), summary)
        self.assertGreaterEqual(figures["coverage"], rospy.get_param("~min_coverage", 0.75), summary)


if __name__ == "__main__":
    rostest.rosrun("considerate", "mapping_check", Mapping)
