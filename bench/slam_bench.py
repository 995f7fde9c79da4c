#!/usr/bin/python3
"""SLAM on recorded data, ours against upstream slam_gmapping (issue 13 item 2).

    source catkin_ws/env.sh && bench/slam_bench.py [--homes household,flat] [--rate 2]
                                                   [--bags DIR] [--png docs/eval/slam_bench.png]
                                                   [--record-only] [--seeds N,M,...]
                                                   [--gmapping-runs N] [--slams ours,ours_loops,gmapping]

1. Record (once per home and seed, kept in DIR, default ~/.cache/considerate/slam_bags): the simulated
   Pepper (its 61-beam 3 m laser with naoqi's blank beams, its odometry noise) explores the
   home (sim.launch mapping:=true explore:=true, our stack driving) while rosbag records
   /scan, the odometry's tf (odom -> base_footprint) and /base_pose_ground_truth; the SLAM's
   own map -> odom is filtered out of the bag.
2. Play each bag (`rosbag play --clock -r RATE`) through our `slam` and through upstream
   `slam_gmapping`, each alone on a fresh master with its launch files' parameters
   (config/slam.yaml, config/ros_nav/gmapping.yaml), recording what it publishes: `ours` as
   it ships (the pose graph off, config/slam.yaml says why), `ours_loops` with its pose graph
   and loop closure on, and gmapping `--gmapping-runs` times (a particle filter with its own
   randomness: each run differs); `--slams` picks which.
3. Print per home and SLAM: the absolute trajectory error (RMSE of the positions after the
   best rigid alignment), the relative pose error over 1 s and over 10 s of driving
   (Kuemmerle et al. 2009: the error of each relative motion, translation and rotation,
   mean; the odometry's own is printed beside them), the final map's
   occupied and free precision and recall against the true map after the best small rigid
   shift, CPU seconds per scan of the bag and the peak resident memory of the SLAM process.
Ratios are ours / gmapping's on the same data in the same run (with several gmapping runs:
against their mean and against gmapping's best run). With several seeds, a summary per home
follows: each SLAM's mean over the bags (gmapping's runs pooled) with its range, ours' means
against gmapping's, and the worst over the bags of ours' ATE against gmapping's best run on
that bag."""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import rosbag
import rospkg

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test"))
from mapping_check import known_cells, near, true_cells, true_map  # noqa: E402
from new_home_check import stop  # noqa: E402  (SIGINT, then kill)

PKG = rospkg.RosPack().get_path("considerate")
HOMES = {"household": os.path.join(PKG, "maps", "household"), "flat": os.path.join(PKG, "maps", "flat")}
SLAMS = {
    # as it ships: config/slam.yaml alone
    "ours": (["rosrun", "considerate", "slam", "__name:=slam_gmapping"],
             os.path.join(PKG, "config", "slam.yaml")),
    # the same with the pose graph's loop closure on: what it adds
    "ours_loops": (["rosrun", "considerate", "slam", "__name:=slam_gmapping", "_loopClosure:=true"],
                   os.path.join(PKG, "config", "slam.yaml")),
    "gmapping": (["rosrun", "gmapping", "slam_gmapping", "__name:=slam_gmapping"],
                 os.path.join(PKG, "config", "ros_nav", "gmapping.yaml")),
}


# every SLAM runs under slam_gmapping's name (its interface)
UNDER_TEST = "/slam_gmapping"


