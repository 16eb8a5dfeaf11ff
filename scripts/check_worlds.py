#!/usr/bin/env python3
"""Check the thesis world files in worlds/ (case-1a ... case-4b).

Verifies, with plain BFS and shortest-path counting, every fact the world
layouts must keep (see the thesis cases I-IV):

  * counts of fixed and moving obstacles per case;
  * shortest path start->goal is 18 steps in cases I(a-c), and case I(c)
    has exactly two shortest paths;
  * III(x) uses exactly the fixed obstacles of I(x); II(a) the fixed
    obstacles of I(a); II(b) those of I(a) plus one; IV(x) the fixed and
    moving obstacles of II(x);
  * no fixed obstacle in the goal band (top two rows), on the start or on
    the fixed goal;
  * moving-obstacle regions lie in rows 1..7 inside the grid, hold no fixed
    obstacle and not the start, contain their start cell;
  * with moving obstacles frozen at their start cells the goal and every
    band cell are reachable from the start.

Prints one line per world; exits non-zero on any violation.

Usage: check_worlds.py [--ascii] [WORLDS_DIR]
"""

import json
import os
import sys
from collections import OrderedDict, deque

SIZE = 10
START = (0, 0)
FIXED_GOAL = (9, 9)
BAND_ROWS = (8, 9)
REGION_ROWS = (1, 7)
BAND = {"band": {"min": [0, 8], "max": [9, 9]}, "moves": "per_attempt"}

# name -> (fixed count, moving count, moving goal?)
CASES = OrderedDict([
    ("case-1a", (4, 0, False)),
    ("case-1b", (8, 0, False)),
    ("case-1c", (14, 0, False)),
    ("case-2a", (4, 2, False)),
    ("case-2b", (5, 3, False)),
    ("case-3a", (4, 0, True)),
    ("case-3b", (8, 0, True)),
    ("case-3c", (14, 0, True)),
    ("case-4a", (4, 2, True)),
    ("case-4b", (5, 3, True)),
])

KEYS_FIXED = ["name", "description", "size", "start", "goal", "obstacles"]
KEYS_MOVING = KEYS_FIXED + ["moving_obstacles"]

errors = []
warnings = []


def fail(name, msg):
    errors.append("%s: %s" % (name, msg))


def warn(name, msg):
    warnings.append("%s: %s" % (name, msg))


def as_cell(name, value, what):
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
        fail(name, "%s is not an [x, y] integer pair: %r" % (what, value))
        return None
    x, y = value
    if not (0 <= x < SIZE and 0 <= y < SIZE):
        fail(name, "%s %r is outside the %dx%d grid" % (what, value, SIZE, SIZE))
        return None
    return (x, y)


def band_cells():
    return [(x, y) for y in BAND_ROWS for x in range(SIZE)]


def bfs(blocked, src=START):
    """Return (dist, count) dicts: BFS distance and number of shortest paths."""
    dist = {src: 0}
    count = {src: 1}
    q = deque([src])
    while q:
        x, y = q.popleft()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            c = (nx, ny)
            if not (0 <= nx < SIZE and 0 <= ny < SIZE) or c in blocked:
                continue
            if c not in dist:
                dist[c] = dist[(x, y)] + 1
                count[c] = count[(x, y)]
                q.append(c)
            elif dist[c] == dist[(x, y)] + 1:
                count[c] += count[(x, y)]
    return dist, count


def monotone_paths(blocked, goal):
    """Independent DP count of up/right paths from START to goal."""
    p = {}
    for y in range(goal[1] + 1):
        for x in range(goal[0] + 1):
            if (x, y) in blocked:
                p[(x, y)] = 0
            elif (x, y) == START:
                p[(x, y)] = 1
            else:
                p[(x, y)] = p.get((x - 1, y), 0) + p.get((x, y - 1), 0)
    return p[goal]


def load(path, name):
    with open(path) as f:
        return json.load(f, object_pairs_hook=OrderedDict)


