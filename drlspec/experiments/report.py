"""``drlspec report``: the thesis-style comparison table of finished schemes, and one plot."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

from drlspec.errors import UsageError
from drlspec.experiments.plots import plot_curves
from drlspec.experiments.store import read_curve
from drlspec.experiments.summary import Summary

HEADER = [
    "scheme",
    "final ± SE",
    "median run",
    "solved mean (n)",
    "stuck",
    "ep. 1–10",
    "ep. to threshold",
    "memory",
    "time (s)",
    "thesis",
]


def _number(value: float | None, digits: int = 1) -> str:
    return "—" if value is None else f"{value:,.{digits}f}"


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
        "—" if summary.memory_cells is None else f"{summary.memory_cells:,}",
        _number(summary.wall_time_s),
        _number(summary.reference, 2),
    ]


def format_table(summaries: Sequence[Summary]) -> str:
    """A Markdown table, one row per scheme."""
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
    return [(f, Summary(**json.loads((f / "summary.json").read_text(encoding="utf-8")))) for f in _folders(paths)]


def report(paths: Sequence[Path], plot: Path | None = None) -> str:
    """The comparison table; also a combined learning-curve plot when ``plot`` is given."""
    found = load_summaries(paths)
    if plot is not None:
        curves = []
        for folder, summary in found:
            _, mean, sem = read_curve(folder)
            curves.append((summary.label, mean, sem))
        plot_curves(curves, plot, title="learning curves (mean ± SE over runs)", ylabel="performance")
    return format_table([summary for _, summary in found])
