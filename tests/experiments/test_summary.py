"""Threshold measures of a summary: the mean curve's crossing and each run's own."""

from __future__ import annotations

import numpy as np
import pytest

from drlspec.experiments.report import format_table
from drlspec.experiments.summary import first_crossing, run_crossings, summarize


def test_first_crossing_single_episode_and_moving_average() -> None:
    curve = np.array([-900, -500, -390, -600, -380, -370, -360, -350, -340, -330, -320, -310], dtype=float)
    assert first_crossing(curve, -400) == 3
    assert first_crossing(curve, -400, window=3) == 7  # mean(-380, -370, -360) is the first ≥ −400
    assert first_crossing(curve, -100) is None
    assert first_crossing(curve, -400, window=20) is None
    assert first_crossing(np.array([300.0, 240, 229, 250]), 230, higher_is_better=False) == 3
    with pytest.raises(ValueError):
        first_crossing(curve, 0, window=0)


def test_per_run_crossings_count_runs_that_never_reach() -> None:
    performance = np.array([[-500, -300, -300], [-500, -500, -500], [-300, -300, -300]], dtype=float)
    found = run_crossings(performance, -400, window=1, higher_is_better=True)
    assert found.episodes == [2, None, 1]
    assert found.never == 1
    assert found.mean == pytest.approx(1.5) and found.median == pytest.approx(1.5)


def test_summary_reports_mean_curve_and_run_level_measures() -> None:
    rng = np.random.default_rng(0)
    performance = -1000 + np.cumsum(rng.uniform(0, 40, size=(5, 60)), axis=1)
    performance[4] = -1000.0  # one run never learns
    summary = summarize("x", performance, fraction=0.1, threshold=-400, higher_is_better=True, wall_time_s=1)
    expected = [first_crossing(row, -400) for row in performance]
    assert summary.run_episodes_to_threshold == expected and expected[4] is None
    assert summary.runs_never_reached == 1
    moving = [first_crossing(row, -400, window=10) for row in performance]
    assert summary.run_ma10_to_threshold == moving
    reached = [e for e in moving if e is not None]
    assert summary.run_ma10_mean == pytest.approx(np.mean(reached))
    assert summary.run_ma10_median == pytest.approx(np.median(reached))
    assert summary.run_ma10_never == 1
    assert summary.episodes_to_threshold == first_crossing(performance.mean(axis=0), -400)
    table = format_table([summary])
    assert "runs: MA10 ep. ± SE, median (never)" in table
    assert f"{summary.run_ma10_mean:.1f} ± " in table and "(1) |" in table


def test_summary_without_threshold_has_no_crossings() -> None:
    summary = summarize("x", np.zeros((2, 5)), fraction=0.1, threshold=None, higher_is_better=True, wall_time_s=0)
    assert summary.episodes_to_threshold is None and summary.run_ma10_never is None
    assert "| — | — | — |" in format_table([summary])
