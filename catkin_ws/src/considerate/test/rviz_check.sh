#!/usr/bin/env bash
# Headless rviz check: start sim.launch (with rviz) under Xvfb, take screenshots of the whole
# screen with imagemagick's `import`, and pass when test/rviz_pixels.py finds the map and the
# robot drawn (pixels, not just a file). Exit 0 pass, 1 fail.
#   test/rviz_check.sh [OUT.png]      (default: $ROS_HOME or /tmp; the last screenshot is kept)
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
OUT="${1:-${TMPDIR:-/tmp}/considerate_rviz_check.png}"
# shellcheck source=headless_rviz.sh
source "$HERE/headless_rviz.sh"
headless_rviz_init rviz_check convert

cat > "$WORK/inner.sh" <<INNER
#!/usr/bin/env bash
set -u
roslaunch -p $PORT considerate sim.launch rviz:=true > "$WORK/launch.log" 2>&1 &
LAUNCH=\$!
status=1
for i in \$(seq 1 40); do
  sleep 2
  if ! kill -0 \$LAUNCH 2>/dev/null; then echo "rviz_check: roslaunch exited early" >&2; break; fi
  import -window root "$WORK/shot.png" 2>/dev/null || continue
  if /usr/bin/python3 "$HERE/rviz_pixels.py" "$WORK/shot.png" > "$WORK/check.log" 2>&1; then
    sleep 3   # let the markers and labels settle, then keep a final shot
    import -window root "$WORK/shot.png" && /usr/bin/python3 "$HERE/rviz_pixels.py" "$WORK/shot.png" > "$WORK/check.log" 2>&1 && status=0
    break
  fi
done
kill -INT \$LAUNCH 2>/dev/null; wait \$LAUNCH 2>/dev/null
exit \$status
INNER
set +e
headless_rviz_run
status=$?
set -e
[ -f "$WORK/shot.png" ] && cp "$WORK/shot.png" "$OUT"
cat "$WORK/check.log" 2>/dev/null || true
if [ $status -ne 0 ]; then
  echo "rviz_check: FAILED (screenshot: $OUT); roslaunch log tail:" >&2
  tail -20 "$WORK/launch.log" >&2 || true
  exit 1
fi
echo "rviz_check: map and robot drawn; screenshot $OUT"
