#!/usr/bin/env bash
# The disc through scenarios/corridor/tight_gap.yaml's 0.44 m gap (2 cm to spare on each side,
# the gap's line at y = 1.5 m) from 30 approaches: the start at y = 0.6 to 2.4 m (every 0.2 m),
# the goal at y = 0.8, 1.5 or 2.2 m, seed 1; then arrivals and collisions. SET adds one --set
# to every run (say SET=planner.tight_margin_m=0, which leaves no path at all).
#   OUT=out/tight tools/experiments/tight_gap_approaches.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/build release >/dev/null
navbed=build/release/src/navbed
out=${OUT:-build/tight_gap}
mkdir -p "$out"
rm -f "$out/approaches.jsonl"
"$navbed" batch scenarios/corridor/tight_gap.yaml --seeds 1 --jobs "${JOBS:-0}" \
  --vary start.y_m=0.6,0.8,1.0,1.2,1.4,1.6,1.8,2.0,2.2,2.4 --vary goal.y_m=0.8,1.5,2.2 \
  ${SET:+--set "$SET"} --out "$out/approaches.jsonl" >/dev/null
/usr/bin/python3 - "$out/approaches.jsonl" <<'PY'
import collections, json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
outcomes = collections.Counter(r["outcome"] for r in rows)
print(f"{len(rows)} approaches: {outcomes['arrived']} arrived, "
      f"{sum(r['collisions'] > 0 for r in rows)} with a collision, others: "
      + ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()) if k != "arrived"))
PY
