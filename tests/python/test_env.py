"""navbed.Env and navbed.VectorEnv: the CLI's runs when driven by the expert, vector equal
to single, spaces, errors, memory."""

import resource

import numpy as np
import pytest

import navbed
from conftest import PAPER, REPO, cli_run

DYNAMIC = REPO / "scenarios/dynamic/crossing_paths.yaml"


@pytest.mark.parametrize("scenario,seed", [(PAPER, 1), (PAPER, 2), (DYNAMIC, 3)])
def test_expert_actions_reproduce_the_cli_run_hash(cli, tmp_path, scenario, seed):
    expected = cli_run(cli, scenario, seed, tmp_path)
    env = navbed.Env(scenario)
    env.reset(seed=seed)
    steps = 0
    while True:
        _, _, terminated, truncated, info = env.step(env.expert_action())
        steps += 1
        if terminated or truncated:
            break
    assert info["result"]["run_hash"] == expected["run_hash"]
    assert info["outcome"] == expected["outcome"]
    assert truncated == (expected["outcome"] == "timeout")
    # One step per control cycle: the trace has a row per cycle.
    assert steps == len(navbed.run(scenario, seed=seed, trace=True)["trace"]["t_s"])


def random_actions(space_low, space_high, count, seed, n=None):
    rng = np.random.default_rng(seed)
    shape = (count, 2) if n is None else (count, n, 2)
    return rng.uniform(space_low, space_high, size=shape)


def test_vector_env_equals_single_envs_across_autoresets():
    n, steps = 2, 400
    vec = navbed.VectorEnv(PAPER, n, seeds=[5, 6], threads=2)
    singles = [navbed.Env(PAPER, seed=5 + k, seed_step=n) for k in range(n)]
    low, high = vec.single_action_space.low, vec.single_action_space.high
    actions = random_actions(low, high, steps, 42, n)
    obs, _ = vec.reset()
    single_obs = [e.reset()[0] for e in singles]
    for k, o in enumerate(single_obs):
        for key in o:
            np.testing.assert_array_equal(obs[key][k], o[key])
    resets = 0
    for t in range(steps):
        obs, rewards, terminated, truncated, infos = vec.step(actions[t])
        for k, env in enumerate(singles):
            o, r, te, tr, info = env.step(actions[t, k])
            assert (te, tr) == (terminated[k], truncated[k])
            assert r == pytest.approx(rewards[k], abs=1e-12)
            if te or tr:
                resets += 1
                assert infos["_final_observation"][k]
                np.testing.assert_array_equal(infos["final_observation"][k]["scan"], o["scan"])
                assert infos["final_info"][k]["result"]["run_hash"] == info["result"]["run_hash"]
                o, _ = env.reset()
            for key in o:
                np.testing.assert_array_equal(obs[key][k], o[key])
    assert resets >= 2  # random actions collide: the autoreset was exercised


def test_spaces_contain_their_samples_and_the_observations():
    env = navbed.Env(PAPER, observation=("scan", "goal", "twist", "window"), window_cells=32)
    for space in (env.observation_space, env.action_space):
        space.seed(3)
        for _ in range(20):
            assert space.contains(space.sample())
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    assert obs["window"].shape == (32, 32) and obs["window"].dtype == np.uint8
    assert 0 < (obs["window"] == 255).mean() < 1
    assert env.action_space.shape == (2,)
    assert not env.action_space.contains(np.array([10.0, 0.0], np.float32))
    wheels = navbed.Env(PAPER, action="wheels")
    assert wheels.action_space.high[0] == pytest.approx(1.0 / 0.05)


def test_actions_are_clipped_to_the_robots_limits():
    env = navbed.Env(PAPER, seed=1)
    env.reset()
    for _ in range(30):
        obs, *_ = env.step((100.0, 0.0))
    assert obs["twist"][0] == pytest.approx(1.0, abs=1e-3)  # robot.max_speed_mps


