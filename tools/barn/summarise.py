#!/usr/bin/env python3
"""The BARN table from navbed batch records (tools/barn/run): per prior setting, success,
collision and timeout with Wilson 95 % intervals, the challenge's score (the mean over worlds
of each world's mean over its trials) with a bootstrap 95 % interval over worlds, the median
real-time factor and the control cycle's p99; beside them the Gazebo DWA baseline of
scenarios/barn/dwa_baseline_gazebo.txt, scored with the same formula and these scenarios'
reference lengths, and the leaderboard's range. --figure FILE draws success by world index
(the index is the dataset's difficulty order) for each prior.

    tools/barn/summarise.py RECORDS.jsonl [--figure FILE.png]
"""
import argparse
import json
import math
import pathlib
import random
import re
import statistics
import sys
from collections import defaultdict

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
from table_stats import wilson  # noqa: E402
BARN = REPO / "scenarios/barn"


def rate(k, n):
    """(k / n, and its Wilson interval); nans for n = 0."""
    return (k / n if n else math.nan,) + wilson(k, n)


def bootstrap_mean(values, resamples=2000, seed=1):
    rng = random.Random(seed)
    means = sorted(statistics.fmean(rng.choices(values, k=len(values))) for _ in range(resamples))
    return (statistics.fmean(values), means[int(0.025 * resamples)], means[int(0.975 * resamples) - 1])


def reference_length(world):
    text = (BARN / f"world_{world}.yaml").read_text()
    return float(re.search(r"reference_length_m: ([0-9.e+-]+)", text).group(1))


def score(success, time_s, length, speed=2.0):
    optimal = length / speed
    return optimal / min(max(time_s, 2 * optimal), 8 * optimal) if success else 0.0


def summarise(trials):
    """trials: list of (world, success, collision, timeout, score, rtf, p99)."""
    n = len(trials)
    by_world = defaultdict(list)
    for t in trials:
        by_world[t[0]].append(t[4])
    row = {
        "episodes": n,
        "worlds": len(by_world),
        "success": rate(sum(t[1] for t in trials), n),
        "collision": rate(sum(t[2] for t in trials), n),
        "timeout": rate(sum(t[3] for t in trials), n),
        "score": bootstrap_mean([statistics.fmean(v) for v in by_world.values()]),
    }
    if trials[0][5] is not None:
        row["rtf_median"] = statistics.median(t[5] for t in trials)
        row["p99_median_ms"] = statistics.median(t[6] for t in trials)
        row["p99_max_ms"] = max(t[6] for t in trials)
    return row


def baseline():
    trials = []
    for line in (BARN / "dwa_baseline_gazebo.txt").read_text().split("\n"):
        if not line.strip():
            continue
        world, success, collision, timeout, time_s = line.split()[:5]
        success = int(float(success))
        trials.append((int(world), success, int(float(collision)), int(float(timeout)),
                       score(success, float(time_s), reference_length(int(world))), None, None))
    return summarise(trials)


def interval(v, digits=3, percent=False):
    if percent:
        return f"{100 * v[0]:.1f} % [{100 * v[1]:.1f}, {100 * v[2]:.1f}]"
    return f"{v[0]:.{digits}f} [{v[1]:.{digits}f}, {v[2]:.{digits}f}]"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("records")
    parser.add_argument("--figure")
    args = parser.parse_args()
    groups = defaultdict(list)
    for line in open(args.records):
        r = json.loads(line)
        prior = r.get("variant", {}).get("planner.prior", "none")
        world = int(r["scenario"].split("_")[1])
        arrived = r["outcome"] == "arrived"
        groups[prior].append((world, arrived, r["collisions"] > 0, r["outcome"] == "timeout",
                              r.get("barn_score", 0.0), r["real_time_factor"], r["control_ms_p99"]))
    rows = [(f"navbed, {'mapless (the rule)' if p == 'none' else 'prior map'}", summarise(t))
            for p, t in sorted(groups.items(), key=lambda kv: kv[0] != "none")]
    rows.append(("BARN's DWA in Gazebo (50 worlds x 10)", baseline()))
    print("| | episodes | success (95% CI) | collision | timeout | score (95% CI over worlds) "
          "| RTF median | control p99 median / max ms |")
    print("|---|---|---|---|---|---|---|---|")
    for name, r in rows:
        speed = (f"{r['rtf_median']:.0f} | {r['p99_median_ms']:.2f} / {r['p99_max_ms']:.2f}"
                 if "rtf_median" in r else "~1 | ")
        print(f"| {name} | {r['episodes']} ({r['worlds']} worlds) | {interval(r['success'], percent=True)} "
              f"| {interval(r['collision'], percent=True)} | {interval(r['timeout'], percent=True)} "
              f"| {interval(r['score'])} | {speed} |")
    print("| the challenge's top entries | | | | | 0.40-0.45 | | |")
    if args.figure:
        draw(groups, args.figure)


def draw(groups, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 3.2), dpi=110)
    for prior, trials in sorted(groups.items()):
        worlds = defaultdict(list)
        for t in trials:
            worlds[t[0]].append(t[1])
        xs = sorted(worlds)
        ax.plot(xs, [statistics.fmean(worlds[x]) for x in xs], "o", ms=3,
                label="mapless" if prior == "none" else "prior map", alpha=0.8)
    ax.set_xlabel("BARN world (index: the dataset's difficulty order)")
    ax.set_ylabel("success over seeds")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(loc="lower left")
    fig.tight_layout()
    fig.savefig(path)
    print(f"figure: {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