def parse(name, w, n_fixed, n_moving, moving_goal):
    """Validate the structure of one world; return (fixed set, moving list)."""
    keys = list(w.keys())
    expected = KEYS_MOVING if n_moving else KEYS_FIXED
    if keys != expected:
        fail(name, "keys %r, expected %r" % (keys, expected))
    if w.get("name") != name:
        fail(name, "name field is %r" % w.get("name"))
    if not isinstance(w.get("description"), str) or not w.get("description"):
        fail(name, "missing description")
    if w.get("size") != SIZE:
        fail(name, "size is %r, expected %d" % (w.get("size"), SIZE))
    if w.get("start") != list(START):
        fail(name, "start is %r, expected %r" % (w.get("start"), list(START)))
    goal = w.get("goal")
    if moving_goal:
        if goal != BAND:
            fail(name, "goal is %r, expected %r" % (goal, BAND))
    elif goal != list(FIXED_GOAL):
        fail(name, "goal is %r, expected %r" % (goal, list(FIXED_GOAL)))

    fixed = []
    for o in w.get("obstacles", []):
        c = as_cell(name, o, "obstacle")
        if c is not None:
            fixed.append(c)
    if len(set(fixed)) != len(fixed):
        fail(name, "duplicate fixed obstacles")
    fixed = set(fixed)
    if len(fixed) != n_fixed:
        fail(name, "%d fixed obstacles, expected %d" % (len(fixed), n_fixed))
    for c in sorted(fixed):
        if c == START:
            fail(name, "fixed obstacle on the start")
        if c == FIXED_GOAL:
            fail(name, "fixed obstacle on the goal (9, 9)")
        if c[1] in BAND_ROWS:
            fail(name, "fixed obstacle %r in the goal band (rows 8-9)" % (c,))

    moving = []
    for i, m in enumerate(w.get("moving_obstacles", [])):
        what = "moving obstacle %d" % i
        if not isinstance(m, dict) or list(m.keys()) != ["start", "region"] \
                or not isinstance(m["region"], dict) \
                or list(m["region"].keys()) != ["min", "max"]:
            fail(name, "%s is not {start, region: {min, max}}: %r" % (what, m))
            continue
        s = as_cell(name, m["start"], what + " start")
        lo = as_cell(name, m["region"]["min"], what + " region min")
        hi = as_cell(name, m["region"]["max"], what + " region max")
        if None in (s, lo, hi):
            continue
        if lo[0] > hi[0] or lo[1] > hi[1]:
            fail(name, "%s region min %r > max %r" % (what, lo, hi))
            continue
        cells = {(x, y) for x in range(lo[0], hi[0] + 1)
                 for y in range(lo[1], hi[1] + 1)}
        w_, h_ = hi[0] - lo[0] + 1, hi[1] - lo[1] + 1
        if not (2 <= w_ <= 4 and 2 <= h_ <= 4):
            fail(name, "%s region is %dx%d, expected about 3x3" % (what, w_, h_))
        if lo[1] < REGION_ROWS[0] or hi[1] > REGION_ROWS[1]:
            fail(name, "%s region rows %d..%d outside rows %d..%d"
                 % (what, lo[1], hi[1], REGION_ROWS[0], REGION_ROWS[1]))
        if START in cells:
            fail(name, "%s region contains the start" % what)
        if cells & fixed:
            fail(name, "%s region contains fixed obstacles %r"
                 % (what, sorted(cells & fixed)))
        if s not in cells:
            fail(name, "%s start %r outside its region" % (what, s))
        if s in fixed:
            fail(name, "%s start %r on a fixed obstacle" % (what, s))
        moving.append((s, lo, hi, cells))
    if len(moving) != n_moving:
        fail(name, "%d moving obstacles, expected %d" % (len(moving), n_moving))
    starts = [m[0] for m in moving]
    if len(set(starts)) != len(starts):
        fail(name, "two moving obstacles share a start cell")
    for i in range(len(moving)):
        for j in range(i + 1, len(moving)):
            if moving[i][3] & moving[j][3]:
                warn(name, "regions of moving obstacles %d and %d overlap" % (i, j))
    return fixed, moving


def ascii_picture(fixed, moving, moving_goal):
    region = set()
    for m in moving:
        region |= m[3]
    mstarts = {m[0] for m in moving}
    rows = []
    for y in range(SIZE - 1, -1, -1):
        row = []
        for x in range(SIZE):
            c = (x, y)
            if c == START:
                ch = "S"
            elif c in fixed:
                ch = "#"
            elif c in mstarts:
                ch = "M"
            elif c in region:
                ch = "r"
            elif not moving_goal and c == FIXED_GOAL:
                ch = "G"
            elif moving_goal and y in BAND_ROWS:
                ch = "b"
            else:
                ch = "."
            row.append(ch)
        rows.append("  %d %s" % (y, " ".join(row)))
    rows.append("    " + " ".join(str(x) for x in range(SIZE)))
    return "\n".join(rows)


