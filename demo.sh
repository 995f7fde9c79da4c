#!/usr/bin/env bash
# The main job: a simulated day in the thesis household.
# Today it runs the planning core's execution simulator on the scripted day
# (scenarios/household_day.yaml) with the default planner and the thesis's
# baselines side by side. Run ./setup.sh once first.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"
SCENARIO="${1:-scenarios/household_day.yaml}"
cargo build --release --quiet --bin considerate
BIN=target/release/considerate
echo "Scenario: $SCENARIO"
echo
"$BIN" plan --scenario "$SCENARIO"
echo
printf '%-8s %10s %12s %10s  %s\n' planner reward "finished(s)" "ratio" "order"
for p in best thesis fcfs pf sf rand optimal; do
  "$BIN" plan --scenario "$SCENARIO" --planner "$p" --json 2>/dev/null |
    /usr/bin/env python3 -c '
import json, sys
o = json.load(sys.stdin)
note = " (clairvoyant upper bound)" if o.get("clairvoyant") else ""
if o.get("livelock") and o["livelock"]["stuck_ids"]:
    note = " (livelocked; never did %s)" % o["livelock"]["stuck_ids"]
print("%-8s %10.3f %12.1f %10.3f  %s%s" % (o["planner"], o["total_reward"], o["makespan"], o["time_ratio"], o["order"], note))'
done
