"""The examples in examples/python on a short budget, their outputs checked against the CLI
or against what they must say (not only that they exit 0)."""

import json
import subprocess
import sys

from conftest import PAPER, REPO

EXAMPLES = REPO / "examples/python"


def run_example(name, *args):
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *args], check=True,
                          capture_output=True, text=True, timeout=300)
    return [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]


def cli_outcomes(cli, tmp_path, scenario, seeds, *extra):
    out = tmp_path / "cli.jsonl"
    subprocess.run([cli, "batch", str(scenario), "--seeds", seeds, "--out", str(out), *extra],
                   check=True, capture_output=True)
    return [json.loads(line) for line in out.read_text().splitlines()]


def test_compare_planners_reports_what_the_cli_batch_measures(cli, tmp_path):
    scenario = REPO / "scenarios/paper/random_20x20.yaml"
    lines = run_example("compare_planners.py", "--seeds", "6", "--out", str(tmp_path))
    records = cli_outcomes(cli, tmp_path, scenario, "1-6", "--vary", "planner.local=dwa,rpp")
    for line in lines[:2]:
        mine = [r for r in records if r["variant"]["planner.local"] == line["planner"]]
        assert line["episodes"] == len(mine) == 6
        assert line["success"] == sum(r["outcome"] == "arrived" for r in mine) / 6
    assert lines[2]["paired_seeds"] <= 6
    png = (tmp_path / "compare.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000


def test_random_policy_counts_its_episodes():
    (line,) = run_example("random_policy.py", "--envs", "2", "--steps", "1500")
    assert line["steps"] == 3000
    assert line["episodes"] >= 1 and sum(line["outcomes"].values()) == line["episodes"]
    assert set(line["outcomes"]) <= {"arrived", "collision", "timeout", "stuck", "sim_invalid"}
    assert line["steps_per_s"] > 0


def test_behaviour_cloning_learns_the_expert_and_runs_the_learned_policy(cli, tmp_path):
    fit, dwa, cloned = run_example("behaviour_cloning.py", "--train-seeds", "4", "--test-seeds", "3",
                                   "--dagger-rounds", "1")
    # Learned: far better than predicting the mean action on held-out expert states.
    assert fit["held_out_mse"] < 0.25 * fit["mean_action_mse"]
    records = cli_outcomes(cli, tmp_path, PAPER, "1000-1002")
    assert dwa["success"] == sum(r["outcome"] == "arrived" for r in records) / 3
    assert cloned["episodes"] == 3 and 0.0 <= cloned["success"] <= 1.0
    assert cloned["mean_path_m"] > 0.5  # the learned policy drove
