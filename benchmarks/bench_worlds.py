"""Steps per second of the kinematic robot-soccer worlds under random actions, compiled.

Run: ``python benchmarks/bench_worlds.py [--steps N]``. Each world runs its generated
environment (``generated/ball_pushing``, ``generated/ball_dribbling``): random actions from
the spec's action grids, the spec's terminal tests, a reset after every episode, all inside
one compiled loop (as the kernel calls them). Compile time is reported apart. The pymunk
worlds of the same problems (``dynamics.world: pymunk``) run the same way in a Python loop,
as the runtime's Python path calls them (``--pymunk-steps``, 0 to skip).
"""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from numba import njit

ROOT = Path(__file__).resolve().parents[1]
WORLDS = ("ball_pushing", "ball_dribbling")
PYMUNK_WORLDS = {"ball_pushing": "pymunk_pushing", "ball_dribbling": "pymunk_dribbling"}


def make_driver(env: Any) -> Any:
    """A compiled loop of ``n`` steps with uniformly random actions; returns the episodes ended."""
    reset, step, success, failure = env.reset, env.step, env.success, env.failure
    max_steps = env.MAX_STEPS

    @njit
    def drive(
        n: int,
        grid: np.ndarray,
        counts: np.ndarray,
        rng: np.random.Generator,
        s: np.ndarray,
        out: np.ndarray,
        a: np.ndarray,
    ) -> int:
        episodes, t = 0, 0
        reset(s, rng)
        for _ in range(n):
            for j in range(a.shape[0]):
                a[j] = grid[j, int(rng.random() * counts[j])]
            step(s, a, rng, out)
            s[:] = out
            t += 1
            if success(s) or failure(s) or t >= max_steps:
                episodes += 1
                t = 0
                reset(s, rng)
        return episodes

    return drive


def action_grid(env: Any) -> tuple[np.ndarray, np.ndarray]:
    """The action values of every dimension, padded into one array, and their counts."""
    values = list(env.DESCRIPTION.action_values.values())
    counts = np.array([len(v) for v in values], np.int64)
    grid = np.zeros((len(values), counts.max()))
    for j, v in enumerate(values):
        grid[j, : len(v)] = v
    return grid, counts


def bench(name: str, n_steps: int) -> tuple[float, float, int]:
    """(compile seconds, steps per second, episodes) of one world."""
    sys.path.insert(0, str(ROOT / "generated"))
    env = importlib.import_module(f"{name}.env")
    sys.path.pop(0)
    drive = make_driver(env)
    grid, counts = action_grid(env)
    s, out, a = np.zeros(env.N_STATE), np.zeros(env.N_STATE), np.zeros(env.N_ACTION_DIMS)
    start = time.perf_counter()
    drive(10, grid, counts, np.random.default_rng(0), s, out, a)
    compile_s = time.perf_counter() - start
    start = time.perf_counter()
    episodes = drive(n_steps, grid, counts, np.random.default_rng(1), s, out, a)
    return compile_s, n_steps / (time.perf_counter() - start), episodes


def bench_pymunk(name: str, n_steps: int) -> tuple[float, int]:
    """(steps per second, episodes) of the pymunk world of one problem, driven from Python."""
    sys.path.insert(0, str(ROOT / "generated"))
    env = importlib.import_module(f"{name}.env")
    sys.path.pop(0)
    world = importlib.import_module(f"drlspec.envs.simulators.{PYMUNK_WORLDS[name]}")
    reset, step = world.make_reset(env.SIMULATOR_PARAMETERS), world.make_step(env.SIMULATOR_PARAMETERS)
    grid, counts = action_grid(env)
    s, out, a = np.zeros(env.N_STATE), np.zeros(env.N_STATE), np.zeros(env.N_ACTION_DIMS)
    rng = np.random.default_rng(1)
    env.success(s), env.failure(s)  # compile the terminal tests before the clock starts
    start, episodes, t = time.perf_counter(), 0, 0
    reset(s, rng)
    for _ in range(n_steps):
        for j in range(len(a)):
            a[j] = grid[j, int(rng.random() * counts[j])]
        step(s, a, rng, out)
        s[:] = out
        t += 1
        if env.success(s) or env.failure(s) or t >= env.MAX_STEPS:
            episodes, t = episodes + 1, 0
            reset(s, rng)
    return n_steps / (time.perf_counter() - start), episodes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2_000_000)
    parser.add_argument("--pymunk-steps", type=int, default=100_000)
    args = parser.parse_args()
    print(f"{'world':28} {'compile s':>9} {'steps/s':>12} {'episodes':>9}")
    for name in WORLDS:
        compile_s, rate, episodes = bench(name, args.steps)
        print(f"{name + ' (kinematic)':28} {compile_s:9.2f} {rate:12,.0f} {episodes:9d}")
    for name in WORLDS if args.pymunk_steps else ():
        rate, episodes = bench_pymunk(name, args.pymunk_steps)
        print(f"{name + ' (pymunk)':28} {'-':>9} {rate:12,.0f} {episodes:9d}")


if __name__ == "__main__":
    main()
