#!/usr/bin/python3
"""Pixel check for cargo xtask rviz-planner-shot: the screenshot shows the planner's markers.
Counts pixels of the plan line's green (0.1, 0.9, 0.3), of reward-ripple cylinders
(from blue to red, saturated) and of the pending-instruction labels' yellow
(1.0, 0.85, 0.2). Exit 0 when each is present."""
import subprocess
import sys


def pixels(path):
    out = subprocess.run(["convert", path, "-depth", "8", "rgb:-"], capture_output=True, check=True).stdout
    return [out[i:i + 3] for i in range(0, len(out), 3)]


def main():
    px = pixels(sys.argv[1])
    green = sum(1 for r, g, b in px if g > 150 and r < 90 and b < 120 and g - r > 100)
    ripple = sum(1 for r, g, b in px if (r > 120 and g < 60 and b < 200 and b > 20) or (b > 150 and r < 60 and g < 60))
    yellow = sum(1 for r, g, b in px if r > 200 and g > 160 and b < 90)
    print("plan-green %d, ripple %d, label-yellow %d" % (green, ripple, yellow))
    ok = green > 50 and ripple > 200 and yellow > 50
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
