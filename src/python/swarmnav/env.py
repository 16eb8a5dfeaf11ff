"""One agent in a cell world, Gymnasium style: reset(seed) -> (obs, info),
step(action) -> (obs, reward, terminated, truncated, info).

The observation is the agent's cell, an index y * n + x (row 0 at the bottom, as in the
thesis), or with observation="cell_goal" / "cell_action" the state swarmnav's own learners read:
context * n * n + cell, the context the goal's index in the band or the previous action (0 none,
1 + the action); observation_space grows to match. Actions are 0 up, 1 down, 2 left, 3 right. Rewards are the world's: +100 on the goal,
-100 for a wall or an obstacle (the agent stays), -1 otherwise."""

from . import _core
from ._settings import as_settings, world_path
from .spaces import Discrete

try:
    import gymnasium as _gym

    _Base = _gym.Env
except ImportError:
    _Base = object

ACTIONS = ("up", "down", "left", "right")


def checked_action(action):
    """An integer action (an int or a NumPy integer); 1.7 is refused rather than cut to 1."""
    if isinstance(action, bool) or int(action) != action:
        raise ValueError(f"an action is an integer 0..3 (got {action!r})")
    return int(action)


def cell_info(core, agent):
    """What info holds for one agent after a reset or a step."""
    n = core.side
    cell, goal = core.cell(agent), core.goal
    return {"cell": (cell % n, cell // n), "goal": (goal % n, goal // n), "steps": core.steps,
            "collision": core.collided(agent) if core.steps > 0 else False}


class Rendering:
    """render_mode and render() of the envs: an RGB array of the moment, or nothing."""

    def _set_render(self, render_mode, render_size):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array' (got {render_mode!r})")
        self.render_mode = render_mode
        self.render_size = int(render_size)

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self._core.render(self.render_size)

    def close(self):
        pass


class CellWorldEnv(Rendering, _Base):
    """swarmnav.make(world, env="grid" | "physics", ...) builds one: the exact cell model, or
    a differential-drive robot in Bullet executing each action (the cell its real pose ends in
    is the observation)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, world=None, env="grid", render_mode=None, max_steps=5000, render_size=512, **settings):
        self._core = _core.CellEnv(world_path(world), 1, env, int(max_steps), as_settings(settings))
        self._set_render(render_mode, render_size)
        self.action_space = Discrete(4)
        self.observation_space = Discrete(self._core.states)
        self.spec_world = world

    def reset(self, seed=None, options=None):
        self._core.reset(None if seed is None else int(seed))
        return self._core.observation(0), cell_info(self._core, 0)

    def step(self, action):
        self._core.step([checked_action(action)])
        c = self._core
        return c.observation(0), c.reward(0), c.arrived(0), c.truncated, cell_info(c, 0)

    @property
    def unwrapped(self):
        return self


def make(world=None, env="grid", **kwargs):
    """A single-agent env on `world` (a world file; None: the built-in case I(a))."""
    return CellWorldEnv(world, env=env, **kwargs)
