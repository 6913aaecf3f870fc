"""Fuzzy Q-learning, the v_x agent of DRL-Hybrid, as the original code runs it (docs/code-facts.md §5).

Rules are the learner's features; a rule's membership at s is its normalised activation
μ_i = φ_i(s)/Σφ(s).  Rule i holds one value q_{i,a} per action.  Per step, with the
memberships of the state *before* the transition and the global value Q_v of the previous
step (the one-step misalignment of the code, kept because the stored results depend on it):

* V = Σ_i μ_i max_a q_{i,a};  δ = r + γV − Q_v;
* greedy traces: e_{i,a*_i} += μ_i with a*_i = argmax_a q_{i,a} (not the executed action);
  Q ← Q + c·α·δ·e;  e ← λe (no γ);
* the next global action: every rule's a_i = argmax_a q_{i,a} (or, with probability ε, one
  uniform random index per rule: the later code's ε option), executed at the next step as
  the blend U = Σ_i μ_i·values[a_i], and Q_v = Σ_i μ_i q_{i,a_i}.

Each episode starts with the first action's values (v_x = 0) and Q_v = 0.  Ties take the
first best action, as MATLAB's ``max`` does.  ``greedy_test`` is the thesis's test mode: no
learning, U = Σ_i μ_i(s)·values[argmax_a q_{i,a}] at the current state.

The learner is a :class:`~drlspec.runtime.protocols.CommandingLearner`: the reference loop
executes its ``command`` (the blend), not a row of its action table.  The per-step vector
work runs in small compiled helpers; the learner runs on the reference loop's Python path.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._jit import hot
from ..config import Exploration, FeatureTableConfig, RunConfig, Schedule
from ..encoding import ActiveSet
from ..registry import LEARNERS
from ._table import FeatureTableLearner

GREEDY = Exploration("egreedy", Schedule(0.0), ties="first")
"""The exploration of the thesis's fuzzy agent: always the greedy rule actions."""


@dataclass(frozen=True, eq=False)
class FuzzyQConfig(FeatureTableConfig):
    """One fuzzy Q-learner: rules over ``state_idx``, an action table and its parameters.

    The executed values are the membership-weighted blend of the rules' chosen rows of
    ``action_values`` (one action per rule: ``n_actions`` is per rule).  ``exploration`` must be
    ε-greedy (``Schedule(0.0)``: greedy, as the thesis runs it) with first-index ties.
    ``q_init`` is every rule value's start.
    """

    exploration: Exploration = field(default=GREEDY)
    q_init: float = 0.0
    greedy_test: bool = False


@hot
def _first_best(q, i):
    """argmax_a q[i, a], the first on ties."""
    best = 0
    for a in range(1, q.shape[1]):
        if q[i, a] > q[i, best]:
            best = a
    return best


@hot
def rule_value(q, idx, phi, n, total):
    """V = Σ μ_i max_a q_{i,a} over the active rules (μ_i = φ_i/Σφ)."""
    v = 0.0
    for j in range(n):
        i = idx[0, j]
        v += phi[0, j] * q[i, _first_best(q, i)]
    return v / total


@hot
def global_values(q, idx, phi, n, total, out):
    """out[a] = Σ μ_i q_{i,a}: the value of every rule taking action a."""
    out[:] = 0.0
    for j in range(n):
        for a in range(q.shape[1]):
            out[a] += phi[0, j] * q[idx[0, j], a]
    for a in range(q.shape[1]):
        out[a] /= total


@hot
def learn_step(q, traces, idx, phi, n, total, step, lam):
    """Greedy traces e_{i,a*_i} += μ_i, then Q ← Q + step·e and e ← λe."""
    for j in range(n):
        i = idx[0, j]
        traces[i, _first_best(q, i)] += phi[0, j] / total
    n_rules, n_actions = q.shape
    for i in range(n_rules):
        for a in range(n_actions):
            q[i, a] += step * traces[i, a]
            traces[i, a] *= lam


@hot
def blend(q, idx, phi, n, total, values, explore, random_actions, out):
    """Write U = Σ μ_i values[a_i] into ``out``; return Q_v = Σ μ_i q_{i,a_i}.

    a_i is rule i's greedy action, or ``random_actions[i]`` when ``explore``.
    """
    out[:] = 0.0
    q_v = 0.0
    for j in range(n):
        i = idx[0, j]
        a = random_actions[i] if explore else _first_best(q, i)
        mu = phi[0, j] / total
        for c in range(out.shape[0]):
            out[c] += mu * values[a, c]
        q_v += mu * q[i, a]
    return q_v


