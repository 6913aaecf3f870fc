"""Stage 4.5: each agent's single-RL model (algorithm, features, exploration, coordination, transfer)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from drlspec.spec.common import FROM_A_LIST, Ident, Number, PositiveInt, Schedule, Strict
from drlspec.spec.learning_rules import AlphaRamp, EarlyAbort, UpdateGate
from drlspec.spec.transfer import NoTransfer, TransferModel


class RBFAxis(Strict):
    """Explicit Gaussian centres for one variable, with one shared or one width per centre."""

    centres: list[Number] = Field(min_length=1)
    """Positions of the Gaussian centres along this variable."""
    widths: Annotated[float, Field(gt=0)] | list[Annotated[float, Field(gt=0)]]
    """One width for every centre, or one width per centre."""


class RBFFeatures(Strict):
    """Gaussian RBF grid: ``cores`` evenly spaced centres over each variable's range.

    Width ``half_spacing`` is the thesis's σ = ½·(max − min)/(cores − 1).
    """

    kind: Literal["rbf"]
    """Normalized Gaussian radial basis features."""
    cores: dict[Ident, Annotated[int, Field(ge=2, le=1000)] | RBFAxis] = Field(min_length=1)
    """Per observed variable: how many evenly spaced centres cover its range (2–1000), or explicit centres."""
    width: Literal["half_spacing"] | Annotated[float, Field(gt=0)] = "half_spacing"
    """Gaussian width: `half_spacing` (σ = ½·spacing of the centres) or a number."""
    cutoff: Annotated[float, Field(gt=0)] = 4.0
    """Only cores within this many widths of the state are evaluated (4: |ΔQ| ≤ 1.6e-3·max|w|)."""


class TabularFeatures(Strict):
    """A tabular grid: each variable is rounded to the nearest of ``cells`` nodes over its range."""

    kind: Literal["tabular"]
    """A tabular grid."""
    cells: dict[Ident, Annotated[int, Field(ge=1, le=100000)]] = Field(min_length=1)
    """Per observed variable: how many grid nodes cover its range."""


Features = Annotated[RBFFeatures | TabularFeatures, Field(discriminator="kind")]


class EpsilonGreedy(Strict):
    """ε-greedy action selection."""

    kind: Literal["epsilon_greedy"]
    """ε-greedy action selection."""
    epsilon: Number
    """Initial probability ε of a random action, in (0, 1]."""
    decay: Schedule = Schedule()
    """How ε changes after every episode (3DMC: multiplicative, rate 0.99)."""
    ties: Literal["random", "first"] = "random"
    """Among equally valued best actions: a `random` one or the `first`."""
    synchronized: bool = False
    """Run-level: one random number per step decides exploration for every agent."""
    first_action: dict[Ident, Number] | None = None
    """The action every episode starts with, by action dimension: each agent executes the values of the dimensions it
    controls, whatever it or a transfer source would choose (in-walk kicking); unset: chosen like any other."""


class Greedy(Strict):
    """Always the best-valued action (e.g. a fuzzy-Q agent whose exploration is built in)."""

    kind: Literal["greedy"]
    """Always the best-valued action."""
    ties: Literal["random", "first"] = "random"
    """Among equally valued best actions: a `random` one or the `first`."""
    synchronized: bool = False
    """Run-level: one random number per step decides exploration for every agent."""


class Softmax(Strict):
    """Boltzmann selection ``P(a) ∝ exp((Q_a − max Q)/(offset + τ))``.

    ``form: max_normalized`` divides the Q differences by max |Q| first (in-walk kicking);
    ``form: lenient`` (only with lenient coordination) lets the lenient temperatures drive the
    selection as the original code did: RBF ``exp(Q/(offset + min_b T_b(s)))``, tabular
    ``exp((Q − max Q)·κ·(offset + 1 − min_b T(s, b)))``. ``temperature`` then only switches
    the softmax on.
    """

    kind: Literal["softmax"]
    """Boltzmann (softmax) action selection."""
    temperature: Number
    """Initial temperature τ, > 0."""
    offset: Annotated[float, Field(ge=0)] = 0.0
    """Added to τ in the denominator, so the selection stays defined as τ decays."""
    form: Literal["plain", "max_normalized", "lenient"] = "plain"
    """`plain`, `max_normalized` (Q differences ÷ max|Q|) or `lenient` (the lenient temperatures drive it)."""
    decay: Schedule = Schedule()
    """How τ changes after every episode."""
    synchronized: bool = False
    """Run-level: one random number per step decides exploration for every agent."""
    first_action_epsilon: Schedule | None = None
    """If given, the first action of each episode is ε-greedy, ε following this schedule from ε = 1 (dribbling, facts
    §6.4)."""


Exploration = Annotated[EpsilonGreedy | Softmax | Greedy, Field(discriminator="kind")]


class Learning(Strict):
    """Learning parameters; ranges are checked by the validator so all findings come at once."""

    alpha: Number
    """Learning rate α, in (0, 1]."""
    gamma: Number = 0.99
    """Discount factor γ, in (0, 1]."""
    lambda_: Number = Field(0.0, alias="lambda")
    """Eligibility-trace decay λ, in [0, 1); 0 for `algorithm: sarsa`."""
    traces: Literal["accumulating", "replacing", "none"] = "accumulating"
    """`accumulating` (e ← γλe + φ), `replacing` (e ← 1 at the visited pair) or `none`."""
    trace_update: Literal["single", "results_era_double"] = "single"
    """`single`: one trace update per step; `results_era_double`: the decay-and-accumulate runs twice, as in the 2015
    code behind the thesis's 3DMC results (docs/code-facts.md §2.4)."""
    q_init: Number = 0.0
    """Initial action value: every weight starts at it, so every Q starts at it."""
    bootstrap_terminal: bool = True
    """Whether the update of the terminal step keeps γ·Q(s′, a′), as the original code did (docs/code-facts.md §9)."""
    update_gate: UpdateGate | None = None
    """Run-level: the steps that update (unset: every step); closed steps still choose a′ and move on."""
    alpha_ramp: AlphaRamp | None = None
    """A learning-rate ramp that restarts every episode (unset: the full α on every step)."""


