"""The single-agent, Gymnasium-style env (src/python/swarmnav/env.py)."""

import json
import pathlib
import random

import numpy as np
import pytest

import swarmnav
from conftest import bfs_actions, index, world_file


def test_spaces_and_reset_follow_the_gymnasium_contract(case_1a):
    env = swarmnav.make(case_1a)
    assert env.action_space.n == 4 and env.observation_space.n == 100
    assert env.action_space.contains(3) and not env.action_space.contains(4)
    assert all(env.action_space.contains(env.action_space.sample()) for _ in range(50))
    obs, info = env.reset(seed=3)
    assert obs == index((0, 0), 10) and env.observation_space.contains(obs)
    assert info == {"cell": (0, 0), "goal": (9, 9), "steps": 0, "collision": False}


def test_the_bfs_path_arrives_in_the_optimal_number_of_steps_with_the_thesis_rewards(case_1a):
    actions, n, start, goal = bfs_actions("case-1a")
    assert len(actions) == 18  # the thesis's optimum on case I(a), here by BFS over the JSON
    env = swarmnav.make(case_1a)
    env.reset(seed=0)
    rewards = []
    for k, a in enumerate(actions):
        obs, reward, terminated, truncated, info = env.step(a)
        rewards.append(reward)
        assert terminated == (k == len(actions) - 1) and not truncated
    assert obs == index(goal, n) and info["steps"] == 18
    assert rewards == [-1.0] * 17 + [100.0]


def test_a_wall_costs_100_and_the_agent_stays(case_1a):
    env = swarmnav.make(case_1a)
    env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(1)  # down from (0, 0): the wall
    assert (obs, reward, terminated, truncated, info["collision"]) == (0, -100.0, False, False, True)


def test_a_collision_is_flagged_even_when_it_costs_what_a_step_costs(tmp_path):
    world = json.loads(pathlib.Path(world_file("case-1a")).read_text())
    world["rewards"] = {"goal": 100.0, "collision": -1.0, "step": -1.0}
    path = tmp_path / "cheap-walls.json"
    path.write_text(json.dumps(world))
    env = swarmnav.make(str(path))
    env.reset(seed=0)
    seen = [(r[1], r[4]["collision"]) for r in (env.step(a) for a in (0, 2, 1))]  # up, left (wall), down
    assert seen == [(-1.0, False), (-1.0, True), (-1.0, False)]


def test_the_step_cap_truncates_and_a_finished_episode_refuses_steps(case_1a):
    env = swarmnav.make(case_1a, max_steps=5)
    env.reset(seed=0)
    results = [env.step(2) for _ in range(5)]  # left into the wall, five times
    assert [r[3] for r in results] == [False] * 4 + [True]
    assert not any(r[2] for r in results)
    with pytest.raises(ValueError, match="call reset"):
        env.step(0)
    with pytest.raises(ValueError, match="action must be"):
        env.reset()
        env.step(4)


def test_bad_inputs_are_value_errors_naming_the_field(tmp_path):
    with pytest.raises(ValueError, match="no-such.json"):
        swarmnav.make(str(tmp_path / "no-such.json"))
    with pytest.raises(ValueError, match="env"):
        swarmnav.make(world_file("case-1a"), env="model")
    with pytest.raises(ValueError, match="alpha"):
        swarmnav.make(world_file("case-1a"), alpha=2)
    with pytest.raises(ValueError, match="seed"):  # a seed is reset()'s, not silently ignored
        swarmnav.make(world_file("case-1a"), seed=5)
    with pytest.raises(ValueError, match="integer"):
        env = swarmnav.make(world_file("case-1a"))
        env.reset()
        env.step(1.7)
    # the world's own checks, as the CLI's: a world of two agents with their own goals
    with pytest.raises(ValueError, match="defines 2 agents"):
        swarmnav.make(world_file("corridor-headon"))
    with pytest.raises(ValueError, match="cell holds 4 robots"):
        swarmnav.parallel_env(world_file("case-1a"), agents=64, env="physics")


