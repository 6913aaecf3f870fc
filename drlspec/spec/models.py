"""The complete spec: problem, stages 4.1–4.5, experiment and the variants it compares."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from drlspec.spec.common import Expression, FormatVersion, Ident, Label, Number, Strict
from drlspec.spec.learning import Experiment, Model
from drlspec.spec.problem import Actions, Derived, Dynamics, Problem, Variable


class Goals(Strict):
    """Stage 4.2: the common goal and, optionally, each agent's individual goal."""

    common: Expression
    """Stage 4.2: the condition under which the whole system has reached its goal (a boolean expression)."""
    individual: dict[Ident, Expression] = {}
    """Stage 4.2: per agent, the sub-goal the designer assigns it; together they should imply the common goal."""


class Rewards(Strict):
    """Stage 4.3: a global reward and/or one individual reward per agent."""

    global_: Expression | None = Field(None, alias="global")
    """Stage 4.3: the reward of the whole system, learned by agents with `reward: global` and by a centralized agent."""
    individual: dict[Ident, Expression] = {}
    """Stage 4.3: per agent, its own reward; an agent should observe or control every variable in it."""


class Agent(Strict):
    """Stage 4.4: what one agent controls and observes, and which reward and goal it pursues.

    ``actions`` is ``product`` (every combination of the controlled dimensions) or the name
    of an ``exclusive`` joint-action set. ``model`` holds per-agent overrides of the shared
    stage-4.5 model (same keys, partial). The run-level keys ``coordination``,
    ``exploration.synchronized`` and ``features.cutoff`` hold one value for every agent: an
    override that differs from the others is an error (rule ``model-run-level``).
    """

    controls: list[Ident] = Field(min_length=1)
    """The action dimensions (`actions.dimensions`) this agent chooses; each dimension has exactly one agent."""
    actions: Ident | Literal["product"] = "product"
    """`product`: every combination of the controlled dimensions' values; or the name of an `actions.exclusive` set
    this agent chooses from."""
    state: list[Ident] | Literal["joint"] = "joint"
    """What the agent observes: `joint` (every observable variable) or a list of state and derived names, its own
    state vector (stage 4.4)."""
    reward: Literal["global", "individual"] | None = None
    """The reward it learns from: `global` or `individual` (`rewards.individual.<agent>`); unset: the individual one
    if declared, else the global one."""
    goal: Literal["common", "individual"] | None = None
    """The goal it pursues: `common` or `individual` (`goals.individual.<agent>`); unset: the individual one if
    declared, else the common one."""
    model: dict[str, Any] = {}
    """This agent's overrides of the shared `model` (same keys, all optional), deep-merged over it."""
    description: str = ""
    """Free text for reports."""


class Reference(Strict):
    """What the thesis reports for a variant, for side-by-side comparison."""

    table: str = ""
    """The thesis table the value comes from (e.g. `5.3`)."""
    value: Number | None = None
    """The final performance the thesis reports for this scheme, in the units of `experiment.performance`."""
    note: str = ""
    """Caveats about the reference value."""


class Variant(Strict):
    """A compared scheme: a small override of the base spec.

    ``scheme: centralized`` derives the CRL counterpart (one agent over the joint action
    space, or over the named ``exclusive`` action set) instead of writing it by hand.
    """

    description: str = ""
    """What this scheme is, in one sentence (shown in reports)."""
    scheme: Literal["decentralized", "centralized"] = "decentralized"
    """`decentralized`: the base agents with the overrides; `centralized`: the derived CRL counterpart, one agent
    over every action dimension with the joint state, the global reward and the common goal."""
    joint_actions: Ident | Literal["product"] = "product"
    """For `scheme: centralized`: `product` (every combination of the dimensions' values) or the name of an
    `actions.exclusive` set."""
    reference: Reference = Reference()
    """What the thesis reports for this scheme, for side-by-side comparison."""
    overrides: dict[str, Any] = {}
    """Changes to the base spec for this scheme, deep-merged over it."""


class Spec(Strict):
    """A DRL problem and its methodology, as one YAML document."""

    drlspec: FormatVersion
    """Version of the spec format (1)."""
    problem: Problem
    """The task: name, time base, episode limits, reset distribution and terminal conditions."""
    parameters: dict[Ident, Number] = {}
    """Named constants, usable in every expression (e.g. `gravity: 0.0025`)."""
    state: dict[Ident, Variable] = Field(min_length=1)
    """The state variables by name, each with its range, unit and observability."""
    derived: dict[Ident, Derived] = {}
    """Quantities computed from the state after every step; agents may observe them like state variables."""
    dynamics: Dynamics
    """How the state changes in one step: `equations`, a `kinematic_chain` or a built-in `simulator`."""
    actions: Actions
    """Stage 4.1: the action space as named dimensions (Proposition 1)."""
    goals: Goals
    """Stage 4.2: the common goal and the agents' individual goals."""
    rewards: Rewards
    """Stage 4.3: the global reward and the agents' individual rewards."""
    agents: dict[Ident, Agent] = Field(min_length=1)
    """Stage 4.4: the learning agents by name: what each controls and observes, and its reward and goal."""
    model: dict[str, Any]
    """Stage 4.5: the single-RL model every agent starts from (algorithm, features, exploration, learning,
    coordination, transfer); `agents.<name>.model` overrides parts of it."""
    experiment: Experiment
    """How each scheme is evaluated: runs, episodes, seed and the performance index."""
    variants: dict[Label, Variant] = {}
    """The compared schemes under the thesis's names (e.g. `DRL-ObsF-CAdec`), each a small override of the base."""

    def agent_model(self, agent: str) -> Model:
        """The effective stage-4.5 model of ``agent``: shared model plus its overrides."""
        from drlspec.spec.merge import deep_merge

        return Model.model_validate(deep_merge(self.model, self.agents[agent].model))
