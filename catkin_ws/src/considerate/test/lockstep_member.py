"""A test node that steers Pepper on /cmd_vel itself, as a member of the lockstep loop
(docs/ros.md, "Lockstep: the step handshake"), so its commands land at the steps they were
computed for whatever the machine's load, and the clock needs no real-time cap.

`LockstepDriver.drive(step, timeout)` runs `step(pose)` at every turn (every `period`
simulated s) on the ground-truth pose of that step and sends the command it returns, until it
returns None or `timeout` simulated s pass; then it sends a stop. `wait(secs)` lets simulated
time pass standing still. Between one drive and the next the member holds its answer (up to
HOLD s wall) so the next one starts at the very next step, however long the test took to
compute it, and no drive starts before `start` (simulated s; until then turns are answered at
once and after it they are held too): so every drive starts at the same step, and in the same
phase with the laser's scans, on an idle and on a loaded machine. After `release()` it answers
at once. `FreeDriver` does the same on a free-running clock
(upstream stacks, which take no part in the handshake). The node's name must be in
pepper_sim's `~lockstep_members`."""
import queue
import threading
import time

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from considerate_msgs.msg import LockstepAck, LockstepStep

import nav_common

TRUTH = "/base_pose_ground_truth"
CMD = "/cmd_vel"
HOLD = 2.0   # s wall a turn between two drives waits for the next (under /lockstep_timeout)


def twist(vx, vy, wz):
    t = Twist()
    t.linear.x, t.linear.y, t.angular.z = vx, vy, wz
    return t


class FreeDriver:
    """drive() on a free-running clock: a command every `period` simulated s."""

    def __init__(self, nav, period=0.05):
        self.nav, self.period = nav, period
        self.cmd = rospy.Publisher(CMD, Twist, queue_size=1)
        while self.cmd.get_num_connections() == 0 and not rospy.is_shutdown():
            time.sleep(0.05)

    def drive(self, step, timeout):
        t0 = rospy.get_time()
        done = False
        while not done and rospy.get_time() - t0 < timeout and not rospy.is_shutdown():
            c = step(self.nav.pose())
            done = c is None
            if not done:
                self.cmd.publish(twist(*c))
                self.nav.sleep_sim(self.period)
        self.cmd.publish(twist(0.0, 0.0, 0.0))
        return done

    def pose(self):
        return self.nav.pose()

    def wait(self, secs):
        self.nav.sleep_sim(secs)

    def release(self):
        pass


class _Drive:
    """One drive() of LockstepDriver: its step function, its end (set at its first turn),
    whether it got there, and the event the caller waits on."""

    def __init__(self, step, timeout):
        self.step, self.timeout = step, timeout
        self.end = None
        self.reached = False
        self.finished = threading.Event()


class LockstepDriver:
    """drive() as a lockstep member: a command at every turn, counted for the simulator."""

    def __init__(self, period=0.05, start=2.0):
        self.node = rospy.get_name()
        self.period, self.start = period, start
        self.timeout = float(rospy.get_param("/lockstep_timeout", 5.0))
        self.cv = threading.Condition()
        self.received = {}           # publisher -> ground-truth messages received
        self.baseline_sent, self.baseline_received = {}, {}
        self.pose_now = None
        self.cmds_sent = 0
        self.joined = False
        self.job = None              # the _Drive under way
        self.holding = True          # from `start` on until release(): hold the turn for a drive
        self.steps = queue.Queue()
        self.cmd = rospy.Publisher(CMD, Twist, queue_size=100)
        self.ack = rospy.Publisher("/lockstep/ack", LockstepAck, queue_size=100)
        rospy.Subscriber(TRUTH, Odometry, self._truth, queue_size=100)
        rospy.Subscriber("/lockstep/step", LockstepStep, self.steps.put, queue_size=100)
        threading.Thread(target=self._turns, daemon=True).start()

    def _truth(self, m):
        p = m.pose.pose
        with self.cv:
            self.pose_now = (p.position.x, p.position.y, nav_common.yaw_of(p.orientation))
            who = m._connection_header["callerid"]
            self.received[who] = self.received.get(who, 0) + 1
            self.cv.notify_all()

    def _answer(self, stamp):
        a = LockstepAck()
        a.stamp, a.node, a.next = stamp, self.node, 0.0 if stamp < 0 else stamp + self.period
        a.topics, a.counts = [CMD], [self.cmds_sent]
        self.ack.publish(a)

    def _missing(self, want):
        """Ground-truth messages counted by the turn that have not arrived yet."""
        return sum(max(0, (n - self.baseline_sent.get(p, 0))
                       - (self.received.get(p, 0) - self.baseline_received.get(p, 0)))
                   for p, n in want.items())

    def _turns(self):
        last_hello = 0.0
        while not rospy.is_shutdown():
            if not self.joined and time.monotonic() - last_hello > 0.5:
                self._answer(-1.0)
                last_hello = time.monotonic()
            try:
                s = self.steps.get(timeout=0.1)
            except queue.Empty:
                continue
            if s.turn != self.node:
                continue
            want = {p: n for p, t, n in zip(s.publishers, s.topics, s.counts) if t == TRUTH}
            if s.join:
                end = time.monotonic() + self.timeout
                while self.cmd.get_num_connections() == 0 and time.monotonic() < end:
                    time.sleep(0.01)
                with self.cv:
                    self.baseline_sent, self.baseline_received = want, dict(self.received)
                self.joined = True
                self._answer(s.stamp)
                continue
            if not self.joined:
                self._answer(s.stamp)
                continue
            with self.cv:
                if not self.cv.wait_for(lambda: self._missing(want) == 0, self.timeout):
                    rospy.logwarn("lockstep: %s runs t = %.3f without %d on %s", self.node,
                                  s.stamp, self._missing(want), TRUTH)
                job = None
                if s.stamp >= self.start - 1e-9:
                    if self.job is None and self.holding:
                        self.cv.wait_for(lambda: self.job is not None or not self.holding, HOLD)
                    job = self.job
                pose = self.pose_now
            if job is not None:
                self._run(job, s.stamp, pose)
            self._answer(s.stamp)

    def _run(self, job, stamp, pose):
        if job.end is None:
            job.end = stamp + job.timeout
        c = None if stamp >= job.end else job.step(pose)
        if c is None:
            c = (0.0, 0.0, 0.0)
            with self.cv:
                self.job = None
            job.reached = stamp < job.end
            job.finished.set()
        self.cmd.publish(twist(*c))
        self.cmds_sent += 1

    def drive(self, step, timeout):
        job = _Drive(step, timeout)
        with self.cv:
            self.job = job
            self.cv.notify_all()
        while not job.finished.wait(0.1):
            if rospy.is_shutdown():
                return False
        return job.reached

    def pose(self):
        """The ground truth of the step the loop is at (None before the first)."""
        with self.cv:
            return self.pose_now

    def wait(self, secs):
        self.drive(lambda pose: (0.0, 0.0, 0.0), secs)

    def release(self):
        """Answer every turn at once from now on (the test drives no more)."""
        with self.cv:
            self.holding = False
            self.cv.notify_all()
