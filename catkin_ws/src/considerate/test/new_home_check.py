#!/usr/bin/python3
"""rostest node for test/new_home.test: the new-home workflow end to end in the simulated
flat, each step with the project's own commands (see the .test file). Held: exploration
ends back at the start without a collision; the saved map agrees with the true flat
(anchored at the start pose, as mapping_check measures it); `considerate graph` proposes
one place per room (the flat's six true rooms, matched by where each node falls); the
editor names them, refuses a node in a wall and a duplicate name with one line each; the
residents are registered; every instruction of the day (scripted and spoken) is done on
the new map without a collision. Prints `NEW_HOME {json}` with the figures."""
import json
import math
import os
import signal
import subprocess
import tempfile
import time
import unittest

import numpy as np

import rospy
import rostest
import yaml
from geometry_msgs.msg import PointStamped, PoseStamped
from std_msgs.msg import String

import nav_common
from considerate_msgs.msg import Human
from considerate_msgs.srv import RegisterHuman
from mapping_check import compare, served, true_map

WORLD = os.path.join(nav_common.PKG, "maps", "flat")
RESIDENTS = [("Fiona", "10.0.1.21", "bedroom"), ("George", "10.0.1.22", "study"),
             ("Hana", "10.0.1.23", "living_room")]


def launch(args, log):
    """roslaunch considerate sim.launch ARGS on this test's master, output into `log`."""
    return subprocess.Popen(["roslaunch", "considerate", "sim.launch", "rviz:=false",
                             "use_sim_time:=true"] + args, stdout=log, stderr=subprocess.STDOUT)


def stop(proc, timeout=60):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def world_start():
    with open(WORLD + "_start.yaml") as f:
        s = yaml.safe_load(f)
    return s["initial_pose_x"], s["initial_pose_y"], s["initial_pose_a"]


def to_world(start, x, y):
    """A point of the SLAM map (its frame is the start pose) in the true flat's frame."""
    sx, sy, sa = start
    return sx + math.cos(sa) * x - math.sin(sa) * y, sy + math.sin(sa) * x + math.cos(sa) * y


def to_map(start, x, y):
    sx, sy, sa = start
    dx, dy = x - sx, y - sy
    return math.cos(sa) * dx + math.sin(sa) * dy, -math.sin(sa) * dx + math.cos(sa) * dy


def true_rooms():
    with open(WORLD + "_true_rooms.yaml") as f:
        return {r["name"]: r["polygon"] for r in yaml.safe_load(f)["rooms"]}


def room_of(rooms, x, y):
    for name, poly in rooms.items():
        xs, ys = [p[0] for p in poly], [p[1] for p in poly]
        if min(xs) <= x <= max(xs) and min(ys) <= y <= max(ys):
            return name
    return None


class Collisions:
    """pepper_sim's collision reports, whichever simulator run sends them."""

    def __init__(self):
        self.seen = []
        rospy.Subscriber("/pepper_sim/collision", PoseStamped,
                         lambda m: self.seen.append((round(m.pose.position.x, 2), round(m.pose.position.y, 2))))


class Editor:
    """graph_editor on the saved map, spoken to as a person in rviz would."""

    def __init__(self, home):
        self.proc = subprocess.Popen(["rosrun", "considerate", "graph_editor", "_map:=" + home + ".yaml",
                                      "__name:=graph_editor"], stdout=subprocess.DEVNULL)
        self.lines = []
        rospy.Subscriber("/graph_editor/feedback", String, lambda m: self.lines.append(m.data))
        self.command_pub = rospy.Publisher("/graph_editor/command", String, queue_size=10)
        self.click_pub = rospy.Publisher("/clicked_point", PointStamped, queue_size=10)
        self.wait(lambda: self.lines and self.command_pub.get_num_connections() and self.click_pub.get_num_connections(),
                  "graph_editor to start")

    def wait(self, cond, what, timeout=60):
        t0 = time.time()
        while not cond():
            if time.time() - t0 > timeout or self.proc.poll() is not None:
                raise AssertionError("no %s (feedback so far: %s)" % (what, self.lines))
            time.sleep(0.05)

    def answer(self, send):
        n = len(self.lines)
        send()
        self.wait(lambda: len(self.lines) > n, "answer from graph_editor")
        return self.lines[n]

    def command(self, text):
        return self.answer(lambda: self.command_pub.publish(String(data=text)))

    def click(self, x, y):
        p = PointStamped()
        p.header.frame_id = "map"
        p.point.x, p.point.y = x, y
        return self.answer(lambda: self.click_pub.publish(p))

    def close(self):
        self.proc.terminate()
        self.proc.wait(timeout=20)


