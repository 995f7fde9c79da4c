#!/usr/bin/python3
"""rostest node for test/bad_input.test: a map YAML with a missing image, a bad resolution
or an unreadable PGM, and a graph YAML naming an unknown node, each give one clear error
line (file, field, problem) and a non-zero exit - run directly and through roslaunch."""
import os
import signal
import subprocess
import tempfile
import unittest

import rospkg
import rostest

PKG = rospkg.RosPack().get_path("considerate")
BAD = os.path.join(PKG, "test", "bad")
CASES = [  # (node, file, expected words in the single error line)
    ("map_server", "missing_image.yaml", ["missing_image.yaml", "field 'image'", "cannot read", "does_not_exist.pgm"]),
    ("map_server", "no_image_field.yaml", ["no_image_field.yaml", "field 'image'", "missing"]),
    ("map_server", "bad_resolution.yaml", ["bad_resolution.yaml", "field 'resolution'", "positive"]),
    ("map_server", "unreadable_pgm.yaml", ["unreadable_pgm.yaml", "field 'image'", "not_a_pgm.pgm", "not a PGM"]),
    ("graph_markers", "unknown_node_graph.yaml", ["unknown_node_graph.yaml", "field 'edges[1].to'", "unknown node id 9"]),
]


def node(name):
    return os.path.join(PKG, "bin", name)


class BadInput(unittest.TestCase):
    def test_direct_runs_fail_with_one_line(self):
        for exe, f, words in CASES:
            p = subprocess.run([node(exe), os.path.join(BAD, f)], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=30, universal_newlines=True)
            self.assertEqual(p.returncode, 1, "%s %s: exit %d" % (exe, f, p.returncode))
            lines = p.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, "%s %s: %r" % (exe, f, p.stderr))
            for w in words:
                self.assertIn(w, lines[0])
            self.assertNotIn("panicked", p.stderr)

    def test_roslaunch_shows_the_error_and_stops(self):
        env = dict(os.environ)
        # a free port below the ephemeral range (free_port.py says why)
        port = subprocess.check_output(["/usr/bin/python3", os.path.join(os.path.dirname(os.path.abspath(__file__)), "free_port.py")], text=True).strip()
        env["ROS_MASTER_URI"] = "http://localhost:" + port
        # a broken map is read by two nodes (map server and simulator), a graph by one; each
        # says it in one line and stops (the second may be stopped by roslaunch before it reads
        # the file: the first required node's death ends the launch)
        for arg, f, words, readers in [("map", "bad_resolution.yaml", CASES[2][2], 2),
                                       ("graph", "unknown_node_graph.yaml", CASES[4][2], 1)]:
            # Output to a file, and wait for roslaunch alone: when a required node dies
            # while roslaunch is still starting the others, roslaunch can leave the
            # master it started running, and that master would hold a pipe open.
            with tempfile.TemporaryFile("w+") as log:
                p = subprocess.Popen(["roslaunch", "-p", port, "considerate", "sim.launch", "rviz:=false",
                                      "%s:=%s" % (arg, os.path.join(BAD, f))],
                                     stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
                try:
                    p.wait(timeout=60)
                finally:
                    # Whatever roslaunch left behind goes too: its session, and the master,
                    # which roslaunch starts in a process group of its own (so killpg
                    # misses it; a passing suite once left it running)
                    try:
                        os.killpg(p.pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
                    kill_master_on(port)
                log.seek(0)
                out = log.read()
            error_lines = [l for l in out.splitlines() if all(w in l for w in words)]
            self.assertTrue(1 <= len(error_lines) <= readers, out[-3000:])
            self.assertIn("exit code 1", out)
            # roslaunch reports the required node's death and exit status, then shuts down
            self.assertIn("REQUIRED process", out)
            self.assertIn("Initiating shutdown", out)


def kill_master_on(port):
    """SIGKILL every process that runs a ROS master on `port` or talks to one there."""
    # roslaunch gives its nodes the URI with a trailing slash
    uris = {("ROS_MASTER_URI=http://localhost:%s%s" % (port, end)).encode() for end in ("", "/")}
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                cmd = f.read().split(b"\0")
            with open("/proc/%s/environ" % pid, "rb") as f:
                env = f.read().split(b"\0")
        except OSError:
            continue
        master = any(b"rosmaster" in c for c in cmd) and port.encode() in cmd
        if master or uris & set(env):
            try:
                os.kill(int(pid), signal.SIGKILL)
            except ProcessLookupError:
                pass


if __name__ == "__main__":
    rostest.rosrun("considerate", "bad_input_check", BadInput)
