"""Learning-curve plots with standard-error bands (matplotlib, drawn off-screen)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from drlspec.errors import DrlspecError


def _axes(title: str, ylabel: str):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(7.5, 4.5), dpi=110)
    axes.set_title(title)
    axes.set_xlabel("episode")
    axes.set_ylabel(ylabel)
    axes.grid(alpha=0.3)
    return plt, figure, axes


def plot_curves(
    curves: Sequence[tuple[str, np.ndarray, np.ndarray]],
    path: Path,
    *,
    title: str,
    ylabel: str,
    ylim: tuple[float, float] | None = None,
) -> Path:
    """Draw each ``(label, mean, sem)`` curve with a ±1 SE band into ``path`` (PNG, whatever its suffix)."""
    if path.is_dir():
        raise DrlspecError(f"{path} is a folder; give the plot a file name, e.g. {path / 'comparison.png'}")
    plt, figure, axes = _axes(title, ylabel)
    for label, mean, sem in curves:
        episodes = np.arange(1, mean.size + 1)
        (line,) = axes.plot(episodes, mean, label=label, linewidth=1.4)
        axes.fill_between(episodes, mean - sem, mean + sem, color=line.get_color(), alpha=0.2, linewidth=0)
    if ylim:
        axes.set_ylim(*ylim)
    axes.legend(fontsize=8, ncol=2)
    figure.tight_layout()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        figure.savefig(path, format="png", metadata={"Software": None})
    except OSError as err:
        raise DrlspecError(f"cannot write the plot {path}: {err.strerror or err}") from None
    finally:
        plt.close(figure)
    return path
