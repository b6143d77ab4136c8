#!/usr/bin/env bash
# The paper's comparative experiment (section 4.2, "a randomly changing environment"), on the
# same seeded worlds for every variant: random 20x20 maps (20 % blocked) with 3-8 unknown
# obstacles on the first path (scenarios/paper/random_20x20.yaml), and a second set that adds
# three moving bodies (tools/experiments/random_20x20_moving.yaml). Variants:
#   fusion            improved A* + improved DWA (the paper's)
#   astar_dwa         A* + improved DWA
#   astar_traditional A* + traditional DWA (heading, velocity, clearance)
#   pure_dwa          no global planner, improved DWA towards the goal
# Writes OUT/{static,moving}.jsonl (resumable: run it again to finish an interrupted sweep),
# OUT/{static,moving}.md (the reports) and the paired comparisons.
#   SEEDS=1-500 OUT=out/paper_experiment tools/experiments/paper_fusion.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/build release >/dev/null
navbed=build/release/src/navbed
seeds=${SEEDS:-1-500}
out=${OUT:-out/paper_experiment}
mkdir -p "$out"
variants=(--variant "planner.global=improved;planner.local=dwa"
          --variant "planner.global=astar;planner.local=dwa"
          --variant "planner.global=astar;planner.local=dwa_traditional"
          --variant "planner.global=none;planner.local=dwa")
for set in static moving; do
  scenario=scenarios/paper/random_20x20.yaml
  [ "$set" = moving ] && scenario=tools/experiments/random_20x20_moving.yaml
  "$navbed" batch "$scenario" --seeds "$seeds" "${variants[@]}" --out "$out/$set.jsonl"
  {
    "$navbed" report "$out/$set.jsonl" --group-by variant.planner.global --group-by variant.planner.local
    echo
    "$navbed" report "$out/$set.jsonl" --format md --pair planner.global=improved,astar \
      --group-by variant.planner.local | sed -n '/^Paired/p'
  } > "$out/$set.md"
  echo "== $set"; cat "$out/$set.md"
done
