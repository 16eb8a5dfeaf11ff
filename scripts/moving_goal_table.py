#!/usr/bin/env python3
"""The moving-goal table of docs/reproduction.md from a sweep's results.

usage: scripts/moving_goal_table.py [--long] DIR   (DIR: the --out of `swarmnav sweep`, e.g. of
experiments/moving-goal.json). Prints one Markdown row per world, agent count and learner, a
column per setting: "converged length [its 95 % bootstrap interval over runs] (greedy success,
greedy length)"; with --long one row per job: world, agents, learner,
setting, converged length, greedy success, greedy length (over the walks that arrive), the
share of the failed walks' loops that lie inside the band (one agent on its cell: '-' where not
measured), and the yardstick the setting is held to (the search optimum; for cell_goal the
goal-known optimum), with the converged length's ratio to it.
"""
import json
import pathlib
import sys


def setting_of(job_id, algo):
    """the varied value of a job id '<world>-<n>a-<algo>[-<param>=<value>]'"""
    tail = job_id.split(f"-{algo}", 1)[1].lstrip("-")
    return tail or "base"


def rows(results):
    for job in sorted((results / "jobs").iterdir()):
        summary = job / "summary.json"
        if not summary.is_file():
            continue
        s = json.loads(summary.read_text())
        (algo, a), = s["algorithms"].items()
        params = s["parameters"]
        search = s.get("search_optimum") or {}
        goal_known = params.get("observation") == "cell_goal"
        yardstick = s["optimal_length"] if goal_known else search.get("expected")
        name = "goal-known" if goal_known else "search"
        loops = a.get("greedy_loops")
        lo, hi = a["intervals"]["converged_length"] or (a["converged_length"], a["converged_length"])
        converged = f'{a["converged_length"]:.1f} [{lo:.1f}, {hi:.1f}]'
        yield (s["world"]["name"], params["agents"], algo, setting_of(job.name, algo), a["converged_length"],
               a["greedy_success"], a["greedy_length"], loops["in_band"] if loops else None, name, yardstick, converged)


def pivot(jobs):
    """one row per (world, agents, learner), one column per setting"""
    settings = sorted({j[3] for j in jobs}, key=lambda v: (v.startswith("observation"), v))
    cells, yardsticks = {}, {}
    for world, agents, algo, setting, _, success, length, _, name, yardstick, converged in jobs:
        glen = f"{length:.1f}" if length is not None else "-"
        cells[(world, agents, algo, setting)] = f"{converged} ({100 * success:.0f} %, {glen})"
        if name == "search":
            yardsticks[world] = yardstick
    print("| world (search optimum) | agents | learner | " + " | ".join(settings) + " |")
    print("|---|---|---|" + "---|" * len(settings))
    for world, agents, algo in sorted({j[:3] for j in jobs}):
        row = [cells.get((world, agents, algo, v), "") for v in settings]
        print(f"| {world} ({yardsticks.get(world, 0):.1f}) | {agents} | {algo} | " + " | ".join(row) + " |")


def main():
    args = sys.argv[1:]
    long = args[:1] == ["--long"]
    if long:
        args = args[1:]
    if len(args) != 1:
        sys.exit(__doc__)
    jobs = list(rows(pathlib.Path(args[0])))
    if not long:
        return pivot(jobs)
    print("| world | agents | learner | setting | converged | greedy success | greedy length | loops in band "
          "| yardstick | converged / yardstick |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for world, agents, algo, setting, converged, success, length, in_band, name, yardstick, text in jobs:
        ratio = f"{converged / yardstick:.2f}" if yardstick else "-"
        glen = f"{length:.1f}" if length is not None else "-"
        band = f"{100 * in_band:.0f} %" if in_band is not None else "-"
        print(f"| {world} | {agents} | {algo} | {setting} | {text} | {100 * success:.1f} % | {glen} | {band} | "
              f"{name} {yardstick:.1f} | {ratio} |")


if __name__ == "__main__":
    main()
