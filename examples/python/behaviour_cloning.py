#!/usr/bin/env python3
"""Behaviour cloning of navbed's expert (the fusion planner) with numpy only, and the learned
policy run back through navbed.run(controller=...).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/behaviour_cloning.py \
        --train-seeds 20 --test-seeds 10

1. Drive navbed.Env with env.expert_action() on the training seeds and record (observation,
   action) pairs.
2. Fit a policy: ridge regression from features of the observation (the scan's inverse
   ranges pooled into 36 sectors, the goal's distance and bearing, the twist) to (v, w).
3. DAgger (Ross et al. 2011): drive the Env with the learned policy, label the states it
   visits with the expert's action, add them, refit (--dagger-rounds times).
4. Report the held-out mean squared error against predicting the mean action.
5. Run the learned policy as the local planner on the test seeds with navbed.run(
   controller=...) beside the DWA on the same seeds, and print both as JSON lines.
"""

import argparse
import json
import pathlib

import numpy as np

import navbed

REPO = pathlib.Path(__file__).resolve().parents[2]
SECTORS = 36


def features(obs):
    """The policy's input: 36 sector maxima of 1 / range, the goal (distance, cos and sin of
    its bearing), the twist, and a bias."""
    scan = np.asarray(obs["scan"], dtype=np.float64)
    inverse = 1.0 / np.maximum(scan, 0.05)
    pooled = inverse[: len(inverse) // SECTORS * SECTORS].reshape(SECTORS, -1).max(axis=1)
    gx, gy = float(obs["goal"][0]), float(obs["goal"][1])
    bearing = np.arctan2(gy, gx)
    distance = min(np.hypot(gx, gy), 5.0)
    return np.concatenate([pooled, [distance, np.cos(bearing), np.sin(bearing)],
                           np.asarray(obs["twist"], dtype=np.float64), [1.0]])


def collect(scenario, seeds, policy=None):
    """(features, expert actions) along the episodes of `seeds`, driven by the expert or, when
    given, by `policy` (an array of weights): DAgger's labelling of the learner's states."""
    X, Y = [], []
    for seed in seeds:
        env = navbed.Env(scenario, seed=seed)
        obs, _ = env.reset()
        while True:
            expert = env.expert_action()
            X.append(features(obs))
            Y.append(expert)
            action = expert if policy is None else np.clip(
                features(obs) @ policy, env.action_space.low, env.action_space.high)
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                break
    return np.array(X), np.array(Y)


def fit(X, Y, ridge=1e-2):
    return np.linalg.solve(X.T @ X + ridge * np.eye(X.shape[1]), X.T @ Y)


class LearnedPolicy:
    """The fitted policy as navbed's local planner: compute(state) -> (v, w)."""

    def __init__(self, weights, limits):
        self.weights = weights
        self.low, self.high = limits

    def compute(self, state):
        v, w = features(state["observation"]) @ self.weights
        return (float(np.clip(v, self.low[0], self.high[0])), float(np.clip(w, self.low[1], self.high[1])))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train-seeds", type=int, default=20)
    parser.add_argument("--test-seeds", type=int, default=10)
    parser.add_argument("--dagger-rounds", type=int, default=3)
    parser.add_argument("--scenario", default=str(REPO / "scenarios/paper/fusion_unknown_obstacles.yaml"))
    args = parser.parse_args()
    scenario = navbed.load_scenario(args.scenario)

    train = range(1, args.train_seeds + 1)
    test = range(1000, 1000 + args.test_seeds)
    X, Y = collect(scenario, train)
    Xv, Yv = collect(scenario, test)
    weights = fit(X, Y)
    for _ in range(args.dagger_rounds):
        Xd, Yd = collect(scenario, train, policy=weights)
        X, Y = np.vstack([X, Xd]), np.vstack([Y, Yd])
        weights = fit(X, Y)
    mse = float(np.mean((Xv @ weights - Yv) ** 2))
    baseline = float(np.mean((Y.mean(axis=0) - Yv) ** 2))
    print(json.dumps({"train_pairs": len(X), "held_out_pairs": len(Xv), "held_out_mse": mse,
                      "mean_action_mse": baseline}))

    env = navbed.Env(scenario)
    policy = LearnedPolicy(weights, (env.action_space.low, env.action_space.high))
    for name, controller in (("dwa", None), ("cloned", policy)):
        results = [navbed.run(scenario, seed=s, controller=controller) for s in test]
        outcomes = [r["outcome"] for r in results]
        print(json.dumps({"planner": name, "episodes": len(results),
                          "success": outcomes.count("arrived") / len(results),
                          "collisions": outcomes.count("collision"),
                          "mean_path_m": float(np.mean([r["path_length_m"] for r in results]))}))


if __name__ == "__main__":
    main()
