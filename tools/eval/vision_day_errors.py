#!/usr/bin/python3
"""Visual perception over a recorded day (VISION=1 ./demo.sh): how far each localized person
on /considerate/vision/people is from where maps/household_people_sim.yaml puts the nearest
simulated person, and whether a recognised person is that one, split by whether the robot
was standing still or moving (its /odom twist at the frame's stamp).

    tools/eval/vision_day_errors.py demo-output/household_day.bag [PEOPLE_SIM.yaml]
"""
import bisect
import math
import os
import sys

import rosbag
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PEOPLE = os.path.join(HERE, "..", "..", "maps", "household_people_sim.yaml")
MOVING_SPEED = 0.05  # m/s
MOVING_TURN = 0.10   # rad/s


def stats(xs):
    if not xs:
        return "none"
    xs = sorted(xs)
    mean = sum(xs) / len(xs)
    return "n %d, mean %.3f m, median %.3f m, p90 %.3f m, max %.3f m" % (
        len(xs), mean, xs[len(xs) // 2], xs[min(len(xs) - 1, int(0.9 * len(xs)))], xs[-1])


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    bag_path = sys.argv[1]
    people_path = sys.argv[2] if len(sys.argv) > 2 else DEFAULT_PEOPLE
    with open(people_path) as f:
        truth = {p["name"]: (p["x"], p["y"]) for p in yaml.safe_load(f)["people"]}
    try:
        bag = rosbag.Bag(bag_path)
    except Exception as e:  # a corrupt or missing bag: one line, not a traceback
        sys.exit("vision_day_errors: %s: not a readable rosbag file (%s)" % (bag_path, e))
    odom_t, odom_v = [], []
    percepts = []
    with bag:
        for topic, m, _ in bag.read_messages(topics=["/odom", "/considerate/vision/people"]):
            if topic == "/odom":
                odom_t.append(m.header.stamp.to_sec())
                tw = m.twist.twist
                odom_v.append((math.hypot(tw.linear.x, tw.linear.y), abs(tw.angular.z)))
            else:
                percepts.append(m)
    if not percepts:
        sys.exit("vision_day_errors: %s has no /considerate/vision/people (record a day with VISION=1 ./demo.sh)" % bag_path)
    order = sorted(range(len(odom_t)), key=lambda i: odom_t[i])
    odom_t = [odom_t[i] for i in order]
    odom_v = [odom_v[i] for i in order]

    def moving(t):
        i = bisect.bisect_left(odom_t, t)
        near = [j for j in (i - 1, i) if 0 <= j < len(odom_t)]
        if not near:
            return False
        j = min(near, key=lambda k: abs(odom_t[k] - t))
        v, w = odom_v[j]
        return v > MOVING_SPEED or w > MOVING_TURN

    errors = {False: [], True: []}
    named = {False: [0, 0], True: [0, 0]}  # [right, wrong]
    unnamed = 0
    by_person = {}
    for m in percepts:
        mv = moving(m.header.stamp.to_sec())
        for p in m.people:
            if not p.localized:
                continue
            nearest, d = min(((n, math.hypot(p.position.x - x, p.position.y - y)) for n, (x, y) in truth.items()),
                             key=lambda nd: nd[1])
            errors[mv].append(d)
            by_person.setdefault(nearest, []).append(d)
            if p.name:
                named[mv][0 if p.name.lower() == nearest.lower() else 1] += 1
            else:
                unnamed += 1
    print("vision_day_errors: %s: %d frames, %d with people" % (bag_path, len(percepts), sum(1 for m in percepts if m.people)))
    for mv, label in ((False, "robot still "), (True, "robot moving")):
        right, wrong = named[mv]
        print("  %s: localization %s; recognised %d right, %d wrong" % (label, stats(errors[mv]), right, wrong))
    print("  all         : localization %s; %d localized people not recognised" % (stats(errors[False] + errors[True]), unnamed))
    for n in sorted(by_person):
        print("  %-6s: %s" % (n, stats(by_person[n])))


if __name__ == "__main__":
    main()
