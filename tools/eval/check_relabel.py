#!/usr/bin/env python3
"""Checks that the shoulder and hip labels of test/vision/ground_truth.yaml are the merge of
the two annotators' independent placements (test/vision/relabel/annotator_{1,2}.yaml, made
from relabel/tasks.yaml), and prints how far the two agree.

Merge rule: the mean of the two placements (rounded to the pixel); a point is left out
where either annotator put it outside the image (null) or the two are more than 0.1 of
max(box width, box height) apart.

    tools/eval/check_relabel.py    (exit 1 on any label that does not follow the rule)
"""
import math
import os
import sys

import yaml

VISION = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                      "catkin_ws", "src", "considerate", "test", "vision")
APART = 0.1


def load(name):
    with open(os.path.join(VISION, name)) as f:
        return yaml.safe_load(f)


def main():
    truth = load("ground_truth.yaml")["images"]
    people = {}
    for im in truth:
        for k, p in enumerate(im.get("people", [])):
            people[(im["file"], k)] = p
    one, two = load("relabel/annotator_1.yaml"), load("relabel/annotator_2.yaml")
    wrong, kept, left_out, apart = [], 0, [], []
    for a, b in zip(one, two):
        key = (a["file"], a["person"])
        if key != (b["file"], b["person"]):
            sys.exit(f"check_relabel: the annotators' lists differ at {key}")
        p = people[key]
        box = p["box"]
        size = max(box[2] - box[0], box[3] - box[1])
        for name, pa in a["keypoints"].items():
            pb = b["keypoints"].get(name)
            label = p.get("keypoints", {}).get(name)
            if pa is None or pb is None or math.dist(pa, pb) > APART * size:
                left_out.append((key, name))
                if label is not None:
                    wrong.append(f"{key} {name}: labelled {label}, should be left out")
                continue
            apart.append(math.dist(pa, pb) / size)
            want = [round((pa[0] + pb[0]) / 2), round((pa[1] + pb[1]) / 2)]
            kept += 1
            if label != want:
                wrong.append(f"{key} {name}: labelled {label}, the merge is {want}")
    print(f"check_relabel: {kept} points kept, {len(left_out)} left out "
          f"({', '.join(f'{f}#{k} {n}' for (f, k), n in left_out)})")
    apart.sort()
    print(f"check_relabel: the annotators apart by (fraction of the box size) median "
          f"{apart[len(apart) // 2]:.3f}, max {apart[-1]:.3f}")
    for w in wrong:
        print(f"check_relabel: {w}")
    sys.exit(1 if wrong else 0)


if __name__ == "__main__":
    main()
