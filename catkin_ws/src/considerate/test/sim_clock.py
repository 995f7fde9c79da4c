#!/usr/bin/python3
"""Publishes /clock for tests: simulated time runs ~speed times faster than the wall clock,
starting at ~start seconds. Launch files that use it set /use_sim_time to true."""
import time

import rospy
from rosgraph_msgs.msg import Clock


def main():
    rospy.init_node("sim_clock")
    speed = float(rospy.get_param("~speed", 10.0))
    start = float(rospy.get_param("~start", 1.0))
    pub = rospy.Publisher("/clock", Clock, queue_size=1)
    t0 = time.monotonic()
    while not rospy.core.is_shutdown():
        pub.publish(Clock(clock=rospy.Time.from_sec(start + speed * (time.monotonic() - t0))))
        time.sleep(0.005)


if __name__ == "__main__":
    main()
