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


@dataclass(frozen=True)
class ThresholdRule:
    """What reaching the threshold means: ``strict`` (beyond it, not at it), and for the mean curve's
    time to threshold, at least ``count`` episodes reaching it (experiment.performance.threshold_*)."""

    strict: bool = False
    count: int = 1


def first_episode(
    curve: np.ndarray, threshold: float, higher_is_better: bool, rule: ThresholdRule = ThresholdRule()
) -> int | None:
    """1-based index of the first episode whose value reaches ``threshold`` (``None``: never, or fewer
    than ``rule.count`` episodes reach it)."""
    passed = _passes(np.asarray(curve, dtype=np.float64), threshold, higher_is_better, rule.strict)
    hits = np.flatnonzero(passed)
    return int(hits[0]) + 1 if hits.size >= max(rule.count, 1) else None


def _passes(values: np.ndarray, threshold: float, higher_is_better: bool, strict: bool) -> np.ndarray:
    if higher_is_better:
        return values > threshold if strict else values >= threshold
    return values < threshold if strict else values <= threshold


def trailing_mean(values: np.ndarray, window: int) -> np.ndarray:
    """Per row, the mean of the trailing ``window`` episodes; before a full window, the cumulative mean.

    Episode i (1-based) of a row gets the mean of episodes max(1, i − window + 1) … i, as the
    kicking code's ``pscored`` (window 201: episodes i − 200 … i).
    """
    rows = np.atleast_2d(np.asarray(values, dtype=np.float64))
    sums = np.cumsum(rows, axis=1)
    shifted = np.zeros_like(sums)
    shifted[:, window:] = sums[:, :-window]
    counts = np.minimum(np.arange(1, rows.shape[1] + 1), window)
    return (sums - shifted) / counts


def first_crossing(
    curve: np.ndarray, threshold: float, window: int = 1, higher_is_better: bool = True, strict: bool = False
) -> int | None:
    """1-based episode at which the trailing ``window``-episode mean first reaches ``threshold``.

    Episode i (i ≥ ``window``) has the mean of episodes i − window + 1 … i; "reaches" is ≥
    (or ≤ when lower is better; > and < when ``strict``). ``None`` when no full window ever reaches it.
    """
    values = np.asarray(curve, dtype=np.float64)
    if window < 1:
        raise ValueError(f"window must be at least 1 (got {window})")
    if values.size < window:
        return None
    sums = np.convolve(values, np.ones(window), mode="valid") / window
    hits = np.flatnonzero(_passes(sums, threshold, higher_is_better, strict))
    return int(hits[0]) + window if hits.size else None


MOVING_WINDOW = 10
"""Episodes in the moving average of the run-level threshold measure."""


@dataclass(frozen=True)
class RunCrossings:
    """Each run's first episode reaching the threshold, and how many runs never did."""

    episodes: list[int | None]
    never: int
    mean: float | None
    sem: float | None
    median: float | None


def run_crossings(
    performance: np.ndarray, threshold: float, window: int, higher_is_better: bool, strict: bool = False
) -> RunCrossings:
    """:func:`first_crossing` of every run (row); statistics over the runs that reached it."""
    episodes = [first_crossing(row, threshold, window, higher_is_better, strict) for row in performance]
    reached = np.array([e for e in episodes if e is not None], dtype=np.float64)
    if reached.size == 0:
        return RunCrossings(episodes, len(episodes), None, None, None)
    mean, sem = mean_sem(reached)
    return RunCrossings(episodes, len(episodes) - reached.size, float(mean), float(sem), float(np.median(reached)))


@dataclass(frozen=True)
class Summary:
    """What ``summary.json`` holds for one scheme.

    Threshold measures (``None`` without a threshold; "reaches" is ≥, or ≤ when lower is better):

    - ``episodes_to_threshold``: first episode at which the *mean curve over runs* reaches it;
    - ``run_episodes_to_threshold``: each run's first episode reaching it (``None``: never),
      ``runs_never_reached`` counts the ``None`` entries;
    - ``run_ma10_*``: each run's first episode whose trailing 10-episode moving average
      reaches it (the last episode of that window), with mean, SE and median over the runs
      that did, and ``run_ma10_never`` the runs that did not.
    """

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
    run_episodes_to_threshold: list[int | None] | None = None
    runs_never_reached: int | None = None
    run_ma10_to_threshold: list[int | None] | None = None
    run_ma10_mean: float | None = None
    run_ma10_sem: float | None = None
    run_ma10_median: float | None = None
    run_ma10_never: int | None = None
    index_name: str | None = None
    """The performance index's name (its kind, e.g. ``return`` or ``steps``)."""
    higher_is_better: bool | None = None

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return asdict(self)


def _threshold_fields(
    performance: np.ndarray, threshold: float | None, higher_is_better: bool, rule: ThresholdRule
) -> dict[str, Any]:
    if threshold is None:
        return {}
    single = run_crossings(performance, threshold, 1, higher_is_better, rule.strict)
    moving = run_crossings(performance, threshold, MOVING_WINDOW, higher_is_better, rule.strict)
    return {
        "episodes_to_threshold": first_episode(performance.mean(axis=0), threshold, higher_is_better, rule),
        "run_episodes_to_threshold": single.episodes,
        "runs_never_reached": single.never,
        "run_ma10_to_threshold": moving.episodes,
        "run_ma10_mean": moving.mean,
        "run_ma10_sem": moving.sem,
        "run_ma10_median": moving.median,
        "run_ma10_never": moving.never,
    }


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
    index_name: str | None = None,
    curves: np.ndarray | None = None,
    rule: ThresholdRule = ThresholdRule(),
) -> Summary:
    """Summarize a (runs × episodes) performance matrix.

    A run is *stuck* when its final-window value does not pass ``threshold``; stuck runs
    are counted and stay in every mean (they are never dropped). ``curves`` (default: the
    performance itself) are the per-run curves the threshold measures read (a trailing mean).
    """
    runs, episodes = performance.shape
    window = final_window(episodes, fraction)
    per_run = performance[:, window].mean(axis=1)
    final_mean, final_sem = mean_sem(per_run)
    curve = performance.mean(axis=0)
    crossings = _threshold_fields(performance if curves is None else curves, threshold, higher_is_better, rule)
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
        episodes_to_threshold=crossings.pop("episodes_to_threshold", None),
        threshold=threshold,
        wall_time_s=round(wall_time_s, 3),
        memory_cells=memory_cells,
        reference=reference,
        index_name=index_name,
        higher_is_better=higher_is_better,
        **crossings,
    )
