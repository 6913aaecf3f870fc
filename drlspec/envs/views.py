"""Gymnasium and PettingZoo views over a generated environment's compiled functions.

A generated ``env.py`` describes itself with an :class:`EnvDescription`; a scheme module of
the same package (a spec variant) says which agents there are, what each observes and which
action table it picks from (:class:`~drlspec.envs.schemes.SchemeView`). The two classes here
turn that into the APIs users already know: a centralized Gymnasium ``Env`` (one joint
action) and a decentralized PettingZoo ``ParallelEnv`` (one agent per learner of the
scheme, or per action dimension without one). Both draw every random number from the
seeded generator.

Every value a view returns is clipped to its variable's range, so observations lie in the
observation ``Box`` and ``state()`` in ``state_space``: the spec's declared range (for an
observed variable, the feature range its learners use; a tabular grid clips to it by itself),
else the simulator's (``variable_ranges`` of the built-in simulators: the limits its physics
keeps and the field's live region). The rewards, terminal tests and the next step read the
vector unclipped, as the original code does: what a view returns is not their input.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from drlspec.envs.picture import RENDER_FPS, RENDER_MODES, Painter
from drlspec.envs.schemes import SchemeView, base_scheme
from drlspec.envs.simulators import SimulatorUnavailable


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
    step_draws: bool = True
    """Whether ``step`` draws random numbers; when it does not, the views pass it no generator
    (handing numba a ``Generator`` costs more than a mountain-car step itself)."""

    def box(self, indices: list[int] | np.ndarray | None = None) -> spaces.Box:
        """The observation space over ``indices`` of the vector (all when ``None``)."""
        chosen = slice(None) if indices is None else np.asarray(indices, dtype=np.int64)
        return spaces.Box(self.low[chosen], self.high[chosen], dtype=np.float64)


class Observer:
    """The observation of some vector indices: their values clipped to their declared ranges."""

    def __init__(self, description: EnvDescription, indices: np.ndarray) -> None:
        self.indices = np.asarray(indices, dtype=np.int64)
        self.low, self.high = description.low[self.indices], description.high[self.indices]

    def __call__(self, vectors: np.ndarray) -> np.ndarray:
        """The observation of one vector (or of each row of a batch); a new array."""
        observed = vectors[..., self.indices]
        return np.clip(observed, self.low, self.high, out=observed)


def _require_available(description: EnvDescription) -> None:
    """Raise :class:`SimulatorUnavailable` for an env whose simulator's physics is pending."""
    module = sys.modules.get(getattr(description.reset, "py_func", description.reset).__module__)
    reason = getattr(getattr(module, "simulator", None), "UNAVAILABLE", None)
    if reason:
        raise SimulatorUnavailable(reason)


