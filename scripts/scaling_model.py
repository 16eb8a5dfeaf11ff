#!/usr/bin/env python3
"""The expected wall time of a sweep on R MPI ranks of T cores each, from measured job costs.

Each job's cost is the compute its runs took (timing.json: the sum of its runs' seconds, on
one core each). The model hands the jobs out as the MPI sweep does (the likely longest first,
each to the first rank that is free) and lets a rank's T threads share a job's runs evenly
(a job of c seconds takes max(c / T, c / runs) seconds: no job goes faster than its longest
run). It ignores start-up and the file system: a lower bound a real cluster approaches when its
jobs last minutes, as the thesis's do.

    scripts/scaling_model.py results/thesis [--threads 32] [--spec experiments/sensitivity.json]

With --spec, the jobs are that spec's, each costed as the measured job of the same world,
agent count and algorithm (a study varies parameters, which changes the cost little)."""

import argparse
import heapq
import json
import pathlib


def measured_jobs(sweep_dir):
    jobs = {}
    for timing in sorted(pathlib.Path(sweep_dir, "jobs").glob("*/timing.json")):
        t = json.loads(timing.read_text())
        summary = json.loads((timing.parent / "summary.json").read_text())
        runs = summary["parameters"]["runs"]
        jobs[timing.parent.name] = (sum(a["seconds"] for a in t["algorithms"].values()), runs)
    return jobs


def spec_jobs(spec_path, measured):
    spec = json.loads(pathlib.Path(spec_path).read_text())
    values = sum(len(v) for v in spec.get("vary", {}).values()) or 1
    jobs = []
    for world in spec["worlds"]:
        name = json.loads((pathlib.Path(spec_path).parent / world).read_text())["name"]
        for agents in spec["agents"]:
            for algo in spec["algorithms"][str(agents)]:
                cost = measured[f"{name}-{agents}a-{algo}"]
                jobs += [cost] * values
    return jobs


def wall_time(jobs, ranks, threads):
    # longest first, each to the rank that frees first
    free = [0.0] * ranks
    for cost, runs in sorted(jobs, reverse=True):
        start = heapq.heappop(free)
        heapq.heappush(free, start + max(cost / threads, cost / runs))
    return max(free)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir")
    parser.add_argument("--threads", type=int, default=32, help="cores per rank (default 32)")
    parser.add_argument("--spec", help="model this spec's jobs instead of the measured ones")
    args = parser.parse_args()
    measured = measured_jobs(args.sweep_dir)
    jobs = spec_jobs(args.spec, measured) if args.spec else list(measured.values())
    total = sum(c for c, _ in jobs)
    print(f"{len(jobs)} jobs, {total:,.0f} core-seconds; the longest {max(c for c, _ in jobs):,.0f} s")
    print(f"{'ranks':>5} {'cores':>6} {'wall':>10} {'efficiency':>10}")
    for ranks in (1, 2, 4, 8, 16, 32, 64, 128):
        wall = wall_time(jobs, ranks, args.threads)
        cores = ranks * args.threads
        print(f"{ranks:>5} {cores:>6} {wall:>9,.0f}s {total / (wall * cores):>10.0%}")


if __name__ == "__main__":
    main()
