#!/usr/bin/env bash
# The main job: a simulated day in the thesis household.
#   ./demo.sh                      play scenarios/household_day.yaml through the whole ROS stack
#   ./demo.sh SCENARIO.yaml        another day (the planner contract's scenario format)
#   ./demo.sh --replay FILE.bag    replay a recorded day into rviz
#   VISION=1 ./demo.sh             also render Pepper's cameras and run visual perception
# rviz opens when there is a display ($DISPLAY); otherwise the run is headless.
# The run is recorded with rosbag into demo-output/ and its figures are printed next to
# what the planning core's simulator predicts for the same scenario. Run ./setup.sh first.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"
# shellcheck source=catkin_ws/env.sh
source catkin_ws/env.sh
RVIZ=false
[ -n "${DISPLAY:-}" ] && RVIZ=true

if [ "${1:-}" = "--replay" ]; then
  bag="${2:?usage: ./demo.sh --replay FILE.bag}"
  rosbag info "$bag" > /dev/null 2>&1 || { echo "demo.sh: $bag: not a readable rosbag file ($(rosbag info "$bag" 2>&1 | tail -1))" >&2; exit 1; }
  exec roslaunch considerate replay.launch bag:="$(realpath "$bag")" rviz:=$RVIZ
fi

SCENARIO="$(realpath "${1:-scenarios/household_day.yaml}")"
OUT="$ROOT/demo-output"
mkdir -p "$OUT"
NAME="$(basename "$SCENARIO" .yaml)"
export ROS_HOME="${ROS_HOME:-$OUT/ros}"
# a fresh day: no task buffer and no unanswered perception instructions from an earlier run
rm -f "$ROS_HOME/considerate/demo_buffer.json" "$ROS_HOME/considerate/demo_buffer.json.journal" \
  "$ROS_HOME/considerate/verbal_outbox.yaml" "$ROS_HOME/considerate/vision_outbox.yaml"
cargo build --quiet --workspace --bins
echo "demo.sh: playing $SCENARIO (rviz: $RVIZ); recording to $OUT/$NAME.bag"
roslaunch considerate sim.launch rviz:=$RVIZ scenario:="$SCENARIO" record:="$OUT/$NAME.bag" \
  summary_file:="$OUT/$NAME.json" buffer_file:="$ROS_HOME/considerate/demo_buffer.json" use_sim_time:=true speed_up:="${SIM_SPEED:-5}" \
  vision:="$([ "${VISION:-0}" = 1 ] && echo true || echo false)"
[ -s "$OUT/$NAME.json" ] || { echo "demo.sh: the day did not finish (no summary in $OUT/$NAME.json)" >&2; exit 1; }
echo
echo "demo.sh: the day is over (roslaunch reports the scenario player's exit as a REQUIRED process"
echo "         that died: that is how the launch ends when the day is done)."
echo "demo.sh: summary in $OUT/$NAME.json; replay with: ./demo.sh --replay $OUT/$NAME.bag"
