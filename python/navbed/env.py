"""navbed.Env and navbed.VectorEnv: Gymnasium-style environments over navbed episodes.

One step is one control period of the scenario (1 / sim.control_hz of sim time: the
physics, the sensors and the rolling window in between run as in ``navbed run``).

Observation: a dict of numpy arrays chosen by ``observation`` (default scan, goal, twist):
  scan    float32 (beams,)  the last lidar scan's ranges, m (range_m where nothing was hit)
  goal    float32 (2,)      the goal in the robot frame (x ahead, y to the left), m
  twist   float32 (2,)      the robot's (v m/s, w rad/s)
  window  uint8 (N, N)      the rolling window around the robot, north up, 255 blocked
  tracks  float32 (K, 6)    the planner's tracks of moving bodies (tracker.source truth or
                            lidar), nearest first, each (valid, x, y, vx, vy, radius) in the
                            robot frame, predicted to now; rows beyond the tracks all 0
Action: ``"twist"`` (v, w) or ``"wheels"`` (left, right wheel speed, rad/s), clipped into
``action_space`` (the robot's limits; backwards as fast as forwards) and then through the
motors' own ramps and limits. A NaN or inf raises :class:`navbed.InputError`.
terminated: arrival or a collision (also stuck, when the expert was asked, and a void run);
truncated: the scenario's time limit. ``info``: outcome (None while running), time_s,
distance_to_goal_m, progress_m (the step's decrease of the distance to the goal), seed, and
when the episode ends ``result`` (the fields of ``navbed run --json``).

Reward: ``reward(obs, action, info) -> float``; the default is :func:`default_reward`.
Seeds: ``reset(seed=s)`` runs seed s; ``reset()`` runs the seed given at construction (or
the scenario's) the first time, then the previous seed + ``seed_step``.
"""

import json
import os
from typing import Any, Callable, Dict, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core, spaces

OBSERVATION_KEYS = ("scan", "goal", "twist", "window", "tracks")
DEFAULT_OBSERVATION = ("scan", "goal", "twist")

#: Floats per row of the "tracks" observation: valid, x, y, vx, vy, radius.
TRACK_FIELDS = 6

#: The default reward's terms.
ARRIVAL_REWARD = 10.0
COLLISION_PENALTY = -10.0
STEP_PENALTY = -0.01


def default_reward(obs: Dict[str, np.ndarray], action: np.ndarray, info: Dict[str, Any]) -> float:
    """progress_m (metres gained towards the goal this step) - 0.01 per step, + 10 on
    arrival, - 10 on a collision."""
    r = info["progress_m"] + STEP_PENALTY
    if info["outcome"] == "arrived":
        r += ARRIVAL_REWARD
    elif info["outcome"] == "collision":
        r += COLLISION_PENALTY
    return float(r)


def _scenario(scenario):
    from . import load_scenario  # late: the package imports this module
    return scenario if isinstance(scenario, _core.Scenario) else load_scenario(scenario)


def _check_keys(observation: Sequence[str]) -> Tuple[str, ...]:
    keys = tuple(observation)
    for key in keys:
        if key not in OBSERVATION_KEYS:
            raise ValueError(f"observation key '{key}': must be one of {', '.join(OBSERVATION_KEYS)}")
    return keys


def _select(arrays, keys) -> Dict[str, np.ndarray]:
    """The observation dict of the chosen keys from the core's (scan, goal, twist, window,
    tracks)."""
    values = dict(zip(OBSERVATION_KEYS, arrays))
    return {key: values[key] for key in keys}


def _observation_spaces(beams: int, range_m: float, cells: int, tracks: int,
                        keys) -> Dict[str, Any]:
    big = np.finfo(np.float32).max
    all_spaces = {
        "scan": spaces.box(0.0, range_m, (beams,), np.float32),
        "goal": spaces.box(-big, big, (2,), np.float32),
        "twist": spaces.box(-big, big, (2,), np.float32),
        "window": spaces.box(0, 255, (cells, cells), np.uint8),
        "tracks": spaces.box(-big, big, (tracks, TRACK_FIELDS), np.float32),
    }
    return {key: all_spaces[key] for key in keys}


