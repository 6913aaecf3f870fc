"""The part every learner over features with an action table shares (SARSA, fuzzy Q)."""

from __future__ import annotations

from typing import Generic, TypeVar

import numpy as np

from ..codes import SCHED
from ..config import FeatureTableConfig, RunConfig
from ..encoding import ActiveSet, FeatureEncoder
from ..policy import schedule_value

C = TypeVar("C", bound=FeatureTableConfig)


class FeatureTableLearner(Generic[C]):
    """Features over the config's ``state_idx`` (the encoder), its action table and exploration schedule."""

    def __init__(self, config: C, run: RunConfig) -> None:
        self.config = config
        self.encoder = FeatureEncoder(config.features, config.state_idx, run.rbf_cutoff)
        self.controls = config.controls
        self.action_table = config.action_values
        self.n_actions = config.n_actions
        self.n_features = self.encoder.n_features

    def observe(self, s: np.ndarray) -> ActiveSet:
        """The active features at ``s`` and their activations φ."""
        return self.encoder.encode(s)

    def exploration_value(self, episode: int, episodes: int) -> float:
        """ε or temperature of this episode under the exploration schedule."""
        sch = self.config.exploration.schedule
        return float(schedule_value(SCHED[sch.kind], sch.x0, sch.rate, episode, episodes))
