#!/usr/bin/env python3
"""One run directory whose curves are those of several jobs, for one plot of them all.

usage: scripts/merge_curves.py OUT LABEL=JOB_DIR [LABEL=JOB_DIR ...]
Writes OUT/curves.csv (each job's makespan curve, its algorithm renamed LABEL), OUT/paths.csv and
OUT/summary.json (the first job's, which `swarmnav render` reads too: the summary names the world
the results are of); then
`swarmnav render --world WORLD --results OUT --out FIGURES` draws them in one curves.png, with
the search optimum of a goal band beside them. The jobs must be of the same world.
"""
import csv
import json
import pathlib
import shutil
import sys


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    jobs = [arg.split("=", 1) for arg in sys.argv[2:]]
    # every job of the same world (render checks the world against summary.json) and curves file format
    worlds = {json.loads((pathlib.Path(job) / "summary.json").read_text())["world"]["name"] for _, job in jobs}
    if len(worlds) != 1:
        sys.exit(f"error: merge_curves.py: the jobs are of several worlds: {', '.join(sorted(worlds))}")
    tables = []
    for label, job in jobs:
        with open(pathlib.Path(job) / "curves.csv", newline="") as g:
            tables.append((label, list(csv.reader(g))))
    if len({tuple(rows[0]) for _, rows in tables}) != 1:
        sys.exit("error: merge_curves.py: the jobs' curves.csv headers differ (written by different versions)")
    with open(out / "curves.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(tables[0][1][0])
        for label, rows in tables:
            for row in rows[1:]:
                w.writerow([row[0], label] + row[2:])
    shutil.copy(pathlib.Path(jobs[0][1]) / "summary.json", out / "summary.json")
    shutil.copy(pathlib.Path(jobs[0][1]) / "paths.csv", out / "paths.csv")


if __name__ == "__main__":
    main()
