"""scripts/scaling_model.py: how a job splits over a rank's threads, and the longest-first hand-out
(expected values worked out by hand from the rules in its docstring)."""

import importlib.util
import pathlib

import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "scaling_model.py"
spec = importlib.util.spec_from_file_location("scaling_model", SCRIPT)
model = importlib.util.module_from_spec(spec)
spec.loader.exec_module(model)


@pytest.mark.parametrize("threads, expected", [
    (1, 130.0),   # one unit of all 13 waves
    (4, 40.0),    # 25 runs a thread: units of 4 waves, 4 units on 4 threads
    (16, 10.0),   # 7 runs a thread: units of 1 wave, 13 units on 16 threads
    (32, 10.0),   # the same 13 units; 19 threads idle
    (8, 20.0),    # 13 runs a thread: units of 2 waves, 7 units on 8 threads
])
def test_a_job_in_lanes_splits_into_whole_waves(threads, expected):
    # 100 runs in lanes are 13 waves of eight; 130 core-seconds make 10 s a wave
    assert model.job_time(130.0, 100, True, threads) == pytest.approx(expected)


def test_a_job_of_single_runs_takes_its_busiest_threads_runs():
    # 100 runs of 1 s on 32 threads: four rounds
    assert model.job_time(100.0, 100, False, 32) == pytest.approx(4.0)
    assert model.job_time(100.0, 100, False, 100) == pytest.approx(1.0)


def test_jobs_go_longest_first_to_the_rank_free_first():
    jobs = [(50.0, 100, False), (100.0, 100, False), (60.0, 100, False)]
    # one thread a rank: 100 on one rank, 60 then 50 on the other
    assert model.wall_time(jobs, 2, 1) == pytest.approx(110.0)
    assert model.wall_time(jobs, 3, 1) == pytest.approx(100.0)
    assert model.wall_time(jobs, 1, 1) == pytest.approx(210.0)
