#!/usr/bin/env bash
# CPU share of each navigation node at 1x real time while the simulated Pepper tours the
# household (map_server + launch/navigation.launch + test/nav_tour_drive.py on a private
# master). Samples utime+stime from /proc/PID/stat over the window; prints % of one core.
#   test/nav_cpu_bench.sh [SECONDS]     (default 120; the first 15 s are not counted)
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
SECS="${1:-120}"
# shellcheck source=../../../env.sh
source "$HERE/../../../env.sh"
WORK="$(mktemp -d)"
PORT="$(/usr/bin/python3 "$HERE/free_port.py")"
export ROS_MASTER_URI="http://localhost:$PORT" ROS_HOME="$WORK/ros"
cat > "$WORK/bench.launch" <<LAUNCH
<launch>
  <node pkg="considerate" type="map_server" name="map_server" args="\$(find considerate)/maps/household.yaml" required="true"/>
  <include file="\$(find considerate)/launch/navigation.launch"/>
  <node pkg="considerate" type="nav_tour_drive.py" name="nav_tour_drive" output="screen"/>
</launch>
LAUNCH
roslaunch -p "$PORT" "$WORK/bench.launch" > "$WORK/launch.log" 2>&1 &
LAUNCH_PID=$!
trap 'kill -INT $LAUNCH_PID 2>/dev/null; wait $LAUNCH_PID 2>/dev/null; rm -rf "$WORK"' EXIT
sleep 15
/usr/bin/python3 - "$SECS" <<'PY'
import os, sys, time, xmlrpc.client
import rosgraph, rosnode
secs = float(sys.argv[1])
nodes = ["/pepper_sim", "/amcl", "/move_base", "/map_server"]
pids = {}
master = rosgraph.Master("/nav_cpu_bench")
for n in nodes:
    try:
        api = rosnode.get_api_uri(master, n)
        pids[n] = xmlrpc.client.ServerProxy(api).getPid("/nav_cpu_bench")[2]
    except Exception as e:
        print("nav_cpu_bench: %s: %s" % (n, e))
missing = [n for n in nodes if n not in pids]
if missing:
    sys.exit("nav_cpu_bench: nodes not running: %s" % missing)
tick = os.sysconf("SC_CLK_TCK")
def cpu(pid):
    f = open("/proc/%d/stat" % pid).read().rsplit(")", 1)[1].split()
    return (int(f[11]) + int(f[12])) / tick
t0, c0 = time.monotonic(), {n: cpu(p) for n, p in pids.items()}
time.sleep(secs)
t1, c1 = time.monotonic(), {n: cpu(p) for n, p in pids.items()}
print("CPU share at 1x real time over %.0f s of touring (%% of one core, /proc utime+stime):" % (t1 - t0))
names = {"/pepper_sim": "pepper_sim (simulator)", "/amcl": "localizer (amcl)", "/move_base": "navigator (move_base)", "/map_server": "map_server"}
for n in nodes:
    print("  %-26s %5.1f %%" % (names[n], 100.0 * (c1[n] - c0[n]) / (t1 - t0)))
PY
grep -c "^goal" "$WORK/launch.log" | sed 's/^/  goals finished during the run: /'
grep "^goal" "$WORK/launch.log" | grep -v "state 3" | sed 's/^/  NOT REACHED: /' || true
