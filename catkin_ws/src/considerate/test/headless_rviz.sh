# Sourced by the headless rviz scripts (rviz_check.sh, rviz_*_shot.sh): a private HOME, ROS
# home and ROS master port under a temporary folder that is removed on exit, an Xvfb screen,
# and sim.launch with rviz inside it. Not run on its own.

# headless_rviz_init NAME [TOOL...]: check the tools, make $WORK, export the environment.
headless_rviz_init() {
  HR_NAME="$1"
  shift
  # shellcheck source=../../../env.sh
  source "$(dirname "${BASH_SOURCE[0]}")/../../../env.sh"   # catkin_ws/env.sh: finds the package
  local t
  for t in xvfb-run import roslaunch rviz "$@"; do
    command -v "$t" >/dev/null || { echo "$HR_NAME: ERROR: $t not installed (run ./setup.sh)" >&2; exit 1; }
  done
  # the models stay where ./setup.sh put them (HOME is a temporary one below)
  export CONSIDERATE_MODELS="${CONSIDERATE_MODELS:-$HOME/.cache/considerate/models}"
  WORK="$(mktemp -d)"
  trap 'rm -rf "$WORK"' EXIT
  mkdir -p "$WORK/home" "$WORK/xdg" "$WORK/ros"
  chmod 700 "$WORK/xdg"
  export HOME="$WORK/home" XDG_RUNTIME_DIR="$WORK/xdg" ROS_HOME="$WORK/ros" LIBGL_ALWAYS_SOFTWARE=1
  PORT="$(/usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/free_port.py")"
  export ROS_MASTER_URI="http://localhost:$PORT" ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
}

# headless_rviz_run: run $WORK/inner.sh on a 1280x800 Xvfb screen; its exit status.
headless_rviz_run() {
  chmod +x "$WORK/inner.sh"
  xvfb-run -a -s "-screen 0 1280x800x24" "$WORK/inner.sh"
}

# headless_rviz_shot_after WAIT [SIM_LAUNCH_ARG...]: sim.launch with rviz and the arguments,
# a screenshot of the whole screen WAIT seconds later into $WORK/shot.png; exit 1 without one.
headless_rviz_shot_after() {
  local wait="$1"
  shift
  {
    echo '#!/usr/bin/env bash'
    echo 'set -u'
    printf 'roslaunch -p %s considerate sim.launch rviz:=true' "$PORT"
    printf ' %q' "$@"
    printf ' > %q 2>&1 &\n' "$WORK/launch.log"
    echo 'LAUNCH=$!'
    echo "sleep $wait"
    printf 'import -window root %q\n' "$WORK/shot.png"
    echo 'kill -INT $LAUNCH 2>/dev/null; wait $LAUNCH 2>/dev/null'
  } > "$WORK/inner.sh"
  headless_rviz_run || true
  [ -f "$WORK/shot.png" ] || { echo "$HR_NAME: no screenshot; launch log:" >&2; tail -20 "$WORK/launch.log" >&2; exit 1; }
}
