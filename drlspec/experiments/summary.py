"""Curves and final performances of a scheme's runs, honestly: every run counts."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np


def final_window(episodes: int, fraction: float) -> slice:
    """The last ``fraction`` of episodes, as the original code counted them.

    MATLAB averaged episodes ceil((1 − fraction)·N) … N (1-based): 31 of 300 for 10 %.
    """
    start = math.ceil(round((1.0 - fraction) * episodes, 9))
    return slice(max(start - 1, 0), episodes)


def mean_sem(values: np.ndarray, axis: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Mean and standard error of the mean along ``axis`` (SE 0 for a single run)."""
    mean = values.mean(axis=axis)
    n = values.shape[axis]
    sem = values.std(axis=axis, ddof=1) / math.sqrt(n) if n > 1 else np.zeros_like(mean)
    return mean, sem


def first_episode(curve: np.ndarray, threshold: float, higher_is_better: bool) -> int | None:
    """1-based index of the first episode whose value passes ``threshold``."""
    passed = curve >= threshold if higher_is_better else curve <= threshold
    hits = np.flatnonzero(passed)
    return int(hits[0]) + 1 if hits.size else None


@dataclass(frozen=True)
class Summary:
    """What ``summary.json`` holds for one scheme."""

    label: str
    runs: int
    episodes: int
    window_episodes: int
    final_mean: float
    final_sem: float
    median_run: float
    solved_runs: int
    solved_mean: float | None
    stuck_runs: int
    first_10_mean: float
    episodes_to_threshold: int | None
    threshold: float | None
    wall_time_s: float
    memory_cells: int | None
    reference: float | None

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return asdict(self)


def summarize(
    label: str,
    performance: np.ndarray,
    *,
    fraction: float,
    threshold: float | None,
    higher_is_better: bool,
    wall_time_s: float,
    memory_cells: int | None = None,
    reference: float | None = None,
) -> Summary:
    """Summarize a (runs × episodes) performance matrix.

    A run is *stuck* when its final-window value does not pass ``threshold``; stuck runs
    are counted and stay in every mean (they are never dropped).
    """
    runs, episodes = performance.shape
    window = final_window(episodes, fraction)
    per_run = performance[:, window].mean(axis=1)
    final_mean, final_sem = mean_sem(per_run)
    curve = performance.mean(axis=0)
    if threshold is None:
        solved = np.ones(runs, dtype=bool)
    else:
        solved = per_run >= threshold if higher_is_better else per_run <= threshold
    return Summary(
        label=label,
        runs=runs,
        episodes=episodes,
        window_episodes=window.stop - window.start,
        final_mean=float(final_mean),
        final_sem=float(final_sem),
        median_run=float(np.median(per_run)),
        solved_runs=int(solved.sum()),
        solved_mean=float(per_run[solved].mean()) if solved.any() else None,
        stuck_runs=int((~solved).sum()),
        first_10_mean=float(curve[:10].mean()),
        episodes_to_threshold=None if threshold is None else first_episode(curve, threshold, higher_is_better),
        threshold=threshold,
        wall_time_s=round(wall_time_s, 3),
        memory_cells=memory_cells,
        reference=reference,
    )
