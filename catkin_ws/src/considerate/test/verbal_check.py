#!/usr/bin/python3
"""rostest node for test/verbal.test: starts verbal_perception itself (as its own child
process, on a copy of maps/household_people.yaml in a fresh folder) and checks that
sentences published on /speech (considerate_msgs/SpokenText) and on a per-device topic
(std_msgs/String) become the right considerate_msgs/Instruction messages on /instructions
and replies on /considerate/say; that bad input (empty text, 10 MB, invalid UTF-8, a
truncated message, an unknown device) is rejected with a reason and nothing is executed;
that the register service updates the database live, on disk (mode 0600) and across a
restart, where instruction ids are never reused; and that a corrupt database file leaves
the node running, answering with the reason. Last, the task planner node takes the
instructions into its buffer, chains included, also after verbal_perception restarts, and
instructions spoken while no planner runs reach one that starts later, across a restart of
verbal_perception, without being repeated while nobody can answer."""
import glob
import os
import shutil
import stat
import struct
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from considerate_msgs.msg import Human, Instruction, SpeechResult, SpokenText
from considerate_msgs.srv import ListInstructions, RegisterHuman, RegisterHumanRequest
from std_msgs.msg import String

PKG = rospkg.RosPack().get_path("considerate")
PEOPLE = os.path.join(PKG, "maps", "household_people.yaml")
GRAPH = os.path.join(PKG, "maps", "household_graph.yaml")
NODE = "/verbal_perception"
TIMEOUT = 10.0
DEVICE_TOPICS = {"alex_phone": "10.0.0.11", "bob_phone": "10.0.0.12", "carol_phone": "10.0.0.13"}
PHYSICAL, NEGATIVE, NEUTRAL, POSITIVE = (8.0, 0.98), (5.0, 0.96), (3.0, 0.94), (2.0, 0.92)

# (how it is sent, device or topic, sentence,
#  [(function, (gamma, beta), source, target, destination, index of the previous step or None)],
#  exact reply)
SENTENCES = [
    ("speech", "10.0.0.11", "Chat with me, I feel bad.",
     [("chat", NEGATIVE, "Alex", "Alex", 0, None)], "Alex feels bad and may need to chat."),
    ("topic", "carol_phone", "Check Bob's status.",
     [("check_status", NEUTRAL, "Carol", "Bob", 4, None), ("report", NEUTRAL, "Carol", "Carol", 8, 0)],
     "I will check on Bob and report back to Carol."),
    ("speech", "10.0.0.12", "Please bring my medicine, I have a headache.",
     [("bring_medicine", PHYSICAL, "Bob", "Bob", 4, None)], "Bob has a headache and needs medicine."),
    ("topic", "bob_phone", "I don't need medicine.", [], "I am listening, Bob. Tell me if you need something."),
    ("speech", "10.0.0.15", "I feel great, let's chat!",  # Eli: no last location, so his room;
     [("chat", NEUTRAL, "Eli", "Eli", 7, None)], "Eli may need to chat."),  # cheer never ranks
    ("speech", "10.0.0.15", "Play some music for me!",  # leisure is the positive class
     [("play_music", POSITIVE, "Eli", "Eli", 7, None)], "Eli would like some music."),
    ("speech", "10.0.0.14", "I fell and my knee hurts.",
     [("call_caregiver", PHYSICAL, "Dana", "Dana", 1, None)],
     "Dana may have fallen, is in pain and needs the caregiver; I will call them."),
    ("speech", " 10.0.0.11 ", "I am so sad today.",  # addresses compare without outer spaces
     [("encourage", NEGATIVE, "Alex", "Alex", 0, None)], "Alex feels sad and could use some encouragement."),
    ("speech", "10.0.0.13", "Can you check on Dana? And bring Bob his pills.",
     [("check_status", NEUTRAL, "Carol", "Dana", 1, None), ("report", NEUTRAL, "Carol", "Carol", 8, 0),
      ("bring_medicine", PHYSICAL, "Carol", "Bob", 4, None)],
     "I will check on Dana and report back to Carol. Bob needs medicine."),
]


