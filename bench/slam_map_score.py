#!/usr/bin/python3
"""A saved SLAM map (map_server's format, in the SLAM's own frame: the robot's start) against
a home's true map, with slam_bench.py's measures: occupied and free precision and recall after
the best small rigid shift, and that shift. With `slam_replay --map-out`, a setting of the
mapper is scored on a recorded bag in seconds:

    source catkin_ws/env.sh && bench/slam_export.py ~/.cache/considerate/slam_bags/flat.bag flat.txt
    cargo run --release -p considerate_nav --example slam_replay -- flat.txt --map-out flat_map
    bench/slam_map_score.py flat flat_map.yaml"""
import os
import sys
import types

import numpy as np

import slam_bench
from mapping_check import true_map


def as_message(yaml_path):
    """The saved map as the OccupancyGrid fields map_scores reads (-1 / 0 / 100)."""
    free, occ, res, origin = true_map(yaml_path)
    h, w = free.shape
    data = np.full((h, w), -1, dtype=np.int16)
    data[free], data[occ] = 0, 100
    position = types.SimpleNamespace(x=origin[0], y=origin[1])
    info = types.SimpleNamespace(width=w, height=h, resolution=res,
                                 origin=types.SimpleNamespace(position=position))
    return types.SimpleNamespace(info=info, data=data.ravel().tolist())


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in slam_bench.HOMES:
        sys.exit(__doc__ + "\n\nhomes: " + ", ".join(slam_bench.HOMES))
    home, path = sys.argv[1], sys.argv[2]
    if not os.path.exists(path):
        sys.exit("slam_map_score: %s: no such file" % path)
    truth = true_map(slam_bench.HOMES[home] + ".yaml")
    scores, _ = slam_bench.map_scores(as_message(path), slam_bench.start_of(home), truth)
    a = scores.pop("alignment")
    print("slam_map_score: %s %s: %s; aligned by %.1f deg, (%.2f, %.2f) m" % (
        home, path, ", ".join("%s %.3f" % (k.replace("_", " "), v) for k, v in scores.items()),
        a["yaw_deg"], a["x_m"], a["y_m"]))


if __name__ == "__main__":
    main()