class FuzzyQLearner(FeatureTableLearner[FuzzyQConfig]):
    """Fuzzy Q(λ) with greedy traces; rule values ``q`` (n_rules × n_actions) are its policy."""

    def __init__(self, config: FuzzyQConfig, run: RunConfig) -> None:
        _check_supported(config, run)
        super().__init__(config, run)
        self.n_rules = self.n_features
        self.q = np.full((self.n_rules, self.n_actions), float(config.q_init))
        self.traces = np.zeros((self.n_rules, self.n_actions))
        self._command = self.action_table[0].copy()
        self._q_v = 0.0
        self._explore = False
        self._random_actions = np.zeros(self.n_rules, np.int64)

    def start_episode(self) -> None:
        """Zero the traces; the first step executes the first action with Q_v = 0 (as coded)."""
        self.traces[:] = 0.0
        self._command = self.action_table[0].copy()
        self._q_v = 0.0

    def final_values(self) -> np.ndarray:
        """float64[n_rules, n_actions]: the rule values (its policy) at the end of a run."""
        return self.q.copy()

    def load_values(self, values: np.ndarray) -> None:
        """Replace the rule values by ``values`` (a stored policy)."""
        self.q[:] = np.asarray(values, dtype=np.float64).reshape(self.q.shape)

    def action_values(self, obs: ActiveSet) -> np.ndarray:
        """Q(s, a) = Σ μ_i q_{i,a}: the value of every rule choosing a (for coordination and sources)."""
        out = np.zeros(self.n_actions)
        global_values(self.q, obs.idx, obs.phi, obs.n, obs.total, out)
        return out

    def act(self, q: np.ndarray, x: float, u: float, tmin: float, rng: np.random.Generator) -> int:
        """Decide whether the next blend explores (u < ε: one random action per rule, drawn now).

        Returns the greedy index of the global values ``q``; the executed action is the
        blend of :meth:`command`, which the next :meth:`update` computes.
        """
        self._explore = u < x
        if self._explore:
            self._random_actions[:] = rng.integers(self.n_actions, size=self.n_rules)
        return int(np.argmax(q))

    def follow(self, obs: ActiveSet, action: int) -> None:
        """A transfer source chose ``action``: execute its row next, with Q_v = Q(obs, action) (not the blend)."""
        self._command = self.action_table[action].copy()
        self._q_v = float(self.action_values(obs)[action])

    def td_error(self, reward: float, obs: ActiveSet, action: int, q_next: np.ndarray, next_action: int) -> float:
        """δ = r + γ V(s) − Q_v with s the pre-transition state and Q_v the previous step's (as coded)."""
        v = rule_value(self.q, obs.idx, obs.phi, obs.n, obs.total)
        return reward + self.config.gamma * v - self._q_v

    def update(self, obs: ActiveSet, action: int, delta: float, factor: float, accepted: bool) -> None:
        """Greedy-trace step c·α·δ (0 if rejected), then the blend executed at the next step."""
        if self.config.greedy_test:
            return
        step = factor * self.config.alpha * delta if accepted else 0.0
        learn_step(self.q, self.traces, obs.idx, obs.phi, obs.n, obs.total, step, self.config.lam)
        self._command = np.zeros(self.controls.size)
        args = (self.action_table, self._explore, self._random_actions, self._command)
        self._q_v = blend(self.q, obs.idx, obs.phi, obs.n, obs.total, *args)

    def command(self, obs: ActiveSet, action: int) -> np.ndarray:
        """The values executed at ``obs``: the last update's blend, or in a test the greedy blend of ``obs``."""
        if not self.config.greedy_test:
            return self._command
        out = np.zeros(self.controls.size)
        blend(self.q, obs.idx, obs.phi, obs.n, obs.total, self.action_table, False, self._random_actions, out)
        return out


def _check_supported(config: FuzzyQConfig, run: RunConfig) -> None:
    """Refuse what the fuzzy learner does not implement (rather than ignore it)."""
    ex = config.exploration
    if ex.kind != "egreedy" or ex.ties != "first":
        raise ValueError(
            "the fuzzy Q-learner explores ε-greedily with first-index ties (as coded); "
            f"got {ex.kind} exploration with {ex.ties} ties"
        )
    if run.coordination.kind != "ind":
        raise ValueError(
            f"a fuzzy Q-learner learns independently (DRL-Hybrid); got coordination {run.coordination.kind!r}"
        )


LEARNERS.register(FuzzyQConfig, FuzzyQLearner)
