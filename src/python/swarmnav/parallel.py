"""Several agents in one cell world, PettingZoo parallel style: reset(seed) -> (observations,
infos), step(actions) -> (observations, rewards, terminations, truncations, infos), each a dict
keyed by agent name. An agent leaves `agents` once it arrives (terminated) or when the step cap
ends the episode (truncated); `possible_agents` never changes."""

from . import _core
from ._settings import as_settings, world_path
from .env import Rendering, cell_info, checked_action
from .spaces import Discrete


class ParallelCellWorldEnv(Rendering):
    metadata = {"render_modes": ["rgb_array"], "name": "swarmnav_cell_world_v0", "is_parallelizable": True}

    def __init__(self, world=None, agents=2, env="grid", render_mode=None, max_steps=5000, render_size=512, **settings):
        self._core = _core.CellEnv(world_path(world), int(agents), env, int(max_steps), as_settings(settings))
        self._set_render(render_mode, render_size)
        self.possible_agents = [f"agent_{i}" for i in range(int(agents))]
        self.agents = []
        self._index = {name: i for i, name in enumerate(self.possible_agents)}
        self._action_space = Discrete(4)
        self._observation_space = Discrete(self._core.states)  # grows with observation=...

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def observation_space(self, agent):
        return self._observation_space

    def action_space(self, agent):
        return self._action_space

    def reset(self, seed=None, options=None):
        self._core.reset(None if seed is None else int(seed))
        self.agents = list(self.possible_agents)
        return ({a: self._core.observation(i) for a, i in self._index.items()},
                {a: cell_info(self._core, i) for a, i in self._index.items()})

    def step(self, actions):
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ValueError(f"no action for {', '.join(missing)}")
        unknown = [a for a in actions if a not in self._index]
        if unknown:
            raise ValueError(f"unknown agent {', '.join(map(str, unknown))}")
        # agents that have left take no part: their action is ignored by the core
        self._core.step([checked_action(actions.get(a, 0)) for a in self.possible_agents])
        c = self._core
        live = self.agents
        obs = {a: c.observation(self._index[a]) for a in live}
        rewards = {a: c.reward(self._index[a]) for a in live}
        terminations = {a: c.arrived(self._index[a]) for a in live}
        truncations = {a: c.truncated and not terminations[a] for a in live}
        infos = {a: cell_info(c, self._index[a]) for a in live}
        self.agents = [a for a in live if not (terminations[a] or truncations[a])]
        return obs, rewards, terminations, truncations, infos

    def state(self):
        """Every agent's cell, in possible_agents order (arrived agents keep their goal cell)."""
        return [self._core.cell(i) for i in range(len(self.possible_agents))]


def parallel_env(world=None, agents=2, env="grid", **kwargs):
    """A multi-agent env on `world` with `agents` learners."""
    return ParallelCellWorldEnv(world, agents=agents, env=env, **kwargs)
