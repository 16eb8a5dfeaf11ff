"""swarmnav: multi-robot path search on cell worlds and their physical twins, from Python.

    env = swarmnav.make("worlds/case-1a.json")            # Gymnasium style, one agent
    env = swarmnav.parallel_env("worlds/case-2a.json", agents=4)  # PettingZoo parallel style
    vec = swarmnav.VectorEnv("worlds/case-1a.json", num_envs=1024)  # K envs per C++ call
    result = swarmnav.run("worlds/case-1a.json", algo="q", runs=10, seed=1)  # the built-in learners
"""

from . import _core
from .env import ACTIONS, CellWorldEnv, make
from .experiment import CURVE_COLUMNS, run
from .parallel import ParallelCellWorldEnv, parallel_env
from .spaces import Discrete
from .vector import VectorEnv

InputError = _core.InputError
NumericalError = _core.NumericalError

__all__ = ["ACTIONS", "CURVE_COLUMNS", "CellWorldEnv", "Discrete", "InputError", "NumericalError",
           "ParallelCellWorldEnv", "VectorEnv", "make", "parallel_env", "run"]

# with gymnasium installed, the env is registered: gymnasium.make("swarmnav/CellWorld-v0", world=...)
try:
    import gymnasium as _gymnasium
except ImportError:
    _gymnasium = None
if _gymnasium is not None and "swarmnav/CellWorld-v0" not in _gymnasium.registry:
    _gymnasium.register(id="swarmnav/CellWorld-v0", entry_point="swarmnav.env:CellWorldEnv")