class _Core:
    """Shared episode bookkeeping: the vector, the step counter, one transition and the picture."""

    def __init__(self, description: EnvDescription, scheme: SchemeView, max_steps: int, render_mode: str | None):
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ValueError(f"render_mode must be one of {', '.join(RENDER_MODES)} or None, not {render_mode!r}")
        _require_available(description)
        self.description, self.scheme, self.max_steps = description, scheme, max_steps
        self.state = np.zeros(len(description.vector_names))
        self._spare = np.zeros_like(self.state)
        self.action = np.zeros(len(description.action_values))
        self._joint = scheme.joint_actions(len(description.action_values))
        self.steps = 0
        self.painter = Painter(description, render_mode) if render_mode else None
        self.whole = Observer(description, np.arange(len(description.vector_names)))
        """The whole vector, clipped to the ranges (``state()``)."""

    def start(self, rng: np.random.Generator) -> None:
        self.state = np.zeros(len(self.description.vector_names))
        self.description.reset(self.state, rng)
        self.steps = 0
        if self.painter:
            self.painter.restart(self.state)

    def physical(self, choices: tuple[int, ...]) -> np.ndarray:
        """The action vector from each agent's row of its action table (in agent order)."""
        if self._joint is not None:
            return self._joint[choices]
        for agent, choice in zip(self.scheme.agents.values(), choices, strict=True):
            self.action[agent.controls] = agent.table[choice]
        return self.action

    def advance(self, action: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """Apply the physical action vector; return (previous, next) vectors."""
        before, after = self.state, self._spare
        self.description.step(before, action, rng if self.description.step_draws else 0, after)
        self.state, self._spare = after, before  # observations and state() are copies
        self.steps += 1
        if self.painter:
            self.painter.record(after)
        return before, after

    def ended(self) -> tuple[bool, bool, bool]:
        """(succeeded, terminated, truncated) for the current vector; ``success`` is evaluated once."""
        succeeded = bool(self.description.success(self.state))
        terminated = succeeded or bool(self.description.failure(self.state))
        return succeeded, terminated, bool(self.max_steps and self.steps >= self.max_steps)

    def render(self) -> np.ndarray | None:
        return self.painter.draw() if self.painter else None


def _metadata(description: EnvDescription, scheme: SchemeView) -> dict[str, Any]:
    name = description.name if scheme.label is None else f"{description.name}:{scheme.label}"
    return {"render_modes": list(RENDER_MODES), "render_fps": RENDER_FPS, "name": name}


class _SharedView:
    """What both views do the same way, through their :class:`_Core`."""

    _core: _Core

    def state(self) -> np.ndarray:
        """The whole vector (every state variable, output and derived quantity), clipped to ``state_space``."""
        return self._core.whole(self._core.state)

    def render(self) -> Any:
        """An RGB array (``rgb_array``), or the picture drawn in a window (``human``)."""
        return self._core.render()

    def close(self) -> None:
        """Close the picture's window, if any."""
        if self._core.painter:
            self._core.painter.close()


class CentralizedEnv(_SharedView, gymnasium.Env[np.ndarray, Any]):
    """The centralized view: one joint action over every agent of the scheme.

    Without a variant every action dimension is an agent (``MultiDiscrete``) and the reward is
    the spec's global one; a centralized variant (one learner, e.g. CRL-5a) offers its joint
    action set as ``Discrete(n)`` and its learner's reward. The observation is the union of
    what the scheme's agents observe (the spec's observable state), not the whole vector.
    """

    def __init__(self, description: EnvDescription, scheme: SchemeView | None = None, render_mode: str | None = None):
        self.description = description
        self.scheme = scheme or base_scheme(description)
        self._core = _Core(description, self.scheme, description.max_steps, render_mode)
        self.render_mode = render_mode
        self.metadata = _metadata(description, self.scheme)
        sizes = [len(agent.table) for agent in self.scheme.agents.values()]
        self.action_space: spaces.Space[Any] = (
            spaces.Discrete(sizes[0]) if len(sizes) == 1 else spaces.MultiDiscrete(sizes)
        )
        self.observed = self.scheme.observed()
        self.observe = Observer(description, self.observed)
        self.observation_space = description.box(self.observed)
        self.state_space = description.box()
        self._single = len(sizes) == 1
        self._reward = np.zeros(1)
        self.reward_function = self.scheme.rewards if self._single else description.joint_reward
        """``reward(s, a, s_next, r)`` writing this view's reward into ``r[0]``: the learner's, or the global one."""

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        """Start an episode; ``seed`` seeds the environment's generator."""
        super().reset(seed=seed)
        self._core.start(self.np_random)
        return self.observe(self._core.state), {}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Apply one joint action (an index, or one index per agent)."""
        choices = (int(action),) if self._single else tuple(np.asarray(action).reshape(-1).tolist())
        values = self._core.physical(choices)
        before, after = self._core.advance(values, self.np_random)
        self.reward_function(before, values, after, self._reward)
        succeeded, terminated, truncated = self._core.ended()
        return self.observe(after), float(self._reward[0]), terminated, truncated, {"success": succeeded}


class DecentralizedEnv(_SharedView, ParallelEnv):
    """The decentralized view: one agent per learner of the scheme, each with its declared state subset."""

    def __init__(
        self,
        description: EnvDescription,
        scheme: SchemeView | None = None,
        render_mode: str | None = None,
        max_cycles: int | None = None,
    ):
        self.description = description
        self.scheme = scheme or base_scheme(description)
        self.possible_agents = list(self.scheme.agents)
        self.agents: list[str] = []
        limit = description.max_steps if max_cycles is None else max_cycles
        self._core = _Core(description, self.scheme, limit, render_mode)
        self._rng = np.random.default_rng()
        self.render_mode = render_mode
        self.metadata = _metadata(description, self.scheme)
        self.state_space = description.box()
        self._rewards = np.zeros(len(self.possible_agents))
        self._observation_spaces = {a: description.box(v.observed) for a, v in self.scheme.agents.items()}
        self._observers = {a: Observer(description, v.observed) for a, v in self.scheme.agents.items()}
        self._action_spaces = {a: spaces.Discrete(len(v.table)) for a, v in self.scheme.agents.items()}

    def observation_space(self, agent: str) -> spaces.Box:
        """The agent's state subset as a Box (the same object every call)."""
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Discrete:
        """The agent's action table, by row (the same object every call)."""
        return self._action_spaces[agent]

    def _observe(self) -> dict[str, np.ndarray]:
        state = self._core.state
        return {a: self._observers[a](state) for a in self.agents}

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
        """Start an episode with every agent active."""
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self.agents = list(self.possible_agents)
        self._core.start(self._rng)
        return self._observe(), {agent: {} for agent in self.agents}

    def step(self, actions: dict[str, Any]) -> tuple[dict, dict, dict, dict, dict]:
        """Every agent acts in parallel with a row of its own action table."""
        values = self._core.physical(tuple(int(actions[a]) for a in self.possible_agents))
        before, after = self._core.advance(values, self._rng)
        self.scheme.rewards(before, values, after, self._rewards)
        succeeded, terminated, truncated = self._core.ended()
        observations = self._observe()
        agents = list(self.agents)
        if terminated or truncated:
            self.agents = []
        return (
            observations,
            {a: float(self._rewards[i]) for i, a in enumerate(self.possible_agents) if a in agents},
            {a: terminated for a in agents},
            {a: truncated for a in agents},
            {a: {"success": succeeded} for a in agents},
        )
