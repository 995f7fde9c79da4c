#!/usr/bin/python3
"""Drives the simulated Pepper round the household's semantic nodes through our move_base
until shut down (for cargo xtask nav-cpu-bench); logs each goal's result."""
import math

import rospy

import nav_common


def main():
    rospy.init_node("nav_tour_drive")
    nav = nav_common.Nav()
    nodes = nav_common.graph_nodes()
    order = [2, 3, 0, 1, 2, 4, 5, 7, 8, 6, 4, 3]
    i, prev = 0, nodes[2]
    while not rospy.is_shutdown():
        name, x, y = nodes[order[i % len(order)]]
        state, text, secs = nav.drive(x, y, math.atan2(y - prev[2], x - prev[1]))
        rospy.loginfo("nav_tour_drive: %s state %s in %.1f s %s", name, state, secs, text)
        print("goal %s: state %s in %.1f s" % (name, state, secs), flush=True)
        prev = (name, x, y)
        i += 1


if __name__ == "__main__":
    main()
