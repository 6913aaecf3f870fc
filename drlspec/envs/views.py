"""Gymnasium and PettingZoo views over a generated environment's compiled functions.

A generated ``env.py`` describes itself with an :class:`EnvDescription`; the two classes
here turn that into the APIs users already know: a centralized Gymnasium ``Env`` (one
joint action) and a decentralized PettingZoo ``ParallelEnv`` (one agent per action
dimension, named after it). Both draw every random number from the seeded generator.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv


@dataclass(frozen=True, eq=False)
class EnvDescription:
    """What a generated environment module offers: layout, spaces and compiled functions."""

    name: str
    vector_names: list[str]
    low: np.ndarray
    high: np.ndarray
    action_values: dict[str, list[float]]
    observations: dict[str, list[int]]
    max_steps: int
    reset: Callable[..., None]
    step: Callable[..., None]
    success: Callable[..., bool]
    failure: Callable[..., bool]
    dimension_rewards: Callable[..., None]
    joint_reward: Callable[..., None]

    def box(self, indices: list[int] | None = None) -> spaces.Box:
        """The observation space over ``indices`` of the vector (all when ``None``)."""
        chosen = slice(None) if indices is None else indices
        return spaces.Box(self.low[chosen], self.high[chosen], dtype=np.float64)


class _Core:
    """Shared episode bookkeeping: the vector, the step counter, and one transition."""

    def __init__(self, description: EnvDescription):
        self.description = description
        self.state = np.zeros(len(description.vector_names))
        self.steps = 0

    def start(self, rng: np.random.Generator) -> None:
        self.state = np.zeros(len(self.description.vector_names))
        self.description.reset(self.state, rng)
        self.steps = 0

    def advance(self, action: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """Apply the physical action vector; return (previous, next) vectors."""
        before, after = self.state, np.zeros_like(self.state)
        self.description.step(before, action, rng, after)
        self.state = after
        self.steps += 1
        return before, after

    def ended(self) -> tuple[bool, bool]:
        """(terminated, truncated) for the current vector."""
        d = self.description
        terminated = bool(d.success(self.state) or d.failure(self.state))
        return terminated, bool(d.max_steps and self.steps >= d.max_steps)


class CentralizedEnv(gymnasium.Env):
    """The CRL view: one agent chooses an index per action dimension (MultiDiscrete)."""

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, description: EnvDescription):
        self.description = description
        self._core = _Core(description)
        sizes = [len(v) for v in description.action_values.values()]
        self.action_space = spaces.MultiDiscrete(sizes)
        self.observation_space = description.box()

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode; ``seed`` seeds the environment's generator."""
        super().reset(seed=seed)
        self._core.start(self.np_random)
        return self._core.state.copy(), {}

    def step(self, action: Any):
        """Apply one joint action (one index per dimension)."""
        indices = np.asarray(action, dtype=np.int64).reshape(-1)
        values = [
            self.description.action_values[d][int(i)]
            for d, i in zip(self.description.action_values, indices, strict=True)
        ]
        before, after = self._core.advance(np.array(values, dtype=np.float64), self.np_random)
        reward = np.zeros(1)
        self.description.joint_reward(before, np.array(values, dtype=np.float64), after, reward)
        terminated, truncated = self._core.ended()
        info = {"success": bool(self.description.success(after))}
        return after.copy(), float(reward[0]), terminated, truncated, info


class DecentralizedEnv(ParallelEnv):
    """The DRL view: one agent per action dimension, each with its own observation."""

    metadata: dict[str, Any] = {"render_modes": [], "name": "drlspec"}

    def __init__(self, description: EnvDescription):
        self.description = description
        self.possible_agents = list(description.action_values)
        self.agents: list[str] = []
        self._core = _Core(description)
        self._rng = np.random.default_rng()
        self.render_mode = None
        self._observation_spaces = {a: description.box(description.observations[a]) for a in self.possible_agents}
        self._action_spaces = {a: spaces.Discrete(len(description.action_values[a])) for a in self.possible_agents}

    def observation_space(self, agent: str) -> spaces.Box:
        """The agent's state subset as a Box (the same object every call)."""
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Discrete:
        """The agent's action values, by index (the same object every call)."""
        return self._action_spaces[agent]

    def _observe(self) -> dict[str, np.ndarray]:
        state = self._core.state
        return {a: state[self.description.observations[a]].copy() for a in self.agents}

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode with every agent active."""
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self.agents = list(self.possible_agents)
        self._core.start(self._rng)
        return self._observe(), {agent: {} for agent in self.agents}

    def step(self, actions: dict[str, Any]):
        """Every agent acts in parallel on its own dimension."""
        values = np.array(
            [self.description.action_values[a][int(actions[a])] for a in self.possible_agents],
            dtype=np.float64,
        )
        before, after = self._core.advance(values, self._rng)
        rewards = np.zeros(len(self.possible_agents))
        self.description.dimension_rewards(before, values, after, rewards)
        terminated, truncated = self._core.ended()
        observations = self._observe()
        agents = list(self.agents)
        if terminated or truncated:
            self.agents = []
        return (
            observations,
            {a: float(rewards[i]) for i, a in enumerate(self.possible_agents) if a in agents},
            {a: terminated for a in agents},
            {a: truncated for a in agents},
            {a: {} for a in agents},
        )
