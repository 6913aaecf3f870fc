"""Resources: memory cells of DRL vs its CRL counterpart and the Eq. (3.1) action-search ratio."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

from drlspec.resolved import ResolvedSpec
from drlspec.spec.learning import Model, RBFFeatures
from drlspec.spec.models import Spec
from drlspec.validate.core import Issue, info, rule, warning

LARGE_JOINT_ACTION_SPACE = 1000


def feature_count(model: Model, state: list[str]) -> int | None:
    """Number of features (RBF cores or table cells) over ``state``; ``None`` if not covered."""
    features = model.features
    sizes: list[int] = []
    for var in state:
        if isinstance(features, RBFFeatures):
            axis = features.cores.get(var)
            if axis is None:
                return None
            sizes.append(axis if isinstance(axis, int) else len(axis.centres))
        else:
            if var not in features.cells:
                return None
            sizes.append(features.cells[var])
    return math.prod(sizes)


def action_count(spec: Spec, agent: str) -> int:
    """Number of discrete actions an agent chooses from."""
    chosen = spec.agents[agent]
    if chosen.actions != "product":
        return len(spec.actions.exclusive.get(chosen.actions, {}))
    dims = spec.actions.dimensions
    return math.prod(len(dims[d].discrete_values()) for d in chosen.controls if d in dims)


@dataclass(frozen=True)
class Resources:
    """Memory and action-search figures for a spec and its centralized counterpart."""

    cells: dict[str, int]
    crl_cells: int | None
    actions: dict[str, int]
    joint_actions: int

    @property
    def total(self) -> int:
        """Memory cells of all agents together."""
        return sum(self.cells.values())

    @property
    def search_ratio(self) -> float:
        """Eq. (3.1): Π|N^m| / Σ|N^m|, the action-selection saving of DRL."""
        return self.joint_actions / sum(self.actions.values())


def resources(ctx: ResolvedSpec) -> Resources | None:
    """The resource comparison, or ``None`` if some agent's features do not cover its state."""
    cells: dict[str, int] = {}
    actions: dict[str, int] = {}
    for name in ctx.spec.agents:
        count = feature_count(ctx.models[name], ctx.state_of(name))
        if count is None:
            return None
        actions[name] = action_count(ctx.spec, name)
        cells[name] = count * actions[name]
    dims = ctx.spec.actions.dimensions.values()
    joint_actions = math.prod(len(d.discrete_values()) for d in dims)
    joint_state = ctx.joint_state()
    shared = ctx.models[next(iter(ctx.spec.agents))]
    joint_features = feature_count(shared, joint_state)
    crl = None if joint_features is None else joint_features * joint_actions
    return Resources(cells, crl, actions, joint_actions)


@rule("resources-memory", "4.5")
def memory(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Memory cells (features × actions) per agent and in total, against the CRL counterpart."""
    found = resources(ctx)
    if found is None:
        return
    parts = ", ".join(f"{name} {cells:,}" for name, cells in found.cells.items())
    text = f"memory cells: {parts}"
    if ctx.is_decentralized:
        text += f"; total {found.total:,}"
        if found.crl_cells:
            share = 100 * found.total / found.crl_cells
            text += f" vs {found.crl_cells:,} for the CRL counterpart ({share:.1f} %)"
    yield info(("agents",), text)


@rule("resources-action-search", "4.5")
def action_search(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Eq. (3.1) and a warning when the CRL joint action space is impractically large."""
    found = resources(ctx)
    if found is None or not ctx.is_decentralized:
        return
    sizes = " × ".join(str(n) for n in found.actions.values())
    yield info(
        ("actions",),
        (
            f"action search (Eq. 3.1): the CRL counterpart searches {found.joint_actions:,} joint "
            f"actions ({sizes}) against {sum(found.actions.values())} for DRL, a ratio of "
            f"{found.search_ratio:.2f}"
        ),
    )
    if found.joint_actions >= LARGE_JOINT_ACTION_SPACE:
        yield warning(
            ("actions", "dimensions"),
            (
                f"the centralized joint action space has {found.joint_actions:,} actions ({sizes}): "
                "a CRL counterpart is impractical to learn here; compare against DRL-Ind instead"
            ),
        )
