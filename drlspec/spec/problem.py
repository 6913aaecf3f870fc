"""The problem half of a spec: state, parameters, dynamics, episodes and the action space (stage 4.1)."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, Field, model_validator

from drlspec.spec.common import FROM_A_LIST, Expression, Ident, Number, PositiveInt, Range, Strict

MAX_ACTION_VALUES = 10_000
"""Values a continuous action dimension may be discretized into (each is an action to learn)."""


class Variable(Strict):
    """A state variable: its unit, its nominal range and whether agents can observe it.

    The range spans the features (RBF centres, table cells) and the observation space; it
    is not a clipping bound — dynamics clip explicitly where the problem does.
    """

    range: Range
    """[low, high] the variable nominally spans: the features (RBF centres, table cells) and the observation space
    cover it. Not a clipping bound."""
    unit: str = ""
    """Unit, for reports (e.g. `m/s`)."""
    observable: bool = True
    """Whether agents can observe it; `false` for a quantity no sensor measures."""
    description: str = ""
    """Free text for reports."""


class Derived(Strict):
    """A quantity computed from the state after every step (e.g. a distance or a sign).

    ``expr`` is deterministic (random draws belong in ``problem.reset``); ``range`` spans
    the features and the observation space and, as for state variables, is not clipped.
    """

    expr: Expression
    """How the quantity is computed from the state, the actions and the parameters (deterministic)."""
    range: Range
    """[low, high] the variable nominally spans: the features (RBF centres, table cells) and the observation space
    cover it. Not a clipping bound."""
    unit: str = ""
    """Unit, for reports."""
    observable: bool = True
    """Whether agents can observe it."""
    description: str = ""
    """Free text for reports."""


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
    """Per-step update equations."""
    update: list[Assignment] = Field(min_length=1)
    """Assignments evaluated top to bottom every step, one `name: expression` per item; a name that is not a state
    variable is a local intermediate."""


class DHJoint(Strict):
    """One Denavit–Hartenberg row ``A = Rz(theta)·Tz(d)·Tx(a)·Rx(alpha)``.

    The joint variable (a state variable of the same name) replaces ``theta`` for a
    revolute joint and ``d`` for a prismatic one; the other entries are constants.
    """

    variable: Ident | None = None
    """The state variable of a revolute or prismatic joint; omitted for a fixed row."""
    type: Literal["revolute", "prismatic", "fixed"] = "revolute"
    """`revolute` (the variable replaces theta), `prismatic` (it replaces d) or `fixed`."""
    theta: Number = 0.0
    """Rotation about z (rad); the joint variable for a revolute joint."""
    d: Number = 0.0
    """Offset along z; the joint variable for a prismatic joint."""
    a: Number = 0.0
    """Link length along x."""
    alpha: Number = 0.0
    """Twist about x (rad)."""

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
    """A serial manipulator given by its Denavit–Hartenberg table."""
    joints: list[DHJoint] = Field(min_length=1)
    """Denavit–Hartenberg rows, from the base to the tool."""
    base: Annotated[tuple[Number, Number, Number], FROM_A_LIST] = (0.0, 0.0, 0.0)
    """Position (x, y, z) of the chain's base."""
    actuation: dict[Ident, Ident] = Field(description="joint variable -> action dimension")
    tool: Annotated[tuple[Ident, Ident, Ident], FROM_A_LIST] = Field(description="names of the tool x, y, z outputs")


class SimulatorDynamics(Strict):
    """A named built-in simulator (e.g. the pymunk robot-soccer worlds) with its parameters."""

    kind: Literal["simulator"]
    """A built-in simulator."""
    name: str
    """Which registered simulator."""
    parameters: dict[str, Any] = {}
    """The simulator's parameters; each has a default."""
    world: Literal["kinematic", "pymunk"] = "kinematic"
    """Which fidelity runs the simulator: `kinematic` (the original code's models, compiled) or `pymunk`
    (a physics world with the same variables and inputs: collisions with the robot's outline, on the Python path)."""


Dynamics = Annotated[EquationsDynamics | KinematicChainDynamics | SimulatorDynamics, Field(discriminator="kind")]


class Terminal(Strict):
    """Conditions that end an episode, evaluated on the post-step state."""

    success: Expression | None = None
    """Condition on the post-step state that ends an episode with the goal reached."""
    failure: Expression | None = None
    """Condition on the post-step state that ends an episode as failed."""


class Problem(Strict):
    """What the task is: name, time base, episode limits, reset distribution and end conditions."""

    name: Ident
    """Identifier of the problem; names the generated package and the results folder."""
    title: str = ""
    """Human-readable title."""
    description: str = ""
    """What the task is, in prose."""
    source: str = ""
    """Where the problem comes from (thesis section, paper)."""
    time_step: Annotated[float, Field(gt=0)] = 1.0
    """Duration of one step, in the problem's time unit (seconds for the robot simulators)."""
    max_steps: PositiveInt | None = None
    """Most steps in an episode; needed unless `max_time` is given."""
    max_time: Annotated[float, Field(gt=0)] | None = None
    """Most simulated time in an episode (unit of `time_step`); divided by it when `max_steps` is not given."""
    reset: dict[Ident, Expression] = {}
    """Each state variable's value when an episode starts (expressions; `uniform(low, high)` draws at random)."""
    accept_reset: Expression | None = None
    """Condition on the reset state: the reset is drawn again until it holds."""
    terminal: Terminal = Terminal()
    """Conditions that end an episode before its step limit."""


class DiscreteDimension(Strict):
    """An action dimension with an explicit list of values."""

    kind: Literal["discrete"]
    """An explicit list of values."""
    values: list[Number] = Field(min_length=1)
    """The values this dimension can take, i.e. the actions of its agent."""
    labels: list[str] | None = None
    """One name per value (e.g. West, Neutral, East)."""
    unit: str = ""
    """Unit, for reports."""
    description: str = ""
    """Free text for reports."""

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
    """A continuous range, discretized with a fixed step."""
    range: Range
    """[low, high] of the action."""
    step: Annotated[float, Field(gt=0)]
    """Spacing of the discrete values low, low + step, …, high."""
    unit: str = ""
    """Unit, for reports."""
    description: str = ""
    """Free text for reports."""

    @model_validator(mode="after")
    def _bounded_count(self) -> ContinuousDimension:
        low, high = self.range
        count = (high - low) / self.step
        if not math.isfinite(count) or count + 1 > MAX_ACTION_VALUES:
            shown = f"{count + 1:.3g}" if math.isfinite(count) else "infinitely many"
            raise ValueError(
                f"step {self.step:g} over [{low:g}, {high:g}] makes {shown} action values, "
                f"more than the limit of {MAX_ACTION_VALUES:,}; use a larger step"
            )
        return self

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
    """Whether every dimension can act in the same step; Proposition 1 needs `true` to decentralize."""
    dimensions: dict[Ident, ActionDimension] = Field(min_length=1)
    """The action dimensions by name (at least one); a decentralized model gives each to one agent."""
    exclusive: dict[Ident, dict[Ident, dict[Ident, Number]]] = {}
    """Named joint-action sets whose members are mutually exclusive: set, then member label, then each dimension's
    value (e.g. the original 5-action 3DMC)."""
