"""Shared fixtures of the Python API tests: the shipped worlds, the CLI binary, and a BFS over
a world file written here from the JSON (an oracle independent of the C++ core)."""

import collections
import json
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
WORLDS = pathlib.Path(os.environ.get("SWARMNAV_WORLDS", ROOT / "worlds"))
# 0 up, 1 down, 2 left, 3 right
MOVES = {0: (0, 1), 1: (0, -1), 2: (-1, 0), 3: (1, 0)}


def cli_binary():
    """The swarmnav CLI: $SWARMNAV_BIN (ctest sets it), else the one of the build tree the
    imported package comes from (<build>/python/swarmnav -> <build>/src/cli/swarmnav)."""
    import swarmnav

    if os.environ.get("SWARMNAV_BIN"):
        return os.environ["SWARMNAV_BIN"]
    candidate = pathlib.Path(swarmnav.__file__).resolve().parents[2] / "src" / "cli" / "swarmnav"
    return str(candidate) if candidate.exists() else None


def world_file(name):
    return str(WORLDS / f"{name}.json")


@pytest.fixture
def case_1a():
    return world_file("case-1a")


def bfs_actions(name):
    """The actions of one shortest path from start to goal on a static world, by BFS."""
    w = json.loads(pathlib.Path(world_file(name)).read_text())
    n = w["size"]
    blocked = {tuple(c) for c in w.get("obstacles", [])}
    start, goal = tuple(w["start"]), tuple(w["goal"])
    previous = {start: None}
    queue = collections.deque([start])
    while queue:
        cell = queue.popleft()
        if cell == goal:
            break
        for action, (dx, dy) in MOVES.items():
            nxt = (cell[0] + dx, cell[1] + dy)
            if 0 <= nxt[0] < n and 0 <= nxt[1] < n and nxt not in blocked and nxt not in previous:
                previous[nxt] = (cell, action)
                queue.append(nxt)
    actions, cell = [], goal
    while previous[cell] is not None:
        cell, action = previous[cell]
        actions.append(action)
    return actions[::-1], n, start, goal


def index(cell, n):
    return cell[1] * n + cell[0]
