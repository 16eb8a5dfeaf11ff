"""The multi-agent, PettingZoo-parallel-style env (src/python/swarmnav/parallel.py)."""

import pytest

import swarmnav
from conftest import bfs_actions, index


def test_dicts_keyed_by_agent_and_agents_shrink_as_they_arrive(case_1a):
    env = swarmnav.parallel_env(case_1a, agents=2)
    assert env.possible_agents == ["agent_0", "agent_1"] and env.agents == []
    obs, infos = env.reset(seed=1)
    assert obs == {"agent_0": 0, "agent_1": 0} and set(infos) == {"agent_0", "agent_1"}
    assert env.observation_space("agent_0").n == 100 and env.action_space("agent_1").n == 4
    path, n, _, goal = bfs_actions("case-1a")
    # agent_1 first bumps into the wall below the start, so it arrives one step after agent_0
    plan = {"agent_0": path + [0], "agent_1": [1] + path}
    for k in range(len(path) + 1):
        live = list(env.agents)
        obs, rewards, terminations, truncations, infos = env.step({a: plan[a][k] for a in live})
        assert set(obs) == set(rewards) == set(terminations) == set(truncations) == set(live)
        if k == 0:
            assert rewards == {"agent_0": -1.0, "agent_1": -100.0}
        if k == len(path) - 1:
            assert terminations == {"agent_0": True, "agent_1": False} and rewards["agent_0"] == 100.0
            assert obs["agent_0"] == index(goal, n) and env.agents == ["agent_1"]
    assert terminations == {"agent_1": True} and env.agents == []
    assert env.possible_agents == ["agent_0", "agent_1"]


def test_the_step_cap_truncates_every_agent_still_searching(case_1a):
    env = swarmnav.parallel_env(case_1a, agents=3, max_steps=2)
    env.reset(seed=0)
    env.step({a: 2 for a in env.agents})
    _, _, terminations, truncations, _ = env.step({a: 2 for a in env.agents})
    assert truncations == {f"agent_{i}": True for i in range(3)} and not any(terminations.values())
    assert env.agents == []


def test_a_missing_action_is_refused(case_1a):
    env = swarmnav.parallel_env(case_1a, agents=2)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="agent_1"):
        env.step({"agent_0": 0})


def test_rgb_array_render_draws_every_agent(case_1a):
    env = swarmnav.parallel_env(case_1a, agents=2, render_mode="rgb_array", render_size=128)
    env.reset(seed=0)
    env.step({"agent_0": 0, "agent_1": 3})
    frame = env.render()
    assert frame.shape == (128, 128, 3) and frame.dtype.name == "uint8"
    assert swarmnav.parallel_env(case_1a, agents=2).render() is None


def test_each_agent_observes_its_own_previous_action(case_1a):
    env = swarmnav.parallel_env(case_1a, agents=2, observation="cell_action")
    assert env.observation_space("agent_0").n == 500
    obs, _ = env.reset(seed=0)
    assert obs == {"agent_0": 0, "agent_1": 0}
    obs, *_ = env.step({"agent_0": 3, "agent_1": 0})  # right to (1, 0); up to (0, 1)
    assert obs == {"agent_0": 4 * 100 + 1, "agent_1": 1 * 100 + 10}
