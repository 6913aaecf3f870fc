"""``drlspec report``: the thesis-style comparison table of finished schemes, and one plot."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from drlspec.errors import UsageError
from drlspec.experiments.plots import Curve, index_label, learning_figure, plot_title, save_figure
from drlspec.experiments.store import read_curve, read_summary
from drlspec.experiments.summary import Summary

HEADER = [
    "scheme",
    "final ± SE",
    "median run",
    "solved mean (n)",
    "stuck",
    "ep. 1–10",
    "ep. to threshold (mean curve)",
    "runs: first ep. (never)",
    "runs: MA10 ep. ± SE, median (never)",
    "memory",
    "time (s)",
    "thesis",
]


def _number(value: float | None, digits: int = 1) -> str:
    return "—" if value is None else f"{value:,.{digits}f}"


def _runs_first(summary: Summary) -> str:
    """Median of the runs' first episodes reaching the threshold, and the runs that never did."""
    episodes = [e for e in summary.run_episodes_to_threshold or [] if e is not None]
    if summary.runs_never_reached is None:
        return "—"
    median = f"{float(np.median(episodes)):g}" if episodes else "—"
    return f"{median} ({summary.runs_never_reached})"


def _runs_moving(summary: Summary) -> str:
    """The run-level moving-average measure: mean ± SE, median (never reached)."""
    if summary.run_ma10_never is None:
        return "—"
    if summary.run_ma10_mean is None:
        return f"— ({summary.run_ma10_never})"
    return (
        f"{summary.run_ma10_mean:.1f} ± {summary.run_ma10_sem or 0:.1f}, "
        f"{summary.run_ma10_median:g} ({summary.run_ma10_never})"
    )


def row(summary: Summary) -> list[str]:
    """One table row."""
    return [
        summary.label,
        f"{summary.final_mean:,.1f} ± {summary.final_sem:,.1f}",
        _number(summary.median_run),
        f"{_number(summary.solved_mean)} ({summary.solved_runs})",
        f"{summary.stuck_runs}/{summary.runs}",
        _number(summary.first_10_mean),
        "—" if summary.episodes_to_threshold is None else str(summary.episodes_to_threshold),
        _runs_first(summary),
        _runs_moving(summary),
        "—" if summary.memory_cells is None else f"{summary.memory_cells:,}",
        _number(summary.wall_time_s),
        _number(summary.reference, 2),
    ]


def format_table(summaries: Sequence[Summary]) -> str:
    """A Markdown table, one row per scheme (threshold columns as defined in :class:`Summary`)."""
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(row(s)) + " |" for s in summaries]
    return "\n".join(lines)


def _folders(paths: Sequence[Path]) -> list[Path]:
    folders: list[Path] = []
    for path in paths:
        if (path / "summary.json").is_file():
            folders.append(path)
        else:
            folders += sorted(p.parent for p in path.glob("*/summary.json"))
    if not folders:
        raise UsageError(f"no results (summary.json) under {', '.join(map(str, paths))}")
    return folders


def load_summaries(paths: Sequence[Path]) -> list[tuple[Path, Summary]]:
    """Every scheme's summary found in (or directly under) ``paths``."""
    return [(f, read_summary(f)) for f in _folders(paths)]


def report(paths: Sequence[Path], plot: Path | None = None) -> str:
    """The comparison table; also a combined learning-curve plot when ``plot`` is given."""
    found = load_summaries(paths)
    if plot is not None:
        comparison_plot(found, plot)
    return format_table([summary for _, summary in found])


def _comparison_axis(summaries: Sequence[Summary]) -> tuple[str, float | None]:
    """The y-axis label (index name and direction) and the threshold shared by every scheme."""
    names = sorted({s.index_name or "performance" for s in summaries})
    directions = {s.higher_is_better for s in summaries}
    direction = directions.pop() if len(directions) == 1 else None
    thresholds = {s.threshold for s in summaries}
    threshold = thresholds.pop() if len(thresholds) == 1 else None
    return index_label(" / ".join(names), direction), threshold


def comparison_plot(found: Sequence[tuple[Path, Summary]], plot: Path) -> Path:
    """Write :func:`comparison_figure` to ``plot``."""
    return save_figure(comparison_figure(found), plot)


def comparison_figure(found: Sequence[tuple[Path, Summary]]) -> Any:
    """Every scheme's mean curve in one figure, labelled by the index and its direction."""
    curves = []
    for folder, summary in found:
        _, mean, sem = read_curve(folder)
        curves.append(Curve(summary.label, mean, sem, summary.runs, summary.window_episodes, summary.reference))
    summaries = [summary for _, summary in found]
    ylabel, threshold = _comparison_axis(summaries)
    return learning_figure(curves, title=plot_title("learning curves", curves), ylabel=ylabel, threshold=threshold)
