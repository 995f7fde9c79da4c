"""Shared pieces of the task planner rostests (imported by the *_check.py nodes)."""
import os
import threading
import time

import rospkg
import rospy
from considerate_msgs.msg import Instruction
from considerate_msgs.srv import AddInstruction, CancelInstruction, ListInstructions

PKG = rospkg.RosPack().get_path("considerate")
GRAPH = os.path.join(PKG, "maps", "household_graph.yaml")
REPO = os.path.normpath(os.path.join(PKG, "..", "..", ".."))

# Table 5-5
PRIORITIES = {"physical": (8.0, 0.98), "negative": (5.0, 0.96), "neutral": (3.0, 0.94),
              "positive": (2.0, 0.92), "self_generated": (1.0, 0.90)}


def instruction(id, destination, priority="neutral", duration=5.0, previous_id=Instruction.NONE,
                start_time=0.0, function="chat", source="alex", target="alex"):
    m = Instruction()
    m.id, m.destination, m.duration, m.previous_id, m.start_time = id, destination, duration, previous_id, start_time
    m.gamma, m.beta = PRIORITIES[priority]
    m.type = Instruction.TYPE_ROBOT if priority == "self_generated" else Instruction.TYPE_HUMAN
    m.source, m.target, m.status, m.function = source, target, priority, function
    return m


class Recorder:
    """Collects messages of one topic, thread-safely."""

    def __init__(self, topic, kind):
        self.items, self.lock = [], threading.Lock()
        self.sub = rospy.Subscriber(topic, kind, self._add, queue_size=100000)

    def _add(self, m):
        with self.lock:
            self.items.append(m)

    def get(self):
        with self.lock:
            return list(self.items)


def services(timeout=60):
    for s in ("add_instruction", "cancel_instruction", "list_instructions"):
        rospy.wait_for_service("/considerate/" + s, timeout=timeout)
    return (rospy.ServiceProxy("/considerate/add_instruction", AddInstruction),
            rospy.ServiceProxy("/considerate/cancel_instruction", CancelInstruction),
            rospy.ServiceProxy("/considerate/list_instructions", ListInstructions))


def wait_until(cond, timeout, what, poll=0.0005):
    """Wait (wall clock) until cond() is true."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return
        time.sleep(poll)
    raise AssertionError("timed out waiting for " + what)
