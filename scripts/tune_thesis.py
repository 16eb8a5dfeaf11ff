#!/usr/bin/env python3
"""Tuned against default parameters on the thesis's cases (docs/reproduction.md "Tuned against
default parameters").

usage: scripts/tune_thesis.py SWARMNAV OUT [--threads N]
Writes one tuning spec per learner, case and agent count into OUT/specs/ (q, sarsa and
phe-sarsa with one agent; those and sarsa-swarm with two; cases I(a), II(a), III(a)), runs
`SWARMNAV tune` on each into OUT/<name>/ (a finished tuning is read back, so the same line
resumes), then prints the Markdown tables: per tuning the defaults' and each optimiser's best
objective re-scored on unseen seeds, the point chosen (the optimisers' best on the tuning's own
seeds: chosen without a look at the re-score) and the seconds it took; then per case and agent
count the learners ranked by the re-scored objective at the defaults and at the chosen points.
"""
import json
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
CASES = ["case-1a", "case-2a", "case-3a"]
LEARNERS = {1: ["q", "sarsa", "phe-sarsa"], 2: ["q", "sarsa", "phe-sarsa", "sarsa-swarm"]}
# what every learner searches, and what only some have
COMMON = {
    "alpha": {"min": 0.02, "max": 1.0, "scale": "log"},
    "epsilon": {"min": 0.01, "max": 0.5},
    "epsilon_decay_attempts": {"min": 100, "max": 1000},
}
OWN = {"phe-sarsa": {"xi_max": {"min": 0.1, "max": 10.0, "scale": "log"}},
       "sarsa-swarm": {"swarm_c2": {"min": 0.0, "max": 1.0}}}


def spec(learner, case, agents):
    return {
        "name": f"tune-{learner}-{case}-{agents}a",
        "algorithm": learner,
        "agents": agents,
        "worlds": [str(ROOT / "worlds" / f"{case}.json")],
        "parameters": {"runs": 20, "attempts": 1000, "seed": 1},
        "search": {**COMMON, **OWN.get(learner, {})},
        "objective": "attempts_to_converge",
        "failure_penalty": 1.0,
        "budget": 30,
        "population": 6,
        "seed": 1,
        "rescore": {"seed": 1000004, "runs": 100},
    }


def interval(entry):
    """a re-score with its 95 % interval over runs"""
    lo, hi = entry["rescored_interval"]
    return f'{entry["rescored"]:.3f} [{lo:.3f}, {hi:.3f}]'


def chosen(doc):
    """the optimiser whose best point is lowest on the tuning's own seeds (the first among equals)"""
    opt = doc["optimizers"]
    return min(opt, key=lambda m: opt[m]["objective"])


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    binary, out = sys.argv[1], pathlib.Path(sys.argv[2])
    threads = sys.argv[sys.argv.index("--threads") + 1] if "--threads" in sys.argv else "0"
    (out / "specs").mkdir(parents=True, exist_ok=True)
    rows = []
    for agents, learners in LEARNERS.items():
        for case in CASES:
            for learner in learners:
                s = spec(learner, case, agents)
                path = out / "specs" / f"{s['name']}.json"
                path.write_text(json.dumps(s, indent=1) + "\n")
                t0 = time.monotonic()
                subprocess.run([binary, "tune", str(path), "--quiet", "--threads", threads, "--out",
                                str(out / s["name"])], check=True)
                seconds = time.monotonic() - t0
                doc = json.loads((out / s["name"] / "tune.json").read_text())
                rows.append((case, agents, learner, doc, seconds))
    print("| case | agents | learner | defaults | GA | Firefly | random | the point chosen | s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for case, agents, learner, doc, seconds in rows:
        opt = doc["optimizers"]
        best = chosen(doc)
        point = ", ".join(f"{k} {v:.3g}" for k, v in opt[best]["best_point"].items())
        cells = [interval(opt[m]) for m in ("ga", "firefly", "random")]
        print(f'| {case} | {agents} | {learner} | {interval(doc["defaults"])} | {" | ".join(cells)} | '
              f'{best}: {point} | {seconds:.0f} |')
    print()
    print("| case | agents | ranked at the defaults | ranked tuned (the point chosen, re-scored) |")
    print("|---|---|---|---|")
    for agents, learners in LEARNERS.items():
        for case in CASES:
            mine = [(r[2], r[3]) for r in rows if r[0] == case and r[1] == agents]
            default = sorted(mine, key=lambda x: x[1]["defaults"]["rescored"])
            tuned = sorted(mine, key=lambda x: x[1]["optimizers"][chosen(x[1])]["rescored"])
            fmt = lambda order, key: " < ".join(f"{n} {interval(key(d))}" for n, d in order)
            print(f"| {case} | {agents} | {fmt(default, lambda d: d['defaults'])} | "
                  f"{fmt(tuned, lambda d: d['optimizers'][chosen(d)])} |")


if __name__ == "__main__":
    main()
