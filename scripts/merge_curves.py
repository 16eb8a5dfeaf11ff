#!/usr/bin/env python3
"""One run directory whose curves are those of several jobs, for one plot of them all.

usage: scripts/merge_curves.py OUT LABEL=JOB_DIR [LABEL=JOB_DIR ...]
Writes OUT/curves.csv (each job's makespan curve, its algorithm renamed LABEL) and OUT/paths.csv
(the first job's, which `swarmnav render` reads too); then
`swarmnav render --world WORLD --results OUT --out FIGURES` draws them in one curves.png, with
the search optimum of a goal band beside them. The jobs must be of the same world.
"""
import csv
import pathlib
import shutil
import sys


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    jobs = [arg.split("=", 1) for arg in sys.argv[2:]]
    with open(out / "curves.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["attempt", "algorithm", "mean", "std", "min", "max"])
        for label, job in jobs:
            with open(pathlib.Path(job) / "curves.csv", newline="") as g:
                for row in list(csv.reader(g))[1:]:
                    w.writerow([row[0], label] + row[2:])
    shutil.copy(pathlib.Path(jobs[0][1]) / "paths.csv", out / "paths.csv")


if __name__ == "__main__":
    main()
