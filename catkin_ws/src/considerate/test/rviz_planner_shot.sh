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
# shellcheck source=headless_rviz.sh
source "$HERE/headless_rviz.sh"
headless_rviz_init rviz_planner_shot
SCENARIO="$(cd "$HERE/../../../.." && pwd)/scenarios/household_day.yaml"
headless_rviz_shot_after "$WAIT" use_sim_time:=true speed_up:=4 scenario:="$SCENARIO"
cp "$WORK/shot.png" "$OUT"
/usr/bin/python3 "$HERE/rviz_planner_pixels.py" "$OUT"