class RawString(String):
    """std_msgs/String whose body is given as raw bytes (rospy would encode a str)."""

    def __init__(self, raw):
        String.__init__(self)
        self.raw = raw

    def serialize(self, buff):
        buff.write(struct.pack("<I", len(self.raw)) + self.raw)


class RawSpoken(SpokenText):
    """considerate_msgs/SpokenText with raw device/text bytes, or a raw body."""

    def __init__(self, device=b"", text=b"", body=None):
        SpokenText.__init__(self)
        self.raw = body if body is not None else (
            struct.pack("<IIII", 0, 0, 0, 0) + struct.pack("<I", len(device)) + device
            + struct.pack("<I", len(text)) + text)

    def serialize(self, buff):
        buff.write(self.raw)


class Node:
    """verbal_perception as a child process of this test, with its private parameters."""

    def __init__(self, folder, people=None, **params):
        self.folder = folder
        self.people = people or os.path.join(folder, "people.yaml")
        rospy.set_param(NODE, dict(dict(people=self.people, graph=GRAPH, device_topics=DEVICE_TOPICS,
                                        id_file=os.path.join(folder, "next_id")), **params))
        self.log_path = os.path.join(folder, "node-%d.log" % int(time.time() * 1000))
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen([os.path.join(PKG, "bin", "verbal_perception"), "__name:=verbal_perception"],
                                     stdout=self.log, stderr=subprocess.STDOUT)

    def output(self):
        self.log.flush()
        with open(self.log_path) as f:
            return f.read()

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
        self.log.close()
        rospy.delete_param(NODE)


