#!/usr/bin/env python3
"""A random policy in the vectorised environment.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/random_policy.py \
        --envs 2 --steps 5000

Steps navbed.VectorEnv (n worlds in C++ threads, autoreset) with uniform random actions
from its action space and prints one JSON line: steps, episodes ended by outcome, mean return
of the ended episodes, steps per second.
"""

import argparse
import collections
import json
import pathlib
import time

import numpy as np

import navbed

REPO = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--envs", type=int, default=2)
    parser.add_argument("--steps", type=int, default=5000, help="vector steps")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--scenario", default=str(REPO / "scenarios/paper/fusion_unknown_obstacles.yaml"))
    args = parser.parse_args()

    env = navbed.VectorEnv(args.scenario, args.envs, seeds=[args.seed + k for k in range(args.envs)])
    env.action_space.seed(args.seed)
    env.reset()
    outcomes = collections.Counter()
    returns, running = [], np.zeros(args.envs)
    started = time.perf_counter()
    for _ in range(args.steps):
        _, rewards, terminated, truncated, infos = env.step(env.action_space.sample())
        running += rewards
        for k in np.flatnonzero(terminated | truncated):
            outcomes[infos["final_info"][k]["outcome"]] += 1
            returns.append(running[k])
            running[k] = 0.0
    elapsed = time.perf_counter() - started
    print(json.dumps({"envs": args.envs, "steps": args.steps * args.envs,
                      "episodes": sum(outcomes.values()), "outcomes": dict(outcomes),
                      "mean_return": float(np.mean(returns)) if returns else None,
                      "steps_per_s": args.steps * args.envs / elapsed}))


if __name__ == "__main__":
    main()
