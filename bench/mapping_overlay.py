#!/usr/bin/python3
"""Draw a SLAM map over the true one: `MAPPING_DUMP=/tmp/m.npz ./test.sh --only
mapping_ros.test` saves the map mapping_check.py measured, then
    bench/mapping_overlay.py /tmp/m.npz out.png     (after `source catkin_ws/env.sh`)
draws, on the true map (maps/household.yaml: walls grey), the SLAM map's occupied cells red and
its free cells that lie on a true wall blue, through the start pose as mapping_check.py
compares them, and the driven path (ground truth) green."""
import math
import os
import sys

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test"))
from mapping_check import true_map  # noqa: E402


def main(dump, out, scale=4):
    d = np.load(dump)
    grid = d["data"].reshape(int(d["h"]), int(d["w"]))
    free, occupied, res, origin = true_map()
    h, w = free.shape
    img = np.full((h, w, 3), 255, np.uint8)
    img[occupied] = (150, 150, 150)
    sx, sy, syaw = d["start"]
    c, s = math.cos(syaw), math.sin(syaw)

    def cells(x, y):
        return np.floor((x - origin[0]) / res).astype(int), np.floor((y - origin[1]) / res).astype(int)

    ys, xs = np.nonzero(grid >= 0)
    gx, gy = d["ox"] + (xs + 0.5) * d["res"], d["oy"] + (ys + 0.5) * d["res"]
    cx, cy = cells(sx + c * gx - s * gy, sy + s * gx + c * gy)
    inside = (cx >= 0) & (cy >= 0) & (cx < w) & (cy < h)
    values = grid[ys, xs]
    occ = inside & (values >= 65)
    img[cy[occ], cx[occ]] = (220, 0, 0)
    wrong = inside & (values == 0)
    wrong[wrong] = occupied[cy[wrong], cx[wrong]]
    img[cy[wrong], cx[wrong]] = (0, 0, 255)
    track = d["track"]
    tx, ty = cells(track[:, 0], track[:, 1])
    img[ty, tx] = (0, 160, 0)
    Image.fromarray(img[::-1]).resize((w * scale, h * scale), Image.NEAREST).save(out)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: mapping_overlay.py DUMP.npz OUT.png")
    main(sys.argv[1], sys.argv[2])
