"""Control sharing (CoSh, thesis Eq. 6.1; docs/code-facts.md §10.3).

With probability p the agents execute the source's discretised action instead of their own
choice.  Random draws per call, in order: one test number u shared by all agents when the
transfer is ``synchronized`` (every agent follows the source if u < p), else one per agent in
agent order (each decides alone, as the results-era dribbling code did).
"""

from __future__ import annotations

import numpy as np

from ..registry import SOURCES
from ._shared import TransferSource


class ControlSharing(TransferSource):
    """CoSh: the source's action with probability p, the learner's own (exploratory) choice otherwise."""

    def select(
        self, s: np.ndarray, proposed: list[int], q_values: list[np.ndarray], rng: np.random.Generator
    ) -> list[int]:
        """The executed actions at ``s``."""
        v = self.source_action(s)
        shared = rng.random() if self.transfer.synchronized else 0.0
        actions = list(proposed)
        for m in range(len(proposed)):
            u = shared if self.transfer.synchronized else rng.random()
            self.replaced[m] = u < self.p
            if self.replaced[m]:
                actions[m] = self.nearest(m, v)
        return actions


SOURCES.register("cosh", ControlSharing)
