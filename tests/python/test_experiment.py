"""swarmnav.run (src/python/swarmnav/experiment.py): the built-in learners, the CLI's numbers."""

import csv
import json
import subprocess

import numpy as np
import pytest

import swarmnav
from conftest import cli_binary, world_file


def cli(*args):
    binary = cli_binary()
    if not binary:
        pytest.skip("no swarmnav binary: set SWARMNAV_BIN (ctest does)")
    subprocess.run([binary, *args], check=True, capture_output=True)


def test_the_same_seed_gives_the_cli_summary_and_curves(tmp_path):
    world = world_file("case-3a")  # a moving goal: every draw of every stream counts
    result = swarmnav.run(world, algo="q,phe-sarsa", agents=2, runs=3, attempts=150, max_steps=400, seed=7, alpha=0.2)
    out = tmp_path / "cli"
    cli("run", "--world", world, "--algo", "q,phe-sarsa", "--agents", "2", "--runs", "3", "--attempts", "150",
        "--max-steps", "400", "--seed", "7", "--set", "alpha=0.2", "--out", str(out), "--quiet")
    assert result["summary"] == json.loads((out / "summary.json").read_text())
    with open(out / "curves.csv") as f:
        rows = list(csv.DictReader(f))
    for algo in ("q", "phe-sarsa"):
        curve = result["curves"][algo]
        assert curve.shape == (150, 4)
        mine = [r for r in rows if r["algorithm"] == algo]
        assert np.array_equal(curve[:, 0], [float(r["mean"]) for r in mine])
        assert np.array_equal(curve[:, 3], [float(r["max"]) for r in mine])
    assert len(result["agent_curves"]["q"]) == 2


def test_unknown_algorithms_and_parameters_are_value_errors():
    with pytest.raises(ValueError, match="algo"):
        swarmnav.run(world_file("case-1a"), algo="nope", runs=1, attempts=5)
    with pytest.raises(ValueError, match="no_such_parameter"):
        swarmnav.run(world_file("case-1a"), runs=1, attempts=5, no_such_parameter=1)


def test_the_chapter_four_learners_run_as_the_cli_runs_them(tmp_path):
    # Nash-Q, WoLF-PHC and Minimax-Q by name, as `swarmnav run` gives them; Nash-Q with one agent refused
    world = world_file("corridor-headon")
    names = "nash-q,wolf-phc,minimax-q"
    result = swarmnav.run(world, algo=names, agents=2, runs=2, attempts=30, max_steps=60, seed=3)
    out = tmp_path / "cli"
    cli("run", "--world", world, "--algo", names, "--agents", "2", "--runs", "2", "--attempts", "30",
        "--max-steps", "60", "--seed", "3", "--out", str(out), "--quiet")
    assert result["summary"] == json.loads((out / "summary.json").read_text())
    assert sorted(result["curves"]) == ["minimax-q", "nash-q", "wolf-phc"]
    with pytest.raises(ValueError, match="nash-q needs exactly 2 agents"):
        swarmnav.run(world_file("case-1a"), algo="nash-q", agents=1, runs=1, attempts=5)
