#!/usr/bin/env bash
# Headless rviz view of the task planner at work: sim.launch with rviz under Xvfb plays the
# household day on a sped-up clock; after WAIT seconds a screenshot is taken, and
# test/rviz_planner_pixels.py checks that the reward ripple, the planned sequence and the robot
# are drawn. Exit 0 pass, 1 fail.
#   test/rviz_planner_shot.sh [OUT.png] [WAIT]
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
OUT="${1:-${TMPDIR:-/tmp}/considerate_rviz_planner.png}"
WAIT="${2:-25}"
# shellcheck source=../../../env.sh
source "$HERE/../../../env.sh"
for t in xvfb-run import roslaunch rviz; do
  command -v "$t" >/dev/null || { echo "rviz_planner_shot: ERROR: $t not installed (run ./setup.sh)" >&2; exit 1; }
done
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$WORK/home" "$WORK/xdg" "$WORK/ros"
chmod 700 "$WORK/xdg"
export HOME="$WORK/home" XDG_RUNTIME_DIR="$WORK/xdg" ROS_HOME="$WORK/ros" LIBGL_ALWAYS_SOFTWARE=1
PORT=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI="http://localhost:$PORT" ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
SCENARIO="$(cd "$HERE/../../../.." && pwd)/scenarios/household_day.yaml"
cat > "$WORK/inner.sh" <<INNER
#!/usr/bin/env bash
set -u
roslaunch -p $PORT considerate sim.launch rviz:=true use_sim_time:=true speed_up:=4 scenario:="$SCENARIO" > "$WORK/launch.log" 2>&1 &
LAUNCH=\$!
sleep $WAIT
import -window root "$WORK/shot.png"
kill -INT \$LAUNCH 2>/dev/null; wait \$LAUNCH 2>/dev/null
INNER
chmod +x "$WORK/inner.sh"
xvfb-run -a -s "-screen 0 1280x800x24" "$WORK/inner.sh" || true
[ -f "$WORK/shot.png" ] || { echo "rviz_planner_shot: no screenshot; launch log:" >&2; tail -20 "$WORK/launch.log" >&2; exit 1; }
cp "$WORK/shot.png" "$OUT"
/usr/bin/python3 "$HERE/rviz_planner_pixels.py" "$OUT"
