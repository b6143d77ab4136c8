"""navbed from Python: scenarios, episodes and batches, and a Gymnasium-style environment.

    import navbed
    scenario = navbed.load_scenario("scenarios/paper/fusion_unknown_obstacles.yaml",
                                    overrides={"planner.global": "astar"})
    result = navbed.run(scenario, seed=3)           # the fields of `navbed run --json`
    env = navbed.Env(scenario, seed=1)              # reset / step / render / close
    rows = navbed.batch(["scenarios/paper/random_20x20.yaml"], seeds=(1, 20)).rows

Everything is navbed's C++ underneath (navbed._core): the same validation, the same
episodes bit for bit, the same worker pool. See docs/python.md.
"""

import json
import os
import tempfile
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from .errors import InputError, Problem, ScenarioError
from .env import Env, VectorEnv, default_reward

__version__ = _core.__version__
Scenario = _core.Scenario

__all__ = ["Scenario", "load_scenario", "run", "batch", "BatchResult", "Env", "VectorEnv",
           "default_reward", "InputError", "ScenarioError", "Problem"]


def _yaml_text(value: Any) -> str:
    """A Python value as the YAML text of a --set override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, str)):
        return str(value) if isinstance(value, str) else repr(value)
    return json.dumps(value)  # lists and dicts: JSON is YAML's flow style


def _override_list(overrides: Union[None, Mapping[str, Any], Iterable[str]]) -> List[str]:
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return [f"{key}={_yaml_text(value)}" for key, value in overrides.items()]
    return [str(o) for o in overrides]


def load_scenario(path: Union[str, os.PathLike],
                  overrides: Union[None, Mapping[str, Any], Iterable[str]] = None) -> Scenario:
    """Reads and validates the scenario at ``path`` with ``overrides`` (a dict such as
    ``{"planner.global": "astar", "robot.radius_m": 0.3}``, or ``"key=value"`` strings, as
    ``--set``). Raises :class:`ScenarioError` with every problem (file, line, field, rule)."""
    return _core.load_scenario(os.fspath(path), _override_list(overrides))


def _as_scenario(scenario: Union[str, os.PathLike, Scenario]) -> Scenario:
    return scenario if isinstance(scenario, Scenario) else load_scenario(scenario)


def run(scenario: Union[str, os.PathLike, Scenario], seed: Optional[int] = None,
        trace: bool = False, controller: Any = None,
        video: Optional[Union[str, os.PathLike]] = None) -> Dict[str, Any]:
    """Runs one episode and returns the fields of ``navbed run --json`` as a dict.

    seed: the episode's seed (default: the scenario's). trace: also return the per-cycle trace
    under ``"trace"``, a dict of numpy arrays (the columns of ``--trace``). controller: an
    object with ``compute(state) -> (v, w)`` that replaces the scenario's local planner (see
    docs/python.md for ``state``); the episode is otherwise the same (global plan, rolling
    window, replans, metrics). video: write the episode's MP4 (top view) to this path."""
    s = _as_scenario(scenario)
    text, columns = _core.run(s, s.seed if seed is None else int(seed), bool(trace),
                              controller, "" if video is None else os.fspath(video))
    result = json.loads(text)
    if trace:
        result["trace"] = columns
    return result


class BatchResult:
    """A batch's records: ``rows`` (a list of dicts, one per episode, in job order, the
    fields of ``navbed batch``'s JSON Lines) and ``columns`` (a dict of numpy arrays, one per
    scalar field), with the run's counts in ``counts``."""

    def __init__(self, rows: List[Dict[str, Any]], counts: Dict[str, Any]):
        self.rows = rows
        self.counts = counts
        self.columns: Dict[str, np.ndarray] = {}
        for key in rows[0].keys() if rows else []:
            values = [row.get(key) for row in rows]
            if all(isinstance(v, bool) for v in values):
                self.columns[key] = np.array(values, dtype=bool)
            elif all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
                self.columns[key] = np.array(values, dtype=float if any(
                    isinstance(v, float) for v in values) else np.int64)
            elif all(isinstance(v, str) for v in values):
                self.columns[key] = np.array(values, dtype=str)

    def __len__(self):
        return len(self.rows)


def batch(scenarios: Union[str, os.PathLike, Sequence[Union[str, os.PathLike]]],
          seeds: Union[int, Tuple[int, int]] = (1, 1), jobs: int = 0,
          vary: Iterable[str] = (), variants: Iterable[str] = (),
          overrides: Union[None, Mapping[str, Any], Iterable[str]] = None,
          out: Optional[Union[str, os.PathLike]] = None) -> BatchResult:
    """``navbed batch`` from Python: every scenario file x variant x seed on ``jobs`` worker
    threads (0: every core), with the GIL released. seeds: one seed or an inclusive range
    (first, last). vary / variants / overrides: as ``--vary`` ("key=v1,v2"), ``--variant``
    ("k1=v1;k2=v2") and ``--set``. out: keep the JSON Lines file there (and resume from it,
    as the CLI does); by default a temporary file, removed afterwards."""
    if isinstance(scenarios, (str, os.PathLike)):
        scenarios = [scenarios]
    first, last = (seeds, seeds) if isinstance(seeds, int) else seeds
    options = _core.BatchOptions()
    options.scenarios = [os.fspath(s) for s in scenarios]
    options.first_seed, options.last_seed = int(first), int(last)
    options.jobs = int(jobs)
    options.vary = list(vary)
    options.variants = list(variants)
    options.overrides = _override_list(overrides)
    temporary = None
    if out is None:
        handle, temporary = tempfile.mkstemp(prefix="navbed-batch-", suffix=".jsonl")
        os.close(handle)
        os.unlink(temporary)  # RunBatch creates it
        out = temporary
    options.out = os.fspath(out)
    try:
        counts = _core.batch(options)
        with open(options.out, encoding="utf-8") as f:
            rows = [json.loads(line) for line in f if line.strip()]
    finally:
        if temporary is not None and os.path.exists(temporary):
            os.unlink(temporary)
    rows.sort(key=lambda row: row["job"])
    return BatchResult(rows, counts)
