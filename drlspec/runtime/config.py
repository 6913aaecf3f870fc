"""Frozen run configuration: plain floats, ints, strings and numpy arrays (no pydantic).

A :class:`RunConfig` fully describes one run's learners; the kernel sees it only as packed
arrays (:mod:`drlspec.runtime.packing`).  Option names that select between thesis text and
original-code behaviour are listed in ``docs/fidelity.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np

from .features import DEFAULT_CUTOFF, RBFGrid, TabularGrid
from .protocols import LearnerSpec

if TYPE_CHECKING:
    from .transfer import TransferConfig

TraceKind = Literal["accumulating", "replacing", "none"]
TraceUpdate = Literal["single", "results_era_double"]
ScheduleKind = Literal["multiplicative", "exp", "pct5"]
CoordKind = Literal["ind", "cadec", "cainc", "lenient"]
"""The built-in coordination schemes (others plug in through :data:`.registry.COORDINATIONS`)."""


@dataclass(frozen=True)
class Schedule:
    """Decay of an exploration parameter per episode (docs/code-facts.md §2.2).

    ``multiplicative``: x0·rate^i; ``exp``: x0·exp(−rate·i/E); ``pct5``: x0·0.05^(rate·i/E).
    """

    x0: float
    kind: ScheduleKind = "multiplicative"
    rate: float = 1.0


@dataclass(frozen=True)
class Exploration:
    """ε-greedy or softmax exploration (docs/code-facts.md §2.3).

    For softmax, ``form`` is one of ``plain`` (÷(offset+T)), ``maxabs`` (shooting),
    ``lenient_rbf`` (÷(offset+scale·min_b T_b(s))), ``lenient_tabular``
    (×scale·(offset+1−min_b T(s,b))).  ``ties`` applies to greedy choices.
    ``first_action``: the first action of every episode is ε-greedy with ε on this schedule
    instead (dribbling, docs/code-facts.md §6.4); ``None``: the first action is chosen like the others.
    ``fixed_first``: the first executed action of every episode is this action index, whatever
    was chosen or proposed by an action source (kicking-facts fact 1); ``None``: no fixed action.
    """

    kind: Literal["egreedy", "softmax"]
    schedule: Schedule
    ties: Literal["random", "first"] = "random"
    form: Literal["plain", "maxabs", "lenient_rbf", "lenient_tabular"] = "plain"
    offset: float = 0.0
    scale: float = 1.0
    max_subtract: bool = True
    first_action: Schedule | None = None
    fixed_first: int | None = None


@dataclass(frozen=True, eq=False)
class FeatureTableConfig:
    """What every learner over features with an action table is given (SARSA, fuzzy Q).

    ``action_values`` is float64[n_actions, len(controls)]; row k holds the physical values
    written into the action vector at ``controls`` for action k; ``exploration`` chooses
    among the actions.  Construction normalises ``state_idx`` and ``controls`` to flat int64
    arrays and ``action_values`` to that shape.
    """

    features: RBFGrid | TabularGrid
    state_idx: np.ndarray
    action_values: np.ndarray
    controls: np.ndarray
    alpha: float
    gamma: float
    lam: float
    exploration: Exploration

    def __post_init__(self) -> None:
        sidx = np.asarray(self.state_idx, dtype=np.int64).ravel()
        ctrl = np.asarray(self.controls, dtype=np.int64).ravel()
        av = np.asarray(self.action_values, dtype=np.float64).reshape(-1, ctrl.size)
        if sidx.size != len(self.features.centres):
            raise ValueError("state_idx must select one state variable per feature dimension")
        object.__setattr__(self, "state_idx", sidx)
        object.__setattr__(self, "controls", ctrl)
        object.__setattr__(self, "action_values", av)

    @property
    def n_actions(self) -> int:
        """Number of discrete actions."""
        return int(self.action_values.shape[0])


@dataclass(frozen=True, eq=False)
class LearnerConfig(FeatureTableConfig):
    """One SARSA learner: features over ``state_idx``, an action table and its SARSA parameters.

    The learner writes row k of ``action_values`` at ``controls`` when it picks action k.
    ``trace="none"`` or ``lam=0`` gives SARSA(0).  ``q_init`` is the initial action value:
    every weight starts at it, so Q = Σφw/Σφ ≡ q_init (RBF and tabular alike).
    ``ramp_start``/``ramp_keep``: the per-episode learning-rate ramp — step k (1-based) of an
    episode learns with α·(1 − (1 − ramp_start)·ramp_keep^(k−1)); ``ramp_start = 1``: no ramp.
    """

    trace: TraceKind = "accumulating"
    trace_update: TraceUpdate = "single"
    q_init: float = 0.0
    ramp_start: float = 1.0
    ramp_keep: float = 0.5


@dataclass(frozen=True)
class Coordination:
    """Coordination between learners (docs/code-facts.md §3.5, §10.1, §10.2).

    CA (``cadec``/``cainc``): p_m = Boltzmann(T=``ca_temperature``, max-subtracted) probability
    at s' of a separately sampled action (``ca_prob="sampled"``) or of the executed action
    (``"executed"``), minus 1/N_m if ``ca_bias``; σ = min_m p_m; c = 1 − σ + offset (dec) or
    σ + offset (inc), clipped to [ca_clip_lo, ca_clip_hi]; transition t uses c(s_{t+1−lag});
    c = ``ca_start`` before any value exists in an episode.

    Lenient: temperatures per feature×action start at 1 per run; accept if δ > 0 or
    u > 1 − exp(−k·T); ``lenient_test="pre_decay"`` (RBF, as coded) or ``"post_decay"``
    (tabular, as coded); ``lenient_trace_on_reject`` keeps the (first) trace update on a
    rejected update; ``lenient_accept_all_negative`` adds the Oct–Nov 2015 clause.
    """

    kind: CoordKind | str = "ind"
    ca_temperature: float = 1.0 + 1e-5
    ca_offset: float = 1e-6
    ca_bias: bool = False
    ca_clip_lo: float = -np.inf
    ca_clip_hi: float = np.inf
    ca_start: float = 1.0
    ca_lag: int = 1
    ca_prob: Literal["sampled", "executed"] = "sampled"
    lenient_k: float = 1.0
    lenient_beta: float = 0.9
    lenient_test: Literal["pre_decay", "post_decay"] = "pre_decay"
    lenient_trace_on_reject: bool = True
    lenient_accept_all_negative: bool = False


@dataclass(frozen=True, eq=False)
class RunConfig:
    """Everything the kernel needs for one run besides the environment and the seed.

    ``run_step_budget`` > 0 enables the run-level abort (docs/code-facts.md §3.2): once the run's cumulative
    steps exceed it, the current and later episodes are recorded as ``max_steps`` steps and
    return ``abort_return`` (default −max_steps) for every agent.  ``trace_tol``: trace rows
    whose largest |e| falls below it are dropped (0 keeps every visited row).

    ``early_abort_after`` > 0 enables the early-abort rule (RL.break of the kicking code): from
    0-based episode ⌊early_abort_after·E⌋ on, while no earlier episode's last state passed the
    world's ``abort_unless``, every episode ends after ``early_abort_steps`` steps.  A world's
    ``update_gate(s, a, s_next)`` (:mod:`.episode_rules`) decides which steps update at all.

    ``learners`` are :class:`LearnerConfig` (the SARSA family, compiled) or any config
    registered in :data:`.registry.LEARNERS`; ``action_source`` names the action-selection
    source (:data:`.registry.SOURCES`; ``"own_policy"``: each learner executes its own choice);
    ``transfer`` is the source of knowledge of the ``"cosh"`` / ``"neash"`` sources (:mod:`.transfer`).
    """

    learners: tuple[LearnerConfig | LearnerSpec, ...]
    coordination: Coordination = field(default_factory=Coordination)
    max_steps: int = 5000
    run_step_budget: int = 0
    abort_return: float | None = None
    sync_exploration: bool = False
    rbf_cutoff: float = DEFAULT_CUTOFF
    trace_tol: float = 1e-12
    action_source: str = "own_policy"
    early_abort_after: float = 0.0
    early_abort_steps: int = 1
    transfer: TransferConfig | None = None

    def __post_init__(self) -> None:
        if not self.learners:
            raise ValueError("a run needs at least one learner")
        if self.max_steps < 1:
            raise ValueError(f"max_steps must be at least 1 (got {self.max_steps}): a 0-step episode learns nothing")
        if self.run_step_budget < 0:
            raise ValueError(f"run_step_budget must be 0 (off) or positive (got {self.run_step_budget})")
        if not 0.0 <= self.early_abort_after < 1.0 or self.early_abort_steps < 1:
            raise ValueError("early_abort_after must be in [0, 1) (0: off) and early_abort_steps at least 1")
        if not 0 <= self.coordination.ca_lag <= 2:
            raise ValueError(f"ca_lag must be 0, 1 or 2 (got {self.coordination.ca_lag})")

    @property
    def abort_value(self) -> float:
        """Return recorded for every agent in an aborted episode."""
        return -float(self.max_steps) if self.abort_return is None else self.abort_return

    @property
    def n_learners(self) -> int:
        """Number of learners (= reward slots the environment must write)."""
        return len(self.learners)
