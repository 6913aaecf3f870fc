"""A variant's linear sources as one smooth symbolic controller of its parameters θ (tune-source's NLP).

θ holds, per action dimension with a linear source, one gain per input and — only if the source
declares an ``offset`` for that dimension — its offset.  The controller is the spec's source
(:mod:`drlspec.transfer.source`) with its input clipping (``clip_inputs``) and its clipping to the
action range as smooth saturations, ``abs(γ)``/``abs(φ)`` inputs as a smooth ``|·|``
(:mod:`drlspec.transfer.smooth_dribbling`), and without the snap to the agents' action grid.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi
import numpy as np

from drlspec.errors import UsageError
from drlspec.expr import parse, to_source
from drlspec.resolved import ResolvedSpec
from drlspec.resolved import variable_ranges as declared_ranges
from drlspec.spec.build import LoadedSpec
from drlspec.spec.transfer import LinearSource, Transfer
from drlspec.transfer.smooth_dribbling import OBSERVED, Relaxation, smooth_abs, smooth_clip
from drlspec.transfer.source import action_limits
from drlspec.transfer.tune import FittedDimension, linear_sources

SUPPORTED = (
    "--method rollouts supports the linear sources of the biped_dribbling kinematic world "
    "(specs/dribbling.yaml: DRL+CoSh, DRL+NeASh, DRL+Transfer) over rho, gamma, phi and abs(gamma), abs(phi)"
)

GAIN_REACH = 3.0
"""Each gain stays within ``K0 ± 3·max(|K0|, 1)``; an offset within half its dimension's range of the shipped one."""


def input_kind(loaded: LoadedSpec, name: str) -> tuple[str, bool]:
    """(observed quantity, whether the input is its absolute value) for a source input; refuses others."""
    if name in OBSERVED:
        return name, False
    derived = loaded.spec.derived.get(name)
    text = to_source(parse(derived.expr)) if derived else ""
    for quantity in OBSERVED:
        if text == f"abs({quantity})":
            return quantity, True
    raise UsageError(f"{loaded.variant}: {SUPPORTED}; its source reads {name!r}")


@dataclass(frozen=True)
class _Dimension:
    name: str
    agent: str
    source: LinearSource
    gains: list[int]
    """Indices of the gains in θ."""
    offset: int | None
    """Index of the offset in θ (``None``: the source declares none; it stays 0)."""


class LinearController:
    """The variant's linear sources, symbolic in θ."""

    def __init__(self, loaded: LoadedSpec, relaxation: Relaxation):
        ctx = ResolvedSpec(loaded)
        transfer = ctx.models[next(iter(ctx.spec.agents))].transfer
        self.clip = isinstance(transfer, Transfer) and transfer.clip_inputs
        self.loaded, self.relaxation = loaded, relaxation
        self.ranges = declared_ranges(loaded.spec)
        self.action_names = list(loaded.spec.actions.dimensions)
        self.low, self.high = action_limits(ctx)
        self.dimensions: list[_Dimension] = []
        k = 0
        for dim, (agent, source) in linear_sources(loaded).items():
            gains = list(range(k, k + len(source.inputs)))
            k += len(gains)
            offset = k if dim in source.offset else None
            k += offset is not None
            self.dimensions.append(_Dimension(dim, agent, source, gains, offset))
        self.size = k

    def initial(self) -> np.ndarray:
        """θ of the shipped sources."""
        theta = np.zeros(self.size)
        for d in self.dimensions:
            theta[d.gains] = [float(g) for g in d.source.gains[d.name]]
            if d.offset is not None:
                theta[d.offset] = float(d.source.offset[d.name])
        return theta

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The box θ stays in (:data:`GAIN_REACH`)."""
        theta0 = self.initial()
        reach = GAIN_REACH * np.maximum(np.abs(theta0), 1.0)
        for d in self.dimensions:
            if d.offset is not None:
                j = self.action_names.index(d.name)
                reach[d.offset] = (self.high[j] - self.low[j]) / 2.0
        return theta0 - reach, theta0 + reach

    def request(self, theta: Any, observed: Any) -> Any:
        """The source's continuous velocity request (one per action dimension) at the observed (ρ, γ, φ)."""
        quantities = dict(zip(OBSERVED, casadi.vertsplit(observed), strict=True))
        eps = self.relaxation.saturation
        outputs: list[Any] = [casadi.SX(0.0)] * len(self.action_names)
        for d in self.dimensions:
            value = theta[d.offset] if d.offset is not None else 0
            for name, k in zip(d.source.inputs, d.gains, strict=True):
                quantity, absolute = input_kind(self.loaded, name)
                x = smooth_abs(quantities[quantity], self.relaxation.angle) if absolute else quantities[quantity]
                if self.clip and name in self.ranges:
                    x = smooth_clip(x, *self.ranges[name], eps)
                value = value + theta[k] * x
            j = self.action_names.index(d.name)
            outputs[j] = smooth_clip(value, self.low[j], self.high[j], eps)
        return casadi.vertcat(*outputs)

    def fitted(self, theta: np.ndarray) -> list[FittedDimension]:
        """The per-dimension report of θ against the shipped gains."""
        theta0, rows = self.initial(), []
        for d in self.dimensions:
            before = float(theta0[d.offset]) if d.offset is not None else 0.0
            after = float(theta[d.offset]) if d.offset is not None else 0.0
            gains0, gains = [float(theta0[k]) for k in d.gains], [float(theta[k]) for k in d.gains]
            rows.append(FittedDimension(d.agent, d.name, list(d.source.inputs), gains0, before, gains, after))
        return rows


__all__ = ["SUPPORTED", "LinearController", "input_kind"]
