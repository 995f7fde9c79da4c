#!/usr/bin/python3
"""Benchmark of the running task planner (issue 4): end-to-end decision latency, from an
instruction published on /instructions to the move_base goal it causes on move_base/goal,
with 10 and 200 instructions pending, and the node's CPU share from idle to busy.
Run through bench/task_planner.sh, which starts roscore, a stand-in move_base and the node."""
import os
import statistics
import sys
import threading
import time

import rospy
from considerate_msgs.msg import Instruction
from considerate_msgs.msg import PlannerStatus
from move_base_msgs.msg import MoveBaseActionGoal

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "catkin_ws", "src", "considerate", "test"))
from planner_common import instruction, wait_until  # noqa: E402

goals = []
latency = []
lock = threading.Lock()


def on_status(m):
    with lock:
        if not latency or latency[-1] != m.decision_latency:
            latency.append(m.decision_latency)


def on_goal(m):
    with lock:
        goals.append((time.monotonic(), m.goal.target_pose.pose.position.x, m.goal.target_pose.pose.position.y))


def cpu_seconds(pid):
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def main():
    pid = int(sys.argv[1])
    rospy.init_node("task_planner_bench")
    pub = rospy.Publisher("/instructions", Instruction, queue_size=1000)
    rospy.Subscriber("/move_base/goal", MoveBaseActionGoal, on_goal, queue_size=1000)
    rospy.Subscriber("/considerate/status", PlannerStatus, on_status, queue_size=1000)
    wait_until(lambda: pub.get_num_connections() > 0, 30, "the planner")
    time.sleep(1.0)
    next_id = [1]

    def send(dest, priority="neutral", gamma=None):
        m = instruction(next_id[0], dest, priority, duration=0.0)
        if gamma:
            m.gamma, m.beta = gamma, 0.999
        next_id[0] += 1
        pub.publish(m)

    cpu0, wall0 = cpu_seconds(pid), time.monotonic()
    print("Decision latency: instruction received by the node -> replanned and the move_base goal sent")
    print("(the node's own measurement, PlannerStatus.decision_latency); and, where the new instruction")
    print("changed the goal, as seen from outside: published here -> goal received here, which adds two")
    print("ROS hops (rosrust's sockets do not set TCP_NODELAY).\n")
    print("| pending | in-node median ms | in-node p90 ms | in-node max ms | outside median ms | samples |")
    print("|---:|---:|---:|---:|---:|---:|")
    for pending in (10, 200):
        while next_id[0] <= pending + (0 if pending == 10 else 10 + 40):
            send(1 + next_id[0] % 8)
            time.sleep(0.002)
        time.sleep(2.0)
        lat = []
        for k in range(20):
            # An urgent request alternately at two far-apart nodes, so that each one
            # changes where the robot must go next.
            with lock:
                before = len(goals)
                before_lat = len(latency)
            t = time.monotonic()
            send(0 if k % 2 == 0 else 7, gamma=1000.0 * (k + 1))
            wait_until(lambda: len(latency) > before_lat, 5, "the status")
            time.sleep(0.3)
            with lock:
                outside = (goals[before][0] - t) * 1e3 if len(goals) > before and goals[before][0] - t < 0.3 else None
                lat.append((outside, latency[before_lat] * 1e3))
            time.sleep(0.3)
        inside = sorted(x[1] for x in lat)
        outside = sorted(x[0] for x in lat if x[0] is not None)
        print("| %d | %.2f | %.2f | %.2f | %s | %d |" % (pending, statistics.median(inside), inside[int(0.9 * (len(inside) - 1))],
              inside[-1], "%.2f" % statistics.median(outside) if outside else "-", len(lat)))
    cpu1, wall1 = cpu_seconds(pid), time.monotonic()
    print("\nnode CPU share over the run (idle to busy, %d instructions): %.1f %% of one core"
          % (next_id[0] - 1, 100.0 * (cpu1 - cpu0) / (wall1 - wall0)))


if __name__ == "__main__":
    main()
