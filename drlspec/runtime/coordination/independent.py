"""Independent learners (``kind="ind"``): factor 1, every update accepted."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..config import Coordination
from ..registry import COORDINATIONS


class Independent:
    """No coordination: each learner learns as if alone."""

    def __init__(self, config: Coordination, learners: list[Any]) -> None:
        self.config = config

    def start_episode(self) -> None:
        """Nothing to reset."""

    def min_temperature(self, m: int, obs: Any) -> float:
        """1: the lenient temperatures never decay without lenience."""
        return 1.0

    def factor(self, q_next: list[np.ndarray], next_actions: list[int], rng: np.random.Generator) -> float:
        """Always 1."""
        return 1.0

    def accept(
        self, observations: list[Any], actions: list[int], deltas: list[float], rng: np.random.Generator
    ) -> list[bool]:
        """Every update is applied."""
        return [True] * len(deltas)


COORDINATIONS.register("ind", Independent)
