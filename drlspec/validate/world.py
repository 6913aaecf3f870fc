"""Stage 4.1 rules about the world: derived quantities are deterministic, resets stay in range,
a simulator's parameters agree with the spec parameters that restate them."""

from __future__ import annotations

from collections.abc import Iterator

from drlspec.envs.simulators._pymunk_worlds import PYMUNK_MODULES
from drlspec.expr import Call, Expr, ExprError, evaluate, function_names, is_random, parse
from drlspec.expr.functions import random_functions
from drlspec.resolved import SIMULATORS, ResolvedSpec
from drlspec.spec.problem import SimulatorDynamics
from drlspec.validate.core import Issue, error, rule


@rule("derived-deterministic", "4.1")
def derived_deterministic(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A derived quantity is recomputed after every step, so a random draw in it is refused."""
    for name, derived in ctx.spec.derived.items():
        tree = parse(derived.expr)
        if is_random(tree):
            draws = ", ".join(sorted(function_names(tree) & random_functions()))
            yield error(
                ("derived", name, "expr"),
                (
                    f"{draws} is a random draw, and a derived quantity is recomputed after every step, "
                    "so it would be redrawn each step: draw it once per episode in problem.reset "
                    "(into a state variable) instead"
                ),
            )


def _constant(tree: Expr, env: dict[str, float]) -> float | None:
    """The value of a constant expression over ``env``, or ``None`` when it is not constant."""
    try:
        value = evaluate(tree, env)
    except (ExprError, ArithmeticError, ValueError, TypeError):
        return None
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) else None


def _draw_bounds(text: str, env: dict[str, float]) -> tuple[float, float] | None:
    """``(lo, hi)`` of a reset written as one ``uniform(lo, hi)`` with constant bounds."""
    tree = parse(text)
    if not (isinstance(tree, Call) and tree.func == "uniform"):
        return None
    low, high = (_constant(arg, env) for arg in tree.args)
    return None if low is None or high is None else (low, high)


@rule("reset-in-range", "4.1")
def reset_in_range(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A constant initial value, or the bounds of a ``uniform`` draw, lie in the variable's range."""
    env = dict(ctx.spec.parameters)
    for name, text in ctx.spec.problem.reset.items():
        variable = ctx.spec.state.get(name)
        if variable is None:
            continue
        low, high = variable.range
        shown = f"[{low:g}, {high:g}]"
        value = _constant(parse(text), env)
        if value is not None:
            env[name] = value
            if not low <= value <= high:
                yield error(
                    ("problem", "reset", name),
                    f"initial value {value:g} is outside the declared range {shown} of '{name}'",
                )
            continue
        bounds = _draw_bounds(text, env)
        if bounds is not None and not (low <= bounds[0] and bounds[1] <= high):
            yield error(
                ("problem", "reset", name),
                (
                    f"uniform({bounds[0]:g}, {bounds[1]:g}) can draw values outside the declared "
                    f"range {shown} of '{name}'"
                ),
            )


@rule("simulator-parameters-agree", "4.1")
def simulator_parameters_agree(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A simulator parameter and the spec parameter restating it (the pushing field) are equal.

    The world uses its own value (start poses, goal position) and the spec's expressions the
    spec's (terminal tests), so a difference would silently give two fields.
    """
    dynamics = ctx.spec.dynamics
    if not isinstance(dynamics, SimulatorDynamics) or dynamics.name not in SIMULATORS:
        return
    info = SIMULATORS[dynamics.name]
    try:
        values = info.parameters.model_validate(dynamics.parameters)
    except ValueError:
        return  # reported by dynamics-builtin
    for own, restated in info.agrees_with.items():
        if restated not in ctx.spec.parameters:
            continue
        world_value, spec_value = float(getattr(values, own)), float(ctx.spec.parameters[restated])
        if world_value != spec_value:
            given = own in dynamics.parameters
            yield error(
                ("dynamics", "parameters", own) if given else ("parameters", restated),
                f"the simulator's {own} is {world_value:g}{'' if given else ' (its default)'} but parameters."
                f"{restated} is {spec_value:g}: the world and the spec's expressions would use different "
                "values; make them equal",
            )


@rule("simulator-world-available", "4.1")
def simulator_world_available(ctx: ResolvedSpec) -> Iterator[Issue]:
    """``world: pymunk`` names a simulator that has a pymunk world (else the kinematic one would run)."""
    dynamics = ctx.spec.dynamics
    if not isinstance(dynamics, SimulatorDynamics) or dynamics.world != "pymunk" or dynamics.name in PYMUNK_MODULES:
        return
    if dynamics.name in SIMULATORS:
        yield error(
            ("dynamics", "world"),
            f"the '{dynamics.name}' simulator has no pymunk world (only {', '.join(sorted(PYMUNK_MODULES))} "
            "have one): use world: kinematic",
        )


@rule("simulator-parameters-world", "4.1")
def simulator_parameters_world(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A parameter only the kinematic world reads is not given for ``world: pymunk`` (it would be ignored)."""
    dynamics = ctx.spec.dynamics
    if not isinstance(dynamics, SimulatorDynamics) or dynamics.name not in SIMULATORS or dynamics.world == "kinematic":
        return
    for name in sorted(SIMULATORS[dynamics.name].kinematic_only & set(dynamics.parameters)):
        yield error(
            ("dynamics", "parameters", name),
            f"'{name}' is read only by the kinematic world's contact rule; the {dynamics.world} world "
            "contacts by collision of the bodies' outlines, so remove it or use world: kinematic",
        )
