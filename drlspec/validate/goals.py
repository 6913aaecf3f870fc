"""Stage 4.2: the individual goals together must imply the common goal."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from drlspec.expr import BoolOp, Expr, evaluate, parse, to_source
from drlspec.resolved import ResolvedSpec, names_in
from drlspec.validate.core import Issue, info, rule, warning

SAMPLES = 4000


def conjuncts(expr: Expr) -> set[str]:
    """The ``and``-ed parts of a condition, in canonical source form."""
    if isinstance(expr, BoolOp) and expr.op == "and":
        return set().union(*(conjuncts(value) for value in expr.values))
    return {to_source(expr)}


def _counterexample(ctx: ResolvedSpec, individual: list[str], common: str) -> dict[str, float] | None:
    """A sampled state where every individual goal holds but the common goal does not."""
    rng = np.random.default_rng(0)
    env: dict[str, float] = dict(ctx.spec.parameters)
    parsed = [parse(text) for text in individual]
    target = parse(common)
    for _ in range(SAMPLES):
        for name, var in ctx.spec.state.items():
            low, high = var.range
            env[name] = float(rng.choice([low, high, rng.uniform(low, high), rng.uniform(low, high)]))
        if all(evaluate(goal, env) for goal in parsed) and not evaluate(target, env):
            return {name: round(env[name], 4) for name in ctx.spec.state}
    return None


@rule("goals-imply-common", "4.2")
def individual_goals_imply_common(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Individual goals, taken together, must guarantee the common goal."""
    spec = ctx.spec
    agents = list(spec.agents)
    if not ctx.is_decentralized or not all(a in spec.goals.individual for a in agents):
        return
    individual = [spec.goals.individual[a] for a in agents]
    parts = set().union(*(conjuncts(parse(text)) for text in individual))
    if conjuncts(parse(spec.goals.common)) <= parts:
        yield info(("goals",), "the individual goals together imply the common goal")
        return
    names = set().union(*(names_in(t) for t in [*individual, spec.goals.common]))
    if names <= set(spec.state) | set(spec.parameters):
        example = _counterexample(ctx, individual, spec.goals.common)
        if example is not None:
            shown = ", ".join(f"{k}={v:g}" for k, v in example.items())
            yield warning(
                ("goals", "individual"),
                (f"the individual goals can all hold while the common goal does not (e.g. {shown})"),
            )
            return
    yield warning(
        ("goals", "individual"),
        (
            "could not show that the individual goals together imply the common goal; "
            "check that reaching every individual goal reaches the common one"
        ),
    )