def trajectory(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    cells = [obs]
    for a in actions:
        obs, _, terminated, truncated, _ = env.step(a)
        cells.append(obs)
        if terminated or truncated:
            break
    return cells


def test_the_same_seed_gives_the_same_trajectory_among_moving_obstacles():
    # case IV(a): moving obstacles and a moving goal; the obstacles' walks come from the seed
    env = swarmnav.make(world_file("case-4a"))
    rng = random.Random(11)
    actions = [rng.randrange(4) for _ in range(400)]
    first, again = trajectory(env, 5, actions), trajectory(env, 5, actions)
    assert first == again
    others = [trajectory(env, s, actions) for s in (6, 7, 8)]
    assert any(o != first for o in others)
    # and the goals drawn per episode follow the seed too
    def goals():
        return [env.reset(seed=9)[1]["goal"]] + [env.reset()[1]["goal"] for _ in range(5)]

    drawn = goals()
    assert drawn == goals() and len(set(drawn)) > 1


def test_rgb_array_render_is_an_image_of_the_world(case_1a):
    env = swarmnav.make(case_1a, render_mode="rgb_array", render_size=256)
    env.reset(seed=0)
    first = env.render()
    env.step(0)
    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8 and frame.shape == (256, 256, 3)
    colours = np.unique(frame.reshape(-1, 3), axis=0)
    assert len(colours) > 8  # grid, obstacles, start, goal, path, text: not a blank frame
    assert first.shape == frame.shape and (first != frame).any()  # the step shows (path, title)
    assert swarmnav.make(case_1a).render() is None  # no render_mode, no picture


def test_a_python_q_learner_finds_the_optimal_path_on_case_1a(case_1a):
    # tabular Q-learning (thesis Algorithm 3.4) written here, trained through the Python API
    env = swarmnav.make(case_1a)
    n_states, n_actions = env.observation_space.n, env.action_space.n
    q = [[0.0] * n_actions for _ in range(n_states)]
    rng = random.Random(1)
    alpha, gamma = 0.5, 0.95
    for episode in range(400):
        epsilon = max(0.01, 0.3 * (1 - episode / 300))
        s, _ = env.reset(seed=episode)
        done = False
        while not done:
            if rng.random() < epsilon:
                a = rng.randrange(n_actions)
            else:
                best = max(q[s])
                a = rng.choice([i for i in range(n_actions) if q[s][i] == best])
            s2, r, terminated, truncated, _ = env.step(a)
            target = r if terminated else r + gamma * max(q[s2])
            q[s][a] += alpha * (target - q[s][a])
            s, done = s2, terminated or truncated
    # the greedy policy's walk: the BFS optimum, 18 steps
    s, _ = env.reset(seed=0)
    for steps in range(1, 100):
        s, _, terminated, _, _ = env.step(max(range(n_actions), key=lambda i: q[s][i]))
        if terminated:
            break
    assert terminated and steps == len(bfs_actions("case-1a")[0])


def test_the_physical_env_drives_a_robot_to_the_next_cell(case_1a):
    env = swarmnav.make(case_1a, env="physics")
    obs, _ = env.reset(seed=0)
    obs, reward, _, _, info = env.step(0)  # up: a free cell
    assert (obs, reward, info["cell"]) == (index((0, 1), 10), -1.0, (0, 1))
    obs, reward, _, _, info = env.step(2)  # left: the wall, the robot drives back to its cell
    assert (obs, reward, info["collision"]) == (index((0, 1), 10), -100.0, True)


def test_the_observation_setting_grows_the_space_and_encodes_goal_or_memory():
    # case III(a): a 20-cell band; the goal's index in the band is the context of cell_goal
    env = swarmnav.make(world_file("case-3a"), observation="cell_goal")
    assert env.observation_space.n == 20 * 100
    obs, info = env.reset(seed=5)
    gx, gy = info["goal"]
    band = [(x, y) for y in (8, 9) for x in range(10)]
    assert obs == band.index((gx, gy)) * 100 + index((0, 0), 10)
    # cell_action: the previous action is the context, none (0) at the start, 1 + the action after
    env = swarmnav.make(world_file("case-1a"), observation="cell_action")
    assert env.observation_space.n == 5 * 100
    obs, _ = env.reset(seed=0)
    assert obs == index((0, 0), 10)
    obs, *_ = env.step(3)  # right, to (1, 0)
    assert obs == (1 + 3) * 100 + index((1, 0), 10)
    obs, *_ = env.step(2)  # left, back to (0, 0)
    assert obs == (1 + 2) * 100 + index((0, 0), 10)
    with pytest.raises(ValueError, match="observation"):
        swarmnav.make(world_file("case-1a"), observation="goal")
