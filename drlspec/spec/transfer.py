"""Knowledge transfer in a spec (thesis ch. 6): the source policy and how CoSh/NeASh share its actions."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from drlspec.spec.common import Expression, Ident, Number, Probability, Schedule, Strict


class ExpressionSource(Strict):
    """A source policy written as one expression per action dimension (e.g. a bang-bang rule)."""

    kind: Literal["expression"]
    """A source policy written as expressions."""
    actions: dict[Ident, Expression] = Field(min_length=1)
    """Per action dimension, the expression of the source's action."""


class LinearSource(Strict):
    """A linear controller ``u_m = offset_m + Σ_j K_mj · input_j`` clipped to the action range."""

    kind: Literal["linear"]
    """A linear controller."""
    inputs: list[Ident] = Field(min_length=1)
    """The variables the controller reads, in the order of the gains."""
    gains: dict[Ident, list[Number]] = Field(min_length=1)
    """Per action dimension, one gain per input."""
    offset: dict[Ident, Number] = {}
    """Per action dimension, the constant term (default 0)."""


class PolicySource(Strict):
    """A previously learned policy: the greedy actions of a saved run (`runs/run_NNN.policy.npz`)."""

    kind: Literal["policy"]
    """A saved run's greedy policy."""
    path: str = Field(min_length=1)
    """The saved policy file, relative to the spec's folder."""


Source = Annotated[ExpressionSource | LinearSource | PolicySource, Field(discriminator="kind")]


class NoTransfer(Strict):
    """Learn from scratch."""

    kind: Literal["none"]
    """No knowledge transfer."""


class IndexNoise(Strict):
    """NeASh in action-index space (the dribbling code of 2015, docs/code-facts.md §10.3).

    With the agent's source action index a_sh and greedy index a_g (0-based, N actions):
    a_src = clip(round(a_sh + source·n·(1 − p)), 0, N − 1) and
    a_tgt = clip(round(a_g + target·n′·ε), 0, N − 1), n and n′ two independent N(0, 1) draws,
    ε = ``epsilon`` decayed on ``epsilon_decay`` (the code's exploration rate of the episode).
    """

    source: Annotated[float, Field(ge=0)] = 2.0
    """Standard deviation of the source proposal, in action-index steps, before the factor 1 − p."""
    target: Annotated[float, Field(ge=0)] = 1.0
    """Standard deviation of the target proposal, in action-index steps, before the factor ε."""
    epsilon: Probability = 1.0
    """ε of the first episode (the code's ε0)."""
    epsilon_decay: Schedule
    """How ε changes after every episode (the code decays ε and p on one schedule)."""
    ties: Literal["first", "random"] = "first"
    """Among equally valued best actions the greedy index is the `first` (the code's max) or a `random` one."""


class Transfer(Strict):
    """DRL+CoSh (control sharing) or DRL+NeASh (nearby action sharing) from a source policy."""

    kind: Literal["cosh", "neash"]
    """`cosh`: control sharing (thesis §6.3.1); `neash`: nearby action sharing (§6.3.2)."""
    source: Source
    """The source policy; its actions are discretized to the agent's nearest action value."""
    probability: Probability = 1.0
    """Initial probability p that the source's action is executed."""
    decay: Schedule = Schedule(kind="five_percent", rate=1.0)
    """How p changes after every episode."""
    noise_scale: Annotated[float, Field(ge=0)] = 0.0
    """NeASh: ϱ; actions are perturbed by noise of scale (max − min)/noise_scale (0: none)."""
    noise: Literal["gaussian", "triangular"] = "gaussian"
    """NeASh: `gaussian` (σ = (max − min)/ϱ) or `triangular` (support width (max − min)/ϱ), weighted by 1 − p
    around the source's action and by p around the greedy action."""
    space: Literal["velocity", "index"] = "velocity"
    """NeASh: perturb physical actions by (max − min)/ϱ (`velocity`, the later code) or action indices by
    `index_noise` (`index`, the 2015 dribbling code)."""
    index_noise: IndexNoise | None = None
    """NeASh with `space: index`: the index steps of both proposals and the ε that scales the target's."""
    synchronized: bool = True
    """One random number per step decides for every agent whether the source acts (NeASh: and one noise draw);
    `false`: each agent draws its own."""
    clip_inputs: bool = True
    """The source reads its inputs clipped to their declared ranges (the observation the learners' grids see)."""


TransferModel = Annotated[NoTransfer | Transfer, Field(discriminator="kind")]
