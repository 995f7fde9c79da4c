#!/usr/bin/env bash
# The whole test suite: rustfmt and clippy checks, `cargo test --workspace` (ROS crate
# included), then every rostest under test/, parse checks of the launch files, and the
# headless rviz check.
# Fails loudly (non-zero) when a tool is missing; nothing is ever skipped.
# Run ./setup.sh first (once). Logs and JUnit results go to $ROS_HOME (a fresh temp dir).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"
start=$(date +%s)
fail() { echo "test.sh: ERROR: $*" >&2; exit 1; }

for tool in cargo roscore rosmaster rostest roslaunch rosrun rostopic xvfb-run import convert rviz; do
  command -v "$tool" >/dev/null || fail "$tool not found; run ./setup.sh"
done
[ -x /usr/bin/python3 ] || fail "/usr/bin/python3 not found; run ./setup.sh"
for c in fmt clippy; do
  cargo $c --version > /dev/null 2>&1 || fail "cargo $c not found (the Rust toolchain's rustfmt/clippy component: rustup component add ${c/fmt/rustfmt})"
done
[ -x /usr/lib/robot_state_publisher/robot_state_publisher ] || fail "robot_state_publisher missing; run ./setup.sh"
[ -x /usr/lib/tf2_ros/static_transform_publisher ] || fail "tf2_ros missing; run ./setup.sh"
/usr/bin/python3 -c "import rospy, rostest, tf2_ros, nav_msgs.srv, yaml" || fail "ROS Python modules missing; run ./setup.sh"

# shellcheck source=catkin_ws/env.sh
source catkin_ws/env.sh
/usr/bin/python3 -c "import considerate_msgs.msg, considerate_msgs.srv" ||
  fail "considerate_msgs Python modules missing; run ./setup.sh"
