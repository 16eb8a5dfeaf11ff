"""The vector env (src/python/swarmnav/vector.py): K envs per C++ call, auto-reset."""

import random

import numpy as np
import pytest

import swarmnav
from conftest import bfs_actions, index, world_file


def test_arrival_resets_in_the_same_step_and_reports_the_final_cell(case_1a):
    path, n, start, goal = bfs_actions("case-1a")
    vec = swarmnav.VectorEnv(case_1a, num_envs=8, seed=2)
    obs, _ = vec.reset(seed=2)
    assert obs.dtype == np.int32 and obs.shape == (8,) and (obs == index(start, n)).all()
    for k, a in enumerate(path):
        obs, rewards, terminated, truncated, infos = vec.step(np.full(8, a))
        assert terminated.dtype == np.bool_ and not truncated.any()
    assert terminated.all() and (rewards == 100.0).all()
    assert (infos["final_obs"] == index(goal, n)).all() and (obs == index(start, n)).all()
    assert infos["_final_obs"].all()
    # the next step belongs to the new episode
    obs, rewards, terminated, _, _ = vec.step(np.full(8, path[0]))
    assert not terminated.any() and (rewards == -1.0).all()


def test_the_step_cap_truncates_and_resets(case_1a):
    vec = swarmnav.VectorEnv(case_1a, num_envs=4, max_steps=3)
    vec.reset(seed=0)
    actions = np.array([0, 3, 0, 3])
    for _ in range(2):
        _, _, _, truncated, _ = vec.step(actions)
        assert not truncated.any()
    obs, _, terminated, truncated, infos = vec.step(actions)
    assert truncated.all() and not terminated.any() and (obs == 0).all()
    assert infos["final_obs"].tolist() == [index((0, 3), 10), index((3, 0), 10)] * 2


def test_env_zero_is_the_single_env_of_the_same_seed():
    # among moving obstacles, env 0 of a vector seeded s and make().reset(seed=s) draw alike
    world = world_file("case-4a")
    rng = random.Random(4)
    actions = [rng.randrange(4) for _ in range(300)]
    single = swarmnav.make(world)
    vec = swarmnav.VectorEnv(world, num_envs=3)
    obs_single, _ = single.reset(seed=12)
    obs_vec, _ = vec.reset(seed=12)
    assert obs_vec[0] == obs_single
    for a in actions:
        obs_single, r_single, term, trunc, _ = single.step(a)
        obs_vec, r_vec, _, _, infos = vec.step(np.array([a, 0, 1]))
        assert (infos["final_obs"][0], r_vec[0]) == (obs_single, r_single)
        if term or trunc:
            break


def test_the_constructor_seed_is_the_first_reset_seed():
    world = world_file("case-3a")  # a moving goal: every reset draws one
    a, b = swarmnav.VectorEnv(world, num_envs=4, seed=7), swarmnav.VectorEnv(world, num_envs=4, seed=99)
    a.reset()
    b.reset(seed=7)
    rng = np.random.default_rng(0)
    for _ in range(200):
        actions = rng.integers(0, 4, size=4)
        ra, rb = a.step(actions), b.step(actions)
        assert all((x == y).all() for x, y in zip(ra[:4], rb[:4]))


def test_bad_actions_are_refused_and_change_nothing(case_1a):
    vec = swarmnav.VectorEnv(case_1a, num_envs=3)
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions\[2\]"):
        vec.step(np.array([0, 0, 7]))
    with pytest.raises(ValueError, match="expected 3 actions"):
        vec.step(np.array([0, 0]))
    with pytest.raises(ValueError, match="integer"):
        vec.step(np.array([0.9, 3.99, 0.0]))
    with pytest.raises(ValueError, match="step.. before reset"):
        swarmnav.VectorEnv(case_1a, num_envs=3).step(np.array([0, 0, 0]))
    obs, rewards, _, _, _ = vec.step(np.array([0, 0, 0]))
    assert (obs == index((0, 1), 10)).all()  # the refused call moved no env
