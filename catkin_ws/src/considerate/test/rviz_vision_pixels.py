#!/usr/bin/python3
"""Pixel check for cargo xtask rviz-vision-shot: the screenshot shows the annotated camera image of
/considerate/vision/image in the left dock (Carol's yellow shirt, the green skeleton, the
yellow-orange person box, the red joints) and the household map in the 3-D view (rviz's unknown
colour around it). Exit 0 when each is there."""
import subprocess
import sys

DOCK_RIGHT = 345          # the left dock ends here at 1280x800
UNKNOWN = (112, 137, 134)  # rviz "map" colour scheme


def load(path):
    ppm = subprocess.run(["convert", path, "-depth", "8", "ppm:-"], check=True, stdout=subprocess.PIPE).stdout
    parts = ppm.split(maxsplit=4)
    assert parts[0] == b"P6", parts[0]
    return int(parts[1]), int(parts[2]), parts[4]


def main(path):
    w, h, d = load(path)
    dock = {"shirt": 0, "skeleton": 0, "box": 0, "joints": 0}
    unknown = 0
    for y in range(h):
        for x in range(w):
            i = (y * w + x) * 3
            r, g, b = d[i], d[i + 1], d[i + 2]
            if x < DOCK_RIGHT:
                if r > 200 and 170 < g < 230 and b < 90 and r - g < 50:
                    dock["shirt"] += 1       # Carol's shirt (234, 209, 41), shaded
                if g > 200 and r < 120 and b < 120:
                    dock["skeleton"] += 1    # bones (60, 255, 60)
                if r > 230 and 180 < g < 215 and b < 40:
                    dock["box"] += 1         # person box (255, 200, 0)
                if r > 200 and g < 80 and b < 80:
                    dock["joints"] += 1      # joints (255, 40, 40)
            elif max(abs(a - c) for a, c in zip((r, g, b), UNKNOWN)) <= 6:
                unknown += 1
    print("camera pane: %s; map: %d pixels of the unknown margin" % (dock, unknown))
    ok = dock["shirt"] > 300 and dock["skeleton"] > 30 and dock["box"] > 30 and dock["joints"] > 10 and unknown > 8000
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