class NoCoordination(Strict):
    """DRL-Ind: agents learn independently."""

    kind: Literal["none"]
    """Independent learners, DRL-Ind (thesis §3.4.1)."""


class Lenient(Strict):
    """DRL-Lenient (Eqs. 3.2–3.4): negative updates forgiven while temperatures are high.

    ``test`` picks the temperature the acceptance test uses (default: as the original code
    did, before the decay for RBF features and after it for tables); ``trace_on_reject``
    keeps the trace update of a rejected step; ``accept_all_negative`` is the Oct–Nov 2015
    clause that accepted an update whenever every agent's TD error was negative.
    """

    kind: Literal["lenient"]
    """Lenient learners, DRL-Lenient (thesis §3.4.2)."""
    kappa: Number
    """Lenience coefficient κ > 0: a negative update is applied with probability exp(−κ·τ)."""
    beta: Number
    """Lenience discount β in (0, 1): every visit decays the visited temperatures by β (Eqs. 3.3–3.4)."""
    test: Literal["pre_decay", "post_decay"] | None = None
    """Which temperature the acceptance test reads: `pre_decay` or `post_decay`; unset: as the original code."""
    trace_on_reject: bool = True
    """Whether a rejected update still updates the eligibility trace."""
    accept_all_negative: bool = False
    """Also accept an update whenever every agent's TD error is negative (Oct–Nov 2015 code)."""


class CooperativeAdaptation(Strict):
    """DRL-CAdec / DRL-CAinc (Eqs. 3.6–3.8): a shared, adaptive learning-rate factor.

    ``bias`` subtracts 1/N_m from each agent's probability (unequal action counts);
    ``probability_of`` says whose Boltzmann probability is used: the executed action or a
    separately sampled one (what the original ε-greedy code did, with ``temperature``).
    """

    kind: Literal["cadec", "cainc"]
    """`cadec`: ς = 1 − min over agents of P(a*) (Eq. 3.6); `cainc`: ς = min P(a*) (Eq. 3.7); thesis §3.4.3."""
    bias: bool = False
    """Subtract 1/N_m from agent m's probability (agents with unequal numbers of actions)."""
    probability_of: Literal["executed", "sampled"] = "executed"
    """Whose Boltzmann probability enters ς: the `executed` action's or a separately `sampled` one's."""
    temperature: Annotated[float, Field(gt=0)] = 1.0
    """Temperature of the Boltzmann distribution the probabilities are taken from (ε-greedy learners, or
    `sampled`); softmax learners' `executed` probability is that of their own softmax."""
    offset: Number = 0.0
    """Added to the factor ς."""
    clip: Annotated[tuple[Number, Number], FROM_A_LIST] | None = None
    """[low, high] the factor ς is clipped to; unset: no clipping."""
    lag: Annotated[int, Field(ge=0, le=2)] = 1
    """Transition t is updated with the factor computed at step t + 1 − lag."""
    initial: Number = 1.0
    """The factor used before the first one is computed in an episode (ball-pushing used 0)."""


