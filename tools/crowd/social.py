#!/usr/bin/env python3
"""The crowd metrics of navbed batch records (JSON Lines), one row per scenario and variant:
episodes, arrivals, collisions with a person (and those at the robot's fault, the rate with a
Wilson 95 % interval), mean minimum distance to a person, time under the personal-space and
discomfort distances, path irregularity, the agents' delay, median real-time factor.
Usage: tools/crowd/social.py FILE.jsonl..."""
import json
import math
import statistics
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from table_stats import wilson  # noqa: E402


def main(paths):
    groups = {}
    for path in paths:
        for line in open(path, encoding="utf-8"):
            record = json.loads(line)
            if "person_collisions" not in record:
                continue
            variant = ";".join(f"{k}={v}" for k, v in sorted(record.get("variant", {}).items())) or "-"
            groups.setdefault((record["scenario"], variant), []).append(record)
    print("| scenario | variant | n | arrived | person collisions | at fault (95% CI) | min distance m | "
          "personal space s | discomfort s | irregularity rad | agent delay s | RTF median |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (scenario, variant), rs in sorted(groups.items()):
        n = len(rs)
        arrived = sum(r["outcome"] == "arrived" for r in rs)
        hit = sum(r["person_collisions"] > 0 for r in rs)
        fault = sum(r["person_collisions_at_fault"] > 0 for r in rs)
        lo, hi = wilson(fault, n)
        mean = lambda key: statistics.fmean(r[key] for r in rs)
        print(f"| {scenario} | {variant} | {n} | {arrived / n:.3f} | {hit / n:.3f} | "
              f"{fault / n:.3f} [{lo:.3f}, {hi:.3f}] | {mean('min_person_distance_m'):.3f} | "
              f"{mean('personal_space_s'):.2f} | {mean('discomfort_s'):.2f} | "
              f"{mean('path_irregularity_rad'):.3f} | {mean('agent_delay_s'):.2f} | "
              f"{statistics.median(r['real_time_factor'] for r in rs):.0f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
