"""Steps/s of drlspec's compiled kernel vs a naive numpy SARSA(λ), DRL-ObsF-Ind 3DMC.

Usage: ``python benchmarks/bench_sarsa.py [episodes] [naive_steps]``.
drlspec runs the generated scheme users train (``generated/mountain_car_3d/schemes/
drl_obsf_ind.py``, compiled from ``specs/mountain_car_3d.yaml``). The naive learner is the
same algorithm (two agents, dense 2,916 RBF features, accumulating
traces with the results-era double update, ε-greedy with random ties) written with numpy
vector operations per step; both are measured in this process on one core.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from drlspec.runtime.api import run_one
from drlspec.runtime.features import dense_rbf

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from generated.mountain_car_3d.schemes import drl_obsf_ind as scheme


def _naive_step(s: np.ndarray, f: np.ndarray) -> np.ndarray:
    th = np.arctan2(f[1], f[0])
    force = np.array([abs(f[0]) * np.cos(th), abs(f[1]) * np.sin(th)])
    out = np.empty(4)
    for k in range(2):
        x, v = s[2 * k], s[2 * k + 1]
        v2 = np.clip(0.999 * (v + 0.001 * force[k] - 0.0025 * np.cos(3 * x)), -0.07, 0.07)
        x2 = x + v2
        if x2 <= -1.2 or x2 >= 0.6:
            v2 = 0.0
        out[2 * k], out[2 * k + 1] = np.clip(x2, -1.2, 0.6), v2
    return out


def _choose(q: np.ndarray, eps: float, rng: np.random.Generator) -> int:
    if rng.random() < eps:
        return int(rng.integers(3))
    best = np.flatnonzero(q == q.max())
    return int(best[rng.integers(best.size)])


def naive_run(max_steps: int, seed: int = 0) -> tuple[int, float]:
    """Naive numpy DRL-ObsF-Ind; returns (steps done, seconds)."""
    grid, rng = scheme.RUN.learners[0].features, np.random.default_rng(seed)
    alpha, gamma, lam, eps = 0.2, 0.99, 0.95, 0.06
    W = [np.zeros((grid.n_features, 3)) for _ in range(2)]
    gl, done_steps, t0 = gamma * lam, 0, time.perf_counter()
    while done_steps < max_steps:
        E = [np.zeros_like(w) for w in W]
        s = np.array([-np.pi / 6, 0.0, -np.pi / 6, 0.0])
        phi = dense_rbf(grid, s)
        a = [_choose(phi @ w / phi.sum(), eps, rng) for w in W]
        for _ in range(5000):
            s2 = _naive_step(s, np.array([a[0] - 1.0, a[1] - 1.0]))
            r = [0.0 if s2[0] >= 0.5 else -1.0, 0.0 if s2[2] >= 0.5 else -1.0]
            phi2 = dense_rbf(grid, s2)
            a2 = [_choose(phi2 @ w / phi2.sum(), eps, rng) for w in W]
            for m in range(2):
                delta = r[m] + gamma * (phi2 @ W[m][:, a2[m]]) / phi2.sum() - (phi @ W[m][:, a[m]]) / phi.sum()
                E[m] *= gl * gl
                E[m][:, a[m]] += (1 + gl) * phi
                W[m] += alpha * delta * E[m]
            s, phi, a = s2, phi2, a2
            done_steps += 1
            if (s[0] >= 0.5 and s[2] >= 0.5) or done_steps >= max_steps:
                break
        eps *= 0.99
    return done_steps, time.perf_counter() - t0


def drlspec_rate(episodes: int, seed: int = 0) -> tuple[int, float]:
    """Compiled kernel (warm): returns (steps, seconds) for one run of ``episodes``."""
    run_one(scheme, scheme.RUN, 1, np.random.SeedSequence(seed))  # compile / load cache
    t0 = time.perf_counter()
    res = run_one(scheme, scheme.RUN, episodes, np.random.SeedSequence(seed))
    return int(res.steps.sum()), time.perf_counter() - t0


def main() -> None:
    episodes = int(sys.argv[1]) if len(sys.argv) > 1 else 300
    naive_steps = int(sys.argv[2]) if len(sys.argv) > 2 else 20_000
    n_fast, t_fast = drlspec_rate(episodes)
    n_slow, t_slow = naive_run(naive_steps)
    fast, slow = n_fast / t_fast, n_slow / t_slow
    print(f"drlspec kernel : {fast:12,.0f} steps/s ({n_fast} steps, {t_fast:.2f} s, cutoff {scheme.RUN.rbf_cutoff}σ)")
    print(f"naive numpy    : {slow:12,.0f} steps/s ({n_slow} steps, {t_slow:.2f} s)")
    print(f"ratio          : {fast / slow:12.1f}x")


if __name__ == "__main__":
    main()
