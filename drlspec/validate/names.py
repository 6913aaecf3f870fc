"""Rules about names: every expression and reference must resolve to something declared."""

from __future__ import annotations

import difflib
from collections.abc import Collection, Iterator

from drlspec.expr import check_names, is_boolean, parse
from drlspec.resolved import SIMULATORS, ResolvedSpec
from drlspec.spec.merge import Path
from drlspec.spec.problem import EquationsDynamics, KinematicChainDynamics, SimulatorDynamics
from drlspec.validate.core import Issue, error, rule


def _suggest(name: str, known: Collection[str]) -> str:
    close = difflib.get_close_matches(name, list(known), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _unknown(path: Path, what: str, name: str, known: Collection[str]) -> Issue:
    return error(path, f"'{name}' is not a declared {what}{_suggest(name, known)}")


def expression_issues(path: Path, text: str, scope: Collection[str]) -> Iterator[Issue]:
    """Undeclared names in one expression."""
    for message in check_names(parse(text), scope):
        yield error(path, message)


@rule("names-unique", "names")
def unique_names(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A name means one thing: parameters, state, derived and actions do not share names."""
    sections: dict[str, Collection[str]] = {
        "parameters": ctx.spec.parameters,
        "state": ctx.spec.state,
        "derived": ctx.spec.derived,
        "actions.dimensions": ctx.spec.actions.dimensions,
    }
    owner: dict[str, str] = {}
    for section, names in sections.items():
        for name in names:
            if name in owner:
                path = (*section.split("."), name)
                yield error(path, f"'{name}' is already declared in {owner[name]}", at_key=True)
            owner.setdefault(name, section)


def _scopes(ctx: ResolvedSpec) -> Iterator[tuple[Path, str, Collection[str]]]:
    """Every expression of the spec with the names it may use."""
    spec, graph = ctx.spec, ctx.graph
    constants = set(spec.parameters)
    variables = constants | set(spec.state) | graph.outputs
    observed = variables | set(spec.derived)
    acting = observed | graph.actions
    yield from _reset_scopes(ctx, constants)
    for name, derived in spec.derived.items():
        yield ("derived", name, "expr"), derived.expr, variables | set(spec.derived) - {name}
    for end in ("success", "failure"):
        text = getattr(spec.problem.terminal, end)
        if text:
            yield ("problem", "terminal", end), text, observed
    yield ("goals", "common"), spec.goals.common, observed
    for agent, text in spec.goals.individual.items():
        yield ("goals", "individual", agent), text, observed
    if spec.rewards.global_:
        yield ("rewards", "global"), spec.rewards.global_, acting
    for agent, text in spec.rewards.individual.items():
        yield ("rewards", "individual", agent), text, acting


def _reset_scopes(ctx: ResolvedSpec, constants: set[str]) -> Iterator[tuple[Path, str, Collection[str]]]:
    scope = set(constants)
    for name, text in ctx.spec.problem.reset.items():
        # The consumer checks each expression before asking for the next, so the growing set is
        # passed as it is: copying it for every entry made long resets quadratic.
        yield ("problem", "reset", name), text, scope
        scope.add(name)
    if ctx.spec.problem.accept_reset:
        everything = scope | set(ctx.spec.state) | set(ctx.spec.derived) | ctx.graph.outputs
        yield ("problem", "accept_reset"), ctx.spec.problem.accept_reset, everything


def all_expressions(ctx: ResolvedSpec) -> Iterator[tuple[Path, str]]:
    """Every expression of the spec (dynamics updates included) with where it is written."""
    for path, text, _ in _scopes(ctx):
        yield path, text
    dynamics = ctx.spec.dynamics
    if isinstance(dynamics, EquationsDynamics):
        for index, step in enumerate(dynamics.update):
            ((target, text),) = step.items()
            yield ("dynamics", "update", index, target), text


@rule("names-undeclared", "names")
def undeclared_names(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Every name in an expression is a declared parameter, variable, action or output."""
    for path, text, scope in _scopes(ctx):
        yield from expression_issues(path, text, scope)
    dynamics = ctx.spec.dynamics
    if isinstance(dynamics, EquationsDynamics):
        yield from _equation_names(ctx, dynamics)


def _equation_names(ctx: ResolvedSpec, dynamics: EquationsDynamics) -> Iterator[Issue]:
    scope = set(ctx.spec.parameters) | set(ctx.spec.state) | ctx.graph.actions
    for index, step in enumerate(dynamics.update):
        ((target, text),) = step.items()
        path: Path = ("dynamics", "update", index, target)
        yield from expression_issues(path, text, scope)
        if target in ctx.spec.parameters or target in ctx.graph.actions:
            yield error(path, f"cannot assign to '{target}': it is not a state variable", at_key=True)
        scope.add(target)


@rule("expressions-boolean", "names")
def boolean_conditions(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Goals and terminal conditions are conditions, not numbers."""
    spec = ctx.spec
    conditions: list[tuple[Path, str | None]] = [
        (("goals", "common"), spec.goals.common),
        (("problem", "terminal", "success"), spec.problem.terminal.success),
        (("problem", "terminal", "failure"), spec.problem.terminal.failure),
        (("problem", "accept_reset"), spec.problem.accept_reset),
        *((("goals", "individual", a), t) for a, t in spec.goals.individual.items()),
    ]
    for path, text in conditions:
        if text and not is_boolean(parse(text)):
            yield error(path, f"must be a condition (a comparison, and/or/not), got {text!r}")


@rule("names-references", "names")
def references(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Agents, goals, rewards and features refer to declared agents, actions and variables."""
    spec = ctx.spec
    for section in ("goals", "rewards"):
        for agent in getattr(spec, section).individual:
            if agent not in spec.agents:
                yield _unknown((section, "individual", agent), "agent", agent, spec.agents)
    observable = set(spec.state) | set(spec.derived) | ctx.graph.outputs
    for name, agent in spec.agents.items():
        for index, dim in enumerate(agent.controls):
            if dim not in spec.actions.dimensions:
                path = ("agents", name, "controls", index)
                yield _unknown(path, "action dimension", dim, spec.actions.dimensions)
        if agent.state != "joint":
            for index, var in enumerate(agent.state):
                if var not in observable:
                    yield _unknown(("agents", name, "state", index), "variable", var, observable)
        if agent.actions != "product" and agent.actions not in spec.actions.exclusive:
            actions_path: Path = ("agents", name, "actions")
            yield _unknown(actions_path, "exclusive action set", agent.actions, spec.actions.exclusive)
    yield from _exclusive_references(ctx)
    yield from _reset_references(ctx)


def _exclusive_references(ctx: ResolvedSpec) -> Iterator[Issue]:
    dims = ctx.spec.actions.dimensions
    for set_name, members in ctx.spec.actions.exclusive.items():
        for label, values in members.items():
            for dim, value in values.items():
                path = ("actions", "exclusive", set_name, label, dim)
                if dim not in dims:
                    yield _unknown(path, "action dimension", dim, dims)
                elif value not in dims[dim].discrete_values():
                    yield error(path, f"{value:g} is not one of the values of '{dim}'")


def _reset_references(ctx: ResolvedSpec) -> Iterator[Issue]:
    spec = ctx.spec
    for name in spec.problem.reset:
        if name not in spec.state:
            yield _unknown(("problem", "reset", name), "state variable", name, spec.state)
    if isinstance(spec.dynamics, EquationsDynamics):
        for name in spec.state:
            if name not in spec.problem.reset:
                yield error(("problem", "reset"), f"state variable '{name}' has no initial value")


@rule("dynamics-builtin", "names")
def builtin_dynamics(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Simulators and kinematic chains match what the spec declares."""
    dynamics = ctx.spec.dynamics
    if isinstance(dynamics, SimulatorDynamics):
        yield from _simulator_issues(ctx, dynamics)
    elif isinstance(dynamics, KinematicChainDynamics):
        yield from _chain_issues(ctx, dynamics)


def _simulator_issues(ctx: ResolvedSpec, dynamics: SimulatorDynamics) -> Iterator[Issue]:
    from pydantic import ValidationError

    from drlspec.spec.pydantic_errors import findings_from_validation

    info = SIMULATORS.get(dynamics.name)
    if info is None:
        yield _unknown(("dynamics", "name"), "simulator", dynamics.name, SIMULATORS)
        return
    for name in ctx.spec.state:
        if name not in info.variables:
            yield _unknown(("state", name), f"variable of {info.name}", name, info.variables)
    for name in ctx.spec.actions.dimensions:
        if name not in info.inputs:
            yield _unknown(("actions", "dimensions", name), f"input of {info.name}", name, info.inputs)
    try:
        info.parameters.model_validate(dynamics.parameters)
    except ValidationError as err:
        for path, finding, at_key in findings_from_validation(err, info.parameters, dynamics.parameters):
            yield error(("dynamics", "parameters", *path), finding.message, at_key=at_key)


def _chain_issues(ctx: ResolvedSpec, dynamics: KinematicChainDynamics) -> Iterator[Issue]:
    state, dims = ctx.spec.state, ctx.spec.actions.dimensions
    for index, joint in enumerate(dynamics.joints):
        if joint.variable is not None and joint.variable not in state:
            path = ("dynamics", "joints", index, "variable")
            yield _unknown(path, "state variable", joint.variable, state)
    joints = {joint.variable for joint in dynamics.joints if joint.variable}
    for variable, action in dynamics.actuation.items():
        where: Path = ("dynamics", "actuation", variable)
        if variable not in joints:
            yield _unknown(where, "joint variable", variable, joints)
        if action not in dims:
            yield _unknown(where, "action dimension", action, dims)


RESULTS_FILES = frozenset({"comparison.png", "settings.json", "summary.json"})
"""Names in a results folder beside the schemes' subfolders (a variant's label names its subfolder)."""


@rule("variants-module-names", "names")
def variant_module_names(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Each variant gets its own generated module, so two labels must not map to one module name."""
    from drlspec.codegen.pycode import module_name

    owner: dict[str, str] = {}
    for label in ctx.spec.variants:
        if label.lower() in RESULTS_FILES:
            yield error(
                ("variants", label), f"'{label}' is a file name the results folder uses; rename it", at_key=True
            )
        module = module_name(label)
        if module in owner:
            message = f"'{label}' and '{owner[module]}' would both be generated as module '{module}'; rename one"
            yield error(("variants", label), message, at_key=True)
        owner.setdefault(module, label)
