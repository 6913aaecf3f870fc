"""Side by side: drlspec's ball-pushing learning phase against the original runs (thesis §5.3).

Usage (after ``drlspec run specs/ball_pushing.yaml --all``)::

    python benchmarks/compare_pushing.py [results/ball_pushing]

Per scheme: the per-episode % of goals over the last 10 % of the episodes (episodes 900–1000,
the MATLAB window) and the cumulative % of goals at episode 1000 (the running mean the original
plots, i.e. the mean over all 1000 episodes), each as the mean over runs, ours beside the
original's; then both curves in 100-episode blocks. Every run counts on both sides.

Bands (issue 7): last-10 % within −3 … +5 points of the original for every scheme of Table 5.5
(its Lenient, 45.0, is the β = 0.6 run; the β = 0.7 run, the thesis figure's curve, is reported
beside the same interval but not banded); cumulative % at episode 1000 within ±3 points for
DRL-Ind and CRL. Exit status 1 if a banded
figure is outside its band. The greedy tests (the thesis's 62–77 %) are not compared here.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from episode_tables import block_means, episode_matrices, last_window, print_block_table
from reference_data import FILES_PUSHING, original_pushing

INDEX = "scored goals"
LAST_BAND = (-3.0, 5.0)
CUMULATIVE_BAND = 3.0
CUMULATIVE_BANDED = ("DRL-Ind", "CRL")
NOT_BANDED = ("DRL-Lenient-b0.7",)
BLOCK = 100


@dataclass(frozen=True)
class Figures:
    """The compared figures of one scheme."""

    runs: int | None
    last_10: float
    last_10_sem: float | None
    cumulative: float
    blocks: np.ndarray


def ours(results: Path, label: str) -> np.ndarray | None:
    """Our per-run, per-episode % goals (0 or 100) from ``episodes.csv`` (runs × episodes)."""
    matrices = episode_matrices(results, label)
    return None if matrices is None else matrices[INDEX]


def our_figures(goals: np.ndarray) -> Figures:
    """Figures of a (runs × episodes) matrix of per-episode % goals."""
    runs, episodes = goals.shape
    per_run = goals[:, last_window(episodes)].mean(axis=1)
    sem = float(per_run.std(ddof=1) / math.sqrt(runs)) if runs > 1 else None
    curve = goals.mean(axis=0)
    return Figures(runs, float(per_run.mean()), sem, float(goals.mean()), block_means(curve, BLOCK))


def original_figures(label: str) -> Figures:
    """Figures of the original's across-run curves (no per-run data was stored)."""
    curves = original_pushing(label)
    per_episode = curves["per_episode_goal_pct_mean_over_runs"]
    last = float(per_episode[last_window(per_episode.size)].mean())
    return Figures(None, last, None, float(curves["cum_goal_pct_mean"][-1]), block_means(per_episode, BLOCK))


def outside(label: str, mine: Figures, theirs: Figures) -> list[str]:
    """The banded figures of ``label`` outside their band."""
    failed: list[str] = []
    if label in NOT_BANDED:
        return failed
    low, high = LAST_BAND
    if not low <= mine.last_10 - theirs.last_10 <= high:
        failed.append("last 10 %")
    if label in CUMULATIVE_BANDED and abs(mine.cumulative - theirs.cumulative) > CUMULATIVE_BAND:
        failed.append("cumulative")
    return failed


def main(results: Path) -> int:
    """Print the comparison tables; 1 if a banded figure is outside its band."""
    print(
        "| scheme | runs | % goals, last 10 % (ours ± SE / orig.) [band] "
        "| cumulative % at ep. 1000 (ours / orig.) | in bands |"
    )
    print("|---|---|---|---|---|")
    failures = 0
    curves: dict[str, tuple[Figures, Figures]] = {}
    for label in FILES_PUSHING:
        goals = ours(results, label)
        theirs = original_figures(label)
        if goals is None:
            print(f"| {label} | (no results) | — / {theirs.last_10:.1f} | — / {theirs.cumulative:.1f} | |")
            continue
        mine = our_figures(goals)
        curves[label] = (mine, theirs)
        failed = outside(label, mine, theirs)
        failures += bool(failed)
        low, high = theirs.last_10 + LAST_BAND[0], theirs.last_10 + LAST_BAND[1]
        cumulative_band = f" [±{CUMULATIVE_BAND:g}]" if label in CUMULATIVE_BANDED else ""
        print(
            f"| {label} | {mine.runs} | {mine.last_10:.1f} ± {mine.last_10_sem or 0.0:.1f} / {theirs.last_10:.1f} "
            f"[{low:.1f}, {high:.1f}] | {mine.cumulative:.1f} / {theirs.cumulative:.1f}{cumulative_band} | "
            f"{_verdict(label, mine, theirs, failed)} |"
        )
    print_blocks(curves)
    return 1 if failures else 0


def _verdict(label: str, mine: Figures, theirs: Figures, failed: list[str]) -> str:
    if label in NOT_BANDED:
        inside = LAST_BAND[0] <= mine.last_10 - theirs.last_10 <= LAST_BAND[1]
        return f"reported ({'inside' if inside else 'outside'} the interval)"
    return "yes" if not failed else "no: " + ", ".join(failed)


def print_blocks(curves: dict[str, tuple[Figures, Figures]]) -> None:
    """Per-episode % goals in 100-episode blocks, ours / original."""
    cells = {
        label: [f"{a:.0f} / {b:.0f}" for a, b in zip(mine.blocks, theirs.blocks, strict=False)]
        for label, (mine, theirs) in curves.items()
    }
    print_block_table(f"% goals per {BLOCK}-episode block, ours / original", BLOCK, cells)


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("results/ball_pushing")))
