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
# shellcheck source=headless_rviz.sh
source "$HERE/headless_rviz.sh"
headless_rviz_init rviz_vision_shot
headless_rviz_shot_after "$WAIT" vision:=true start_x:=3.45 start_y:=4.93 start_yaw:=-1.0472 people_db:="$WORK/ros/people.yaml"
cp "$WORK/shot.png" "$OUT"
echo "rviz_vision_shot: screenshot $OUT"
/usr/bin/python3 "$HERE/rviz_vision_pixels.py" "$OUT" || { echo "rviz_vision_shot: launch log:" >&2; grep -iE "warn|err" "$WORK/launch.log" | tail -20 >&2; exit 1; }