def main(argv):
    draw = "--ascii" in argv
    args = [a for a in argv if a != "--ascii"]
    wdir = args[0] if args else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), os.pardir, "worlds")

    worlds = {}
    for name, (n_fixed, n_moving, moving_goal) in CASES.items():
        path = os.path.join(wdir, name + ".json")
        try:
            w = load(path, name)
        except (OSError, ValueError) as e:
            fail(name, "cannot read %s: %s" % (path, e))
            continue
        worlds[name] = parse(name, w, n_fixed, n_moving, moving_goal)

    # Relations between cases.
    def rel(a, b, check, msg):
        if a in worlds and b in worlds and not check(worlds[a], worlds[b]):
            fail(a, msg)
    same_fixed = lambda p, q: p[0] == q[0]
    same_moving = lambda p, q: [m[:3] for m in p[1]] == [m[:3] for m in q[1]]
    for x in "abc":
        rel("case-3" + x, "case-1" + x, same_fixed,
            "fixed obstacles differ from case-1" + x)
    rel("case-2a", "case-1a", same_fixed, "fixed obstacles differ from case-1a")
    rel("case-2b", "case-1a", lambda p, q: p[0] >= q[0] and len(p[0] - q[0]) == 1,
        "fixed obstacles are not those of case-1a plus one")
    for x in "ab":
        rel("case-4" + x, "case-2" + x, same_fixed,
            "fixed obstacles differ from case-2" + x)
        rel("case-4" + x, "case-2" + x, same_moving,
            "moving obstacles differ from case-2" + x)

    # Reachability and shortest paths, moving obstacles frozen at their starts.
    lines = []
    for name, (fixed, moving) in worlds.items():
        n_fixed, n_moving, moving_goal = CASES[name]
        frozen = fixed | {m[0] for m in moving}
        dist, count = bfs(frozen)
        band = [c for c in band_cells() if c not in frozen]
        unreachable = [c for c in band if c not in dist]
        if unreachable:
            fail(name, "band cells unreachable (moving frozen): %r" % unreachable)
        if FIXED_GOAL not in dist:
            fail(name, "goal (9, 9) unreachable (moving frozen)")
            continue
        if moving_goal:
            reach = [c for c in band if c in dist]
            ds = [dist[c] for c in reach]
            ps = [count[c] for c in reach]
            info = ("goal band %d cells, BFS length mean %.2f (min %d, max %d), "
                    "shortest paths per cell min %d / mean %.1f"
                    % (len(reach), sum(ds) / len(ds), min(ds), max(ds),
                       min(ps), sum(ps) / len(ps)))
        else:
            d, n = dist[FIXED_GOAL], count[FIXED_GOAL]
            if d == 18 and n != monotone_paths(frozen, FIXED_GOAL):
                fail(name, "BFS path count %d disagrees with monotone DP" % n)
            if n_moving == 0 and d != 18:
                fail(name, "shortest path is %d steps, expected 18" % d)
            if n_moving and d != 18:
                warn(name, "shortest path with moving obstacles frozen is %d, not 18" % d)
            if name == "case-1c" and n != 2:
                fail(name, "%d shortest paths, expected exactly 2" % n)
            if name in ("case-1a", "case-1b"):
                if n < 10:
                    fail(name, "only %d shortest paths, expected many" % n)
                off = [c for c in sorted(fixed)
                       if not (1 <= c[0] <= SIZE - 2 and 1 <= c[1] <= 7
                               and abs(c[0] - c[1]) <= 3)]
                if off:
                    fail(name, "obstacles %r not in the interior diagonal region" % off)
            info = "goal (9, 9), shortest length %d, shortest paths %d" % (d, n)
        lines.append("%-8s fixed %2d  moving %d  %s%s" % (
            name, len(fixed), len(moving), info,
            " (moving frozen at start)" if moving else ""))
        if draw:
            lines.append(ascii_picture(fixed, moving, moving_goal))

    for line in lines:
        print(line)
    for w in warnings:
        print("WARN " + w)
    for e in errors:
        print("FAIL " + e)
    if errors:
        print("%d violation(s)" % len(errors))
        return 1
    print("all %d worlds OK" % len(CASES))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