def test_nan_actions_raise():
    env = navbed.Env(PAPER, seed=1)
    env.reset()
    with pytest.raises(navbed.InputError, match="must be finite"):
        env.step((float("nan"), 0.0))
    with pytest.raises(ValueError):
        env.step((0.0, float("inf")))
    vec = navbed.VectorEnv(PAPER, 2, threads=2)
    vec.reset()
    with pytest.raises(navbed.InputError, match="row 1"):
        vec.step(np.array([[0.1, 0.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError):
        navbed.Env(PAPER, observation=("scan", "nonesuch"))


def test_render_is_an_rgb_image_of_the_scene():
    env = navbed.Env(PAPER, seed=1, render_size=(320, 240))
    env.reset()
    frame = env.render()
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 3


def rss_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() // 1024


def test_no_memory_growth_over_100000_steps():
    env = navbed.Env(PAPER, seed=1)
    actions = random_actions(env.action_space.low, env.action_space.high, 1000, 7)

    def run(steps):
        env.reset()
        for t in range(steps):
            _, _, terminated, truncated, _ = env.step(actions[t % 1000])
            if terminated or truncated:
                env.reset()

    run(10_000)
    before = rss_kib()
    run(100_000)
    assert rss_kib() - before < 4096  # KiB: no per-step or per-episode leak


def test_an_episode_that_ends_at_its_reset_is_reported_not_crashed():
    # A NaN in the first scan voids the episode before its first step.
    s = navbed.load_scenario(PAPER, {"debug.inject_nan_into": "scan", "debug.inject_nan_at_s": 0})
    env = navbed.Env(s, seed=1)
    _, info = env.reset()
    assert info["outcome"] == "sim_invalid" and info["result"]["outcome"] == "sim_invalid"
    with pytest.raises(ValueError, match="reset"):
        env.step((0.0, 0.0))
    vec = navbed.VectorEnv(s, 2, threads=2)
    vec.reset()
    _, _, terminated, truncated, infos = vec.step(np.zeros((2, 2)))
    assert terminated.all() and not truncated.any()
    assert [i["outcome"] for i in infos["final_info"]] == ["sim_invalid", "sim_invalid"]


CIRCLE = REPO / "scenarios/crowd/circle_crossing.yaml"


def test_tracks_are_the_crowd_in_the_robot_frame_nearest_first():
    # Circle crossing: five pedestrians start on the 4 m circle around the origin (up to 0.5 m
    # off per axis) and walk through its centre; the robot stands at its start (0, -4) facing
    # north (yaw pi / 2), so a track (x, y) in its frame is at (-y, x - 4) in the world.
    env = navbed.Env(CIRCLE, observation=("goal", "tracks"), max_tracks=8)
    env.reset(seed=1)
    for _ in range(10):  # a second standing still: the pedestrians are under way
        obs, _, terminated, truncated, _ = env.step([0.0, 0.0])
        assert not (terminated or truncated)
    np.testing.assert_allclose(obs["goal"], [8.0, 0.0], atol=1e-3)  # the robot has not moved
    tracks = obs["tracks"]
    assert tracks.shape == (8, navbed.env.TRACK_FIELDS) and tracks.dtype == np.float32
    assert env.observation_space.contains(obs)
    valid = tracks[:, 0] == 1.0
    assert valid.sum() == 5 and not tracks[~valid].any()
    assert np.all(np.diff(np.hypot(tracks[valid, 1], tracks[valid, 2])) >= 0)  # nearest first
    np.testing.assert_allclose(tracks[valid, 5], 0.3)
    for x, y, vx, vy in tracks[valid, 1:5]:
        p, v = np.array([-y, x - 4.0]), np.array([-vy, vx])
        assert 2.2 < np.linalg.norm(p) < 4.8  # a second's walk in from the circle at most
        assert np.dot(v, -p) > 0  # walking towards the centre


def test_no_tracker_no_tracks_and_the_vector_env_observes_them_alike():
    env = navbed.Env(PAPER, observation=("tracks",), max_tracks=4)
    obs, _ = env.reset(seed=1)
    assert obs["tracks"].shape == (4, 6) and not obs["tracks"].any()
    vec = navbed.VectorEnv(CIRCLE, 2, seeds=[3, 4], threads=2, observation=("tracks",))
    singles = [navbed.Env(CIRCLE, seed=3 + k, observation=("tracks",)) for k in range(2)]
    obs, _ = vec.reset()
    for k, single in enumerate(singles):
        np.testing.assert_array_equal(obs["tracks"][k], single.reset()[0]["tracks"])
    actions = np.array([e.expert_action() for e in singles])
    obs, *_ = vec.step(actions)
    for k, single in enumerate(singles):
        np.testing.assert_array_equal(obs["tracks"][k], single.step(actions[k])[0]["tracks"])
