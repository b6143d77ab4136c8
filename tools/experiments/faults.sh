#!/usr/bin/env bash
# Sensor and actuator faults over the paper family (scenarios/paper/random_20x20.yaml: random
# 20x20 maps, 3-8 unknown obstacles on the path), one fault at a time, each at five levels
# (the first is "off"), on the same seeded worlds for every level:
#   lidar.noise_std_m               Gaussian range noise, m
#   lidar.dropout_probability       beams returning max range ("no return")
#   lidar.scan_dropout_probability  whole scans lost
#   lidar.blind_width_rad           a blinded sector straight ahead (blind_center_rad 0)
#   motors.latency_s                command latency, s
#   motors.slip                     wheel slip (ground speed 1 - slip u of the wheels')
#   motors.max_wheel_accel_radps2   motors weaker than the 20 rad/s^2 the planner assumes
# Writes OUT/<fault>.jsonl (resumable), and OUT/faults.md: success and collision rates (Wilson
# 95 % intervals) per level, the table in the README.
#   SEEDS=1-200 JOBS=2 OUT=out/faults tools/experiments/faults.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/build release >/dev/null
navbed=build/release/src/navbed
seeds=${SEEDS:-1-200}
jobs=${JOBS:-0}
out=${OUT:-out/faults}
mkdir -p "$out"
faults=("lidar.noise_std_m=0,0.02,0.05,0.1,0.2"
        "lidar.dropout_probability=0,0.2,0.4,0.6,0.8"
        "lidar.scan_dropout_probability=0,0.25,0.5,0.75,0.9"
        "lidar.blind_width_rad=0,0.5,1.0,1.57,3.14"
        "motors.latency_s=0,0.05,0.1,0.2,0.4"
        "motors.slip=0,0.1,0.2,0.4,0.6"
        "motors.max_wheel_accel_radps2=20,10,5,2.5,1.25")
table="$out/faults.md"
{
  echo "| fault | level | episodes | success (95% CI) | collision | at fault | timeout |"
  echo "|---|---|---|---|---|---|---|"
} > "$table.partial"
for fault in "${faults[@]}"; do
  key=${fault%%=*}
  order=-g
  [[ $key == *max_wheel* ]] && order=-gr  # the nominal level first
  "$navbed" batch scenarios/paper/random_20x20.yaml --seeds "$seeds" --jobs "$jobs" --vary "$fault" \
    --out "$out/$key.jsonl"
  # CSV columns: the group key, then the report's headers (episodes, success, collision,
  # at fault, timeout, ...); one row per level, in the order of the sweep.
  "$navbed" report "$out/$key.jsonl" --group-by "variant.$key" --format csv |
    awk -F'","' -v key="$key" 'NR > 1 { level = $1; gsub(/"/, "", level)
      print level "\t| " key " | " level " | " $2 " | " $3 " | " $4 " | " $5 " | " $6 " |" }' |
    sort "$order" -k1,1 | cut -f2- \
    >> "$table.partial"
done
mv "$table.partial" "$table"
cat "$table"
