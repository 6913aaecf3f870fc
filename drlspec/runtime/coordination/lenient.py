"""Lenient learners (docs/code-facts.md §10.2).

Temperatures per feature × action start at 1 per run; on each update the temperature of
(s, a) decays, T[:, a] ← clip(T[:, a] − (1 − β)·T_a(s)·φ, 0, 1), and the update is accepted
if δ > 0 or u > 1 − exp(−k·T) with T the pre-decay (``lenient_test="pre_decay"``) or
post-decay value; ``lenient_accept_all_negative`` also accepts when every learner's δ < 0.
Lenient softmax forms read min_b T_b(s) through :meth:`Lenient.min_temperature`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..config import Coordination
from ..registry import COORDINATIONS
from ..updates import lenient_accept, lenient_min_temp, lenient_step
from .independent import Independent


class Lenient(Independent):
    """Leniency towards teammates' exploration: early negative updates are often ignored."""

    def __init__(self, config: Coordination, learners: list[Any]) -> None:
        super().__init__(config, learners)
        self.n_actions = [int(lr.n_actions) for lr in learners]
        self.temperatures = [np.ones(int(lr.n_features) * n) for lr, n in zip(learners, self.n_actions, strict=True)]

    def min_temperature(self, m: int, obs: Any) -> float:
        """min_b T_b(s), interpolated over the active set like Q."""
        return float(
            lenient_min_temp(self.temperatures[m], 0, self.n_actions[m], obs.idx, obs.phi, 0, obs.n, obs.total)
        )

    def _accept_one(self, m: int, obs: Any, action: int, delta: float, forced: bool, rng: np.random.Generator) -> bool:
        co = self.config
        table, n_actions, post = self.temperatures[m], self.n_actions[m], co.lenient_test == "post_decay"
        temp = lenient_step(table, 0, n_actions, action, obs.idx, obs.phi, 0, obs.n, obs.total, co.lenient_beta, post)
        if forced or delta > 0.0:
            return True
        return bool(lenient_accept(delta, co.lenient_k, temp, rng.random()))

    def accept(
        self, observations: list[Any], actions: list[int], deltas: list[float], rng: np.random.Generator
    ) -> list[bool]:
        """Decay each learner's temperature of (s, a) and test its update, learner by learner."""
        forced = self.config.lenient_accept_all_negative and all(d < 0.0 for d in deltas)
        return [
            self._accept_one(m, obs, a, d, forced, rng)
            for m, (obs, a, d) in enumerate(zip(observations, actions, deltas, strict=True))
        ]


COORDINATIONS.register("lenient", Lenient)
