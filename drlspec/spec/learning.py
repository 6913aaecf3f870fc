"""Stage 4.5: each agent's single-RL model (algorithm, features, exploration, coordination, transfer)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from drlspec.spec.common import Expression, Ident, Number, PositiveInt, Probability, Strict


class RBFAxis(Strict):
    """Explicit Gaussian centres for one variable, with one shared or one width per centre."""

    centres: list[Number] = Field(min_length=1)
    widths: Annotated[float, Field(gt=0)] | list[Annotated[float, Field(gt=0)]]


class RBFFeatures(Strict):
    """Gaussian RBF grid: ``cores`` evenly spaced centres over each variable's range.

    Width ``half_spacing`` is the thesis's σ = ½·(max − min)/(cores − 1).
    """

    kind: Literal["rbf"]
    cores: dict[Ident, Annotated[int, Field(ge=2, le=1000)] | RBFAxis] = Field(min_length=1)
    width: Literal["half_spacing"] | Annotated[float, Field(gt=0)] = "half_spacing"
    cutoff: Annotated[float, Field(gt=0)] = 4.0
    """Only cores within this many widths of the state are evaluated (4: |ΔQ| ≤ 1.6e-3·max|w|)."""


class TabularFeatures(Strict):
    """A tabular grid: each variable is rounded to the nearest of ``cells`` nodes over its range."""

    kind: Literal["tabular"]
    cells: dict[Ident, Annotated[int, Field(ge=1, le=100000)]] = Field(min_length=1)


Features = Annotated[RBFFeatures | TabularFeatures, Field(discriminator="kind")]


class Schedule(Strict):
    """How an exploration quantity changes after every episode ``i`` of ``E``.

    ``multiplicative``: x ← rate·x; ``exponential``: x0·exp(−rate·i/E);
    ``five_percent``: x0·0.05^(rate·i/E) (reaches 5 % of x0 after E/rate episodes).
    """

    kind: Literal["constant", "multiplicative", "exponential", "five_percent"] = "constant"
    rate: Annotated[float, Field(ge=0)] = 1.0


class EpsilonGreedy(Strict):
    """ε-greedy action selection."""

    kind: Literal["epsilon_greedy"]
    epsilon: Number
    decay: Schedule = Schedule()
    ties: Literal["random", "first"] = "random"
    synchronized: bool = False


class Greedy(Strict):
    """Always the best-valued action (e.g. a fuzzy-Q agent whose exploration is built in)."""

    kind: Literal["greedy"]
    ties: Literal["random", "first"] = "random"
    synchronized: bool = False


class Softmax(Strict):
    """Boltzmann selection ``P(a) ∝ exp((Q_a − max Q)/(offset + τ))``.

    ``form: max_normalized`` divides the Q differences by max |Q| first (in-walk kicking).
    """

    kind: Literal["softmax"]
    temperature: Number
    offset: Annotated[float, Field(ge=0)] = 0.0
    form: Literal["plain", "max_normalized"] = "plain"
    decay: Schedule = Schedule()
    synchronized: bool = False
    first_action_epsilon: Schedule | None = None


Exploration = Annotated[EpsilonGreedy | Softmax | Greedy, Field(discriminator="kind")]


class Learning(Strict):
    """Learning parameters; ranges are checked by the validator so all findings come at once."""

    alpha: Number
    gamma: Number = 0.99
    lambda_: Number = Field(0.0, alias="lambda")
    traces: Literal["accumulating", "replacing", "none"] = "accumulating"
    trace_update: Literal["single", "results_era_double"] = "single"
    q_init: Number = 0.0
    bootstrap_terminal: bool = True


class NoCoordination(Strict):
    """DRL-Ind: agents learn independently."""

    kind: Literal["none"]


class Lenient(Strict):
    """DRL-Lenient (Eqs. 3.2–3.4): negative updates forgiven while temperatures are high.

    ``test`` picks the temperature the acceptance test uses (default: as the original code
    did, before the decay for RBF features and after it for tables); ``trace_on_reject``
    keeps the trace update of a rejected step; ``accept_all_negative`` is the Oct–Nov 2015
    clause that accepted an update whenever every agent's TD error was negative.
    """

    kind: Literal["lenient"]
    kappa: Number
    beta: Number
    test: Literal["pre_decay", "post_decay"] | None = None
    trace_on_reject: bool = True
    accept_all_negative: bool = False


class CooperativeAdaptation(Strict):
    """DRL-CAdec / DRL-CAinc (Eqs. 3.6–3.8): a shared, adaptive learning-rate factor.

    ``bias`` subtracts 1/N_m from each agent's probability (unequal action counts);
    ``probability_of`` says whose Boltzmann probability is used: the executed action or a
    separately sampled one (what the original ε-greedy code did, with ``temperature``).
    """

    kind: Literal["cadec", "cainc"]
    bias: bool = False
    probability_of: Literal["executed", "sampled"] = "executed"
    temperature: Annotated[float, Field(gt=0)] = 1.0
    offset: Number = 0.0
    clip: tuple[Number, Number] | None = None
    lag: Annotated[int, Field(ge=0, le=2)] = 1
    initial: Number = 1.0
    """The factor used before the first one is computed in an episode (ball-pushing used 0)."""


Coordination = Annotated[NoCoordination | Lenient | CooperativeAdaptation, Field(discriminator="kind")]


class ExpressionSource(Strict):
    """A source policy written as one expression per action dimension (e.g. a bang-bang rule)."""

    kind: Literal["expression"]
    actions: dict[Ident, Expression] = Field(min_length=1)


class LinearSource(Strict):
    """A linear controller ``u_m = offset_m + Σ_j K_mj · input_j`` clipped to the action range."""

    kind: Literal["linear"]
    inputs: list[Ident] = Field(min_length=1)
    gains: dict[Ident, list[Number]] = Field(min_length=1)
    offset: dict[Ident, Number] = {}


Source = Annotated[ExpressionSource | LinearSource, Field(discriminator="kind")]


class NoTransfer(Strict):
    """Learn from scratch."""

    kind: Literal["none"]


class Transfer(Strict):
    """DRL+CoSh (control sharing) or DRL+NeASh (nearby action sharing) from a source policy."""

    kind: Literal["cosh", "neash"]
    source: Source
    """The source policy; its actions are discretized to the agent's nearest action value."""
    probability: Probability = 1.0
    decay: Schedule = Schedule(kind="five_percent", rate=1.0)
    noise_scale: Annotated[float, Field(ge=0)] = 0.0
    """NeASh: actions are perturbed by Gaussian noise of σ = (max − min)/noise_scale (0: none)."""
    synchronized: bool = True


TransferModel = Annotated[NoTransfer | Transfer, Field(discriminator="kind")]


class Model(Strict):
    """One agent's complete single-RL model (stage 4.5)."""

    algorithm: Literal["sarsa_lambda", "sarsa", "q_learning", "fuzzy_q"]
    features: Features
    exploration: Exploration
    learning: Learning
    coordination: Coordination = NoCoordination(kind="none")
    transfer: TransferModel = NoTransfer(kind="none")


class PerformanceIndex(Strict):
    """How one episode is scored and what counts as better."""

    kind: Literal["return", "steps", "success_rate", "simulator"]
    name: str = "return"
    aggregate: Literal["mean_over_agents", "global"] = "mean_over_agents"
    higher_is_better: bool = True
    threshold: Number | None = None


class Experiment(Strict):
    """How a scheme is evaluated: independent runs of a number of episodes."""

    runs: PositiveInt = 25
    episodes: PositiveInt
    seed: Annotated[int, Field(ge=0)] = 0
    performance: PerformanceIndex
    final_window: Annotated[float, Field(gt=0, le=1)] = 0.1
    run_step_budget: Annotated[int, Field(ge=0)] = 0
