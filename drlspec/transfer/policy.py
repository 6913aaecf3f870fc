"""A previously learned policy as a source of knowledge (``source: {kind: policy, path: …}``).

The source's joint action at ``s`` is what the saved run's learners execute greedily there (argmax
of their stored action values, first index on ties, so the source draws no random numbers; a fuzzy
learner executes its greedy blend).  The policy file (``runs/run_NNN.policy.npz``) is read on the
first call and checked against the digest the generated code recorded, so a run is never trained
from another policy than the one the code was generated for; the generated code that learned it
is imported from drlspec's code cache only, never from the folder the file names (a policy file
beside a stranger's spec could otherwise point the import at code of its own).  The source is
plain Python, so schemes using it train on the reference loop.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from drlspec.experiments.policies import GreedyAgent, PolicyError, import_trained_scheme, load_policy
from drlspec.runtime.reference import joint_action
from drlspec.transfer.source import file_digest


class SavedPolicySource:
    """``source(s, v)`` from a saved run's greedy policy; loads it on first use."""

    def __init__(self, path: str, digest: str, n_action_dims: int) -> None:
        self.path = Path(path)
        self.digest = digest
        self.n_action_dims = n_action_dims
        self._agent: GreedyAgent | None = None

    def _load(self) -> GreedyAgent:
        if not self.path.is_file():
            raise PolicyError(
                f"{self.path}: no saved policy (the transfer source); run drlspec from the folder it is in"
            )
        if file_digest(self.path) != self.digest:
            raise PolicyError(f"{self.path} changed since the code was generated; generate (or run) the spec again")
        policy = load_policy(self.path)  # its code comes from the code cache (or its spec copy), never search_path
        agent = GreedyAgent(import_trained_scheme(policy), policy)
        if agent.n_action_dims != self.n_action_dims:
            raise PolicyError(
                f"{self.path}: its scheme acts on {agent.n_action_dims} action dimensions, "
                f"this one on {self.n_action_dims}"
            )
        return agent

    def __call__(self, s: np.ndarray, v: np.ndarray) -> None:
        """Write the saved policy's greedy joint action at ``s`` into ``v``."""
        if self._agent is None:
            self._agent = self._load()
        agent = self._agent
        observations = [learner.observe(s) for learner in agent.learners]
        chosen = [
            int(np.argmax(learner.action_values(obs)))
            for learner, obs in zip(agent.learners, observations, strict=True)
        ]
        v[:] = joint_action(agent.learners, observations, chosen, v.size)

    def __getstate__(self) -> dict[str, Any]:
        """Pickled without the loaded agent (worker processes load their own)."""
        return {**self.__dict__, "_agent": None}
