"""navbed import barn against independent computations: NumPy reads the reference path and
sums its polyline (start -> cells -> goal, a cell at (0.15 x - 4.575, 0.15 y + 5.075), as
the BARN dataset's SOURCES.md gives it); the scenario navbed writes must carry that length,
and a BARN episode's barn_score must follow the challenge's formula from its own time."""

import json
import re
import subprocess

import numpy as np

from conftest import REPO

FIXTURES = REPO / "tests/map/fixtures"


def reference_length(path_file):
    cells = np.load(path_file)
    points = np.column_stack([0.15 * cells[:, 0] - 4.575, 0.15 * cells[:, 1] + 5.075])
    points = np.vstack([[-2.0, 3.0], points, [-2.0, 13.0]])
    return float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))


def test_reference_length_equals_numpy(cli, tmp_path):
    out = tmp_path / "w.yaml"
    subprocess.run([cli, "import", "barn", str(FIXTURES / "barn_cut.world"), "--path",
                    str(FIXTURES / "barn_path_0.npy"), "--out", str(out)], check=True,
                   capture_output=True)
    written = float(re.search(r"reference_length_m: ([0-9.e+-]+)", out.read_text()).group(1))
    assert abs(written - reference_length(FIXTURES / "barn_path_0.npy")) < 1e-12


def test_barn_score_follows_the_formula(cli, tmp_path):
    scenario = REPO / "scenarios/barn/world_0.yaml"
    out = tmp_path / "r.json"
    subprocess.run([cli, "run", str(scenario), "--seed", "1", "--json", str(out)], check=True,
                   capture_output=True)
    r = json.loads(out.read_text())
    length = float(re.search(r"reference_length_m: ([0-9.e+-]+)", scenario.read_text()).group(1))
    optimal = length / 2.0
    expected = optimal / min(max(r["time_s"], 2 * optimal), 8 * optimal) if r["outcome"] == "arrived" else 0.0
    assert abs(r["barn_score"] - expected) < 1e-12