def nearest_wall(saved, x, y):
    """The centre of the saved map's occupied cell nearest to map point (x, y): a person
    clicks on a wall they see in rviz (inside a thick wall the map is unknown)."""
    info = saved.info
    grid = np.array(saved.data, dtype=np.int16).reshape(info.height, info.width)
    ys, xs = np.nonzero(grid >= 65)
    wx = info.origin.position.x + (xs + 0.5) * info.resolution
    wy = info.origin.position.y + (ys + 0.5) * info.resolution
    k = int(np.argmin((wx - x) ** 2 + (wy - y) ** 2))
    return float(wx[k]), float(wy[k])


def name_the_places(home, start, figures, saved):
    """Name each proposed node after the true room it stands in; a room without a node gets
    one (a click at its middle), a second node in a room is deleted."""
    rooms = true_rooms()
    with open(home + "_graph.yaml") as f:
        proposed = yaml.safe_load(f)["nodes"]
    editor = Editor(home)
    try:
        seen, lines = set(), []
        for n in proposed:
            room = room_of(rooms, *to_world(start, n["x"], n["y"]))
            if room is None or room in seen:
                lines.append(editor.command("delete %d" % n["id"]))
            else:
                seen.add(room)
                lines.append(editor.command("name %d %s" % (n["id"], room)))
        figures["proposed"] = len(proposed)
        figures["proposed_in_distinct_rooms"] = len(seen)
        for room in sorted(set(rooms) - seen):
            poly = rooms[room]
            cx = sum(p[0] for p in poly) / len(poly)
            cy = sum(p[1] for p in poly) / len(poly)
            added = editor.click(*to_map(start, cx, cy))
            lines.append(added)
            new_id = int(added.split("(id ")[1].split(")")[0])
            lines.append(editor.command("name %d %s" % (new_id, room)))
        # what a person gets wrong is refused with one line, and nothing changes
        wall = editor.click(*nearest_wall(saved, *to_map(start, 5.85, 2.5)))
        with open(home + "_graph.yaml") as f:
            other = next(n for n in yaml.safe_load(f)["nodes"] if n["name"] != "bedroom")
        taken = editor.command("name %d bedroom" % other["id"])
        figures["editor_lines"] = lines
        return wall, taken, lines
    finally:
        editor.close()


def scenario(home, start_node):
    with open(home + "_graph.yaml") as f:
        graph = yaml.safe_load(f)
    ids = {n["name"]: n["id"] for n in graph["nodes"]}

    def ins(i, t, prio, dur, who, status, function, room):
        return {"id": i, "priority": prio, "type": "human", "start_time": t, "duration": dur, "source": who,
                "target": who, "status": status, "function": function, "destination": ids[room]}
    day = {
        "graph": {"nodes": graph["nodes"], "edges": graph["edges"]},
        "robot": {"start_node": start_node, "speed": 0.35},
        "instructions": [
            ins(1, 0, "negative", 20, "fiona", "negative", "chat", "bedroom"),
            ins(2, 5, "physical", 15, "george", "physical", "bring_medicine", "study"),
            ins(3, 10, "neutral", 10, "hana", "neutral", "check_status", "bathroom"),
            ins(4, 40, "positive", 15, "hana", "positive", "play_music", "living_room"),
            ins(5, 60, "neutral", 10, "guest", "neutral", "welcome", "corridor"),
            ins(6, 70, "neutral", 10, "george", "neutral", "remind", "kitchen"),
        ],
        "speech": [{"time": 30, "device": RESIDENTS[1][1], "text": "I have a headache"}],
    }
    return day, ids


