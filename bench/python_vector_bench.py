#!/usr/bin/env python3
"""Grid steps per second from Python: swarmnav.VectorEnv (K envs in one C++ call) against a
pure-Python loop stepping K single envs, on one core, random actions drawn beforehand.

    PYTHONPATH=build/python python3 bench/python_vector_bench.py [--world worlds/case-1a.json] [--envs 1024]
"""

import argparse
import pathlib
import time

import numpy as np

import swarmnav

ROOT = pathlib.Path(__file__).resolve().parents[1]


def vector_rate(world, envs, calls):
    vec = swarmnav.VectorEnv(world, num_envs=envs, seed=0)
    vec.reset(seed=0)
    actions = np.random.default_rng(0).integers(0, 4, size=(calls, envs))
    vec.step(actions[0])  # warm
    best = 0.0
    for _ in range(3):  # best of three: the machine's noise only ever slows a run
        t0 = time.perf_counter()
        for row in actions:
            vec.step(row)
        best = max(best, calls * envs / (time.perf_counter() - t0))
    return best


def python_loop_rate(world, envs, calls):
    singles = [swarmnav.make(world) for _ in range(envs)]
    for k, env in enumerate(singles):
        env.reset(seed=k)
    actions = np.random.default_rng(0).integers(0, 4, size=(calls, envs)).tolist()
    t0 = time.perf_counter()
    for row in actions:
        for env, a in zip(singles, row):
            _, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                env.reset()
    return calls * envs / (time.perf_counter() - t0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", default=str(ROOT / "worlds" / "case-1a.json"))
    parser.add_argument("--envs", type=int, default=1024)
    parser.add_argument("--calls", type=int, default=2000)
    args = parser.parse_args()
    vector = vector_rate(args.world, args.envs, args.calls)
    loop = python_loop_rate(args.world, args.envs, max(1, args.calls // 100))
    print(f"world {pathlib.Path(args.world).name}, K = {args.envs}")
    print(f"VectorEnv.step          {vector:14,.0f} steps/s")
    print(f"Python loop over K envs {loop:14,.0f} steps/s")
    print(f"ratio                   {vector / loop:14,.1f} x")


if __name__ == "__main__":
    main()
