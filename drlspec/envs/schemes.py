"""Who acts in a generated environment: the agents of a scheme, what each observes and picks from.

A generated scheme module (one spec variant) lists its learners with the state indices they
observe, their action table (one row of physical values per action) and the action
dimensions a row is written to. Without a variant, every action dimension is an agent that
observes its declared state and picks one of the dimension's values.
"""

from __future__ import annotations

import itertools
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from drlspec.envs.views import EnvDescription

JOINT_TABLE_LIMIT = 100_000
"""The largest joint action set whose action vectors the views precompute (one dict look-up per step)."""


@dataclass(frozen=True, eq=False)
class AgentView:
    """One agent: the vector indices it observes, its action table and the dimensions it controls."""

    observed: np.ndarray
    table: np.ndarray
    controls: np.ndarray


@dataclass(frozen=True, eq=False)
class SchemeView:
    """The agents of a scheme (in learner order) and the function writing one reward per agent."""

    label: str | None
    agents: dict[str, AgentView]
    rewards: Callable[..., None]

    def joint_actions(self, n_dims: int) -> dict[tuple[int, ...], np.ndarray] | None:
        """Every combination of the agents' choices → its action vector (``None`` past :data:`JOINT_TABLE_LIMIT`)."""
        sizes = [len(agent.table) for agent in self.agents.values()]
        if math.prod(sizes) > JOINT_TABLE_LIMIT:
            return None
        table = {}
        for choices in itertools.product(*(range(n) for n in sizes)):
            action = np.zeros(n_dims)
            for agent, choice in zip(self.agents.values(), choices, strict=True):
                action[agent.controls] = agent.table[choice]
            table[choices] = action
        return table

    def observed(self) -> np.ndarray:
        """Every vector index some agent observes, in vector order."""
        return np.unique(np.concatenate([agent.observed for agent in self.agents.values()]))


def base_scheme(description: EnvDescription) -> SchemeView:
    """One agent per action dimension, named after it, observing its declared state."""
    agents = {
        dim: AgentView(
            observed=np.asarray(description.observations[dim], dtype=np.int64),
            table=np.asarray(values, dtype=np.float64).reshape(-1, 1),
            controls=np.array([k]),
        )
        for k, (dim, values) in enumerate(description.action_values.items())
    }
    return SchemeView(None, agents, description.dimension_rewards)


def scheme_view(scheme: ModuleType) -> SchemeView:
    """The agents of a generated scheme module, named as its ``AGENTS``."""
    agents = {
        name: AgentView(
            observed=np.asarray(learner.state_idx, dtype=np.int64),
            table=np.asarray(learner.action_values, dtype=np.float64).reshape(len(learner.action_values), -1),
            controls=np.asarray(learner.controls, dtype=np.int64),
        )
        for name, learner in zip(scheme.AGENTS, scheme.LEARNERS, strict=True)
    }
    return SchemeView(scheme.LABEL, agents, scheme.rewards)


def scheme_environment(scheme: ModuleType) -> Any:
    """The generated env module a scheme trains on (a variant may have its own)."""
    reset = getattr(scheme.reset, "py_func", scheme.reset)
    return sys.modules[reset.__module__]
