"""Nearby action sharing (NeASh, thesis Algorithm 6.1; docs/code-facts.md §10.3, kicking facts 5).

Per call, random draws in order: when ``synchronized``, one noise number n (N(0, 1), or the
triangular variate of one uniform) and one test number u shared by all agents; otherwise n and
u per agent, in agent order.  Then per agent: if u < p the source proposal
clip(V_src + (range/ϱ)·n·(1 − p)) is executed, else the target proposal
clip(V_greedy + (range/ϱ)·n·p), both discretised to the agent's nearest action; the greedy
action (drawn only for the target, ties as the agent's exploration breaks them) replaces the
agent's own exploratory choice, so NeASh does not use ε-greedy.
"""

from __future__ import annotations

import numpy as np

from ..config import RunConfig
from ..registry import SOURCES
from ..transfer import noise_draw, perturb
from ._shared import TransferSource


class NearbyActionSharing(TransferSource):
    """NeASh: noise around the source's action and around the greedy action, shrinking as p moves."""

    def __init__(self, run: RunConfig) -> None:
        super().__init__(run)
        if self.transfer.space != "velocity":
            raise ValueError("index-space NeASh is the neash_index action source, not neash")
        self.v_tgt = np.zeros(self.transfer.n_action_dims)
        self.v_out = np.zeros(self.transfer.n_action_dims)
        self.triangular = self.transfer.noise == "triangular"

    def _proposal(self, m: int, v: np.ndarray, n: float, weight: float) -> int:
        t = self.transfer
        perturb(v, t.low, t.high, t.noise_scale, n, weight, self.v_out)
        return self.nearest(m, self.v_out)

    def select(
        self, s: np.ndarray, proposed: list[int], q_values: list[np.ndarray], rng: np.random.Generator
    ) -> list[int]:
        """The executed actions at ``s``."""
        v = self.source_action(s)
        sync = self.transfer.synchronized
        n = noise_draw(rng, self.triangular) if sync else 0.0
        u = rng.random() if sync else 0.0
        actions = list(proposed)
        for m in range(len(proposed)):
            if not sync:
                n = noise_draw(rng, self.triangular)
                u = rng.random()
            self.replaced[m] = True
            if u < self.p:
                actions[m] = self._proposal(m, v, n, 1.0 - self.p)
            else:
                g = self.greedy(m, q_values[m], rng)
                self.v_tgt[self.controls[m]] = self.tables[m].reshape(self.n_actions[m], -1)[g]
                actions[m] = self._proposal(m, self.v_tgt, n, self.p)
        return actions


SOURCES.register("neash", NearbyActionSharing)
