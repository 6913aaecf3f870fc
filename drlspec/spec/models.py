"""The complete spec: problem, stages 4.1–4.5, experiment and the variants it compares."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from drlspec.spec.common import Expression, Ident, Label, Number, Strict
from drlspec.spec.learning import Experiment, Model
from drlspec.spec.problem import Actions, Derived, Dynamics, Problem, Variable


class Goals(Strict):
    """Stage 4.2: the common goal and, optionally, each agent's individual goal."""

    common: Expression
    individual: dict[Ident, Expression] = {}


class Rewards(Strict):
    """Stage 4.3: a global reward and/or one individual reward per agent."""

    global_: Expression | None = Field(None, alias="global")
    individual: dict[Ident, Expression] = {}


class Agent(Strict):
    """Stage 4.4: what one agent controls and observes, and which reward and goal it pursues.

    ``actions`` is ``product`` (every combination of the controlled dimensions) or the name
    of an ``exclusive`` joint-action set. ``model`` holds per-agent overrides of the shared
    stage-4.5 model (same keys, partial).
    """

    controls: list[Ident] = Field(min_length=1)
    actions: Ident | Literal["product"] = "product"
    state: list[Ident] | Literal["joint"] = "joint"
    reward: Literal["global", "individual"] | None = None
    goal: Literal["common", "individual"] | None = None
    model: dict[str, Any] = {}
    description: str = ""


class Reference(Strict):
    """What the thesis reports for a variant, for side-by-side comparison."""

    table: str = ""
    value: Number | None = None
    note: str = ""


class Variant(Strict):
    """A compared scheme: a small override of the base spec.

    ``scheme: centralized`` derives the CRL counterpart (one agent over the joint action
    space, or over the named ``exclusive`` action set) instead of writing it by hand.
    """

    description: str = ""
    scheme: Literal["decentralized", "centralized"] = "decentralized"
    joint_actions: Ident | Literal["product"] = "product"
    reference: Reference = Reference()
    overrides: dict[str, Any] = {}


class Spec(Strict):
    """A DRL problem and its methodology, as one YAML document."""

    drlspec: Literal[1]
    problem: Problem
    parameters: dict[Ident, Number] = {}
    state: dict[Ident, Variable] = Field(min_length=1)
    derived: dict[Ident, Derived] = {}
    dynamics: Dynamics
    actions: Actions
    goals: Goals
    rewards: Rewards
    agents: dict[Ident, Agent] = Field(min_length=1)
    model: dict[str, Any]
    experiment: Experiment
    variants: dict[Label, Variant] = {}

    def agent_model(self, agent: str) -> Model:
        """The effective stage-4.5 model of ``agent``: shared model plus its overrides."""
        from drlspec.spec.merge import deep_merge

        return Model.model_validate(deep_merge(self.model, self.agents[agent].model))
