"""Stage 4.5 rule: NeASh in action-index space is declared only where it means something."""

from __future__ import annotations

from collections.abc import Iterator

from drlspec.resolved import ResolvedSpec
from drlspec.spec.transfer import Transfer
from drlspec.validate.core import Issue, error, rule


def _velocity_findings(ctx: ResolvedSpec, agent: str, transfer: Transfer) -> Iterator[Issue]:
    if "index_noise" in transfer.model_fields_set and transfer.index_noise is not None:
        yield error(
            ctx.model_path(agent, "transfer", "index_noise"),
            "index_noise is read only by NeASh in index space: add space: index or remove it",
        )


def _index_findings(ctx: ResolvedSpec, agent: str, transfer: Transfer) -> Iterator[Issue]:
    where = ctx.model_path(agent, "transfer", "space")
    if transfer.kind != "neash":
        yield error(where, "space: index is a NeASh rule; CoSh executes the source's action as it is: remove it")
        return
    if transfer.index_noise is None:
        yield error(
            where,
            "space: index needs index_noise (source and target index steps, epsilon and its epsilon_decay: "
            "the ε that scales the target's noise)",
        )
    if transfer.noise != "gaussian":
        yield error(
            ctx.model_path(agent, "transfer", "noise"),
            "NeASh in index space draws normal noise only: remove noise or use space: velocity",
        )
    if "noise_scale" in transfer.model_fields_set:
        yield error(
            ctx.model_path(agent, "transfer", "noise_scale"),
            "noise_scale (ϱ) scales velocity-space noise; in index space index_noise gives the steps: remove it",
        )
    controls = ctx.spec.agents[agent].controls
    if len(controls) != 1:
        yield error(
            where,
            f"{agent} controls {len(controls)} action dimensions ({', '.join(controls)}); index space steps "
            "through one dimension's ordered values: give each agent one dimension or use space: velocity",
        )


@rule("transfer-space", "4.5")
def transfer_space(ctx: ResolvedSpec) -> Iterator[Issue]:
    """`space: index` is NeASh with index_noise, normal noise and one action dimension per agent;
    `index_noise` is given only with it."""
    for agent, model in ctx.models.items():
        transfer = model.transfer
        if not isinstance(transfer, Transfer):
            continue
        if transfer.space == "index":
            yield from _index_findings(ctx, agent, transfer)
        else:
            yield from _velocity_findings(ctx, agent, transfer)
