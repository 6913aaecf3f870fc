"""What the comparison scripts share: reading our ``episodes.csv``, the last-X % window, block tables."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from drlspec.reproduce.originals import episode_matrices as stored_matrices


def last_window(episodes: int, fraction: float = 0.1) -> slice:
    """Episodes ceil((1 − fraction)·N) … N (1-based), as the original counted the last X %."""
    return slice(math.ceil(round((1.0 - fraction) * episodes, 9)) - 1, episodes)


def episode_matrices(results: Path, label: str) -> dict[str, np.ndarray] | None:
    """Every column after ``run, episode`` of ``results/label/episodes.csv`` as a runs × episodes matrix.

    The keys keep the file's order, so the first is the spec's index. ``None`` if there is no file.
    """
    return stored_matrices(results / label)


def block_means(curve: np.ndarray, block: int) -> np.ndarray:
    """The means of ``curve`` over consecutive blocks of ``block`` episodes (a partial last block is dropped)."""
    return curve[: curve.size // block * block].reshape(-1, block).mean(axis=1)


def print_block_table(title: str, block: int, cells: dict[str, list[str]]) -> None:
    """A markdown table under ``title``: one row of per-block cells per scheme, headed by the episode ranges."""
    if not cells:
        return
    n_blocks = min(len(row) for row in cells.values())
    heads = " | ".join(f"{k * block + 1}–{(k + 1) * block}" for k in range(n_blocks))
    print(f"\n{title}\n")
    print(f"| scheme | {heads} |")
    print("|---|" + "---|" * n_blocks)
    for label, row in cells.items():
        print(f"| {label} | {' | '.join(row[:n_blocks])} |")
