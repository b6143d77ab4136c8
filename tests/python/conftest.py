"""Shared fixtures: the repository, the CLI (NAVBED_BINARY, as the C++ tests find it) and
scenario files. Run by ctest (python.*), or by hand:
    PYTHONPATH=build/release/python NAVBED_BINARY=build/release/src/navbed \
        /usr/bin/python3 -m pytest tests/python
"""

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
PAPER = REPO / "scenarios/paper/fusion_unknown_obstacles.yaml"


@pytest.fixture(scope="session")
def cli():
    binary = os.environ.get("NAVBED_BINARY", str(REPO / "build/release/src/navbed"))
    assert os.path.exists(binary), f"no navbed CLI at {binary} (set NAVBED_BINARY)"
    return binary


def cli_run(cli, scenario, seed, tmp_path, extra=()):
    """The CLI's JSON result of one episode."""
    out = tmp_path / f"run_{seed}.json"
    subprocess.run([cli, "run", str(scenario), "--seed", str(seed), "--json", str(out), *extra],
                   check=True, capture_output=True)
    return json.loads(out.read_text())
