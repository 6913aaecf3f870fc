"""All ten 3DMC schemes × N runs × 300 episodes vs the original results (facts §3.5, §15).

Usage: ``PYTHONPATH=. python benchmarks/bench_3dmc_schemes.py [runs] [processes] [cutoff]``.
Prints per scheme: median over runs of the last-10 % value (original median beside it),
mean of solved runs, stuck runs, mean of episodes 1–10 (vs original) and the first episode
where the mean curve exceeds −400 (vs original), plus the total wall time.
"""

from __future__ import annotations

import sys
import time
from concurrent.futures import Executor, ProcessPoolExecutor
from pathlib import Path

import numpy as np

from drlspec.runtime import _testing_schemes as schemes
from drlspec.runtime.api import final_window, run_many, warm_up

REF_DIR = Path("/work/shared/research/ref-results")
STUCK = -1000.0  # a run whose last-10 % value is below this is "stuck" (§15)


def load_ref(label: str) -> np.ndarray:
    """Per-run performance curves of the original (E × runs)."""
    path = REF_DIR / schemes.REF_FILES[label]
    data = np.genfromtxt(path, delimiter=",", names=True)
    cols = [n for n in data.dtype.names if n.startswith("run")]
    return np.stack([data[c] for c in cols], axis=1)


def summarise(curves: np.ndarray) -> dict[str, float]:
    """Statistics of an E × runs matrix of per-episode performance."""
    final = curves[final_window(curves.shape[0])].mean(axis=0)
    mean_curve = curves.mean(axis=1)
    above = np.nonzero(mean_curve > -400.0)[0]
    solved = final[final >= STUCK]
    return {"median": float(np.median(final)),
            "solved_mean": float(solved.mean()) if solved.size else float("nan"),
            "stuck": int((final < STUCK).sum()), "first10": float(mean_curve[:10].mean()),
            "ep400": int(above[0] + 1) if above.size else -1}


def run_scheme(label: str, runs: int, pool: Executor, cutoff: float,
               seed: int = 2026) -> np.ndarray:
    """E × runs performance matrix of one scheme."""
    cfg = schemes.scheme(label, cutoff=cutoff)
    results = run_many(schemes.env_for(label), cfg, 300, runs, seed, executor=pool)
    return np.stack([r.performance for r in results], axis=1)


def main() -> None:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 25
    processes = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    cutoff = float(sys.argv[3]) if len(sys.argv) > 3 else schemes.DEFAULT_CUTOFF
    t0 = time.perf_counter()
    print(f"{'scheme':18s} {'median':>8s} {'orig':>6s} {'solved':>8s} {'stuck':>5s} "
          f"{'ep1-10':>8s} {'orig':>8s} {'ep>-400':>7s} {'orig':>5s}  time")
    # compile once in the parent; forked workers inherit kernel and env functions
    warm_up(schemes.env_for("CRL-9a"), schemes.env_for("DRL-ObsF-Ind"))
    print(f"kernel ready after {time.perf_counter() - t0:.1f}s", flush=True)
    with ProcessPoolExecutor(max_workers=processes) as pool:
        for label in schemes.SCHEMES:
            t = time.perf_counter()
            ours = summarise(run_scheme(label, runs, pool, cutoff))
            ref = summarise(load_ref(label))
            print(f"{label:18s} {ours['median']:8.1f} {schemes.ORIGINAL_MEDIANS[label]:6d} "
                  f"{ours['solved_mean']:8.1f} {ours['stuck']:5d} {ours['first10']:8.1f} "
                  f"{ref['first10']:8.1f} {ours['ep400']:7d} {ref['ep400']:5d}  "
                  f"{time.perf_counter() - t:.1f}s", flush=True)
    print(f"total {time.perf_counter() - t0:.1f}s for 10 schemes × {runs} runs × 300 episodes "
          f"({processes} processes, cutoff {cutoff}σ)")


if __name__ == "__main__":
    main()
