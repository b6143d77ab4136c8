#!/usr/bin/env python3
"""Compare two local planners on the same seeds with navbed.batch, and plot them.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/compare_planners.py \
        --seeds 50 --out /tmp/compare

Runs the paper's random 20x20 family with the DWA and with Regulated Pure Pursuit on seeds
1..N (paired: the same worlds), prints one JSON line per planner (success rate, mean time
and path length of the arrivals) and the paired difference, and writes compare.png (matplotlib)
with each planner's episode times.
"""

import argparse
import json
import os
import pathlib

import numpy as np

import navbed

REPO = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=50)
    parser.add_argument("--jobs", type=int, default=0)
    parser.add_argument("--scenario", default=str(REPO / "scenarios/paper/random_20x20.yaml"))
    parser.add_argument("--out", default=".")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    result = navbed.batch(args.scenario, seeds=(1, args.seeds), jobs=args.jobs,
                          vary=["planner.local=dwa,rpp"])
    c = result.columns
    planner_of = np.array([row["variant"]["planner.local"] for row in result.rows])
    arrived = c["outcome"] == "arrived"
    summary = {}
    for planner in ("dwa", "rpp"):
        mine = planner_of == planner
        ok = mine & arrived
        summary[planner] = {
            "planner": planner, "episodes": int(mine.sum()), "success": float(ok.sum() / mine.sum()),
            "mean_time_s": float(c["time_s"][ok].mean()) if ok.any() else None,
            "mean_path_m": float(c["path_length_m"][ok].mean()) if ok.any() else None,
        }
        print(json.dumps(summary[planner]))
    # Paired: the seeds both planners arrived on.
    by_seed = {(row["variant"]["planner.local"], row["seed"]): row for row in result.rows}
    both = [s for s in range(1, args.seeds + 1)
            if by_seed[("dwa", s)]["outcome"] == "arrived" and by_seed[("rpp", s)]["outcome"] == "arrived"]
    diff = np.array([by_seed[("rpp", s)]["time_s"] - by_seed[("dwa", s)]["time_s"] for s in both])
    print(json.dumps({"paired_seeds": len(both),
                      "mean_time_difference_rpp_minus_dwa_s": float(diff.mean()) if len(both) else None}))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for planner in ("dwa", "rpp"):
        ok = (planner_of == planner) & arrived
        ax.plot(c["seed"][ok], c["time_s"][ok], "o", label=f"{planner} ({summary[planner]['success']:.0%} arrived)")
    ax.set_xlabel("seed (world)")
    ax.set_ylabel("time to goal, s")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "compare.png"), dpi=100)


if __name__ == "__main__":
    main()
