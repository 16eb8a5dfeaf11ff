"""The built-in learners from Python: the same experiment, and the same numbers, as
`swarmnav run` with the same world, parameters and seed."""

import json

from . import _core
from ._settings import as_settings, world_path


def run(world=None, algo="all", agents=1, runs=100, seed=1, attempts=2500, max_steps=5000, threads=0, **params):
    """Train `algo` (a name, a comma-separated list, or "all") for `runs` runs on `world`.

    The defaults are `swarmnav run`'s. Any parameter of `swarmnav run --help-params` may be passed by name (alpha=0.2,
    env="physics", ...). Returns a dict: "summary", summary.json as a dict; "curves", per
    algorithm an attempts x 4 array of the makespan's mean, std, min and max over the runs;
    "agent_curves", per algorithm a list of such arrays, one per agent (two agents or more)."""
    settings = as_settings({"algo": algo, "agents": agents, "runs": runs, "seed": seed, "attempts": attempts,
                            "max_steps": max_steps, **params})
    summary, curves, agent_curves = _core.run(world_path(world), settings, int(threads))
    return {"summary": json.loads(summary), "curves": dict(curves), "agent_curves": dict(agent_curves)}


CURVE_COLUMNS = ("mean", "std", "min", "max")