class NewHome(unittest.TestCase):
    def test_a_new_home_from_nothing_to_a_day(self):
        rospy.init_node("new_home_check")
        # the day's clock cap; exploring needs none (our stack and the explorer in lockstep,
        # 0: uncapped, the same run whatever the machine's load)
        speed = str(rospy.get_param("~speed_up", 4))
        explore_speed = str(rospy.get_param("~explore_speed_up", 0))
        d = tempfile.mkdtemp(prefix="new_home_", dir=os.environ.get("ROS_HOME"))
        home = os.path.join(d, "flat")
        start = world_start()
        collisions = Collisions()
        figures = {}

        # 1. explore and map, saved at the end
        with open(os.path.join(d, "explore.log"), "w") as log:
            t0 = time.time()
            explore = launch(["home:=" + WORLD, "mapping:=true", "explore:=true", "map_file:=" + home,
                              "speed_up:=" + explore_speed], log)
            try:
                explore.wait(timeout=900)
            except subprocess.TimeoutExpired:
                pass  # the assertion below shows how far it got
            finally:
                stop(explore)
            figures["explore_wall_s"] = round(time.time() - t0, 1)
        out = open(os.path.join(d, "explore.log")).read()
        done = [l for l in out.splitlines() if "explore: done" in l]
        steps = [l for l in out.splitlines() if "explore:" in l or "ERROR" in l]
        self.assertTrue(done, "exploration did not finish; its steps:\n%s\nthe log's end:\n%s"
                        % ("\n".join(steps[-40:]), out[-2000:]))
        figures["explore"] = done[-1].split("explore: ")[-1]
        self.assertIn("back at the start", done[-1])
        self.assertTrue(os.path.exists(home + ".yaml"), "no saved map at " + home)
        figures["explore_collisions"] = list(collisions.seen)
        self.assertEqual(collisions.seen, [])
        saved = served(home + ".yaml")
        figures["map"] = compare(saved, start, true_map(WORLD + ".yaml"))

        # 2. the places, proposed from the saved map
        r = subprocess.run(["rosrun", "considerate", "considerate", "graph", home + ".yaml"],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        figures["graph_output"] = r.stdout.splitlines()

        # 3. named as a person would, in the editor
        wall, taken, _ = name_the_places(home, start, figures, saved)
        self.assertIn("is in a wall or furniture", wall)
        self.assertIn("already used", taken)
        with open(home + "_graph.yaml") as f:
            graph = yaml.safe_load(f)
        names = sorted(n["name"] for n in graph["nodes"])
        self.assertEqual(names, sorted(true_rooms()), graph)

        # 4. register the residents and run a day of requests on the new map
        # the robot starts where mapping began: in the corridor
        day, ids = scenario(home, start_node=None)
        day["robot"]["start_node"] = ids["corridor"]
        scen = os.path.join(d, "day.yaml")
        with open(scen, "w") as f:
            yaml.safe_dump(day, f)
        summary = os.path.join(d, "summary.json")
        with open(os.path.join(d, "day.log"), "w") as log:
            stack = launch(["home:=" + home, "world:=" + WORLD + ".yaml", "world_start:=" + WORLD + "_start.yaml",
                            "people_db:=" + os.path.join(d, "people.yaml"),
                            "buffer_file:=" + os.path.join(d, "buffer.json"), "speed_up:=" + speed], log)
            try:
                rospy.wait_for_service("/considerate/register_human", timeout=120)
                register = rospy.ServiceProxy("/considerate/register_human", RegisterHuman)
                for name, device, room in RESIDENTS:
                    h = Human(name=name, device_address=device, age=-1, location=Human.LOCATION_UNKNOWN,
                              activity=Human.ACTIVITY_UNKNOWN)
                    a = register(human=h, room=ids[room], activity="")
                    self.assertTrue(a.ok, a.reason)
                player = subprocess.run(["rosrun", "considerate", "scenario_player", scen,
                                         "_summary_file:=" + summary, "__name:=scenario_player"],
                                        capture_output=True, text=True, timeout=900)
                self.assertEqual(player.returncode, 0, player.stdout[-3000:] + player.stderr[-2000:])
            finally:
                stop(stack)
        s = json.load(open(summary))
        figures["day"] = {k: s[k] for k in ("completed", "instructions", "reward", "navigation_time",
                                            "spoken_sentences", "spoken_done")}
        figures["day"]["predicted_reward"] = (s.get("predicted") or {}).get("reward")
        figures["day_collisions"] = list(collisions.seen)
        print("NEW_HOME " + json.dumps(figures), flush=True)
        self.assertEqual(s["completed"], s["instructions"], s)
        self.assertEqual(s["spoken_sentences"], 1)
        self.assertEqual(s["spoken_done"], len(s["spoken_instructions"]))
        self.assertGreaterEqual(len(s["spoken_instructions"]), 1)
        self.assertEqual(collisions.seen, [])
        self.assertGreaterEqual(figures["map"]["agreement"], 0.9, figures["map"])
        self.assertGreaterEqual(figures["map"]["coverage"], 0.85, figures["map"])


if __name__ == "__main__":
    rostest.rosrun("considerate", "new_home_check", NewHome)