class Master:
    """A roscore of our own on a free port, for the processes started with `env`."""

    def __init__(self):
        import socket
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        self.port = s.getsockname()[1]
        s.close()
        self.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % self.port,
                        ROS_HOME=tempfile.mkdtemp(prefix="slam_bench_"))
        self.proc = subprocess.Popen(["roscore", "-p", str(self.port)], env=self.env,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 30
        while subprocess.run(["rosparam", "list"], env=self.env, capture_output=True).returncode != 0:
            if time.time() > deadline:
                raise RuntimeError("roscore did not start")
            time.sleep(0.3)

    def start(self, args, log=subprocess.DEVNULL):
        return subprocess.Popen(args, env=self.env, stdout=log, stderr=subprocess.STDOUT)

    def run(self, args):
        subprocess.run(args, env=self.env, check=True, capture_output=True)

    def close(self):
        stop(self.proc)


def record(home, bag, seed=None):
    """The robot explores `home` (the simulator's noise drawn with `seed`, or its default)
    while rosbag records the sensor data and the truth."""
    m = Master()
    raw = bag + ".raw.bag"
    try:
        # the recorder on the simulated clock too, so the bag plays back at the robot's pace
        m.run(["rosparam", "set", "/use_sim_time", "true"])
        rec = m.start(["rosbag", "record", "-O", raw, "/scan", "/tf", "/base_pose_ground_truth",
                       "__name:=bench_record"])
        with open(bag + ".log", "w") as log:
            # uncapped: our stack and the explorer are in lockstep, so the run (and the bag) is
            # the same at any speed; rosbag keeps up with every message at it
            args = ["roslaunch", "considerate", "sim.launch", "rviz:=false", "use_sim_time:=true",
                    "speed_up:=0", "home:=" + HOMES[home], "mapping:=true", "explore:=true"]
            run = m.start(args + ([] if seed is None else ["sim_seed:=%d" % seed]), log)
            run.wait(timeout=1800)
        stop(rec)
    finally:
        m.close()
    # the exploring SLAM's map -> odom goes: the SLAM under test publishes its own
    subprocess.run(["rosbag", "filter", raw, bag,
                    "topic != '/tf' or all(t.header.frame_id.strip('/') != 'map' for t in m.transforms)"],
                   check=True, capture_output=True)
    os.unlink(raw)


def proc_usage(pid):
    """(CPU seconds, peak resident MB) of a process."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    cpu = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    peak = 0.0
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmHWM:"):
                peak = int(line.split()[1]) / 1024.0
    return cpu, peak


def play(bag, slam, out, rate):
    """The bag through one SLAM; what it published in `out`; its CPU and memory."""
    cmd, params = SLAMS[slam]
    m = Master()
    try:
        m.run(["rosparam", "set", "/use_sim_time", "true"])
        m.run(["rosparam", "load", params, "/slam_gmapping"])
        node = m.start(cmd)
        rec = m.start(["rosbag", "record", "-O", out, "/tf", "/map", "__name:=bench_out"])
        time.sleep(3.0)
        player = m.start(["rosbag", "play", "--clock", "-q", "-r", str(rate), bag])
        player.wait(timeout=3600)
        time.sleep(2.0)
        usage = proc_usage(node.pid)
        stop(node)
        stop(rec)
        return usage
    finally:
        m.close()


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2])


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def transforms(bag_path, parent, child, publisher):
    """[(stamp, (x, y, yaw))] of every parent -> child in the bag's /tf that node `publisher`
    sent."""
    out = []
    with rosbag.Bag(bag_path) as b:
        for _, msg, _, conn in b.read_messages(topics=["/tf"], return_connection_header=True):
            if conn.get("callerid", b"").decode() != publisher:
                continue
            for t in msg.transforms:
                if t.header.frame_id.strip("/") == parent and t.child_frame_id.strip("/") == child:
                    r = t.transform
                    out.append((t.header.stamp.to_sec(), (r.translation.x, r.translation.y, yaw_of(r.rotation))))
    out.sort(key=lambda p: p[0])
    return out


def at(series, t):
    """The newest entry of a sorted series at or before t (None before the first)."""
    lo, hi = 0, len(series)
    while lo < hi:
        mid = (lo + hi) // 2
        if series[mid][0] <= t:
            lo = mid + 1
        else:
            hi = mid
    return series[lo - 1][1] if lo else None


class Recording:
    """What a recorded bag holds for the scoring, read once: the ground truth and the
    odometry (each [(stamp, (x, y, yaw))]), and whether it still holds a map -> odom (the
    recording SLAM's, when it was not filtered out)."""

    def __init__(self, bag_path):
        self.truth, self.odom, self.has_map_to_odom = [], [], False
        with rosbag.Bag(bag_path) as b:
            for topic, m, _ in b.read_messages(topics=["/base_pose_ground_truth", "/tf"]):
                if topic == "/base_pose_ground_truth":
                    p = m.pose.pose
                    self.truth.append((m.header.stamp.to_sec(), (p.position.x, p.position.y, yaw_of(p.orientation))))
                    continue
                for t in m.transforms:
                    parent, child = t.header.frame_id.strip("/"), t.child_frame_id.strip("/")
                    if (parent, child) == ("odom", "base_footprint"):
                        r = t.transform
                        self.odom.append((t.header.stamp.to_sec(),
                                          (r.translation.x, r.translation.y, yaw_of(r.rotation))))
                    elif (parent, child) == ("map", "odom"):
                        self.has_map_to_odom = True
        self.truth.sort(key=lambda p: p[0])
        self.odom.sort(key=lambda p: p[0])


def trajectories(rec, out_bag, start, step=0.5):
    """Matched (truth, estimate) poses every `step` s of the recording's ground truth: the
    truth in the SLAM frame (the start pose), the estimate as map -> odom -> base_footprint
    (with no out_bag: the odometry alone, map -> odom the identity)."""
    # the SLAM under test's own: a bag that still holds the recording SLAM's map -> odom plays
    # it back into the output too (from rosbag play), and mixed in it would be scored as ours
    m2o = transforms(out_bag, "map", "odom", UNDER_TEST) if out_bag else [(-math.inf, (0.0, 0.0, 0.0))]
    to_slam = inverse(start)
    pairs, last = [], -1e9
    for t, p in rec.truth:
        if t - last < step:
            continue
        o, s = at(rec.odom, t), at(m2o, t)
        if o is None or s is None:
            continue
        pairs.append((compose(to_slam, p), compose(s, o)))
        last = t
    return pairs


def trajectory_figures(pairs):
    """ATE and the RPE over 1 s and over 10 s (samples 0.5 s apart)."""
    t, r = rpe(pairs)
    t10, r10 = rpe(pairs, gap=20)
    return dict(ate=ate(pairs), rpe_t=t, rpe_r=r, rpe10_t=t10, rpe10_r=r10)


def slam_of(label):
    """The SLAM a result's label names: 'gmapping#2' is gmapping's second run."""
    return label.split("#")[0]


def ate(pairs):
    """RMSE of positions after the best rigid 2-D alignment (Horn/Umeyama without scale)."""
    g = np.array([p[0][:2] for p in pairs])
    e = np.array([p[1][:2] for p in pairs])
    gc, ec = g - g.mean(0), e - e.mean(0)
    u, _, vt = np.linalg.svd(ec.T @ gc)
    r = (u @ vt).T
    if np.linalg.det(r) < 0:
        vt[-1] *= -1
        r = (u @ vt).T
    aligned = (r @ ec.T).T + g.mean(0)
    return float(np.sqrt(((aligned - g) ** 2).sum(1).mean()))


def rpe(pairs, gap=2):
    """Kuemmerle's relative error over consecutive relations `gap` samples apart (2: 1 s; the
    table also gives 20, 10 s, where the odometry's drift shows):
    mean translation (m) and rotation (deg) error of the relative motions."""
    dt, dr = [], []
    for i in range(len(pairs) - gap):
        (g0, e0), (g1, e1) = pairs[i], pairs[i + gap]
        rg, re = compose(inverse(g0), g1), compose(inverse(e0), e1)
        d = compose(inverse(rg), re)
        dt.append(math.hypot(d[0], d[1]))
        dr.append(abs(math.degrees(wrap(d[2]))))
    return float(np.mean(dt)), float(np.mean(dr))


def last_map(out_bag):
    grid = None
    with rosbag.Bag(out_bag) as b:
        for _, m, _ in b.read_messages(topics=["/map"]):
            grid = m
    return grid


def map_scores(msg, start, truth):
    """Occupied / free precision and recall of the SLAM map against the true one after the
    best rigid shift within 4 deg and 0.3 m. An occupied cell is right when a true wall lies
    within one cell; the true walls counted for recall are those next to true floor in the
    region the SLAM mapped; the true floor for recall is all of it."""
    free, occ, res, origin = truth
    th, tw = free.shape
    near_wall = near(occ, 1)
    surface = occ & (np.roll(free, 1, 0) | np.roll(free, -1, 0) | np.roll(free, 1, 1) | np.roll(free, -1, 1))
    gx, gy, is_free = known_cells(msg)

    def cells(dyaw, dx, dy):
        return true_cells(gx, gy, start, origin, res, dyaw, dx, dy)

    def score(cx, cy):
        inside = (cx >= 0) & (cy >= 0) & (cx < tw) & (cy < th)
        cxi, cyi = cx[inside], cy[inside]
        f = is_free[inside]
        right = np.where(f, free[cyi, cxi], near_wall[cyi, cxi])
        return right.sum() / max(1, len(is_free)), inside, cxi, cyi, f

    best = (-1.0, 0.0, 0.0, 0.0)
    for dyaw in np.radians(np.arange(-4.0, 4.01, 1.0)):
        for dx in np.arange(-0.3, 0.301, res):
            for dy in np.arange(-0.3, 0.301, res):
                a = score(*cells(dyaw, dx, dy))[0]
                if a > best[0]:
                    best = (a, dyaw, dx, dy)
    _, inside, cx, cy, f = score(*cells(*best[1:]))
    occ_c = ~f
    mapped_occ = np.zeros_like(occ)
    mapped_occ[cy[occ_c], cx[occ_c]] = True
    mapped_free = np.zeros_like(free)
    mapped_free[cy[f], cx[f]] = True
    seen = np.zeros_like(free)
    seen[cy, cx] = True
    walls = surface & near(seen, 3)
    mo_near = near(mapped_occ, 1)
    return {
        "occupied_precision": float(near_wall[cy[occ_c], cx[occ_c]].mean()) if occ_c.any() else 0.0,
        "occupied_recall": float((walls & mo_near).sum() / max(1, walls.sum())),
        "free_precision": float(free[cy[f], cx[f]].mean()) if f.any() else 0.0,
        "free_recall": float((mapped_free & free).sum() / max(1, free.sum())),
        "alignment": {"yaw_deg": math.degrees(best[1]), "x_m": best[2], "y_m": best[3]},
    }, (msg, best)


def picture(results, truths, starts, path, scale=3):
    """Per home a row: the true map with our map, and with gmapping's (occupied red, free
    light blue), and each SLAM's trajectory (green) against the truth (black)."""
    from PIL import Image
    rows = []
    for home, per in results.items():
        free, occ, res, origin = truths[home]
        h, w = free.shape
        tiles = []
        for slam in ("ours", "gmapping"):
            img = np.full((h, w, 3), 255, np.uint8)
            img[occ] = (170, 170, 170)
            msg, best = per[slam]["map_msg"]
            info = msg.info
            g = np.array(msg.data, dtype=np.int16).reshape(info.height, info.width)
            sx, sy, syaw = starts[home]
            c, s = math.cos(syaw + best[1]), math.sin(syaw + best[1])
            ys, xs = np.nonzero(g >= 0)
            gx = info.origin.position.x + (xs + 0.5) * info.resolution
            gy = info.origin.position.y + (ys + 0.5) * info.resolution
            cx = np.floor((sx + c * gx - s * gy + best[2] - origin[0]) / res).astype(int)
            cy = np.floor((sy + s * gx + c * gy + best[3] - origin[1]) / res).astype(int)
            ok = (cx >= 0) & (cy >= 0) & (cx < w) & (cy < h)
            v = g[ys, xs]
            fr = ok & (v == 0)
            img[cy[fr], cx[fr]] = np.minimum(img[cy[fr], cx[fr]], (200, 225, 255))
            oc = ok & (v >= 65)
            img[cy[oc], cx[oc]] = (220, 0, 0)
            for i, (gt, est) in enumerate(per[slam]["pairs"]):
                for pose, colour in ((compose(starts[home], gt), (0, 0, 0)), (compose(starts[home], est), (0, 160, 0))):
                    px, py = int((pose[0] - origin[0]) / res), int((pose[1] - origin[1]) / res)
                    if 0 <= px < w and 0 <= py < h:
                        img[py, px] = colour
            tiles.append(np.flipud(img))
        gap = np.full((h, 6, 3), 255, np.uint8)
        rows.append(np.hstack([tiles[0], gap, tiles[1]]))
    from PIL import ImageDraw
    width = max(r.shape[1] for r in rows) * scale
    strip = 16
    height = sum(r.shape[0] * scale + strip for r in rows) + strip
    canvas = Image.new("RGB", (width, height), (255, 255, 255))
    draw = ImageDraw.Draw(canvas)
    y = 0
    for (home, per), row in zip(results.items(), rows):
        tile_w = truths[home][0].shape[1] * scale
        for x, slam, name in ((0, "ours", "ours (slam)"), (tile_w + 6 * scale, "gmapping", "gmapping")):
            draw.text((x + 4, y + 2), "%s, %s: ATE %.3f m" % (home, name, per[slam]["ate"]), fill=(0, 0, 0))
        img = Image.fromarray(row).resize((row.shape[1] * scale, row.shape[0] * scale), Image.NEAREST)
        canvas.paste(img, (0, y + strip))
        y += strip + img.height
    draw.text((4, y + 2), "red: occupied, light blue: free, grey: true walls; black: true path, green: the SLAM's",
              fill=(0, 0, 0))
    canvas.save(path)


def start_of(home):
    import yaml
    with open(HOMES[home] + "_start.yaml") as f:
        s = yaml.safe_load(f)
    return (s["initial_pose_x"], s["initial_pose_y"], s["initial_pose_a"])


FIGURES = ("ate", "rpe_t", "rpe_r", "rpe10_t", "rpe10_r", "occupied_precision", "occupied_recall",
           "free_precision", "free_recall", "cpu_ms", "mem")


def print_table(rows):
    print("%-11s %8s %9s %9s %9s %9s %7s %7s %7s %7s %9s %8s" % (
        "slam", "ATE m", "RPE m", "RPE deg", "RPE10 m", "RPE10 deg", "occ P", "occ R", "free P", "free R",
        "ms/scan", "MB peak"))
    for slam, r in rows:
        print("%-11s %8.3f %9.4f %9.3f %9.4f %9.3f %7.3f %7.3f %7.3f %7.3f %9.2f %8.1f" % (
            slam, r["ate"], r["rpe_t"], r["rpe_r"], r["rpe10_t"], r["rpe10_r"], r["occupied_precision"],
            r["occupied_recall"],
            r["free_precision"], r["free_recall"], r["cpu_ms"], r["mem"]))


def print_ratios(per, labels):
    """Ours / gmapping's on one bag: against the mean of gmapping's runs and its best run."""
    gm = [r for n, r in per.items() if slam_of(n) == "gmapping"]
    mean = {k: float(np.mean([r[k] for r in gm])) for k in FIGURES}
    best = min(gm, key=lambda r: r["ate"])
    refs = [("gmapping", mean)] if len(gm) == 1 else [("gmapping's mean", mean), ("gmapping's best run", best)]
    for ours in labels:
        o = per[ours]
        for label, g in refs:
            print("%s / %s: ATE %.2f, RPE %.2f (m) %.2f (deg), CPU %.2f, memory %.2f" % (
                ours, label, o["ate"] / g["ate"], o["rpe_t"] / g["rpe_t"], o["rpe_r"] / max(1e-9, g["rpe_r"]),
                o["cpu_ms"] / g["cpu_ms"], o["mem"] / g["mem"]), flush=True)


def print_summary(home, bags, odometry, ours_played):
    """Over several bags of one home: each SLAM's mean (gmapping's runs pooled) with its range,
    ours' mean against gmapping's, and on each bag against gmapping's best run there."""
    names = ours_played + ["gmapping"]
    pooled = {n: [r for per in bags.values() for k, r in per.items() if slam_of(k) == n] for n in names}
    means = {n: {k: float(np.mean([r[k] for r in rs])) for k in FIGURES} for n, rs in pooled.items()}
    print("\n%s over %d bags (%s), mean [min - max]:" % (home, len(bags), ", ".join(bags)))
    for k in FIGURES:
        print("  %-18s " % k + "   ".join("%s %.4f [%.4f - %.4f]" % (
            n, means[n][k], min(r[k] for r in pooled[n]), max(r[k] for r in pooled[n])) for n in names))
    print("  odometry alone: ATE %.4f m, RPE %.4f m %.3f deg, over 10 s %.4f m %.3f deg (means)" % tuple(
        float(np.mean([o[k] for o in odometry])) for k in ("ate", "rpe_t", "rpe_r", "rpe10_t", "rpe10_r")))
    g = means["gmapping"]
    for ours in ours_played:
        o = means[ours]
        worst = max(per[ours]["ate"] / min(r["ate"] for k, r in per.items() if slam_of(k) == "gmapping")
                    for per in bags.values())
        print("%s / gmapping, means over the bags: ATE %.2f, RPE %.2f (m) %.2f (deg), over 10 s %.2f (m) %.2f (deg), "
              "CPU %.2f, memory %.2f, occupied P %.3f / %.3f, R %.3f / %.3f; ATE against gmapping's best run on "
              "each bag: %.2f at worst" % (
                  ours, o["ate"] / g["ate"], o["rpe_t"] / g["rpe_t"], o["rpe_r"] / max(1e-9, g["rpe_r"]),
                  o["rpe10_t"] / g["rpe10_t"], o["rpe10_r"] / max(1e-9, g["rpe10_r"]),
                  o["cpu_ms"] / g["cpu_ms"], o["mem"] / g["mem"], o["occupied_precision"], g["occupied_precision"],
                  o["occupied_recall"], g["occupied_recall"], worst), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--homes", default="household,flat")
    ap.add_argument("--rate", type=float, default=2.0)
    ap.add_argument("--bags", default=os.path.expanduser("~/.cache/considerate/slam_bags"))
    ap.add_argument("--png", default="")
    ap.add_argument("--record-only", action="store_true", help="record the missing bags, then stop")
    ap.add_argument("--gmapping-runs", type=int, default=1, help="plays of each bag through gmapping")
    ap.add_argument("--slams", default="ours,ours_loops,gmapping",
                    help="which to play, comma-separated (gmapping is needed for the ratios)")
    ap.add_argument("--seeds", "--seed", default="",
                    help="the simulator's noise seeds for recording (sim_seed), comma-separated: one bag per "
                         "home and seed, HOME_seedN.bag, and a summary over them (default: one bag, HOME.bag)")
    a = ap.parse_args()
    try:
        seeds = [int(v) for v in a.seeds.split(",")] if a.seeds else [None]
    except ValueError:
        ap.error("--seeds: comma-separated integers, not '%s'" % a.seeds)
    slams = a.slams.split(",")
    if "gmapping" not in slams or any(s not in SLAMS for s in slams):
        ap.error("--slams: a comma-separated choice of %s that includes gmapping, not '%s'" % (", ".join(SLAMS), a.slams))
    ours_played = [s for s in ("ours", "ours_loops") if s in slams]
    if a.png and "ours" not in slams:
        ap.error("--png draws ours beside gmapping: --slams needs ours")
    os.makedirs(a.bags, exist_ok=True)
    results, truths, starts, odometry = {}, {}, {}, {}
    for home in a.homes.split(","):
        if home not in HOMES:
            ap.error("unknown home '%s' (known: %s)" % (home, ", ".join(HOMES)))
        truths[home], starts[home] = true_map(HOMES[home] + ".yaml"), start_of(home)
        results[home], odometry[home] = {}, []
        for seed in seeds:
            name = home + ("" if seed is None else "_seed%d" % seed)
            bag = os.path.join(a.bags, name + ".bag")
            if not os.path.exists(bag):
                print("recording %s (the robot explores it) ..." % name, flush=True)
                record(home, bag, seed)
            if a.record_only:
                continue
            with rosbag.Bag(bag) as b:
                scans = b.get_message_count("/scan")
                secs = b.get_end_time() - b.get_start_time()
            rec = Recording(bag)
            if rec.has_map_to_odom:
                print("note: %s holds a map -> odom (the recording SLAM's, not filtered out): it plays back "
                      "beside the SLAM under test, whose own alone is scored" % bag, flush=True)
            per = results[home][name] = {}
            runs = [(s, s) for s in ours_played]
            runs += [("gmapping" if k == 0 else "gmapping#%d" % (k + 1), "gmapping")
                     for k in range(max(1, a.gmapping_runs))]
            for label, slam in runs:
                out = os.path.join(tempfile.mkdtemp(prefix="slam_out_"), label.replace("#", "_") + ".bag")
                cpu, mem = play(bag, slam, out, a.rate)
                pairs = trajectories(rec, out, starts[home])
                scores, map_msg = map_scores(last_map(out), starts[home], truths[home])
                per[label] = dict(cpu_ms=1000.0 * cpu / max(1, scans), mem=mem, pairs=pairs, map_msg=map_msg,
                                  **trajectory_figures(pairs), **scores)
            odom = trajectory_figures(trajectories(rec, None, starts[home]))
            odometry[home].append(odom)
            print("\n%s: bag of %.0f s, %d scans, rate %.1f" % (name, secs, scans, a.rate))
            print_table(per.items())
            # what no SLAM can do much better than over 1 s: the odometry's own relative error
            print("odometry alone: ATE %.3f m, RPE %.4f m %.3f deg, over 10 s %.4f m %.3f deg" % tuple(
                odom[k] for k in ("ate", "rpe_t", "rpe_r", "rpe10_t", "rpe10_r")))
            print_ratios(per, ours_played)
        if len(results[home]) > 1:
            print_summary(home, results[home], odometry[home], ours_played)
    if a.png and not a.record_only:
        # the first bag of each home
        picture({h: next(iter(b.values())) for h, b in results.items()}, truths, starts, a.png)
        print("wrote " + a.png)


if __name__ == "__main__":
    main()
