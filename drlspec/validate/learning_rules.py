"""Rules for the within-episode learning rules (update gate, learning-rate ramp, fixed first action, early abort).

Each turns a way these fields could mean something other than what runs into a located finding:
an expression over undeclared names or that is not a condition, a gate that differs between
agents (the runtime has one), a first action that is not one of an agent's actions, and the
fuzzy-Q agent, whose runtime does not implement the ramp or a fixed first action.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator

from drlspec.codegen.learning_rules import first_action_row
from drlspec.expr import is_boolean, parse
from drlspec.resolved import ResolvedSpec
from drlspec.spec.learning import EpsilonGreedy
from drlspec.spec.merge import Path
from drlspec.validate.core import Issue, error, rule
from drlspec.validate.names import expression_issues


def _conditions(ctx: ResolvedSpec) -> Iterator[tuple[Path, str]]:
    """The rule expressions with where they are written (a shared model's once)."""
    seen: set[Path] = set()
    for agent, model in ctx.models.items():
        gate = model.learning.update_gate
        path = (*ctx.model_path(agent, "learning", "update_gate"), "when")
        if gate is not None and path not in seen:
            seen.add(path)
            yield path, gate.when
    abort = ctx.spec.experiment.early_abort
    if abort is not None:
        yield ("experiment", "early_abort", "unless"), abort.unless


@rule("learning-rules-conditions", "4.5")
def rule_conditions(ctx: ResolvedSpec) -> Iterator[Issue]:
    """The gate and the early-abort test are conditions over the declared state (post-step, as the rewards)."""
    spec = ctx.spec
    scope = set(spec.parameters) | set(spec.state) | ctx.graph.outputs | set(spec.derived)
    for path, text in _conditions(ctx):
        yield from expression_issues(path, text, scope)
        if not is_boolean(parse(text)):
            yield error(path, f"must be a condition (a comparison, and/or/not), got {text!r}")
    gates = {repr(model.learning.update_gate) for model in ctx.models.values()}
    if len(gates) > 1:
        agent = next(a for a in ctx.models if ctx.model_path(a, "learning", "update_gate")[0] == "agents")
        yield error(
            ctx.model_path(agent, "learning", "update_gate"),
            "'learning.update_gate' is run-level (every learner updates on the same steps); "
            f"{agent}'s override differs from the other agents': set it in the shared model, not per agent",
        )


def _action_rows(ctx: ResolvedSpec, agent: str) -> list[list[float]]:
    """The agent's action table: the product of its dimensions' values, or its exclusive set."""
    chosen, dims = ctx.spec.agents[agent], ctx.spec.actions.dimensions
    if chosen.actions == "product":
        return [list(row) for row in itertools.product(*(dims[d].discrete_values() for d in chosen.controls))]
    members = ctx.spec.actions.exclusive[chosen.actions]
    return [[values.get(d, 0.0) for d in chosen.controls] for values in members.values()]


def _first_action_issues(ctx: ResolvedSpec, agent: str, first: dict[str, float]) -> Iterator[Issue]:
    path = ctx.model_path(agent, "exploration", "first_action")
    dims = ctx.spec.actions.dimensions
    for name in first:
        if name not in dims:
            yield error((*path, name), f"'{name}' is not an action dimension (known: {', '.join(dims)})", at_key=True)
    controls = list(ctx.spec.agents[agent].controls)
    if any(d not in dims for d in controls):
        return  # the agents' own rule reports the undeclared dimension; there is no action table to check
    missing = [d for d in controls if d not in first]
    if missing:
        yield error(path, f"{agent} controls {', '.join(missing)}, which the first action does not give")
    elif first_action_row([first[d] for d in controls], _action_rows(ctx, agent)) is None:
        shown = ", ".join(f"{d} = {first[d]:g}" for d in controls)
        yield error(path, f"{shown} is not one of {agent}'s actions: give values of its action table")


@rule("learning-rules-agents", "4.5")
def rule_agents(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A fixed first action is one of each agent's actions; the fuzzy-Q runtime has neither ramp nor first action."""
    for agent, model in ctx.models.items():
        exploration = model.exploration
        first = exploration.first_action if isinstance(exploration, EpsilonGreedy) else None
        if model.algorithm == "fuzzy_q":
            present = {"exploration": first, "learning": model.learning.alpha_ramp}
            for section, value in present.items():
                key = "first_action" if section == "exploration" else "alpha_ramp"
                if value is not None:
                    yield error(
                        ctx.model_path(agent, section, key),
                        f"the fuzzy_q runtime does not implement {key}: remove it for {agent}",
                    )
        elif first is not None:
            yield from _first_action_issues(ctx, agent, first)
