"""What CoSh and NeASh share: the source's discretised actions and the decayed probability p."""

from __future__ import annotations

import numpy as np

from ..codes import SCHED, TIES
from ..config import RunConfig
from ..policy import greedy, schedule_value
from ..transfer import TransferConfig, nearest_row


class TransferSource:
    """Base of the transfer sources: p per episode, the source's action per agent, greedy choices.

    ``replaced[m]`` says whether agent m's executed action at the last :meth:`select` came from
    the transfer rule rather than its own choice (a commanding learner then executes its row).
    """

    def __init__(self, run: RunConfig) -> None:
        if run.transfer is None:
            raise ValueError(f"action source {run.action_source!r} needs RunConfig.transfer (a source of knowledge)")
        self.transfer: TransferConfig = run.transfer
        self.tables = [np.ascontiguousarray(lc.action_values, dtype=np.float64).ravel() for lc in run.learners]
        self.controls = [np.asarray(lc.controls, dtype=np.int64) for lc in run.learners]
        self.n_actions = [int(lc.n_actions) for lc in run.learners]
        self.ties = [TIES[getattr(getattr(lc, "exploration", None), "ties", "random")] for lc in run.learners]
        self.p = float(self.transfer.schedule.x0)
        self.v_src = np.zeros(self.transfer.n_action_dims)
        self.replaced = [False] * len(run.learners)

    def start_episode(self, episode: int, episodes: int) -> None:
        """p of 0-based ``episode``: the transfer schedule's value (as the exploration schedules)."""
        sch = self.transfer.schedule
        self.p = float(schedule_value(SCHED[sch.kind], sch.x0, sch.rate, episode, episodes))

    def nearest(self, m: int, v: np.ndarray) -> int:
        """Agent m's action nearest to the physical action vector ``v``."""
        c = self.controls[m]
        return int(nearest_row(self.tables[m], 0, self.n_actions[m], c, 0, c.size, v))

    def greedy(self, m: int, q: np.ndarray, rng: np.random.Generator) -> int:
        """Agent m's greedy action (ties as its exploration breaks them)."""
        return int(greedy(np.ascontiguousarray(q)[None], 0, self.n_actions[m], self.ties[m], rng))

    def source_action(self, s: np.ndarray) -> np.ndarray:
        """The source's (clipped) joint physical action at ``s``."""
        self.transfer.source(s, self.v_src)
        return self.v_src
