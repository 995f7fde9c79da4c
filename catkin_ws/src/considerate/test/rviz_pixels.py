#!/usr/bin/python3
"""Pixel check of an rviz screenshot of sim.launch (top-down view of the household).
Exits 0 only if the map is drawn (unknown margin, walls and free floor where the household
map has them), the graph markers sit on the nodes, and the robot is drawn at its start pose;
prints what it measured."""
import subprocess
import sys

# maps/household.yaml: origin (-0.5, -0.5), 156 x 256 cells of 0.05 m
MAP_X0, MAP_Y0, MAP_W, MAP_H = -0.5, -0.5, 7.8, 12.8
ROBOT = (4.6, 7.1)                       # sim.launch start pose (map frame)
LOCAL_COSTMAP_HALF = 2.2                 # half the local costmap window, and a margin, m
UNKNOWN = (112, 137, 134)                # rviz "map" colour scheme
WALLS = [(0.07, 5.0), (6.73, 3.0), (3.4, 0.07), (1.0, 8.05), (0.6, 2.55), (3.35, 10.0), (3.85, 6.0)]
FLOOR = [(1.0, 9.0), (2.0, 7.35), (2.5, 1.5), (5.0, 10.5), (3.0, 4.0)]
# maps/household_graph.yaml node positions: graph_markers draws a blue sphere on each
NODES = [(1.90, 9.60), (4.40, 9.90), (5.90, 7.35), (3.00, 7.35), (2.60, 4.60), (5.25, 3.30),
         (1.30, 1.10), (5.00, 1.60), (2.80, 3.30)]


def load(path):
    ppm = subprocess.run(["convert", path, "-depth", "8", "ppm:-"], check=True,
                         stdout=subprocess.PIPE).stdout
    parts = ppm.split(maxsplit=4)
    assert parts[0] == b"P6", parts[0]
    return int(parts[1]), int(parts[2]), parts[4]


def main(path):
    w, h, d = load(path)
    px = lambda x, y: tuple(d[(y * w + x) * 3:(y * w + x) * 3 + 3])
    near = lambda c, ref, tol: max(abs(a - b) for a, b in zip(c, ref)) <= tol
    # the unknown margin around the house frames the whole map
    xs, ys = [], []
    for y in range(0, h, 2):
        row = d[y * w * 3:(y + 1) * w * 3]
        for x in range(0, w, 2):
            if near(row[x * 3:x * 3 + 3], UNKNOWN, 6):
                xs.append(x)
                ys.append(y)
    if len(xs) < 2000:
        print("FAIL: map not drawn (%d pixels of rviz's unknown colour)" % len(xs))
        return 1
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    aspect = (x1 - x0) / (y1 - y0)
    print("map area: x %d..%d y %d..%d, aspect %.3f (map %.3f)" % (x0, x1, y0, y1, aspect, MAP_W / MAP_H))
    if y1 - y0 < 300 or abs(aspect - MAP_W / MAP_H) > 0.03:
        print("FAIL: the drawn map does not have the household map's shape")
        return 1
    sx, sy = (x1 - x0) / MAP_W, (y1 - y0) / MAP_H
    to_px = lambda wx, wy: (int(round(x0 + (wx - MAP_X0) * sx)), int(round(y1 - (wy - MAP_Y0) * sy)))
    # the local costmap (rviz/considerate.rviz: a 4 m window about the robot) tints what
    # lies under it; only the map outside it is checked
    outside = lambda p: max(abs(p[0] - ROBOT[0]), abs(p[1] - ROBOT[1])) > LOCAL_COSTMAP_HALF
    bad = []
    for p in filter(outside, WALLS):
        c = px(*to_px(*p))
        if max(c) > 30:
            bad.append("wall at %s drawn as %s" % (p, c))
    floor_points = list(filter(outside, FLOOR))
    floor = [px(*to_px(*p)) for p in floor_points]
    for p, c in zip(floor_points, floor):
        if min(c) < 200:
            bad.append("floor at %s drawn as %s" % (p, c))
    if bad:
        print("FAIL: " + "; ".join(bad))
        return 1
    print("walls and floor at %d + %d known places drawn as in the map"
          % (len(list(filter(outside, WALLS))), len(floor_points)))
    blue = [p for p in NODES if (lambda c: c[2] > c[0] + 80 and c[2] > 150)(px(*to_px(*p)))]
    print("graph markers: %d of %d node spheres drawn" % (len(blue), len(NODES)))
    if len(blue) < len(NODES):
        print("FAIL: graph markers missing at %s" % sorted(set(NODES) - set(blue)))
        return 1
    free_colour = max(set(floor), key=floor.count)
    # the robot's body (radius ~0.24 m) must not look like the empty floor
    cx, cy = to_px(*ROBOT)
    r = int(0.18 * sx)
    body = [px(x, y) for y in range(cy - r, cy + r + 1) for x in range(cx - r, cx + r + 1)
            if (x - cx) ** 2 + (y - cy) ** 2 <= r * r]
    differ = sum(1 for c in body if not near(c, free_colour, 25))
    frac = differ / len(body)
    print("robot at %s -> pixel (%d, %d): %.0f %% of %d pixels differ from the floor"
          % (ROBOT, cx, cy, 100 * frac, len(body)))
    if frac < 0.3:
        print("FAIL: no robot drawn at the start pose")
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
