"""The five-stage report of a spec: what each stage decided and why, in the thesis's order."""

from __future__ import annotations

from collections.abc import Iterator

from drlspec.errors import Finding
from drlspec.resolved import ResolvedSpec
from drlspec.spec.build import LoadedSpec
from drlspec.spec.learning import Model, RBFFeatures
from drlspec.spec.merge import dotted, leaf_paths
from drlspec.validate import RULES, check
from drlspec.validate.resources import action_count, feature_count

STAGES = {
    "4.1": "Stage 4.1 — Is the problem decentralizable?",
    "4.2": "Stage 4.2 — Common and individual goals",
    "4.3": "Stage 4.3 — Reward functions",
    "4.4": "Stage 4.4 — Is the problem fully decentralizable?",
    "4.5": "Stage 4.5 — Completing each agent's RL model",
}
_MARK = {"error": "✗", "warning": "!", "info": "→"}


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |" for row in rows]
    return [*lines, ""]


def _code(text: str | None) -> str:
    return f"`{text}`" if text else "—"


def _findings(findings: list[Finding], stage: str) -> list[str]:
    stage_of = {rule.id: rule.stage for rule in RULES}
    lines = [
        f"- {_MARK[f.severity]} {f.message}" + ("" if f.severity == "info" else f" ({f.rule})")
        for f in findings
        if stage_of.get(f.rule, "names") == stage
    ]
    return [*lines, ""] if lines else []


def _problem(ctx: ResolvedSpec) -> Iterator[str]:
    spec = ctx.spec
    problem = spec.problem
    yield f"# {problem.title or problem.name}"
    yield ""
    if problem.description:
        yield problem.description.strip()
        yield ""
    if problem.source:
        yield f"Source: {problem.source}"
        yield ""
    limits = [f"time step {problem.time_step:g}"]
    if problem.max_steps:
        limits.append(f"at most {problem.max_steps:,} steps per episode")
    if problem.max_time:
        limits.append(f"at most {problem.max_time:g} s per episode")
    yield f"Dynamics: `{spec.dynamics.kind}`; " + ", ".join(limits) + "."
    yield ""
    rows = [
        [
            name,
            f"[{var.range[0]:g}, {var.range[1]:g}]",
            var.unit or "—",
            "yes" if var.observable else "no",
            _code(problem.reset.get(name)),
        ]
        for name, var in spec.state.items()
    ]
    yield from _table(["state", "range", "unit", "observable", "initial"], rows)


def _actions(ctx: ResolvedSpec, findings: list[Finding]) -> Iterator[str]:
    spec = ctx.spec
    yield f"## {STAGES['4.1']}"
    yield ""
    rows = []
    for name, dim in spec.actions.dimensions.items():
        values = dim.discrete_values()
        shown = (
            ", ".join(f"{v:g}" for v in values)
            if len(values) <= 9
            else (f"{values[0]:g} … {values[-1]:g} ({len(values)} values)")
        )
        rows.append([name, dim.kind, shown, dim.unit or "—"])
    yield from _table(["dimension", "kind", "values", "unit"], rows)
    together = "act in parallel" if spec.actions.parallel else "are mutually exclusive"
    yield f"The dimensions {together}."
    for set_name, members in spec.actions.exclusive.items():
        yield f"Exclusive joint-action set `{set_name}`: {', '.join(members)}."
    yield ""
    yield from _findings(findings, "4.1")


def _expressions(
    stage: str, label: str, shared: str | None, individual: dict[str, str], findings: list[Finding]
) -> Iterator[str]:
    """One stage that declares a shared expression and one per agent (goals, rewards)."""
    yield f"## {STAGES[stage]}"
    yield ""
    yield f"{label}: {_code(shared)}"
    yield ""
    for agent, text in individual.items():
        yield f"- {agent}: {_code(text)}"
    yield ""
    yield from _findings(findings, stage)


def _goals_and_rewards(ctx: ResolvedSpec, findings: list[Finding]) -> Iterator[str]:
    spec = ctx.spec
    yield from _expressions("4.2", "Common goal", spec.goals.common, spec.goals.individual, findings)
    yield from _expressions("4.3", "Global reward", spec.rewards.global_, spec.rewards.individual, findings)


