"""Learning-curve plots a researcher can publish (matplotlib, drawn off-screen).

The figure has two panels: the main one spans every episode with its y-limits zoomed to where
the curves end (the final window of every curve, the thesis's value and, when near, the
threshold), and a second one shows the early episodes at full scale, where the curves start
far below. Both carry the thesis's value and the threshold as horizontal lines.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drlspec.errors import DrlspecError

EARLY_FRACTION = 0.2
"""Share of the episodes shown in the early-episodes panel (at least :data:`EARLY_MIN` episodes)."""
EARLY_MIN = 10
MIN_SPAN_SHARE = 0.05
"""The zoomed range spans at least this share of the curves' whole range."""
PAD = 0.08
"""Margin around the zoomed range, as a share of its span."""


@dataclass(frozen=True)
class Curve:
    """One scheme's mean curve over its runs, with its standard error and the thesis's value."""

    label: str
    mean: np.ndarray
    sem: np.ndarray
    runs: int
    window: int
    """Episodes in the final window (the zoomed main panel covers them)."""
    reference: float | None = None


def index_label(name: str, higher_is_better: bool | None) -> str:
    """The y-axis label: the performance index's name and its direction."""
    if higher_is_better is None:
        return name
    return f"{name} ({'higher' if higher_is_better else 'lower'} is better)"


def plot_title(what: str, curves: Sequence[Curve]) -> str:
    """``what`` followed by runs × episodes (ranges when the schemes differ)."""
    runs = sorted({curve.runs for curve in curves})
    episodes = sorted({curve.mean.size for curve in curves})

    def span(values: list[int]) -> str:
        return str(values[0]) if len(values) == 1 else f"{values[0]}–{values[-1]}"

    return f"{what} — mean ± SE over {span(runs)} runs × {span(episodes)} episodes"


def zoomed_limits(curves: Sequence[Curve], threshold: float | None = None) -> tuple[float, float]:
    """y-limits covering every curve's final window (mean ± SE) and the thesis values.

    The threshold joins the range only when it lies within one span of it, so a far-away
    threshold (3DMC's −400) does not undo the zoom; its line is then off the main panel.
    """
    values: list[float] = []
    for curve in curves:
        start = max(curve.mean.size - curve.window, 0)
        values += [float(np.min(curve.mean[start:] - curve.sem[start:]))]
        values += [float(np.max(curve.mean[start:] + curve.sem[start:]))]
        if curve.reference is not None:
            values.append(curve.reference)
    low, high = _widened(curves, min(values), max(values))
    span = high - low
    if threshold is not None and low - span <= threshold <= high + span:
        low, high = min(low, threshold), max(high, threshold)
    pad = PAD * (high - low) or max(abs(high) * PAD, 1.0)
    return low - pad, high + pad


def _widened(curves: Sequence[Curve], low: float, high: float) -> tuple[float, float]:
    """``low … high`` stretched to :data:`MIN_SPAN_SHARE` of the curves' whole range, towards their start.

    Without it a single converged curve fills the panel with its noise and every dip leaves it.
    """
    whole_low = min(float(np.min(curve.mean)) for curve in curves)
    whole_high = max(float(np.max(curve.mean)) for curve in curves)
    missing = MIN_SPAN_SHARE * (whole_high - whole_low) - (high - low)
    if missing <= 0:
        return low, high
    start = float(np.mean([curve.mean[0] for curve in curves]))
    return (low - missing, high) if start < low else (low, high + missing)


def _lines(axes: Any, curves: Sequence[Curve], threshold: float | None, last: int | None = None) -> None:
    """The curves with ±1 SE bands, the thesis values and the threshold on ``axes``."""
    for curve in curves:
        mean, sem = curve.mean[:last], curve.sem[:last]
        episodes = np.arange(1, mean.size + 1)
        thesis = "" if curve.reference is None else f" (thesis {curve.reference:g})"
        (line,) = axes.plot(episodes, mean, label=curve.label + thesis, linewidth=1.4)
        axes.fill_between(episodes, mean - sem, mean + sem, color=line.get_color(), alpha=0.2, linewidth=0)
        if curve.reference is not None:
            axes.axhline(
                curve.reference,
                color=line.get_color(),
                linestyle="--",
                linewidth=1.0,
                label=f"_{curve.label}: thesis {curve.reference:g}",
                gid="reference",
            )
    if threshold is not None:
        axes.axhline(
            threshold, color="black", linestyle=":", linewidth=1.2, label=f"threshold {threshold:g}", gid="threshold"
        )


def learning_figure(
    curves: Sequence[Curve],
    *,
    title: str,
    ylabel: str,
    threshold: float | None = None,
) -> Any:
    """The two-panel matplotlib Figure (main zoomed panel, early-episodes panel), not yet saved."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(10.5, 7.0), dpi=110, layout="constrained")
    main, early = figure.subplots(2, 1, height_ratios=[2.2, 1.0])
    figure.suptitle(title)
    _lines(main, curves, threshold)
    main.set_ylim(*zoomed_limits(curves, threshold))
    main.set_title("all episodes, zoomed to the final window", fontsize=9)
    longest = max(curve.mean.size for curve in curves)
    early_episodes = min(longest, max(EARLY_MIN, round(EARLY_FRACTION * longest)))
    _lines(early, curves, threshold, last=early_episodes)
    early.set_title(f"episodes 1–{early_episodes}, full scale", fontsize=9)
    for axes in (main, early):
        axes.set_xlabel("episode")
        axes.set_ylabel(ylabel)
        axes.grid(alpha=0.3)
    _legend(figure, main, curves)
    return figure


def _legend(figure: Any, main: Any, curves: Sequence[Curve]) -> None:
    """One legend beside the panels: the schemes, then what the dashed and dotted lines mean."""
    from matplotlib.lines import Line2D

    handles, labels = main.get_legend_handles_labels()
    if any(curve.reference is not None for curve in curves):
        handles.append(Line2D([], [], color="grey", linestyle="--", linewidth=1.0))
        labels.append("thesis value (dashed, scheme's colour)")
    figure.legend(handles, labels, loc="outside right upper", fontsize=7)


def save_figure(figure: Any, path: Path) -> Path:
    """Write ``figure`` to ``path`` as PNG (whatever its suffix), without a timestamp."""
    if path.is_dir():
        raise DrlspecError(f"{path} is a folder; give the plot a file name, e.g. {path / 'comparison.png'}")
    from drlspec.experiments.store import atomic_write

    try:  # through a new file: a link at ``path`` is replaced, never written through
        atomic_write(path, lambda handle: figure.savefig(handle, format="png", metadata={"Software": None}), "wb")
    except OSError as err:
        raise DrlspecError(f"cannot write the plot {path}: {err.strerror or err}") from None
    return path


def plot_curves(
    curves: Sequence[Curve],
    path: Path,
    *,
    title: str,
    ylabel: str,
    threshold: float | None = None,
) -> Path:
    """Draw :func:`learning_figure` into ``path``."""
    figure = learning_figure(curves, title=title, ylabel=ylabel, threshold=threshold)
    return save_figure(figure, path)