[ "$(rospack find considerate)" = "$ROOT/catkin_ws/src/considerate" ] || fail "rospack does not find the considerate package"
export ROS_HOME="${ROS_HOME_FOR_TESTS:-$(mktemp -d "${TMPDIR:-/tmp}/considerate-tests.XXXXXX")}"
echo "test.sh: ROS logs and results in $ROS_HOME"
# Every process the suite starts inherits this ROS_HOME; whatever is still running when the
# suite ends (a master a launch left behind, a node of a failed test) is named and ended.
leftovers() {
  local pid self=$$ found=()
  for pid in /proc/[0-9]*; do
    pid=${pid#/proc/}
    [ "$pid" = "$self" ] && continue
    # (a process may end while it is looked at: every read is quiet)
    { tr '\0' '\n' < "/proc/$pid/environ"; } 2>/dev/null | grep -qxF "ROS_HOME=$ROS_HOME" || continue
    # not this script's own subshells
    [ "$({ tr '\0' ' ' < "/proc/$pid/cmdline"; } 2>/dev/null)" = "$(tr '\0' ' ' < "/proc/$self/cmdline")" ] && continue
    found+=("$pid")
  done
  ((${#found[@]})) || return 0
  echo "test.sh: ending ${#found[@]} processes the tests left running:" >&2
  for pid in "${found[@]}"; do echo "  $pid $({ tr '\0' ' ' < "/proc/$pid/cmdline"; } 2>/dev/null)" >&2; done
  kill -9 "${found[@]}" 2>/dev/null || true
}
trap leftovers EXIT

export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
echo "=== cargo fmt --check, cargo clippy -D warnings"
cargo fmt --all -- --check || fail "the code is not formatted as rustfmt.toml says: run cargo fmt --all"
cargo clippy --workspace --all-targets --quiet -- -D warnings || fail "clippy has warnings (see above)"

echo "=== cargo test --workspace"
cargo test --workspace 2>&1 | tee "$ROS_HOME/cargo-test.log"
cargo_tests=$(awk '/^test result: /{for(i=1;i<=NF;i++) if($(i+1) ~ /^passed/) n+=$i} END{print n+0}' "$ROS_HOME/cargo-test.log")

# the node links must point at binaries built from the current sources
for n in catkin_ws/src/considerate/bin/*; do
  [ -x "$n" ] || fail "$n is not an executable (run ./setup.sh)"
done
cargo build --workspace --bins --quiet

echo "=== launch files parse (every variant)"
roslaunch --nodes considerate sim.launch > /dev/null
roslaunch --nodes considerate sim.launch rviz:=false > /dev/null
roslaunch --nodes considerate sim.launch rviz:=false scenario:=scenarios/household_day.yaml record:=day.bag > /dev/null
roslaunch --nodes considerate sim.launch rviz:=false vision:=true | grep -x /sim_cameras > /dev/null ||
  fail "sim.launch vision:=true starts no sim_cameras"
roslaunch --nodes considerate sim.launch rviz:=false | grep -q -e sim_cameras -e vision_perception &&
  fail "sim.launch starts visual perception without vision:=true"
roslaunch --nodes considerate replay.launch bag:=day.bag rviz:=false > /dev/null
for backend in considerate ros; do
  roslaunch --nodes considerate pepper.launch nav_backend:=$backend > /dev/null
  roslaunch --nodes considerate pepper.launch nav_backend:=$backend mapping:=true start_driver:=false > /dev/null
done
roslaunch --nodes considerate pepper.launch vision:=false > /dev/null
roslaunch --nodes considerate vision.launch > /dev/null
roslaunch --nodes considerate pepper.launch nav_backend:=bogus | grep bad_nav_backend > /dev/null ||
  fail "pepper.launch accepts an unknown nav_backend"

echo "=== message definitions visible to the ROS tools"
rosmsg show considerate_msgs/Instruction | grep "int32 previous_id" > /dev/null || fail "rosmsg cannot show considerate_msgs/Instruction"
rosmsg show considerate_msgs/Human | grep "string\[\] schedules" > /dev/null || fail "rosmsg cannot show considerate_msgs/Human"
rosmsg show considerate_msgs/PlannerStatus | grep "float64 time_ratio" > /dev/null || fail "rosmsg cannot show considerate_msgs/PlannerStatus"
rosmsg show considerate_msgs/BoundingBoxes | grep "string Class" > /dev/null || fail "rosmsg cannot show considerate_msgs/BoundingBoxes"
rosmsg show considerate_msgs/PersonPercepts | grep "float32\[\] activity_probabilities" > /dev/null || fail "rosmsg cannot show considerate_msgs/PersonPercepts"
for m in Skeletons VisionStatus; do
  rosmsg show considerate_msgs/$m > /dev/null || fail "rosmsg cannot show considerate_msgs/$m"
done
for s in AddInstruction CancelInstruction ListInstructions RegisterHuman ListHumans UpdateHuman EnrolPerson; do
  rossrv show considerate_msgs/$s > /dev/null || fail "rossrv cannot show considerate_msgs/$s"
done

echo "=== rostest"
rostests=(test/*.test)
[ ${#rostests[@]} -gt 0 ] || fail "no rostest files under test/"
for t in "${rostests[@]}"; do
  echo "--- rostest considerate $(basename "$t")"
  # each file starts from a fresh robot: no Human database, task buffer or outbox of an earlier one
  rm -rf "$ROS_HOME/considerate"
  /usr/bin/rostest considerate "$(basename "$t")" || fail "rostest $(basename "$t") failed (logs in $ROS_HOME/log)"
  # the robot's state folder holds personal data: private whichever node made it first
  private="$ROS_HOME/considerate"
  if [ -d "$private" ]; then
    [ "$(stat -c %a "$private")" = 700 ] || fail "$(basename "$t"): $private is $(stat -c %a "$private"), not 700"
    open=$(find "$private" -mindepth 1 \( -type d ! -perm 700 -o -type f ! -perm 600 \) -printf '%m %P\n')
    [ -z "$open" ] || fail "$(basename "$t"): not private in $private: $open"
  fi
done
read -r ros_tests ros_failures < <(/usr/bin/python3 - "$ROS_HOME/test_results/considerate" <<'PY'
import glob, sys, xml.etree.ElementTree as ET
tests = failures = 0
for f in glob.glob(sys.argv[1] + "/rosunit-*.xml"):
    root = ET.parse(f).getroot()
    for suite in ([root] if root.tag == "testsuite" else root.findall("testsuite")):
        tests += int(suite.get("tests", 0))
        failures += int(suite.get("failures", 0)) + int(suite.get("errors", 0))
print(tests, failures)
PY
)
[ "$ros_failures" = 0 ] || fail "$ros_failures rostest cases failed"

echo "=== headless rviz check"
test/rviz_check.sh "$ROS_HOME/rviz_check.png"

echo "test.sh: PASS: $cargo_tests cargo tests, $ros_tests rostest cases in ${#rostests[@]} files, launch parse checks, rviz pixel check ($(( $(date +%s) - start )) s)"
# The plain closing line CI reads: every test above passed (set -e stops at the first failure).
echo "$((cargo_tests + ros_tests)) passed, 0 failed"
