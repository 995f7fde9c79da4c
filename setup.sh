#!/usr/bin/env bash
# One-command set-up for Considerate on Debian 12 (bookworm):
#   * installs ROS 1 from Debian's own packages, Xvfb and imagemagick (headless rviz),
#   * builds the whole Cargo workspace, ROS crate included,
#   * links the node binaries into the catkin package so roslaunch/rostest find them,
#   * fetches and converts the perception models and evaluation photos (scripts/fetch_*.sh).
# Idempotent: apt is skipped when every package is already installed and cargo only
# rebuilds what changed, so a second run takes a few seconds.
#
# Afterwards:  source catkin_ws/env.sh   (one line; sets ROS_PACKAGE_PATH etc.)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"
start=$(date +%s)

APT_PKGS=(
  # ROS 1 core and the message packages the nodes use (see docs/ros.md)
  ros-core python3-rostest tf2-tools ros-robot-state-publisher rviz
  ros-std-msgs ros-geometry-msgs ros-sensor-msgs ros-nav-msgs ros-visualization-msgs
  ros-actionlib-msgs ros-move-base-msgs ros-tf2-msgs ros-map-msgs ros-rosgraph-msgs ros-std-srvs
  python3-sensor-msgs python3-nav-msgs python3-visualization-msgs python3-map-msgs
  python3-std-srvs python3-actionlib
  # rosrun / rospack, and the package.xml files rospack needs for these message packages
  rosbash libstd-srvs-dev libsensor-msgs-dev libnav-msgs-dev libvisualization-msgs-dev
  libmove-base-msgs-dev libmap-msgs-dev
  # headless rviz check
  xvfb xauth libgl1-mesa-dri imagemagick fonts-dejavu-core
  # used by the test scripts; stress-ng loads the cores in bench/nav_stress.sh
  python3-yaml stress-ng
  # visual perception: OpenCV for the opencv crate (its binding generator needs clang), the
  # model set-up's virtual environment, and the package-shipped photos of the evaluation
  libopencv-dev clang libclang-dev pkg-config python3-venv darknet opencv-doc
  # the image-bag builder of the vision rostest
  python3-pil python3-numpy python3-rosbag
)

missing=()
for p in "${APT_PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup.sh: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  SUDO=()
  if [ "$(id -u)" -ne 0 ]; then SUDO=(sudo); fi
  "${SUDO[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y --no-install-recommends "${APT_PKGS[@]}"
else
  echo "setup.sh: all ${#APT_PKGS[@]} Debian packages already installed"
fi

for tool in roscore roslaunch rostest rostopic rosrun xvfb-run import; do
  command -v "$tool" >/dev/null || { echo "setup.sh: ERROR: $tool not found after install" >&2; exit 1; }
done
[ -x /usr/lib/robot_state_publisher/robot_state_publisher ] ||
  { echo "setup.sh: ERROR: robot_state_publisher missing" >&2; exit 1; }

if ! command -v cargo >/dev/null; then
  echo "setup.sh: ERROR: cargo not found; install a Rust toolchain >= 1.80 (rustup) and re-run" >&2
  exit 1
fi

# ROSRUST_MSG_PATH comes from .cargo/config.toml ([env], relative to this checkout), which
# points at catkin_ws/msgpath: a folder of links to exactly the message packages we use.
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
echo "setup.sh: building the Cargo workspace binaries (debug profile, all members incl. the ROS crate; test.sh builds the tests)"
cargo build --workspace --bins

# Link the ROS node binaries into the catkin package (roslaunch looks for type="NAME"
# executables inside the package folder).
TARGET_DIR="$(cargo metadata --format-version 1 --no-deps |
  /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')"
BIN_DIR="$ROOT/catkin_ws/src/considerate/bin"
mkdir -p "$BIN_DIR"
NODES=$(/usr/bin/python3 - "$ROOT/src/ros/Cargo.toml" <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
for block in re.findall(r'\[\[bin\]\](.*?)(?=\n\[|\Z)', text, re.S):
    m = re.search(r'name\s*=\s*"([^"]+)"', block)
    if m:
        print(m.group(1))
EOF
)
for n in $NODES; do
  src="$TARGET_DIR/debug/$n"
  [ -x "$src" ] || { echo "setup.sh: ERROR: built binary $src missing" >&2; exit 1; }
  ln -sfn "$(/usr/bin/python3 -c 'import os,sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))' "$src" "$BIN_DIR")" "$BIN_DIR/$n"
done

# Python modules for considerate_msgs (what catkin's devel space would hold), so that
# rospy test nodes, rostopic and rosservice know our types.
MSG_PKG="$ROOT/catkin_ws/src/considerate_msgs"
PY_OUT="$ROOT/catkin_ws/devel/lib/python3/dist-packages/considerate_msgs"
rm -rf "$PY_OUT"
mkdir -p "$PY_OUT/msg" "$PY_OUT/srv"
INCLUDES=(-Iconsiderate_msgs:"$MSG_PKG/msg" -Istd_msgs:/usr/share/std_msgs/msg -Igeometry_msgs:/usr/share/geometry_msgs/msg)
/usr/bin/python3 /usr/lib/genpy/genmsg_py.py -p considerate_msgs -o "$PY_OUT/msg" "${INCLUDES[@]}" "$MSG_PKG"/msg/*.msg
/usr/bin/python3 /usr/lib/genpy/genmsg_py.py --initpy -p considerate_msgs -o "$PY_OUT/msg"
/usr/bin/python3 /usr/lib/genpy/gensrv_py.py -p considerate_msgs -o "$PY_OUT/srv" "${INCLUDES[@]}" "$MSG_PKG"/srv/*.srv
/usr/bin/python3 /usr/lib/genpy/gensrv_py.py --initpy -p considerate_msgs -o "$PY_OUT/srv"
: > "$PY_OUT/__init__.py"

# Visual perception's models (ONNX Runtime, YOLOv3-tiny, MoveNet) and evaluation photos go
# into a cache outside git (${CONSIDERATE_MODELS:-~/.cache/considerate/models}); both scripts
# check every file's sha256 and only fetch what is missing or wrong.
"$ROOT/scripts/fetch_models.sh"
"$ROOT/scripts/fetch_test_images.sh"

echo "setup.sh: done in $(( $(date +%s) - start )) s. Next: source catkin_ws/env.sh && ./test.sh"
