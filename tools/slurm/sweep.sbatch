#!/usr/bin/env bash
# A navbed sweep as a Slurm job array: task K of N runs every N-th job of the batch starting
# at K (navbed batch --shard K/N) into its own JSON Lines file, DIR/shard-K.jsonl; a dependent
# job merges them (JSON Lines: concatenation is the merge; navbed report refuses a job twice)
# and writes the report. Submit from the repository's root, after tools/build release:
#
#   id=$(sbatch --parsable --array=0-9 tools/slurm/sweep.sbatch --out out/sweep --seeds 1-500 \
#          --variant 'planner.global=improved' --variant 'planner.global=astar' scenarios/paper/random_20x20.yaml)
#   sbatch --dependency=afterok:$id tools/slurm/sweep.sbatch --merge --out out/sweep --shards 10
#
# Options (any order; the rest are scenario files): --out DIR (default out/sweep), --seeds A-B
# (1-500), --variant 'k1=v1;k2=v2' and --vary k=v1,v2 (repeatable, as navbed batch takes them),
# --set k=v (repeatable), --shards N (the sweep's task count: default the array's; give it when
# resubmitting some tasks), --merge (with --shards N), --navbed PATH (build/release/src/navbed).
# A task resubmitted on its own (sbatch --array=K sweep.sbatch --shards N ..., the same N and
# arguments) skips the jobs already in its file and writes the rest: nothing is lost and
# nothing doubled (a second writer on a file is refused, exit 2).
# On a multi-node cluster the repository (or just the navbed binary, the scenarios and maps)
# and DIR must be on a file system every node sees; each task writes only its own file.
# Try it without Slurm: SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=3 tools/slurm/sweep.sbatch ...
#
#SBATCH --job-name=navbed-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
set -euo pipefail
navbed=build/release/src/navbed
out=out/sweep
seeds=1-500
merge=0
shards=
settings=()
scenarios=()
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --variant|--vary|--set) settings+=("$1" "$2"); shift 2 ;;
    --merge) merge=1; shift ;;
    --shards) shards=$2; shift 2 ;;
    --navbed) navbed=$2; shift 2 ;;
    -*) echo "sweep.sbatch: unknown option $1" >&2; exit 2 ;;
    *) scenarios+=("$1"); shift ;;
  esac
done
mkdir -p "$out"
if [ "$merge" = 1 ]; then
  [ -n "$shards" ] || { echo "sweep.sbatch: --merge needs --shards N" >&2; exit 2; }
  files=()
  for k in $(seq 0 $((shards - 1))); do files+=("$out/shard-$k.jsonl"); done
  cat "${files[@]}" > "$out/all.jsonl.partial"
  mv "$out/all.jsonl.partial" "$out/all.jsonl"
  "$navbed" report "$out/all.jsonl" --format json > "$out/report.json"
  "$navbed" report "$out/all.jsonl" > "$out/report.md"
  cat "$out/report.md"
  exit 0
fi
[ ${#scenarios[@]} -gt 0 ] || { echo "sweep.sbatch: no scenario files given" >&2; exit 2; }
k=${SLURM_ARRAY_TASK_ID:?run under sbatch --array, or set SLURM_ARRAY_TASK_ID}
n=${shards:-${SLURM_ARRAY_TASK_COUNT:?run under sbatch --array, or set SLURM_ARRAY_TASK_COUNT}}
exec "$navbed" batch "${scenarios[@]}" --seeds "$seeds" --jobs "${SLURM_CPUS_PER_TASK:-1}" "${settings[@]}" \
  --shard "$k/$n" --out "$out/shard-$k.jsonl"
