"""Cooperative adaptive learning rates, CAdec / CAinc (docs/code-facts.md §10.1).

p_m = the probability at s' of the executed action (``ca_prob="executed"``) under the softmax
the learner drew it from (its form and decayed temperature; docs/code-facts.md §4.5, §6.4), or,
for ε-greedy learners and ``"sampled"``, a Boltzmann(T = ``ca_temperature``, max-subtracted)
probability of the executed or of a separately sampled action; minus 1/N_m if ``ca_bias``;
σ = min_m p_m; c = 1 − σ + offset (dec) or σ + offset (inc), clipped to
[ca_clip_lo, ca_clip_hi]; transition t uses c(s_{t+1−lag}); c = ``ca_start`` before any value
exists in an episode.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..codes import SM_PLAIN
from ..config import Coordination
from ..policy import sample, softmax_probs
from ..registry import COORDINATIONS
from ..updates import ca_factor
from .independent import Independent


class CooperativeAdaptive(Independent):
    """CAdec (``decreasing``) or CAinc: every learner's step is scaled by the factor c."""

    def __init__(self, config: Coordination, learners: list[Any]) -> None:
        super().__init__(config, learners)
        self.learners = learners
        self.decreasing = config.kind == "cadec"
        self.history = [config.ca_start, config.ca_start]  # c(s_t), c(s_{t−1})

    def start_episode(self) -> None:
        """No factor exists yet in a new episode."""
        self.history = [self.config.ca_start, self.config.ca_start]

    def _probability(self, m: int, q: np.ndarray, executed: int, rng: np.random.Generator) -> float:
        co = self.config
        n = q.size
        drawn = getattr(self.learners[m], "selection_probabilities", lambda: None)()
        if co.ca_prob == "executed" and drawn is not None:
            probs = drawn
        else:
            probs = np.zeros(n)
            softmax_probs(q[None], 0, n, SM_PLAIN, co.ca_temperature, 0.0, 1.0, 0.0, True, probs)
        b = executed if co.ca_prob == "executed" else sample(probs, n, rng.random())
        return float(probs[b] - (1.0 / n if co.ca_bias else 0.0))

    def factor(self, q_next: list[np.ndarray], next_actions: list[int], rng: np.random.Generator) -> float:
        """c for this transition, from the least confident learner at s'."""
        co = self.config
        sigma = np.inf
        for m, (q, a) in enumerate(zip(q_next, next_actions, strict=True)):
            sigma = min(sigma, self._probability(m, q, a, rng))
        c_new = float(ca_factor(self.decreasing, sigma, co.ca_offset, co.ca_clip_lo, co.ca_clip_hi))
        c = c_new if co.ca_lag == 0 else self.history[co.ca_lag - 1]
        self.history = [c_new, self.history[0]]
        return c


COORDINATIONS.register("cadec", CooperativeAdaptive)
COORDINATIONS.register("cainc", CooperativeAdaptive)
