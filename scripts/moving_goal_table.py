#!/usr/bin/env python3
"""The moving-goal table of docs/reproduction.md from a sweep's results.

usage: scripts/moving_goal_table.py DIR   (DIR: the --out of `swarmnav sweep`, e.g. of
experiments/moving-goal.json); prints one Markdown row per job: world, agents, learner,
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
        yield (s["world"]["name"], params["agents"], algo, setting_of(job.name, algo), a["converged_length"],
               a["greedy_success"], a["greedy_length"], loops["in_band"] if loops else None, name, yardstick)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    print("| world | agents | learner | setting | converged | greedy success | greedy length | loops in band "
          "| yardstick | converged / yardstick |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for world, agents, algo, setting, converged, success, length, in_band, name, yardstick in rows(pathlib.Path(sys.argv[1])):
        ratio = f"{converged / yardstick:.2f}" if yardstick else "-"
        glen = f"{length:.1f}" if length is not None else "-"
        band = f"{100 * in_band:.0f} %" if in_band is not None else "-"
        print(f"| {world} | {agents} | {algo} | {setting} | {converged:.1f} | {100 * success:.1f} % | {glen} | {band} | "
              f"{name} {yardstick:.1f} | {ratio} |")


if __name__ == "__main__":
    main()