class Verbal(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("verbal_check")
        cls.lock = threading.Lock()
        cls.instructions, cls.says, cls.results = [], [], []

        def keep(store):
            def cb(m):
                with cls.lock:
                    store.append(m)
            return cb

        cls.subs = [rospy.Subscriber("/instructions", Instruction, keep(cls.instructions)),
                    rospy.Subscriber("/considerate/say", String, keep(cls.says)),
                    rospy.Subscriber("/considerate/verbal/result", SpeechResult, keep(cls.results))]
        cls.speech = rospy.Publisher("/speech", SpokenText, queue_size=10)
        cls.phones = {t: rospy.Publisher("/speech/" + t, String, queue_size=10) for t in DEVICE_TOPICS}
        cls.register_srv = rospy.ServiceProxy("/considerate/register_human", RegisterHuman)

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="verbal-check-")
        self.nodes = []

    def tearDown(self):
        for n in self.nodes:
            n.stop()
        shutil.rmtree(self.folder, ignore_errors=True)

    # ---- helpers ----
    def start(self, copy_people=True, **params):
        if copy_people:
            shutil.copy(PEOPLE, os.path.join(self.folder, "people.yaml"))
        n = Node(self.folder, **params)
        self.nodes.append(n)
        rospy.wait_for_service("/considerate/register_human", timeout=TIMEOUT)
        deadline = time.time() + TIMEOUT
        pubs = [self.speech] + list(self.phones.values())
        while time.time() < deadline:
            if all(p.get_num_connections() > 0 for p in pubs) and all(s.get_num_connections() > 0 for s in self.subs):
                # The node's publishers take a new subscriber a moment after it sees itself
                # connected; one answered probe (an empty sentence) closes that gap.
                self.send(SpokenText(device_address="10.0.0.11", text=""), self.speech)
                return n
            self.assertIsNone(n.proc.poll(), "verbal_perception exited:\n" + n.output())
            time.sleep(0.05)
        self.fail("verbal_perception did not connect:\n" + n.output())

    def send(self, msg, publisher):
        """Publish one input; return its SpeechResult, the instructions it announced and
        what was said since."""
        with self.lock:
            r0, i0, s0 = len(self.results), len(self.instructions), len(self.says)
        publisher.publish(msg)
        deadline = time.time() + TIMEOUT
        while time.time() < deadline:
            with self.lock:
                if len(self.results) > r0:
                    result = self.results[r0]
                    got = self.instructions[i0:]
                    if len(got) >= len(result.instruction_ids) and len(self.says) > s0:
                        return result, got, self.says[s0:]
            time.sleep(0.02)
        self.fail("no answer to %r within %g s" % (str(msg)[:100], TIMEOUT))

    def say(self, how, where, text):
        if how == "speech":
            return self.send(SpokenText(device_address=where, text=text), self.speech)
        return self.send(String(data=text), self.phones[where])

    def start_planner(self):
        """The task planner node on the household graph, its buffer and log in this test's folder."""
        rospy.set_param("/task_planner", {"graph": GRAPH, "start_node": 2,
                                          "buffer_file": os.path.join(self.folder, "task_buffer.json")})
        with open(os.path.join(self.folder, "task_planner.log"), "w") as log:
            return subprocess.Popen([os.path.join(PKG, "bin", "task_planner"), "__name:=task_planner"],
                                    stdout=log, stderr=subprocess.STDOUT)

    def stop_planner(self, planner):
        planner.terminate()
        planner.wait(10)
        rospy.delete_param("/task_planner")

    def assert_rejected(self, answer, *reason_words, spoken=None):
        result, got, says = answer
        self.assertFalse(result.accepted, result)
        for w in reason_words:
            self.assertIn(w, result.reason)
        self.assertEqual(list(result.instruction_ids), [])
        self.assertEqual(got, [], "a rejected input published instructions")
        self.assertEqual(says[0].data, result.reply)
        if spoken:
            self.assertEqual(result.reply, spoken)

    def assert_alive(self, node):
        self.assertIsNone(node.proc.poll(), node.output())
        result, got, says = self.say("speech", "10.0.0.11", "Chat with me, I feel bad.")
        self.assertTrue(result.accepted, result)
        self.assertEqual([m.function for m in got], ["chat"])

    def register(self, name, device, location=Human.LOCATION_UNKNOWN, room=RegisterHumanRequest.ROOM_UNKNOWN,
                 age=70, activity=""):
        return self.register_srv(RegisterHumanRequest(
            human=Human(name=name, device_address=device, gender=False, age=age, shirt_color=[10, 20, 30],
                        location=location, activity=Human.ACTIVITY_UNKNOWN, schedules=["07:00 walk"]),
            room=room, activity=activity))

    # ---- tests ----
    def test_sentences_become_instructions(self):
        self.start()
        seen = []
        for how, where, text, expected, reply in SENTENCES:
            before = time.time()
            result, got, says = self.say(how, where, text)
            label = "%s %r" % (where, text)
            self.assertTrue(result.accepted, "%s: %s" % (label, result.reason))
            self.assertEqual(len(got), len(expected), "%s: %s" % (label, [m.function for m in got]))
            self.assertEqual([m.id for m in got], list(result.instruction_ids), label)
            for m, (function, (gamma, beta), source, target, dest, prev) in zip(got, expected):
                self.assertEqual((m.function, m.gamma, m.beta, m.source, m.target, m.destination),
                                 (function, gamma, beta, source, target, dest), label)
                self.assertEqual(m.previous_id, Instruction.NONE if prev is None else got[prev].id, label)
                self.assertEqual((m.type, m.state), (Instruction.TYPE_HUMAN, Instruction.PENDING), label)
                self.assertGreater(m.duration, 0, label)
                self.assertAlmostEqual(m.start_time, before, delta=5.0)
            self.assertEqual(result.speaker, expected[0][2] if expected else "Bob")
            self.assertEqual(says[0].data, result.reply, label)
            if reply is not None:
                self.assertEqual(result.reply, reply, label)
            seen += [m.id for m in got]
        self.assertEqual(len(set(seen)), len(seen), "an instruction id was used twice")
        self.assertEqual(seen, sorted(seen))
        first = self.results[-len(SENTENCES)]
        self.assertEqual((first.mood, round(first.compound, 4)), ("negative", -0.5423))
        self.assertEqual(first.functions, ["chat"])
        headache = self.results[-len(SENTENCES) + 2]
        self.assertEqual(headache.conditions, ["headache"])
        self.assertEqual(self.results[-len(SENTENCES) + 1].topic, "/speech/carol_phone")
        self.assertEqual(self.results[-len(SENTENCES) + 1].device_address, "10.0.0.13")

    def test_bad_input_is_rejected_and_the_node_stays_up(self):
        node = self.start()
        cases = [
            (SpokenText(device_address="10.0.0.11", text=""), self.speech, ["empty"], "Sorry, I did not hear anything."),
            (SpokenText(device_address="10.0.0.11", text="  ?! ... "), self.speech, ["empty"], None),
            (String(data=""), self.phones["bob_phone"], ["empty"], None),
            (SpokenText(device_address="10.0.0.11", text="x" * (10 * 1024 * 1024)), self.speech,
             ["too long", "10485760 bytes"], None),
            (String(data="help " * 2000000), self.phones["alex_phone"], ["too long"], None),
            (RawSpoken(b"10.0.0.12", b"Bring me water \xff\xfe please"), self.speech, ["not valid UTF-8", "15"],
             "Sorry, I could not read that message."),
            (RawString(b"\xc3\x28 chat with me"), self.phones["carol_phone"], ["not valid UTF-8"], None),
            (RawSpoken(b"10.0.0.\xff", b"Chat with me."), self.speech, ["device address is not valid UTF-8"], None),
            (RawSpoken(body=struct.pack("<IIII", 0, 0, 0, 0) + struct.pack("<I", 1000) + b"abc"), self.speech,
             ["malformed", "device_address"], None),
            (SpokenText(device_address="10.0.0.99", text="Chat with me, I feel bad."), self.speech,
             ["unknown device", "10.0.0.99"], "Sorry, I do not know this phone yet. Please introduce yourself to me first."),
            (SpokenText(device_address="", text="Bring me my medicine."), self.speech, ["unknown device"], None),
        ]
        for msg, pub, words, spoken in cases:
            self.assert_rejected(self.send(msg, pub), *words, spoken=spoken)
            self.assertIsNone(node.proc.poll(), node.output())
        self.assert_alive(node)
        out = node.output()
        self.assertIn("rejected", out)
        self.assertNotIn("panicked", out)

    def test_register_updates_live_on_disk_and_across_restarts(self):
        node = self.start()
        self.assert_rejected(self.say("speech", "10.0.0.16", "Chat with me."), "unknown device")
        r = self.register("Fay", "10.0.0.16", room=5, activity="knitting")
        self.assertEqual((r.ok, r.reason, r.added, r.people), (True, "", True, 6))
        _, got, _ = self.say("speech", "10.0.0.16", "Chat with me.")
        self.assertEqual([(m.function, m.source, m.destination) for m in got], [("chat", "Fay", 5)])
        # an update: last seen in the living room, which now wins over her room
        # (names compare without case; the record is replaced as a whole)
        r = self.register("fay", "10.0.0.16", location=4, room=5, activity="knitting")
        self.assertEqual((r.ok, r.added, r.people), (True, False, 6))
        _, got, _ = self.say("speech", "10.0.0.16", "Chat with me.")
        self.assertEqual([m.destination for m in got], [4])
        # refused: a device that belongs to someone else, an unknown node, an empty name
        for req, words in [(("Gus", "10.0.0.11"), ["already belongs to Alex"]),
                           (("Gus", "10.0.0.17", 42), ["location", "42", "not a node"]),
                           (("", "10.0.0.17"), ["name", "empty"])]:
            r = self.register(*req)
            self.assertFalse(r.ok, req)
            self.assertEqual(r.people, 6)
            for w in words:
                self.assertIn(w, r.reason)
        people = node.people
        self.assertEqual(stat.S_IMODE(os.stat(people).st_mode), 0o600)
        with open(people) as f:
            text = f.read()
        self.assertIn("- name: fay\n  device_address: 10.0.0.16\n", text)
        self.assertIn("activity: knitting", text)
        self.assertEqual(text.count("10.0.0.16"), 1)
        self.assertNotIn("Gus", text)
        with self.lock:
            before = [m.id for m in self.instructions]
        # restart: Fay is still known and no id is handed out twice
        node.stop()
        self.nodes.remove(node)
        node = self.start(copy_people=False)
        _, got, _ = self.say("speech", "10.0.0.16", "I have a fever.")
        self.assertEqual([(m.function, m.gamma, m.source, m.destination) for m in got], [("bring_medicine", 8.0, "fay", 4)])
        self.assertGreater(got[0].id, max(before))
        self.assertIn("6 people in", node.output())

    def test_corrupt_database_keeps_the_node_up(self):
        people = os.path.join(self.folder, "people.yaml")
        bad = "people:\n  - name: Alex\n    device_address: 10.0.0.11\n    age: 300\n"
        with open(people, "w") as f:
            f.write(bad)
        node = self.start(copy_people=False)
        time.sleep(0.5)
        self.assertIsNone(node.proc.poll(), node.output())
        errors = [l for l in node.output().splitlines() if "cannot load the Human database" in l]
        self.assertEqual(len(errors), 1, node.output())
        self.assertIn("people.yaml", errors[0])
        self.assertIn("people[0].age", errors[0])
        # the file is kept aside, untouched, for a person to fix
        aside = glob.glob(people + ".corrupt-*")
        self.assertEqual(len(aside), 1)
        self.assertFalse(os.path.exists(people))
        with open(aside[0]) as f:
            self.assertEqual(f.read(), bad)
        self.assert_rejected(self.say("speech", "10.0.0.11", "Chat with me, I feel bad."),
                             "unknown device", "Human database is empty", "people[0].age")
        # registering works again and creates a fresh database
        r = self.register("Alex", "10.0.0.11", location=0)
        self.assertTrue(r.ok, r.reason)
        self.assertEqual(r.people, 1)
        self.assert_alive(node)
        self.assertEqual(stat.S_IMODE(os.stat(people).st_mode), 0o600)

    def test_initial_people_seed_and_bad_configuration(self):
        # no database yet: it starts from the seed file and saves its own copy (0600)
        people = os.path.join(self.folder, "db", "people.yaml")
        node = self.start(copy_people=False, people=people, initial_people=PEOPLE)
        self.assert_alive(node)
        self.assertEqual(stat.S_IMODE(os.stat(people).st_mode), 0o600)
        with open(PEOPLE) as f:
            seed = f.read()
        node.stop()
        self.nodes.remove(node)
        with open(PEOPLE) as f:
            self.assertEqual(f.read(), seed, "the seed file was written")
        # a broken keyword dictionary is a configuration error: one line, exit 1
        keywords = os.path.join(self.folder, "keywords.yaml")
        with open(keywords, "w") as f:
            f.write("functions: [{name: chat, phrases: [chat], bogus_key: 1}]\n")
        n = Node(self.folder, keywords=keywords)
        self.nodes.append(n)
        self.assertEqual(n.proc.wait(TIMEOUT), 1)
        lines = [l for l in n.output().splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, n.output())
        self.assertIn("keywords.yaml", lines[0])

    def test_a_broken_places_file_leaves_the_graph_names(self):
        # a places file that is not YAML, and one naming a node the graph does not have:
        # one error line naming the file, and the graph's own place names still work
        for text in ("places: [[[", "places: {garage: [car port]}\n"):
            places = os.path.join(self.folder, "places.yaml")
            with open(places, "w") as f:
                f.write(text)
            node = self.start(places=places)
            self.assert_alive(node)
            log = self.wait_for_log(node, "using the graph's node names only")
            self.assertIn("~places: " + places, log)
            result, got, _ = self.say("speech", "10.0.0.11", "Please go to the kitchen.")
            self.assertTrue(result.accepted, result.reason)
            self.assertEqual([(i.function, i.destination) for i in got], [("go_to", 7)])
            node.stop()
            self.nodes.remove(node)


    def test_task_planner_accepts_them_also_after_a_restart(self):
        planner = self.start_planner()
        rejected = []
        sub = rospy.Subscriber("/considerate/rejected", Instruction, rejected.append)
        try:
            rospy.wait_for_service("/considerate/list_instructions", timeout=TIMEOUT)
            listing = rospy.ServiceProxy("/considerate/list_instructions", ListInstructions)
            node = self.start()
            deadline = time.time() + TIMEOUT
            while time.time() < deadline and self.nodes[0].proc.poll() is None:
                # wait until the planner is subscribed to /instructions
                if any(n == "/task_planner" for t, subs in rospy.get_master().getSystemState()[2][1]
                       if t == "/instructions" for n in subs):
                    break
                time.sleep(0.05)
            sent = []
            for how, where, text in [("topic", "carol_phone", "Check Bob's status."),
                                     ("speech", "10.0.0.12", "Please bring my medicine, I have a headache.")]:
                sent += self.say(how, where, text)[1]
            node.stop()
            self.nodes.remove(node)
            node = self.start(copy_people=False)
            sent += self.say("speech", "10.0.0.11", "Chat with me, I feel bad.")[1]
            self.assertEqual([m.function for m in sent], ["check_status", "report", "bring_medicine", "chat"])
            # Delivery is at least once: an instruction whose answer the stopped node never
            # read is sent again by its successor, and the planner answers that re-send
            # "duplicate id". Any other refusal is a failure.
            sent_ids = {m.id for m in sent}

            def refused():
                return [(m.id, m.reason) for m in rejected if not ("duplicate id" in m.reason and m.id in sent_ids)]
            deadline = time.time() + TIMEOUT
            while time.time() < deadline:
                known = {m.id: m for m in listing(True).instructions}
                if all(m.id in known for m in sent) or refused():
                    break
                time.sleep(0.1)
            self.assertEqual(refused(), [])
            for m in sent:
                self.assertIn(m.id, known, "the planner does not list instruction %d" % m.id)
                k = known[m.id]
                self.assertEqual((k.previous_id, k.function, k.gamma, k.beta, k.destination, k.source, k.target),
                                 (m.previous_id, m.function, m.gamma, m.beta, m.destination, m.source, m.target))
            self.assertEqual(known[sent[1].id].previous_id, sent[0].id)
            self.assertIsNone(planner.poll())
        finally:
            sub.unregister()
            self.stop_planner(planner)

    def test_unanswered_ones_reach_a_planner_that_starts_later(self):
        """Spoken while no planner runs, kept in the outbox across a restart of
        verbal_perception, not repeated while nobody can answer, and delivered (chain
        included) once the planner comes."""
        node = self.start()
        sent = self.say("topic", "carol_phone", "Check Bob's status.")[1]
        self.assertEqual([m.function for m in sent], ["check_status", "report"])
        node.stop()
        self.nodes.remove(node)
        outbox = os.path.join(self.folder, "verbal_outbox.yaml")
        self.assertTrue(os.path.exists(outbox), os.listdir(self.folder))
        node = self.start(copy_people=False)
        self.assertIn("2 instruction(s) the planner has not answered yet", self.wait_for_log(node, "not answered yet"))
        time.sleep(1.0)  # the restarted node sends them once
        with self.lock:
            i0 = len(self.instructions)
        time.sleep(4.0)  # longer than the re-send interval: with no planner, nothing is repeated
        with self.lock:
            again = [m.id for m in self.instructions[i0:]]
        self.assertEqual(again, [], "re-sent with no planner to answer: %s" % again)
        planner = self.start_planner()
        try:
            rospy.wait_for_service("/considerate/list_instructions", timeout=TIMEOUT)
            listing = rospy.ServiceProxy("/considerate/list_instructions", ListInstructions)
            deadline = time.time() + 3 * TIMEOUT
            known = {}
            while time.time() < deadline:
                known = {m.id: m for m in listing(True).instructions}
                if all(m.id in known for m in sent):
                    break
                time.sleep(0.2)
            for m in sent:
                self.assertIn(m.id, known, "the planner never got instruction %d:\n%s" % (m.id, node.output()))
            self.assertEqual(known[sent[1].id].previous_id, sent[0].id)
            # answered: the outbox empties and nothing more is sent. The answer is
            # "accepted", or "already holds" when the planner's first "accepted" went out
            # before this node's subscription to it was connected and a re-send came back
            # as a duplicate; either settles the instruction.
            answers = ["accepted #%d" % sent[1].id, "already holds #%d" % sent[1].id]
            deadline = time.time() + TIMEOUT
            while time.time() < deadline and not any(a in node.output() for a in answers):
                time.sleep(0.1)
            self.assertTrue(any(a in node.output() for a in answers), node.output())
            with open(outbox) as f:
                self.assertEqual(f.read().strip(), "[]")
        finally:
            self.stop_planner(planner)

    def wait_for_log(self, node, text, timeout=TIMEOUT):
        deadline = time.time() + timeout
        while time.time() < deadline:
            out = node.output()
            if text in out:
                return out
            time.sleep(0.1)
        return node.output()


if __name__ == "__main__":
    rostest.rosrun("considerate", "verbal_check", Verbal)
