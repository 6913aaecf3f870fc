"""Stage 4.5 rules: parameter ranges, feature coverage, and the thesis's findings as warnings."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

from drlspec.resolved import ResolvedSpec
from drlspec.spec.learning import CooperativeAdaptation, RBFFeatures
from drlspec.spec.transfer import Transfer
from drlspec.validate.core import Issue, error, info, rule, warning
from drlspec.validate.names import expression_issues
from drlspec.validate.resources import action_count

# (section, key, check, description of the allowed interval)
_RANGES = [
    ("learning", "alpha", lambda v: 0 < v <= 1, "(0, 1]"),
    ("learning", "gamma", lambda v: 0 < v <= 1, "(0, 1]"),
    ("learning", "lambda", lambda v: 0 <= v < 1, "[0, 1)"),
    ("exploration", "epsilon", lambda v: 0 < v <= 1, "(0, 1]"),
    ("exploration", "temperature", lambda v: v > 0, "(0, ∞)"),
    ("coordination", "kappa", lambda v: v > 0, "(0, ∞)"),
    ("coordination", "beta", lambda v: 0 < v < 1, "(0, 1)"),
]


@rule("learning-ranges", "4.5")
def parameter_ranges(ctx: ResolvedSpec) -> Iterator[Issue]:
    """α, γ ∈ (0, 1], λ ∈ [0, 1), ε ∈ (0, 1], τ, κ > 0, β ∈ (0, 1)."""
    for agent, model in ctx.models.items():
        data = model.model_dump(by_alias=True)
        for section, key, ok, interval in _RANGES:
            value = data.get(section, {}).get(key)
            if isinstance(value, int | float) and not ok(value):
                path = ctx.model_path(agent, section, key)
                yield error(path, f"must be in {interval} (got {value:g})")


@rule("features-cover-state", "4.5")
def features_cover_state(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Every variable an agent observes has RBF cores or table cells."""
    for agent, model in ctx.models.items():
        features = model.features
        covered = features.cores if isinstance(features, RBFFeatures) else features.cells
        key = "cores" if isinstance(features, RBFFeatures) else "cells"
        for var in ctx.state_of(agent):
            if var not in covered:
                path = ctx.model_path(agent, "features", key)
                yield error(path, f"{agent} observes '{var}' but the features give it no {key}")
        known = set(ctx.spec.state) | set(ctx.spec.derived) | ctx.graph.outputs
        for var in covered:
            if var not in known:
                path = (*ctx.model_path(agent, "features", key), var)
                yield error(path, f"'{var}' is not a declared variable", at_key=True)


@rule("coordination-heterogeneous-cainc", "4.5")
def cainc_heterogeneous(ctx: ResolvedSpec) -> Iterator[Issue]:
    """CAinc with unequal action counts learned slowly in the thesis (§5.3)."""
    cainc = {
        agent: model
        for agent, model in ctx.models.items()
        if isinstance(model.coordination, CooperativeAdaptation) and model.coordination.kind == "cainc"
    }
    sizes = {agent: action_count(ctx.spec, agent) for agent in cainc}
    if len(set(sizes.values())) > 1:
        counts = ", ".join(f"{agent}: {n}" for agent, n in sizes.items())
        agent = next(iter(cainc))
        yield warning(
            ctx.model_path(agent, "coordination"),
            (
                f"CAinc with heterogeneous action-space sizes ({counts}): in the thesis, incremental "
                "cooperative adaptation learned slowly in this situation (ball-pushing, §5.3), even "
                "with the 1/N bias; CAdec is the usual choice with softmax exploration"
            ),
        )


_SINGLE_AGENT_EFFECT = {
    "lenient": "its own lenient temperatures still decide which negative updates it forgives",
    "cadec": "the factor 1 − p of its own action probability still scales its learning rate",
    "cainc": "the factor p of its own action probability still scales its learning rate",
}


