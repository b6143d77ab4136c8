"""navbed.load_scenario, navbed.run and navbed.batch against the CLI: the same fields, the
same runs, the same messages."""

import json
import subprocess

import numpy as np
import pytest

import navbed
from conftest import PAPER, REPO, cli_run

WALL_FIELDS = {"wall_s", "setup_s", "metric_s", "real_time_factor", "cpu_s", "control_ms_mean", "control_ms_p99", "control_overruns"}


def test_run_has_exactly_the_cli_fields_and_values(cli, tmp_path):
    expected = cli_run(cli, PAPER, 2, tmp_path)
    got = navbed.run(navbed.load_scenario(PAPER), seed=2)
    assert set(got) == set(expected)
    for key in set(expected) - WALL_FIELDS:
        assert got[key] == expected[key], key


def test_overrides_as_a_dict_are_the_clis_set(cli, tmp_path):
    expected = cli_run(cli, PAPER, 1, tmp_path, ["--set", "planner.global=astar", "--set",
                                                 "robot.max_speed_mps=0.8"])
    s = navbed.load_scenario(PAPER, {"planner.global": "astar", "robot.max_speed_mps": 0.8})
    assert navbed.run(s, seed=1)["run_hash"] == expected["run_hash"]


def test_trace_columns_are_numpy_arrays_of_the_cli_trace(cli, tmp_path):
    trace_file = tmp_path / "trace.csv"
    subprocess.run([cli, "run", str(PAPER), "--seed", "1", "--trace", str(trace_file)],
                   check=True, capture_output=True)
    header, *rows = trace_file.read_text().splitlines()
    expected = np.array([[float(v) for v in row.split(",")] for row in rows])
    trace = navbed.run(PAPER, seed=1, trace=True)["trace"]
    assert list(trace) == header.split(",")
    for k, name in enumerate(header.split(",")):
        assert trace[name].dtype == np.float64
        np.testing.assert_allclose(trace[name], expected[:, k], rtol=1e-8, atol=1e-12)


def test_a_bad_scenario_raises_what_validate_prints(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    text = PAPER.read_text().replace("max_speed_mps: 1.0", "max_speed_mps: -0.5")
    bad.write_text(text)
    validate = subprocess.run([cli, "validate", str(bad)], capture_output=True, text=True)
    assert validate.returncode == 2
    with pytest.raises(navbed.ScenarioError) as caught:
        navbed.load_scenario(bad)
    error = caught.value
    assert isinstance(error, ValueError)
    assert str(error) in validate.stderr
    line = next(k + 1 for k, l in enumerate(text.splitlines()) if "max_speed_mps: -0.5" in l)
    assert (error.file, error.line, error.field) == (str(bad), line, "robot.max_speed_mps")
    assert error.rule == "must be > 0"


def test_a_bad_override_and_a_missing_file_raise(tmp_path):
    with pytest.raises(navbed.ScenarioError) as caught:
        navbed.load_scenario(PAPER, {"planner.global": "nonesuch"})
    assert caught.value.field == "planner.global"
    with pytest.raises(navbed.ScenarioError):
        navbed.load_scenario(tmp_path / "absent.yaml")


def test_batch_rows_are_the_cli_batch_records(cli, tmp_path):
    scenario = REPO / "scenarios/paper/random_20x20.yaml"
    out = tmp_path / "cli.jsonl"
    subprocess.run([cli, "batch", str(scenario), "--seeds", "1-4", "--jobs", "2", "--out",
                    str(out)], check=True, capture_output=True)
    expected = sorted((json.loads(l) for l in out.read_text().splitlines()), key=lambda r: r["job"])
    got = navbed.batch(str(scenario), seeds=(1, 4), jobs=2)
    assert len(got) == 4 and got.counts["done"] == 4
    assert [r["run_hash"] for r in got.rows] == [r["run_hash"] for r in expected]
    assert [r["job_key"] for r in got.rows] == [r["job_key"] for r in expected]
    assert got.columns["seed"].tolist() == [1, 2, 3, 4]
    assert got.columns["outcome"].dtype.kind == "U"


class Stopper:
    """A controller that brakes whatever it sees: the robot never leaves the start."""

    def __init__(self):
        self.calls = 0
        self.keys = None

    def compute(self, state):
        self.calls += 1
        self.keys = set(state)
        assert state["clearance"](state["pose"][0], state["pose"][1]) > 0
        return (0.0, 0.0)


def test_a_python_controller_is_the_local_planner():
    s = navbed.load_scenario(PAPER, {"sim.time_limit_s": 3})
    stopper = Stopper()
    r = navbed.run(s, seed=1, controller=stopper)
    assert r["outcome"] == "timeout" and r["path_length_m"] < 1e-3
    assert stopper.calls == 30  # 3 s at 10 Hz
    assert {"t", "pose", "twist", "goal", "guide_point", "path", "obstacles", "clearance",
            "observation"} <= stopper.keys


class Nan:
    def compute(self, state):
        return (float("nan"), 0.0)


class Raises:
    def compute(self, state):
        raise RuntimeError("from the controller")


def test_a_controller_that_returns_nan_voids_the_run_and_one_that_raises_propagates():
    assert navbed.run(PAPER, seed=1, controller=Nan())["outcome"] == "sim_invalid"
    with pytest.raises(RuntimeError, match="from the controller"):
        navbed.run(PAPER, seed=1, controller=Raises())
    with pytest.raises(TypeError):
        navbed.run(PAPER, seed=1, controller=object())
