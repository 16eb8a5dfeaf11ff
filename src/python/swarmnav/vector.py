"""K single-agent cell-model envs stepped in one C++ call over NumPy arrays.

step(actions) -> (obs, rewards, terminations, truncations, infos): int32, float64, bool, bool
arrays of length K. An env whose episode ends starts the next one in the same call (Gymnasium's
"same-step" auto-reset): obs holds the new episode's start cell, infos["final_obs"] the cell
the episode ended in and infos["_final_obs"] which envs that concerns. Env k uses the random streams of run k of the seed."""

from . import _core
from ._settings import world_path
from .spaces import Discrete


class VectorEnv:
    metadata = {"autoreset_mode": "same-step"}

    def __init__(self, world=None, num_envs=1024, max_steps=5000, seed=0):
        self._core = _core.VectorEnv(world_path(world), int(num_envs), int(max_steps), int(seed))
        self.num_envs = self._core.num_envs
        self.single_action_space = Discrete(4)
        self.single_observation_space = Discrete(self._core.side ** 2)

    def reset(self, seed=None, options=None):
        obs = self._core.reset(None if seed is None else int(seed))
        return obs, {}

    def step(self, actions):
        import numpy as np

        actions = np.asarray(actions)
        if actions.ndim != 1 or actions.dtype.kind not in "iu":
            raise ValueError(f"actions must be a 1-D integer array (got {actions.dtype} of shape {actions.shape})")
        obs, rewards, terminated, truncated, final_obs = self._core.step(actions)
        # "_final_obs" marks the envs whose episode ended (Gymnasium's mask convention)
        return obs, rewards, terminated, truncated, {"final_obs": final_obs, "_final_obs": terminated | truncated}

    def close(self):
        pass
