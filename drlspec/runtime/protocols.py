"""The runtime's pieces as named protocols: world, learner, coordination, action source.

A run is a world (:class:`World`), one learner per agent (:class:`Learner`, built from a
config satisfying :class:`LearnerSpec`), a coordination scheme (:class:`CoordinationScheme`)
and an action-selection source (:class:`ActionSource`); a learner that executes a value it
computes rather than a row of its action table is a :class:`CommandingLearner`.  The plain-Python loop of
:mod:`.reference` runs any such combination; the compiled kernel runs the combinations that
all have a compiled form (:func:`drlspec.runtime.api.has_compiled_form`).  New pieces are
one module each plus a registration in :mod:`.registry`.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class World(Protocol):
    """An environment over float64 arrays; a generated env/scheme module is one.

    Functions write their results into the arrays they are given (``s``, ``s_next``, ``r``);
    ``rng`` is the run's ``numpy.random.Generator`` (the only randomness a world may use).
    """

    N_STATE: int
    N_AGENTS: int
    N_ACTION_DIMS: int

    def reset(self, s: np.ndarray, rng: np.random.Generator) -> None:
        """Write an initial state into ``s``."""

    def step(self, s: np.ndarray, a: np.ndarray, rng: np.random.Generator, s_next: np.ndarray) -> None:
        """Write the successor of ``s`` under the physical action vector ``a`` into ``s_next``."""

    def rewards(self, s: np.ndarray, a: np.ndarray, s_next: np.ndarray, r: np.ndarray) -> None:
        """Write one reward per agent into ``r``."""

    def success(self, s_next: np.ndarray) -> bool:
        """True if ``s_next`` is a goal state."""

    def failure(self, s_next: np.ndarray) -> bool:
        """True if ``s_next`` ends the episode as a failure."""


class LearnerSpec(Protocol):
    """The configuration side of a learner: what it controls and with which action table."""

    @property
    def controls(self) -> np.ndarray:
        """int64[k]: entries of the physical action vector this learner writes."""

    @property
    def action_values(self) -> np.ndarray:
        """float64[n_actions, k]: row a holds the values written for action a."""

    @property
    def n_actions(self) -> int:
        """Number of discrete actions."""


class Learner(Protocol):
    """One agent's learner; its arrays (weights, traces, …) are its state.

    An observation is whatever :meth:`observe` returns (for feature learners the active set
    of φ(s)); the loop only hands it back to the same learner or to the coordination scheme.
    """

    controls: np.ndarray
    action_table: np.ndarray
    n_actions: int

    def start_episode(self) -> None:
        """Reset per-episode state (eligibility traces)."""

    def observe(self, s: np.ndarray) -> Any:
        """This learner's observation of the full state ``s``."""

    def action_values(self, obs: Any) -> np.ndarray:
        """float64[n_actions]: Q(s, ·) at an observation."""

    def exploration_value(self, episode: int, episodes: int) -> float:
        """The decayed exploration parameter (ε or temperature) of 0-based ``episode``."""

    def act(self, q: np.ndarray, x: float, u: float, tmin: float, rng: np.random.Generator) -> int:
        """Pick an action from ``q`` with exploration ``x`` and test number ``u``.

        ``tmin`` is the coordination's temperature of the state (lenient softmax forms).
        """

    def td_error(self, reward: float, obs: Any, action: int, q_next: np.ndarray, next_action: int) -> float:
        """The TD error δ of the transition (obs, action) → reward, q_next, next_action."""

    def update(self, obs: Any, action: int, delta: float, factor: float, accepted: bool) -> None:
        """Learn from δ scaled by the coordination ``factor``; ``accepted`` False: rejected."""


@runtime_checkable
class CommandingLearner(Learner, Protocol):
    """A learner whose executed action is a physical value it computes, not a row of its table.

    The fuzzy Q-learner of DRL-Hybrid executes a membership-weighted blend of its rules'
    actions.  The loop writes ``command(obs, action)`` at the learner's controls instead of
    ``action_table[action]``; ``action`` is still the index the learner's :meth:`act` returned.
    """

    def command(self, obs: Any, action: int) -> np.ndarray:
        """float64[len(controls)]: the values written at the controls at observation ``obs``."""


class CoordinationScheme(Protocol):
    """How learners coordinate: a per-transition factor (CA) and acceptance (lenient)."""

    def start_episode(self) -> None:
        """Reset per-episode state (the CA factor's history)."""

    def min_temperature(self, m: int, obs: Any) -> float:
        """Temperature of learner m's state for lenient softmax forms (1 without lenience)."""

    def factor(self, q_next: list[np.ndarray], next_actions: list[int], rng: np.random.Generator) -> float:
        """The factor c multiplying every learner's step α·δ for this transition."""

    def accept(
        self, observations: list[Any], actions: list[int], deltas: list[float], rng: np.random.Generator
    ) -> list[bool]:
        """Whether each learner applies its update (lenience); may update its own tables."""


class ActionSource(Protocol):
    """The hook at action selection: it may replace or propose the agents' actions.

    Called after the learners have chosen (``proposed``) with their Q values; returns the
    actions executed and learnt from.  Knowledge transfer (CoSh, NeASh) plugs in here.  Optional:
    ``start_episode(episode, episodes)`` (called before each episode, e.g. to decay p) and
    ``replaced`` (per agent, whether the last selection replaced its choice; a commanding learner
    then executes that action's row through its ``follow(obs, action)``).
    """

    def select(
        self, s: np.ndarray, proposed: list[int], q_values: list[np.ndarray], rng: np.random.Generator
    ) -> list[int]:
        """The actions to execute at state ``s``."""