@rule("coordination-single-agent", "4.5")
def coordination_single_agent(ctx: ResolvedSpec) -> Iterator[Issue]:
    """What a coordination scheme does to a lone learner (it still changes how it learns)."""
    if ctx.is_decentralized:
        return
    for agent, model in ctx.models.items():
        kind = model.coordination.kind
        if kind in _SINGLE_AGENT_EFFECT:
            yield info(
                ctx.model_path(agent, "coordination"),
                f"'{kind}' with a single agent: there is no other learner to coordinate with, but "
                f"{_SINGLE_AGENT_EFFECT[kind]}",
            )


def _saved_policy(ctx: ResolvedSpec, agent: str, path: str, where: tuple[str | int, ...]) -> Iterator[Issue]:
    """A saved policy is one run's joint greedy action: it exists, and every agent follows the same file."""
    if not Path(path).is_file():
        yield error(
            where,
            f"no saved policy at '{path}' (a path from the folder drlspec runs in, e.g. "
            "results/<problem>/<variant>/runs/run_001.policy.npz): train that scheme first",
        )
    for other, model in ctx.models.items():
        theirs = getattr(model.transfer, "source", None)
        if other != agent and theirs is not None and (theirs.kind != "policy" or theirs.path != path):
            yield error(where, f"{agent} follows saved policy '{path}' but {other} another source: use one for all")
            return


@rule("transfer-rule", "4.5")
def transfer_rule(ctx: ResolvedSpec) -> Iterator[Issue]:
    """CoSh executes the source's action unperturbed, so NeASh's noise settings would be ignored; NeASh
    chooses every action itself, so the agents' exploration is not used."""
    for agent, model in ctx.models.items():
        transfer = model.transfer
        if not isinstance(transfer, Transfer):
            continue
        if transfer.kind == "cosh":
            for key in ("noise_scale", "noise"):
                if key in transfer.model_fields_set and getattr(transfer, key) != Transfer.model_fields[key].default:
                    yield error(
                        ctx.model_path(agent, "transfer", key),
                        f"{key} perturbs NeASh's proposals; CoSh executes the source's action as it is: "
                        "remove it or use kind: neash",
                    )
        elif agent == next(iter(ctx.models)):
            yield info(
                ctx.model_path(agent, "exploration"),
                "NeASh chooses every action by nearby action sharing (noise around the source's and the greedy "
                "action), so this exploration is not used",
            )


@rule("transfer-source", "4.5")
def transfer_source(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A transfer source covers the agent's own dimensions and reads declared variables.

    A shared source may cover several agents' dimensions; each agent follows its own part.
    """
    scope = set(ctx.spec.parameters) | set(ctx.spec.state) | set(ctx.spec.derived) | ctx.graph.outputs
    for agent, model in ctx.models.items():
        if not isinstance(model.transfer, Transfer):
            continue
        source, base = model.transfer.source, ctx.model_path(agent, "transfer", "source")
        if source.kind == "policy":
            yield from _saved_policy(ctx, agent, source.path, (*base, "path"))
            continue
        controls = ctx.spec.agents[agent].controls
        outputs = source.actions if source.kind == "expression" else source.gains
        key = "actions" if source.kind == "expression" else "gains"
        for dim in outputs:
            if dim not in ctx.spec.actions.dimensions:
                yield error((*base, key, dim), f"'{dim}' is not an action dimension", at_key=True)
        for dim in controls:
            if dim not in outputs:
                yield error((*base, key), f"the source gives no action for '{dim}', which {agent} controls")
        if source.kind == "expression":
            for dim, text in source.actions.items():
                yield from expression_issues((*base, "actions", dim), text, scope)
        else:
            for index, var in enumerate(source.inputs):
                if var not in scope:
                    yield error((*base, "inputs", index), f"'{var}' is not a declared variable")
            for dim, gains in source.gains.items():
                if len(gains) != len(source.inputs):
                    yield error(
                        (*base, "gains", dim),
                        (f"{len(gains)} gains for {len(source.inputs)} inputs"),
                    )
