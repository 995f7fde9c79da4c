#!/usr/bin/env bash
# One-command set-up for Considerate on Debian 12 (bookworm): `cargo xtask setup` installs the
# Debian packages (ROS 1, Xvfb, OpenCV, ...), builds the workspace, links the node binaries,
# generates the Python messages and fetches the models and photos (xtask/src/setup.rs).
# This script only makes sure cargo can build xtask first: a Rust toolchain and a C linker.
#   ./setup.sh                    everything (idempotent: seconds on a second run)
#   ./setup.sh --bootstrap-only   only the C linker (.ci/run then runs `cargo xtask ci`)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
command -v cargo >/dev/null ||
  { echo "setup.sh: ERROR: cargo not found; install a Rust toolchain >= 1.80 (rustup) and re-run" >&2; exit 1; }
if ! command -v cc >/dev/null; then
  echo "setup.sh: no C linker (cc) for cargo; installing Debian's gcc"
  SUDO=(); [ "$(id -u)" -eq 0 ] || SUDO=(sudo)
  "${SUDO[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y --no-install-recommends gcc libc6-dev
fi
[ "${1:-}" = --bootstrap-only ] && exit 0
exec cargo xtask setup "$@"
