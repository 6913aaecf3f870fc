"""Nearby action sharing in action-index space (the 2015 dribbling code; docs/code-facts.md §10.3).

Each agent's action set is one ordered dimension (indices 0 … N − 1).  Per call, random draws
in order: when ``synchronized``, the source noise n, the target noise n′ and the test number u,
shared by all agents; otherwise n, n′, u per agent, in agent order.  Then per agent: a_sh is the
index nearest to the source's action, a_g the greedy index at ``s`` (ties by
``TransferConfig.index_ties``); if u < p the agent executes
clip(round(a_sh + steps_src·n·(1 − p))), else clip(round(a_g + steps_tgt·n′·ε)), ε being the
episode's value of ``TransferConfig.epsilon``.  The learners' own exploratory choices are not used.
"""

from __future__ import annotations

import numpy as np

from ..codes import SCHED, TIES
from ..config import RunConfig
from ..policy import greedy, schedule_value
from ..registry import SOURCES
from ..transfer import index_proposal
from ._shared import TransferSource


class IndexNearbyActionSharing(TransferSource):
    """NeASh over action indices: source noise shrinks with 1 − p, the greedy action's with ε."""

    def __init__(self, run: RunConfig) -> None:
        super().__init__(run)
        t = self.transfer
        if t.space != "index" or t.epsilon is None:
            raise ValueError("the neash_index source needs TransferConfig(space='index', epsilon=Schedule(...))")
        self.epsilon_schedule = t.epsilon
        self.epsilon = float(t.epsilon.x0)
        self.steps_src, self.steps_tgt = (float(x) for x in t.index_steps)
        self.index_ties = TIES[t.index_ties]

    def start_episode(self, episode: int, episodes: int) -> None:
        """p and ε of 0-based ``episode``."""
        super().start_episode(episode, episodes)
        e = self.epsilon_schedule
        self.epsilon = float(schedule_value(SCHED[e.kind], e.x0, e.rate, episode, episodes))

    def _draws(self, rng: np.random.Generator) -> tuple[float, float, float]:
        return rng.standard_normal(), rng.standard_normal(), rng.random()

    def select(
        self, s: np.ndarray, proposed: list[int], q_values: list[np.ndarray], rng: np.random.Generator
    ) -> list[int]:
        """The executed actions at ``s``."""
        v = self.source_action(s)
        sync = self.transfer.synchronized
        n, n_tgt, u = self._draws(rng) if sync else (0.0, 0.0, 0.0)
        actions = list(proposed)
        for m in range(len(proposed)):
            if not sync:
                n, n_tgt, u = self._draws(rng)
            self.replaced[m] = True
            if u < self.p:
                actions[m] = index_proposal(self.nearest(m, v), self.steps_src, n, 1.0 - self.p, self.n_actions[m])
            else:
                q = np.ascontiguousarray(q_values[m])[None]
                g = int(greedy(q, 0, self.n_actions[m], self.index_ties, rng))
                actions[m] = index_proposal(g, self.steps_tgt, n_tgt, self.epsilon, self.n_actions[m])
        return actions


SOURCES.register("neash_index", IndexNearbyActionSharing)
