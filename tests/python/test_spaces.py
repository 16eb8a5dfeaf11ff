"""Where gymnasium is importable (a stand-in here: Debian has none), swarmnav uses its spaces
and registers its env (src/python/swarmnav/spaces.py, __init__.py)."""

import os
import pathlib
import subprocess
import sys

import swarmnav

STUBS = pathlib.Path(__file__).parent / "stubs"


def test_without_gymnasium_the_own_discrete_is_seeded_and_bounded():
    space = swarmnav.Discrete(4, seed=3)
    draws = [space.sample() for _ in range(200)]
    assert set(draws) == {0, 1, 2, 3}
    space.seed(3)
    assert [space.sample() for _ in range(200)] == draws
    assert space.contains(0) and not space.contains(4) and not space.contains(-1) and not space.contains(1.5)


def test_with_gymnasium_its_spaces_are_used_and_the_env_is_registered(case_1a):
    code = f"""
import gymnasium, swarmnav
env = gymnasium.make("swarmnav/CellWorld-v0", world={case_1a!r})
assert isinstance(env, gymnasium.Env) and isinstance(env, swarmnav.CellWorldEnv)
assert type(env.action_space) is gymnasium.spaces.Discrete and env.observation_space.n == 100
obs, info = env.reset(seed=0)
assert obs == 0 and env.step(0)[0] == 10
print("ok")
"""
    path = os.pathsep.join([str(STUBS), os.environ.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": path},
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"
