#!/usr/bin/env bash
# The lockstep stress run (issue 11): test/nav_tour.test (72 goals, every ordered pair of the
# household's nodes) RUNS times in a row, idle or with both cores kept busy by stress-ng, and
# the figures of each run: goals reached, collisions, the footprint's smallest clearance, the
# trajectory digest (equal digests: the same trajectory), wall time and real-time factor.
#
#   bench/nav_stress.sh [RUNS (5)] [idle|load (load)]
#
# Under load, stress-ng runs two CPU workers for at most the whole run (bounded by --timeout)
# and is stopped when the runs end. Run ./setup.sh first.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
runs=${1:-5}
mode=${2:-load}
[[ "$runs" =~ ^[0-9]+$ ]] && ((runs > 0)) || { echo "nav_stress: RUNS must be a positive number" >&2; exit 2; }
[[ "$mode" == idle || "$mode" == load ]] || { echo "nav_stress: mode must be idle or load" >&2; exit 2; }
source catkin_ws/env.sh
export ROS_HOME="$(mktemp -d "${TMPDIR:-/tmp}/considerate-stress.XXXXXX")"
load_pid=
if [ "$mode" = load ]; then
  command -v stress-ng > /dev/null || { echo "nav_stress: stress-ng not found (apt-get install stress-ng)" >&2; exit 1; }
  stress-ng --cpu 2 --timeout $((runs * 900))s --quiet &
  load_pid=$!
  trap 'kill $load_pid 2>/dev/null; wait 2>/dev/null' EXIT
fi
echo "nav_stress: $runs runs of nav_tour, $mode, logs in $ROS_HOME"
total_goals=0 total_failed=0 total_coll=0 min_clear=inf digests=()
for i in $(seq 1 "$runs"); do
  start=$(date +%s)
  rc=0
  rostest considerate nav_tour.test > "$ROS_HOME/run$i.log" 2>&1 || rc=$?
  wall=$(( $(date +%s) - start ))
  log=$(ls -t "$ROS_HOME"/log/latest/nav_tour-*.log | head -1)
  failed=$(grep -a -o "nav_tour: 72 goals, [0-9]* failed" "$log" | tail -1 | awk '{print $4}')
  sim=$(grep -a "nav_tour: simulator:" "$log" | tail -1)
  coll=$(sed -E 's/.*simulator: ([0-9]+) collisions.*/\1/' <<< "$sim")
  clear=$(sed -E 's/.*clearance min ([0-9.]+) m.*/\1/' <<< "$sim")
  digest=$(sed -E 's/.*trajectory ([0-9a-f]+),.*/\1/' <<< "$sim")
  rtf=$(sed -E 's/.*real-time factor ([0-9.]+).*/\1/' <<< "$sim")
  late=$(sed -E 's/.*, ([0-9]+) late answers.*/\1/' <<< "$sim")
  echo "run $i: rostest rc $rc, $((72 - ${failed:-72})) of 72 goals reached, $coll collisions, min clearance $clear m, $late late answers, trajectory $digest, $wall s wall, real-time factor $rtf at the end"
  total_goals=$((total_goals + 72 - ${failed:-72})); total_failed=$((total_failed + rc))
  total_coll=$((total_coll + ${coll:-1})); digests+=("$digest")
  min_clear=$(/usr/bin/python3 -c "print(min(float('$min_clear'), float('${clear:-0}')))")
done
same=$(printf '%s\n' "${digests[@]}" | sort -u | wc -l)
echo "nav_stress: $mode: $total_goals/$((72 * runs)) goals, $total_coll collisions, min clearance $min_clear m, $same distinct trajectory digest(s) over $runs runs"
[ "$total_failed" = 0 ]
