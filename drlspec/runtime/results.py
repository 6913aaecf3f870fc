"""Per-episode results of one run, the "last X %" window, and the seeding convention."""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class RunResult:
    """Per-episode results of one run."""

    returns: np.ndarray
    """float64[E, n_agents]: return of every agent in every episode."""
    steps: np.ndarray
    """int64[E]: steps per episode."""
    outcomes: np.ndarray | None = None
    """int64[E]: bits ``OUTCOME_SUCCESS`` (1) and ``OUTCOME_FAILURE`` (2) of each episode's last state."""
    terms: np.ndarray | None = None
    """float64[E, K]: the world's per-episode index terms, as its ``tally`` leaves them (K = ``N_TERMS``)."""
    weights: tuple[np.ndarray, ...] | None = None
    """Per learner float64[n_features, n_actions]: its action values (SARSA weights, fuzzy rule values) at the end."""

    @property
    def performance(self) -> np.ndarray:
        """float64[E]: mean over agents of the per-agent return (3DMC index, docs/code-facts.md §3.6)."""
        return self.returns.mean(axis=1)


def final_window(n_episodes: int, last_pct: float = 10.0) -> slice:
    """Episodes of the MATLAB "last X %" convention (docs/code-facts.md §0): ceil(frac·N) … N, 1-based."""
    start = math.ceil(round((1.0 - last_pct / 100.0) * n_episodes, 9))
    return slice(start - 1, n_episodes)


def run_seed(seed: int, label: str, index: int) -> np.random.SeedSequence:
    """The seed of run ``index`` of scheme ``label``: independent of order and job count.

    The one seeding convention of drlspec (``drlspec run``, generated packages and
    :func:`drlspec.runtime.run_many` all use it).
    """
    root = np.random.SeedSequence([seed, zlib.crc32(label.encode("utf-8"))])
    return root.spawn(index + 1)[index]
