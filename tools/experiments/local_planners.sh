#!/usr/bin/env bash
# DWA against Regulated Pure Pursuit on the paper family (random 20x20 worlds, 3-8 unknown
# obstacles on the path) and the paper's fusion scenario, paired on the same seeds.
# Usage: SEEDS=1-200 JOBS=2 tools/experiments/local_planners.sh [OUT_DIR]   (about 40 s)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/local_planners}
tools/build release >/dev/null
mkdir -p "$out"
rm -f "$out/records.jsonl"
build/release/src/navbed batch scenarios/paper/random_20x20.yaml scenarios/paper/fusion_unknown_obstacles.yaml \
  --seeds "${SEEDS:-1-200}" --jobs "${JOBS:-2}" --vary planner.local=dwa,rpp --out "$out/records.jsonl"
build/release/src/navbed report "$out/records.jsonl" --group-by scenario --group-by variant.planner.local \
  --pair planner.local=dwa,rpp | tee "$out/report.md"
