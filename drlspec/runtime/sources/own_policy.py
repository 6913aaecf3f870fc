"""The identity action source: every agent executes the action its own learner chose."""

from __future__ import annotations

import numpy as np

from ..config import RunConfig
from ..registry import SOURCES


class OwnPolicy:
    """No transfer: the learners' proposals are executed unchanged."""

    def __init__(self, run: RunConfig) -> None:
        self.run = run

    def select(
        self, s: np.ndarray, proposed: list[int], q_values: list[np.ndarray], rng: np.random.Generator
    ) -> list[int]:
        """``proposed`` itself."""
        return proposed


SOURCES.register("own_policy", OwnPolicy)
