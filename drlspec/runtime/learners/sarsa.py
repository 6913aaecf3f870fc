"""The SARSA(λ) family as a Python :class:`~drlspec.runtime.protocols.Learner` (docs/code-facts.md §2, §9).

Same arithmetic as the compiled kernel — it calls the kernel's own helpers for Q over the
active set, lazy traces, exploration and schedules — so the reference loop and the kernel
agree bit for bit.  Options (:class:`~drlspec.runtime.config.LearnerConfig`): accumulating /
replacing / no traces, the results-era double trace update, ε-greedy or softmax forms with
a schedule, random or first-index ties, the initial value ``q_init``.
"""

from __future__ import annotations

import numpy as np

from ..codes import SCHED, SMFORM, TIES, TRACE, TRACE_NONE
from ..config import LearnerConfig, RunConfig
from ..encoding import ActiveSet
from ..policy import egreedy, sample, schedule_value, softmax_probs
from ..registry import LEARNERS
from ..traces import clear_traces, lazy_q_single, lazy_q_values, trace_step
from ..updates import no_trace_update, trace_constants
from ._table import FeatureTableLearner


class SarsaLearner(FeatureTableLearner[LearnerConfig]):
    """SARSA(λ) over RBF or tabular features; weights start at ``q_init``."""

    def __init__(self, config: LearnerConfig, run: RunConfig) -> None:
        super().__init__(config, run)
        self.trace_mode = TRACE_NONE if config.lam == 0.0 else TRACE[config.trace]
        self.trace_on_reject = run.coordination.lenient_trace_on_reject
        self.trace_tol = run.trace_tol
        size = self.n_features * self.n_actions
        self.weights = np.full(size, config.q_init)
        self.traces = np.zeros(size)
        self._g_last = np.zeros(self.n_features)
        self._scale = np.array([[1.0, 0.0]])  # trace scale σ and accumulated step G (lazy traces)
        self._rows = np.zeros(self.n_features, np.int64)
        self._in_list = np.zeros(self.n_features, np.uint8)
        self._n_rows = 0
        self._probs = np.zeros(self.n_actions)

    @property
    def _lazy(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Weights, traces and per-row update stamps: the first arguments of the trace helpers."""
        return self.weights, self.traces, self._g_last

    def start_episode(self) -> None:
        """Apply pending weight changes and zero the eligibility traces."""
        clear_traces(*self._lazy, self._scale, 0, 0, 0, self.n_actions, self._rows, self._in_list, self._n_rows)
        self._n_rows = 0

    def final_values(self) -> np.ndarray:
        """float64[n_features, n_actions]: the weights with every pending change applied (end of a run)."""
        self.start_episode()
        return self.weights.reshape(self.n_features, self.n_actions).copy()

    def load_values(self, values: np.ndarray) -> None:
        """Replace the weights by ``values`` (a stored policy); traces start from zero."""
        self.start_episode()
        self.weights[:] = np.asarray(values, dtype=np.float64).reshape(-1)

    def action_values(self, obs: ActiveSet) -> np.ndarray:
        """Q(s, ·) = Σφw / Σφ over the active set."""
        q = np.zeros((1, self.n_actions))
        lazy_q_values(*self._lazy, self._scale[0, 1], 0, 0, self.n_actions, obs.idx, obs.phi, 0, obs.n, obs.total, q, 0)
        return q[0]

    def q_value(self, obs: ActiveSet, action: int) -> float:
        """Q(s, a)."""
        return float(
            lazy_q_single(
                *self._lazy, self._scale[0, 1], 0, 0, self.n_actions, action, obs.idx, obs.phi, 0, obs.n, obs.total
            )
        )

    def first_action_value(self, episode: int, episodes: int) -> float | None:
        """ε of the episode's first action under the first-action schedule (``None``: none)."""
        sch = self.config.exploration.first_action
        return None if sch is None else float(schedule_value(SCHED[sch.kind], sch.x0, sch.rate, episode, episodes))

    def act_first(self, q: np.ndarray, eps: float, u: float, rng: np.random.Generator) -> int:
        """The episode's first action: ε-greedy with ``eps`` and test number ``u``."""
        return int(egreedy(q[None], 0, self.n_actions, eps, u, TIES[self.config.exploration.ties], rng))

    def act(self, q: np.ndarray, x: float, u: float, tmin: float, rng: np.random.Generator) -> int:
        """ε-greedy (test number ``u``, ties as configured) or softmax sampled with ``u``."""
        ex = self.config.exploration
        if ex.kind == "egreedy":
            return int(egreedy(q[None], 0, self.n_actions, x, u, TIES[ex.ties], rng))
        softmax_probs(
            q[None], 0, self.n_actions, SMFORM[ex.form], x, ex.offset, ex.scale, tmin, ex.max_subtract, self._probs
        )
        return int(sample(self._probs, self.n_actions, u))

    def selection_probabilities(self) -> np.ndarray | None:
        """The softmax probabilities of this learner's latest choice (``None`` for ε-greedy).

        The loop calls it after the choice at s', so CA reads the executed action's probability.
        """
        return self._probs if self.config.exploration.kind == "softmax" else None

    def td_error(self, reward: float, obs: ActiveSet, action: int, q_next: np.ndarray, next_action: int) -> float:
        """δ = r + γ Q(s', a') − Q(s, a) (bootstrapping also on the terminal step, as coded)."""
        return reward + self.config.gamma * q_next[next_action] - self.q_value(obs, action)

    def update(self, obs: ActiveSet, action: int, delta: float, factor: float, accepted: bool) -> None:
        """Trace line and weight step c·α·δ (0 on a rejected update)."""
        step = factor * self.config.alpha * delta if accepted else 0.0
        if self.trace_mode == TRACE_NONE:
            if accepted:
                no_trace_update(self.weights, 0, self.n_actions, action, obs.idx, obs.phi, 0, obs.n, step)
            return
        double = self.config.trace_update == "results_era_double"
        gl = self.config.gamma * self.config.lam
        decay, gain, run = trace_constants(self.trace_mode, double, gl, accepted, self.trace_on_reject)
        if run:
            self._n_rows = trace_step(
                *self._lazy,
                self._scale,
                0,
                0,
                0,
                self.n_actions,
                action,
                obs.idx,
                obs.phi,
                0,
                obs.n,
                self._rows,
                self._in_list,
                self._n_rows,
                self.trace_mode,
                decay,
                gain,
                step,
                self.trace_tol,
            )


LEARNERS.register(LearnerConfig, SarsaLearner)
