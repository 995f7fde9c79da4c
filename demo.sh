#!/usr/bin/env bash
# The main job (`cargo xtask demo`, xtask/src/demo.rs): a simulated day in the thesis household.
#   ./demo.sh                      play scenarios/household_day.yaml through the whole ROS stack
#   ./demo.sh SCENARIO.yaml        another day (the planner contract's scenario format)
#   ./demo.sh --replay FILE.bag    replay a recorded day into rviz
#   VISION=1 ./demo.sh             also render Pepper's cameras and run visual perception
#   NAV_BACKEND=ros ./demo.sh      the same day on the upstream navigation stack (amcl, move_base)
# rviz opens when there is a display ($DISPLAY); the run is recorded into demo-output/ and its
# figures are printed next to what the planning core predicts. Run ./setup.sh first.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
exec cargo xtask demo "$@"
