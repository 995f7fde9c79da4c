#!/usr/bin/env bash
# Headless rviz view of visual perception in the simulator: sim.launch vision:=true with rviz
# under Xvfb, the robot in the living room looking through the opening into the dining room at
# Carol (maps/household_people_sim.yaml) 2 m ahead; after WAIT seconds a screenshot is taken and
# test/rviz_vision_pixels.py checks that the annotated camera image (her yellow shirt, the
# skeleton, the person box) and the map are drawn (rviz/considerate.rviz, as sim.launch runs it).
# Exit 0 pass, 1 fail.
#   test/rviz_vision_shot.sh [OUT.png] [WAIT]
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
OUT="${1:-${TMPDIR:-/tmp}/considerate_rviz_vision.png}"
WAIT="${2:-25}"
# shellcheck source=../../../env.sh
source "$HERE/../../../env.sh"
for t in xvfb-run import convert roslaunch rviz; do
  command -v "$t" >/dev/null || { echo "rviz_vision_shot: ERROR: $t not installed (run ./setup.sh)" >&2; exit 1; }
done
# the models stay where ./setup.sh put them (HOME is a temporary one below)
export CONSIDERATE_MODELS="${CONSIDERATE_MODELS:-$HOME/.cache/considerate/models}"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$WORK/home" "$WORK/xdg" "$WORK/ros"
chmod 700 "$WORK/xdg"
export HOME="$WORK/home" XDG_RUNTIME_DIR="$WORK/xdg" ROS_HOME="$WORK/ros" LIBGL_ALWAYS_SOFTWARE=1
PORT=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI="http://localhost:$PORT" ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
cat > "$WORK/inner.sh" <<INNER
#!/usr/bin/env bash
set -u
roslaunch -p $PORT considerate sim.launch rviz:=true vision:=true \
  start_x:=3.45 start_y:=4.93 start_yaw:=-1.0472 people_db:="$WORK/ros/people.yaml" > "$WORK/launch.log" 2>&1 &
LAUNCH=\$!
sleep $WAIT
import -window root "$WORK/shot.png"
kill -INT \$LAUNCH 2>/dev/null; wait \$LAUNCH 2>/dev/null
INNER
chmod +x "$WORK/inner.sh"
xvfb-run -a -s "-screen 0 1280x800x24" "$WORK/inner.sh" || true
[ -f "$WORK/shot.png" ] || { echo "rviz_vision_shot: no screenshot; launch log:" >&2; tail -20 "$WORK/launch.log" >&2; exit 1; }
cp "$WORK/shot.png" "$OUT"
echo "rviz_vision_shot: screenshot $OUT"
/usr/bin/python3 "$HERE/rviz_vision_pixels.py" "$OUT" || { echo "rviz_vision_shot: launch log:" >&2; grep -iE "warn|err" "$WORK/launch.log" | tail -20 >&2; exit 1; }
