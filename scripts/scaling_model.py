#!/usr/bin/env python3
"""The expected wall time of a sweep on R MPI ranks of T cores each, from measured job costs.

Each job's cost is the compute its runs took (timing.json: the sum of its runs' seconds, on
one core each). The model hands the jobs out as the MPI sweep does (the likely longest first,
each to the first rank that is free) and splits a job over its rank's T threads as the sweep
does: in units of one run, or, for runs trained in SIMD lanes (timing.json's `lanes`), in
units of whole waves of eight runs (the units of lane_unit_runs in experiment.cpp), each wave
costing the same share of the job. A job takes as long as its busiest thread: no job goes
faster than its longest unit. It ignores start-up and the file system: a lower bound a real
cluster approaches when its jobs last minutes, as the thesis's do.

    scripts/scaling_model.py results/thesis [--threads 32] [--spec experiments/sensitivity.json] [--svg OUT]

With --spec, the jobs are that spec's, each costed as the measured job of the same world,
agent count and algorithm (a study varies parameters, which changes the cost little)."""

import argparse
import heapq
import json
import math
import pathlib

LANES = 8  # runs per SIMD wave (kLaneWidth)


def measured_jobs(sweep_dir):
    jobs = {}
    for timing in sorted(pathlib.Path(sweep_dir, "jobs").glob("*/timing.json")):
        t = json.loads(timing.read_text())
        summary = json.loads((timing.parent / "summary.json").read_text())
        runs = summary["parameters"]["runs"]
        # a timing.json from before `lanes` was recorded counts as runs trained one by one
        lanes = all(a.get("lanes", False) for a in t["algorithms"].values())
        jobs[timing.parent.name] = (sum(a["seconds"] for a in t["algorithms"].values()), runs, lanes)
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


def job_time(cost, runs, lanes, threads):
    """One job on a rank of `threads` threads: its busiest thread's units."""
    if not lanes:
        return math.ceil(runs / threads) * cost / runs
    waves = math.ceil(runs / LANES)
    # lane_unit_runs: a thread's share of the runs, rounded up to whole waves
    unit_waves = max(math.ceil(math.ceil(runs / threads) / LANES), 1)
    units = math.ceil(waves / unit_waves)
    return math.ceil(units / threads) * min(unit_waves, waves) * cost / waves


def wall_time(jobs, ranks, threads):
    # longest first, each to the rank that frees first
    free = [0.0] * ranks
    for cost, runs, lanes in sorted(jobs, reverse=True):
        start = heapq.heappop(free)
        heapq.heappush(free, start + job_time(cost, runs, lanes, threads))
    return max(free)


RANKS = (1, 2, 4, 8, 16, 32, 64, 128)


def write_svg(path, jobs, threads, title):
    """Speed-up over one rank against ranks, both axes log 2, beside the ideal line."""
    import math

    base = wall_time(jobs, 1, threads)
    points = [(r, base / wall_time(jobs, r, threads)) for r in RANKS]
    w, h, left, bottom, top, right = 640, 420, 70, 60, 40, 20
    top_exp = math.log2(RANKS[-1])

    def xy(ranks, speedup):
        return (left + (w - left - right) * math.log2(ranks) / top_exp,
                h - bottom - (h - bottom - top) * math.log2(max(speedup, 1)) / top_exp)

    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="DejaVu Sans" font-size="12">',
             f'<rect width="{w}" height="{h}" fill="white"/>',
             f'<text x="{w / 2}" y="22" text-anchor="middle" font-size="14">{title}</text>']
    for r in RANKS:  # grid and labels, both axes
        x, y = xy(r, r)
        parts.append(f'<line x1="{x:.1f}" y1="{top}" x2="{x:.1f}" y2="{h - bottom}" stroke="#ddd"/>')
        parts.append(f'<text x="{x:.1f}" y="{h - bottom + 16}" text-anchor="middle">{r}</text>')
        parts.append(f'<line x1="{left}" y1="{y:.1f}" x2="{w - right}" y2="{y:.1f}" stroke="#ddd"/>')
        parts.append(f'<text x="{left - 8}" y="{y + 4:.1f}" text-anchor="end">{r}</text>')
    parts.append(f'<text x="{w / 2}" y="{h - 18}" text-anchor="middle">ranks of {threads} cores</text>')
    parts.append(f'<text x="18" y="{h / 2}" text-anchor="middle" transform="rotate(-90 18 {h / 2})">speed-up over one rank</text>')
    ideal = " ".join(f"{x:.1f},{y:.1f}" for x, y in (xy(r, r) for r in RANKS))
    model = " ".join(f"{x:.1f},{y:.1f}" for x, y in (xy(r, s) for r, s in points))
    parts.append(f'<polyline points="{ideal}" fill="none" stroke="#999" stroke-dasharray="6 4"/>')
    parts.append(f'<polyline points="{model}" fill="none" stroke="#1f5fbf" stroke-width="2.5"/>')
    for r, s in points:
        x, y = xy(r, s)
        parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="#1f5fbf"/>')
    parts.append(f'<text x="{left + 12}" y="{top + 16}" fill="#1f5fbf">model (longest-first, measured job costs)</text>')
    parts.append(f'<text x="{left + 12}" y="{top + 32}" fill="#777">ideal</text>')
    parts.append("</svg>")
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)
    pathlib.Path(path).write_text("\n".join(parts) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir")
    parser.add_argument("--threads", type=int, default=32, help="cores per rank (default 32)")
    parser.add_argument("--spec", help="model this spec's jobs instead of the measured ones")
    parser.add_argument("--svg", help="also draw the modelled speed-up into this SVG file")
    args = parser.parse_args()
    measured = measured_jobs(args.sweep_dir)
    jobs = spec_jobs(args.spec, measured) if args.spec else list(measured.values())
    total = sum(job[0] for job in jobs)
    print(f"{len(jobs)} jobs, {total:,.0f} core-seconds; the longest {max(job[0] for job in jobs):,.0f} s")
    print(f"{'ranks':>5} {'cores':>6} {'wall':>10} {'efficiency':>10}")
    for ranks in RANKS:
        wall = wall_time(jobs, ranks, args.threads)
        cores = ranks * args.threads
        print(f"{ranks:>5} {cores:>6} {wall:>9,.0f}s {total / (wall * cores):>10.0%}")
    if args.svg:
        name = pathlib.Path(args.spec).stem if args.spec else pathlib.Path(args.sweep_dir).name
        write_svg(args.svg, jobs, args.threads, f"{name}: {len(jobs)} jobs, {total:,.0f} core-seconds")


if __name__ == "__main__":
    main()
