"""The problem half of a spec: state, parameters, dynamics, episodes and the action space (stage 4.1)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import AfterValidator, Field, model_validator

from drlspec.spec.common import Expression, Ident, Number, PositiveInt, Range, Strict


class Variable(Strict):
    """A state variable: its unit, its nominal range and whether agents can observe it.

    The range spans the features (RBF centres, table cells) and the observation space; it
    is not a clipping bound — dynamics clip explicitly where the problem does.
    """

    range: Range
    unit: str = ""
    observable: bool = True
    description: str = ""


class Derived(Strict):
    """A quantity computed from the state after every step (e.g. a distance or a sign)."""

    expr: Expression
    range: Range
    unit: str = ""
    observable: bool = True
    description: str = ""


def _single_assignment(step: dict[str, str]) -> dict[str, str]:
    if len(step) != 1:
        raise ValueError(f"each update step assigns exactly one name (got {len(step)})")
    return step


Assignment = Annotated[dict[Ident, Expression], AfterValidator(_single_assignment)]


class EquationsDynamics(Strict):
    """Per-step update equations, evaluated top to bottom; each step sees earlier results.

    A target that is not a state variable is a local intermediate of the step.
    """

    kind: Literal["equations"]
    update: list[Assignment] = Field(min_length=1)


class DHJoint(Strict):
    """One Denavit–Hartenberg row ``A = Rz(theta)·Tz(d)·Tx(a)·Rx(alpha)``.

    The joint variable (a state variable of the same name) replaces ``theta`` for a
    revolute joint and ``d`` for a prismatic one; the other entries are constants.
    """

    variable: Ident | None = None
    type: Literal["revolute", "prismatic", "fixed"] = "revolute"
    theta: Number = 0.0
    d: Number = 0.0
    a: Number = 0.0
    alpha: Number = 0.0

    @model_validator(mode="after")
    def _variable_matches_type(self) -> DHJoint:
        if (self.type == "fixed") != (self.variable is None):
            raise ValueError("a fixed row has no variable; revolute/prismatic rows need one")
        return self


class KinematicChainDynamics(Strict):
    """A serial manipulator: joints move by the increments their action dimensions command.

    Every step ``q ← clip(q + u, range)`` for each actuated joint; the forward kinematics
    (compiled with casadi) define the tool position outputs.
    """

    kind: Literal["kinematic_chain"]
    joints: list[DHJoint] = Field(min_length=1)
    base: tuple[Number, Number, Number] = (0.0, 0.0, 0.0)
    actuation: dict[Ident, Ident] = Field(description="joint variable -> action dimension")
    tool: tuple[Ident, Ident, Ident] = Field(description="names of the tool x, y, z outputs")


class SimulatorDynamics(Strict):
    """A named built-in simulator (e.g. the pymunk robot-soccer worlds) with its parameters."""

    kind: Literal["simulator"]
    name: str
    parameters: dict[str, Any] = {}


Dynamics = Annotated[EquationsDynamics | KinematicChainDynamics | SimulatorDynamics, Field(discriminator="kind")]


class Terminal(Strict):
    """Conditions that end an episode, evaluated on the post-step state."""

    success: Expression | None = None
    failure: Expression | None = None


class Problem(Strict):
    """What the task is: name, time base, episode limits, reset distribution and end conditions."""

    name: Ident
    title: str = ""
    description: str = ""
    source: str = ""
    time_step: Annotated[float, Field(gt=0)] = 1.0
    max_steps: PositiveInt | None = None
    max_time: Annotated[float, Field(gt=0)] | None = None
    reset: dict[Ident, Expression] = {}
    accept_reset: Expression | None = None
    terminal: Terminal = Terminal()


class DiscreteDimension(Strict):
    """An action dimension with an explicit list of values."""

    kind: Literal["discrete"]
    values: list[Number] = Field(min_length=1)
    labels: list[str] | None = None
    unit: str = ""
    description: str = ""

    @model_validator(mode="after")
    def _labels_match(self) -> DiscreteDimension:
        if self.labels is not None and len(self.labels) != len(self.values):
            raise ValueError(f"{len(self.labels)} labels for {len(self.values)} values")
        return self

    def discrete_values(self) -> list[float]:
        """The values an agent chooses from."""
        return list(self.values)


class ContinuousDimension(Strict):
    """A continuous action range, discretized with a fixed step for tabular/RBF learners."""

    kind: Literal["continuous"]
    range: Range
    step: Annotated[float, Field(gt=0)]
    unit: str = ""
    description: str = ""

    def discrete_values(self) -> list[float]:
        """``low, low + step, …`` up to ``high`` (inclusive within rounding)."""
        low, high = self.range
        count = round((high - low) / self.step) + 1
        return [round(low + k * self.step, 12) for k in range(count)]


ActionDimension = Annotated[DiscreteDimension | ContinuousDimension, Field(discriminator="kind")]


class Actions(Strict):
    """Stage 4.1: the action space as named dimensions.

    ``parallel`` says whether all dimensions can act in the same step. ``exclusive`` names
    joint-action sets whose members are mutually exclusive (e.g. the original 5-action 3DMC).
    """

    parallel: bool = True
    dimensions: dict[Ident, ActionDimension] = Field(min_length=1)
    exclusive: dict[Ident, dict[Ident, dict[Ident, Number]]] = {}
