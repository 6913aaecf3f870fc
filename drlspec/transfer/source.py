"""A spec's source of knowledge as one casadi ``Function``: observed variables → joint action.

Every agent's ``model.transfer.source`` gives the action of the dimensions it controls (a shared
source may give more; each agent follows its own part).  Expression sources (piecewise
``a if cond else b`` included) and linear sources ``offset + Σ K·input`` are built with the
expression layer's casadi builder; each output is clipped to its action dimension's range (the
velocity limits), and with ``clip_inputs`` each input is first clipped to its declared range.
Code generation turns the function into straight-line njit code (:mod:`drlspec.transfer.codegen`).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import casadi

from drlspec.expr import parse, to_casadi, to_source
from drlspec.resolved import ResolvedSpec, names_in
from drlspec.resolved import variable_ranges as declared_ranges
from drlspec.spec.transfer import ExpressionSource, LinearSource, Transfer


@dataclass(frozen=True)
class SourcePlan:
    """The joint source: its casadi function and what it reads and writes."""

    function: Any
    """``casadi.Function`` from x (one entry per name of ``inputs``) to v (one per action dimension)."""
    inputs: tuple[str, ...]
    """The variables the source reads, in the order of the function's input."""
    dimensions: tuple[str, ...]
    """The action dimensions the function writes, in the action vector's order."""
    formulas: dict[str, str]
    """Per action dimension, the formula the spec gives (drlspec syntax), before clipping."""
    low: tuple[float, ...]
    high: tuple[float, ...]
    """Every action dimension's range: the outputs are clipped to it."""


def file_digest(path: Path) -> str:
    """The sha256 of a file (a saved-policy source: what the generated code records)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def transfer_of(ctx: ResolvedSpec) -> Transfer | None:
    """The run's transfer (run-level: every agent's is the same but for its source), or ``None``."""
    transfers = [model.transfer for model in ctx.models.values()]
    first = transfers[0]
    return first if isinstance(first, Transfer) else None


def dimension_formulas(ctx: ResolvedSpec) -> dict[str, str]:
    """Per controlled action dimension, the formula of its controlling agent's source."""
    formulas: dict[str, str] = {}
    for agent, model in ctx.models.items():
        transfer = model.transfer
        if not isinstance(transfer, Transfer):
            continue
        for dim in ctx.spec.agents[agent].controls:
            formulas[dim] = _formula(transfer.source, dim)
    return formulas


def _formula(source: object, dim: str) -> str:
    if isinstance(source, ExpressionSource):
        return to_source(parse(source.actions[dim]))
    if isinstance(source, LinearSource):
        return to_source(parse(_linear_text(source, dim)))
    raise ValueError(f"a {getattr(source, 'kind', source)!r} source is not an expression of the state")


def _linear_text(source: LinearSource, dim: str) -> str:
    """``offset + K1 * x1 - K2 * x2 …`` without zero terms (``0`` if every term is zero)."""
    offset = float(source.offset.get(dim, 0.0))
    text = repr(offset) if offset else ""
    for gain, name in zip(source.gains[dim], source.inputs, strict=True):
        if gain:
            sign = "-" if gain < 0 else "+"
            term = name if abs(gain) == 1 else f"{abs(float(gain))!r} * {name}"
            text = f"{text} {sign} {term}" if text else (term if gain > 0 else f"-{term}")
    return text or "0"


def action_limits(ctx: ResolvedSpec) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(low, high) of every action dimension, in declaration order."""
    values = [dim.discrete_values() for dim in ctx.spec.actions.dimensions.values()]
    return tuple(min(v) for v in values), tuple(max(v) for v in values)


def build_source(ctx: ResolvedSpec) -> SourcePlan | None:
    """The spec's joint source of knowledge, or ``None`` without transfer."""
    transfer = transfer_of(ctx)
    if transfer is None:
        return None
    formulas = dimension_formulas(ctx)
    parameters = {name: float(value) for name, value in ctx.spec.parameters.items()}
    inputs = tuple(sorted(set().union(*(names_in(text) for text in formulas.values())) - set(parameters)))
    x = casadi.SX.sym("x", len(inputs))
    ranges = declared_ranges(ctx.spec)
    env: dict[str, Any] = dict(parameters)
    for k, name in enumerate(inputs):
        env[name] = x[k]
        if transfer.clip_inputs and name in ranges:
            env[name] = casadi.fmin(casadi.fmax(x[k], ranges[name][0]), ranges[name][1])
    low, high = action_limits(ctx)
    outputs = []
    for j, dim in enumerate(ctx.spec.actions.dimensions):
        value = to_casadi(parse(formulas[dim]), env) if dim in formulas else casadi.SX(0.0)
        outputs.append(casadi.fmin(casadi.fmax(value, low[j]), high[j]))
    function = casadi.Function("source", [x], [casadi.vertcat(*outputs)], ["x"], ["v"])
    return SourcePlan(function, inputs, tuple(ctx.spec.actions.dimensions), formulas, low, high)


def evaluate_source(plan: SourcePlan, values: dict[str, float]) -> list[float]:
    """The source's joint action for named input values (tests, explanations)."""
    x = casadi.DM([float(values[name]) for name in plan.inputs])
    return [float(v) for v in plan.function(x).full().ravel()]