def _agents(ctx: ResolvedSpec, findings: list[Finding]) -> Iterator[str]:
    yield f"## {STAGES['4.4']}"
    yield ""
    rows = []
    for name, agent in ctx.spec.agents.items():
        state = "joint" if agent.state == "joint" else ", ".join(agent.state)
        rows.append(
            [
                name,
                ", ".join(agent.controls),
                state,
                dotted(ctx.reward_of(name)[0]),
                dotted(ctx.goal_of(name)[0]),
            ]
        )
    yield from _table(["agent", "controls", "state", "reward", "goal"], rows)
    yield from _findings(findings, "4.4")


def _model_row(ctx: ResolvedSpec, agent: str, model: Model) -> list[str]:
    features = model.features
    grid = "rbf" if isinstance(features, RBFFeatures) else "tabular"
    count = feature_count(model, ctx.state_of(agent))
    exploration = model.exploration
    if exploration.kind == "greedy":
        shown = "greedy"
    else:
        amount = exploration.epsilon if exploration.kind == "epsilon_greedy" else exploration.temperature
        shown = f"{exploration.kind} {amount:g}, {exploration.decay.kind} {exploration.decay.rate:g}"
    learning = model.learning
    return [
        agent,
        model.algorithm,
        f"{grid} ({count:,})" if count else grid,
        shown,
        f"α {learning.alpha:g}, γ {learning.gamma:g}, λ {learning.lambda_:g}"
        + (f", Q₀ {learning.q_init:g}" if learning.q_init else ""),
        model.coordination.kind,
        model.transfer.kind,
        f"{action_count(ctx.spec, agent):,}",
    ]


def _models(ctx: ResolvedSpec, findings: list[Finding]) -> Iterator[str]:
    yield f"## {STAGES['4.5']}"
    yield ""
    rows = [_model_row(ctx, agent, model) for agent, model in ctx.models.items()]
    header = [
        "agent",
        "algorithm",
        "features",
        "exploration",
        "learning",
        "coordination",
        "transfer",
        "actions",
    ]
    yield from _table(header, rows)
    yield from _findings(findings, "4.5")


def _variants(loaded: LoadedSpec) -> Iterator[str]:
    variants = loaded.spec.variants
    if not variants or loaded.variant is not None:
        return
    yield "## Compared schemes (variants)"
    yield ""
    rows = []
    for name, variant in variants.items():
        changes = ", ".join(_override(variant.overrides, path) for path in leaf_paths(variant.overrides) if path) or "—"
        reference = "—" if variant.reference.value is None else f"{variant.reference.value:g}"
        rows.append([name, variant.scheme, variant.description or "—", changes, reference])
    yield from _table(["variant", "scheme", "description", "overrides", "thesis"], rows)


def _override(overrides: dict, path: tuple) -> str:
    """``learning.alpha=0.25``: the last two parts of an override path and its value."""
    value: object = overrides
    for part in path:
        value = value[part]  # type: ignore[index]
    shown = ", ".join(map(str, value)) if isinstance(value, list) else value
    return f"{dotted(path[-2:])}={shown}"


def explain(loaded: LoadedSpec) -> str:
    """Markdown report of the five stages for a loaded spec (or one of its variants)."""
    ctx = ResolvedSpec(loaded)
    findings = check(loaded)
    parts: list[str] = list(_problem(ctx))
    if loaded.variant is not None and loaded.variant_info is not None:
        info = loaded.variant_info
        about = f" ({info.scheme}): {info.description}" if info.description else f" ({info.scheme})"
        parts[1:1] = ["", f"Variant **{loaded.variant}**{about}"]
    for section in (_actions, _goals_and_rewards, _agents, _models):
        parts.extend(section(ctx, findings))
    parts.extend(_variants(loaded))
    other = [f for f in findings if f.rule in {"names-undeclared", "schema"}]
    if other:
        parts += ["## Other findings", "", *(f"- {f.format()}" for f in other), ""]
    return "\n".join(parts).rstrip() + "\n"