Coordination = Annotated[NoCoordination | Lenient | CooperativeAdaptation, Field(discriminator="kind")]


class Model(Strict):
    """One agent's complete single-RL model (stage 4.5)."""

    algorithm: Literal["sarsa_lambda", "sarsa", "q_learning", "fuzzy_q"]
    """`sarsa_lambda` (SARSA with eligibility traces), `sarsa` (one-step), `q_learning` or `fuzzy_q` (the fuzzy-Q
    agent of DRL-Hybrid)."""
    features: Features
    """How the agent's state is encoded: `rbf` or `tabular`."""
    exploration: Exploration
    """How the agent selects actions: `epsilon_greedy`, `softmax` or `greedy`."""
    learning: Learning
    """Learning rate, discount, traces and initial values."""
    coordination: Coordination = NoCoordination(kind="none")
    """Run-level coordination between agents: `none` (DRL-Ind), `lenient`, `cadec` or `cainc`."""
    transfer: TransferModel = NoTransfer(kind="none")
    """Knowledge transfer from a source policy: `none`, `cosh` or `neash` (thesis ch. 6)."""


class PerformanceIndex(Strict):
    """How one episode is scored and what counts as better."""

    kind: Literal["return", "steps", "success_rate", "simulator"]
    """`return` (sum of rewards), `steps` (episode length), `success_rate` or `simulator` (computed by the
    simulator)."""
    name: str = ""
    """Column and axis label of the index; empty means the kind's name (``steps``, ``return``, …)."""
    aggregate: Literal["mean_over_agents", "global"] = "mean_over_agents"
    """`mean_over_agents`: the mean of the agents' returns (thesis §5.2.3); `global`: one return for the system (the
    first agent's, equal for all under a global reward)."""
    higher_is_better: bool = True
    """Whether a larger index is better (`false` for step counts)."""
    threshold: Number | None = None
    """A level of the index: reports give the first episode that reaches it (e.g. −400 for the 3DMC)."""
    curve_window: PositiveInt | None = None
    """Each run's curve (plots, time to threshold) is the mean of the trailing window of this many episodes, the
    cumulative mean before a full window (kicking: 201); unset: the per-episode values."""
    threshold_strict: bool = False
    """`true`: the threshold is reached only beyond it (> when higher is better), not at it."""
    threshold_count: PositiveInt = 1
    """The mean curve's time to threshold counts only if at least this many episodes reach it (kicking: 2)."""


class Experiment(Strict):
    """How a scheme is evaluated: independent runs of a number of episodes."""

    runs: PositiveInt = 25
    """Independent runs per scheme."""
    episodes: PositiveInt
    """Episodes per run."""
    seed: Annotated[int, Field(ge=0)] = 0
    """Experiment seed; every run's random streams derive from it, so a seed gives one result."""
    performance: PerformanceIndex
    """How an episode is scored and what counts as better."""
    final_window: Annotated[float, Field(gt=0, le=1)] = 0.1
    """Fraction of the last episodes averaged into the final performance (0.1: the last 10 %)."""
    early_abort: EarlyAbort | None = None
    """A run that gives up: past a fraction of its episodes, without success so far, episodes are cut short."""
    run_step_budget: Annotated[int, Field(ge=0)] = 0
    """Run-level abort: once a run has taken more steps in total, the current and later episodes are recorded as
    `max_steps` steps with return −max_steps (0: no budget; docs/code-facts.md §3.2)."""
