#!/usr/bin/env bash
# A navbed sweep across machines as a Slurm job array: task K of N runs every N-th job of the
# batch starting at K (navbed batch --shard K/N) into its own JSON Lines file, and a
# dependent job merges them (the files are plain JSON Lines: concatenation is the merge) and
# writes the report. Submit from the repository's root, after tools/build release:
#
#   sbatch --array=0-9 tools/slurm/sweep.sbatch            # 10 shards
#   sbatch --dependency=afterok:<array job id> --export=MERGE=1,SHARDS=10 tools/slurm/sweep.sbatch
#
# Each task can be resubmitted on its own: a shard skips the jobs already in its file. Try it
# locally without Slurm: SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=3 tools/slurm/sweep.sbatch
# (and 1, 2), then MERGE=1 SHARDS=3 tools/slurm/sweep.sbatch.
#
#SBATCH --job-name=navbed-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=out/sweep/slurm-%A_%a.log
set -euo pipefail
navbed=${NAVBED:-build/release/src/navbed}
out=${OUT:-out/sweep}
seeds=${SEEDS:-1-500}
scenario=${SCENARIO:-scenarios/paper/random_20x20.yaml}
mkdir -p "$out"
if [ "${MERGE:-0}" = 1 ]; then
  shards=${SHARDS:?set SHARDS to the array size}
  cat $(for k in $(seq 0 $((shards - 1))); do echo "$out/shard-$k.jsonl"; done) > "$out/all.jsonl"
  "$navbed" report "$out/all.jsonl" --group-by variant.planner.global --group-by variant.planner.local \
    --plots "$out/plots" > "$out/report.md"
  cat "$out/report.md"
  exit 0
fi
k=${SLURM_ARRAY_TASK_ID:?run under sbatch --array, or set SLURM_ARRAY_TASK_ID}
n=${SLURM_ARRAY_TASK_COUNT:?run under sbatch --array, or set SLURM_ARRAY_TASK_COUNT}
"$navbed" batch "$scenario" --seeds "$seeds" --jobs "${SLURM_CPUS_PER_TASK:-2}" \
  --variant "planner.global=improved;planner.local=dwa" --variant "planner.global=astar;planner.local=dwa" \
  --shard "$k/$n" --out "$out/shard-$k.jsonl"
