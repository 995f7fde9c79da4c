#!/usr/bin/env bash
# The whole test suite (`cargo xtask test`, xtask/src/suite/): rustfmt and clippy checks,
# cargo test --workspace, launch and message checks, every rostest under test/ with the
# privacy check after each, and the headless rviz check. Nothing is skipped; a missing tool
# fails it. Logs and JUnit results go to $ROS_HOME (a fresh temp dir, or $ROS_HOME_FOR_TESTS).
#   ./test.sh [--only FILE.test]...   (run ./setup.sh first, once)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
command -v cargo >/dev/null || { echo "test.sh: ERROR: cargo not found; run ./setup.sh" >&2; exit 1; }
exec cargo xtask test "$@"
