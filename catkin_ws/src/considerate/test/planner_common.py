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

    def clear(self):
        with self.lock:
            self.items = []


def answers_flow(add, accepted, rejected, timeout=30):
    """Make sure the planner's answers reach `accepted` and `rejected` before
    a test counts them. A publisher adds a new subscriber a moment after the
    subscriber sees itself connected (rosrust hands the socket to its sending
    thread through a queue); answers published in that gap are never
    delivered, and on a loaded machine the gap lasts seconds. So: probe
    through the service (a valid instruction, then the same id again, which
    is refused as a duplicate) until one answer of each kind has arrived.
    Returns the probes' ids (they are real instructions in the buffer);
    the recorders are emptied."""
    connected([accepted, rejected], timeout)
    probes = []
    end = time.monotonic() + timeout
    while not (accepted.get() and rejected.get()):
        if time.monotonic() > end:
            raise AssertionError("no answer on %s and %s to %d probes" % (accepted.sub.resolved_name, rejected.sub.resolved_name, len(probes)))
        probes.append(1 + len(probes))
        add(instruction(probes[-1], 4, duration=0.0))
        add(instruction(probes[-1], 4, duration=0.0))
        time.sleep(0.1)
    accepted.clear()
    rejected.clear()
    return probes


def connected(recorders, timeout=30):
    """Wait until every recorder is connected to a publisher of its topic:
    messages published before the TCP connection is made are never delivered
    (on a loaded machine that takes seconds), so a test that counts answers
    must not send anything before."""
    wait_until(lambda: all(r.sub.get_num_connections() > 0 for r in recorders), timeout,
               "subscriptions to " + ", ".join(r.sub.resolved_name for r in recorders), poll=0.01)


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