class Env:
    """One navbed episode as a Gymnasium-style environment (see the module's docstring).

    scenario: a path or a :class:`navbed.Scenario`; seed: the first reset's seed (default the
    scenario's); observation: the keys to observe; action: "twist" or "wheels"; reward: a
    callable replacing :func:`default_reward`; window_cells: the window image's side;
    max_tracks: the rows of the tracks observation; render_size: (width, height) of render()'s
    image."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, scenario, seed: Optional[int] = None,
                 observation: Sequence[str] = DEFAULT_OBSERVATION, action: str = "twist",
                 reward: Optional[Callable] = None, window_cells: int = 64,
                 render_size: Tuple[int, int] = (640, 480), seed_step: int = 1,
                 max_tracks: int = 8):
        self.scenario = _scenario(scenario)
        self._keys = _check_keys(observation)
        cells = window_cells if "window" in self._keys else 0
        tracks = max_tracks if "tracks" in self._keys else 0
        self._action_kind, self._cells, self._tracks = action, cells, tracks
        self._core = _core.StepEnv(self.scenario, action, cells, tracks)
        self._reward = reward or default_reward
        self._next_seed = self.scenario.seed if seed is None else int(seed)
        self._seed_step = int(seed_step)
        self._render_size = render_size
        self._distance = 0.0
        self._seed = self._next_seed
        self._started = False
        self.render_mode = "rgb_array"
        self.metadata = dict(self.metadata, render_fps=self.scenario.control_hz)
        self.observation_space = spaces.dict_space(
            _observation_spaces(self._core.beams, self._core.range_m, cells, tracks, self._keys))
        self.action_space = spaces.box(np.array(self._core.action_low, np.float32),
                                       np.array(self._core.action_high, np.float32), (2,), np.float32)

    def _info(self, distance: float, progress: float, time_s: float, ended: bool) -> Dict[str, Any]:
        info = {"outcome": None, "time_s": time_s, "distance_to_goal_m": distance,
                "progress_m": progress, "seed": self._seed}
        if ended:
            info["outcome"] = self._core.outcome
            info["result"] = json.loads(self._core.result_json())
        return info

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        """A new episode; returns (observation, info). options is accepted and ignored."""
        if seed is not None:
            self._next_seed = int(seed)
        self._core.reset(self._next_seed)
        self._seed = self._next_seed
        self._next_seed += self._seed_step
        self._started = True
        arrays, self._distance = self._core.observe()
        info = self._info(self._distance, 0.0, self._core.time_s, not self._core.running)
        return _select(arrays, self._keys), info

    def step(self, action):
        """One control period; returns (observation, reward, terminated, truncated, info)."""
        if not self._started:
            raise ValueError("call reset() before step()")
        a = np.asarray(action, dtype=np.float64)
        if a.size != 2:
            raise ValueError(f"action must have 2 elements, not {a.size}")
        a0, a1 = a.flat
        arrays, distance, terminated, truncated, time_s = self._core.step(a0, a1)
        info = self._info(distance, self._distance - distance, time_s, terminated or truncated)
        self._distance = distance
        obs = _select(arrays, self._keys)
        return obs, self._reward(obs, a, info), terminated, truncated, info

    def expert_action(self) -> np.ndarray:
        """The fusion planner's action for the current state (what ``navbed run`` would
        command); asking it also lets the planner end the episode as ``stuck``."""
        return np.array(self._core.expert_action(), dtype=np.float64)

    def render(self) -> np.ndarray:
        """The top view now (OSMesa, as the videos): uint8 (height, width, 3)."""
        if not self._started:
            raise ValueError("call reset() before render()")
        width, height = self._render_size
        return self._core.render(int(width), int(height))

    def close(self):
        """Frees the world (the environment can be reset again)."""
        self._core = _core.StepEnv(self.scenario, self._action_kind, self._cells, self._tracks)
        self._started = False

    @property
    def unwrapped(self):
        return self


class VectorEnv:
    """n navbed episodes stepped together in C++ threads (Gymnasium's vector API, autoreset
    in the same step as before Gymnasium 1.0): ``step(actions)`` with actions (n, 2) returns
    batched observations (each key with a leading n), rewards, terminated, truncated and
    infos; an env whose episode ended is reset at once, its last observation and info in
    ``infos["final_observation"]`` / ``infos["final_info"]`` (object arrays, None where no
    episode ended) with the mask ``infos["_final_observation"]``.

    seeds: env k's first seed (default scenario seed + k); each env's next episode takes its
    previous seed + n, so the n envs together run every seed once."""

    metadata = {"render_modes": []}

    def __init__(self, scenario, n: int, seeds: Optional[Sequence[int]] = None,
                 threads: Optional[int] = None, observation: Sequence[str] = DEFAULT_OBSERVATION,
                 action: str = "twist", reward: Optional[Callable] = None, window_cells: int = 64,
                 max_tracks: int = 8):
        if n < 1:
            raise ValueError("n must be >= 1")
        self.scenario = _scenario(scenario)
        self.num_envs = int(n)
        self._keys = _check_keys(observation)
        cells = window_cells if "window" in self._keys else 0
        tracks = max_tracks if "tracks" in self._keys else 0
        threads = (os.cpu_count() or 1) if threads is None else int(threads)
        self._core = _core.VectorStepEnv(self.scenario, action, cells, self.num_envs, threads,
                                         tracks)
        self._reward = reward or default_reward
        base = self.scenario.seed
        self._seeds = list(seeds) if seeds is not None else [base + k for k in range(n)]
        if len(self._seeds) != n:
            raise ValueError(f"seeds must have {n} entries")
        single = _core.StepEnv(self.scenario, action, 0)
        self.single_observation_space = spaces.dict_space(
            _observation_spaces(single.beams, single.range_m, cells, tracks, self._keys))
        self.single_action_space = spaces.box(np.array(single.action_low, np.float32),
                                              np.array(single.action_high, np.float32), (2,), np.float32)
        self.action_space = spaces.box(np.tile(single.action_low, (n, 1)).astype(np.float32),
                                       np.tile(single.action_high, (n, 1)).astype(np.float32),
                                       (n, 2), np.float32)

    def reset(self, seed: Union[None, int, Sequence[int]] = None, options: Optional[dict] = None):
        """Resets every env (seed: an int s gives env k seed s + k; a list gives each its
        own); returns (observations, infos)."""
        if seed is not None:
            self._seeds = [seed + k for k in range(self.num_envs)] if isinstance(seed, int) else list(seed)
        arrays, _ = self._core.reset(list(self._seeds))
        return _select(arrays, self._keys), {"seed": self._core.seeds}

    def step(self, actions):
        """Steps every env; returns (observations, rewards, terminated, truncated, infos)."""
        a = np.asarray(actions, dtype=np.float64)
        arrays, distance, progress, seeds, terminated, truncated, ended = self._core.step(a)
        obs = _select(arrays, self._keys)
        n = self.num_envs
        outcome = np.empty(n, dtype=object)  # None where no episode ended
        final_observation = np.empty(n, dtype=object)
        final_info = np.empty(n, dtype=object)
        for k, final_arrays, final_distance, text in ended:
            result = json.loads(text)
            outcome[k] = result["outcome"]
            final_observation[k] = _select(final_arrays, self._keys)
            final_info[k] = {"outcome": outcome[k], "progress_m": progress[k],
                             "distance_to_goal_m": final_distance, "seed": int(seeds[k]),
                             "time_s": result["time_s"], "result": result}
        if self._reward is default_reward:  # vectorised for the running envs: the same figures
            rewards = progress + STEP_PENALTY
            for k, *_ in ended:
                rewards[k] = default_reward(final_observation[k], a[k], final_info[k])
        else:
            rewards = np.zeros(n)
            for k in range(n):
                info = final_info[k] or {"outcome": None, "progress_m": progress[k],
                                         "distance_to_goal_m": distance[k], "seed": int(seeds[k])}
                o = final_observation[k] or {key: value[k] for key, value in obs.items()}
                rewards[k] = self._reward(o, a[k], info)
        ended_mask = terminated | truncated
        infos = {"final_observation": final_observation, "final_info": final_info,
                 "_final_observation": ended_mask, "_final_info": ended_mask, "outcome": outcome,
                 "progress_m": progress, "distance_to_goal_m": distance, "seed": seeds}
        return obs, rewards, terminated, truncated, infos

    def expert_actions(self) -> np.ndarray:
        """Every env's expert action, (n, 2)."""
        return self._core.expert_actions()

    def close(self):
        pass
