#!/usr/bin/env bash
# Benchmark the task planner node end to end (real time, a stand-in move_base):
#   bench/task_planner.sh
# prints the decision latency (instruction published -> move_base goal sent) at 10 and 200
# pending instructions and the node's CPU share. Run ./setup.sh first.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
source catkin_ws/env.sh
export ROS_HOME="$(mktemp -d "${TMPDIR:-/tmp}/considerate-bench.XXXXXX")"
export ROS_MASTER_URI=http://localhost:11399
roscore -p 11399 > "$ROS_HOME/roscore.log" 2>&1 &
pids=($!)
trap 'kill "${pids[@]}" 2>/dev/null; wait 2>/dev/null' EXIT
until rostopic list > /dev/null 2>&1; do sleep 0.2; done
GRAPH=catkin_ws/src/considerate/maps/household_graph.yaml
catkin_ws/src/considerate/test/fake_move_base.py _graph:="$GRAPH" _speed:=0.35 _start_node:=2 __name:=move_base > "$ROS_HOME/move_base.log" 2>&1 &
pids+=($!)
catkin_ws/src/considerate/bin/task_planner _graph:="$GRAPH" _start_node:=2 _speed:=0.35 _buffer_file:="$ROS_HOME/buffer.json" > "$ROS_HOME/task_planner.log" 2>&1 &
planner=$!
pids+=($planner)
/usr/bin/python3 bench/task_planner_latency.py "$planner"
