"""The tuned parameters: ``--param NAME=LOW:HIGH:STEP`` as a grid over a spec path of the variant's model.

A parameter is a short name (``alpha`` → ``model.learning.alpha``) or a dotted path into the model
(``model.coordination.kappa``, ``agents.agent_x.model.learning.alpha``). It must name a numeric
setting the variant's model has; a value is written into the variant's ``overrides``, so every
evaluated point is a spec that passes the validator like any shipped variant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel

from drlspec.errors import UsageError
from drlspec.spec.build import LoadedSpec

ALIASES: dict[str, tuple[str, ...]] = {
    "alpha": ("model", "learning", "alpha"),
    "lambda": ("model", "learning", "lambda"),
    "gamma": ("model", "learning", "gamma"),
    "q_init": ("model", "learning", "q_init"),
    "epsilon": ("model", "exploration", "epsilon"),
    "temperature": ("model", "exploration", "temperature"),
    "decay": ("model", "exploration", "decay", "rate"),
    "kappa": ("model", "coordination", "kappa"),
    "beta": ("model", "coordination", "beta"),
    "transfer_decay": ("model", "transfer", "decay", "rate"),
    "noise_scale": ("model", "transfer", "noise_scale"),
}
"""Short names of the settings the thesis tuned, and their spec paths."""

MAX_NODES = 1000
"""Grid nodes allowed per parameter."""


@dataclass(frozen=True)
class Dimension:
    """One tuned parameter: its spec path and the grid LOW, LOW + STEP, …, HIGH."""

    name: str
    path: tuple[str, ...]
    low: float
    high: float
    step: float
    integer: bool
    """Whether every grid value is a whole number (written as an int)."""

    @property
    def nodes(self) -> int:
        """How many grid values there are."""
        return round((self.high - self.low) / self.step) + 1

    def value(self, index: int) -> float | int:
        """The grid value at ``index`` (clipped to the grid)."""
        index = min(max(index, 0), self.nodes - 1)
        raw = round(self.low + index * self.step, 10)
        return int(raw) if self.integer else raw

    def snap(self, value: float) -> int:
        """The index of the grid value nearest to ``value``."""
        return min(max(round((value - self.low) / self.step), 0), self.nodes - 1)

    @property
    def dotted(self) -> str:
        """The spec path as ``model.learning.alpha``."""
        return ".".join(self.path)


def _number(text: str, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"--param {what}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise UsageError(f"--param {what}: {text!r} is not a finite number")
    return value


def resolve_path(name: str) -> tuple[str, ...]:
    """The spec path of a short name or dotted path; unknown names are refused with the known ones."""
    if name in ALIASES:
        return ALIASES[name]
    parts = tuple(name.split("."))
    if parts[0] == "model" and len(parts) >= 3:
        return parts
    if parts[0] == "agents" and len(parts) >= 5 and parts[2] == "model":
        return parts
    known = ", ".join(f"{alias} ({'.'.join(path)})" for alias, path in ALIASES.items())
    raise UsageError(
        f"--param {name!r}: unknown parameter; use one of {known}, or a dotted path into the model "
        "(model.<section>.<setting> or agents.<agent>.model.<section>.<setting>)"
    )


def parse_param(text: str) -> Dimension:
    """``NAME=LOW:HIGH:STEP`` as a :class:`Dimension` (not yet checked against a spec)."""
    name, equals, grid = text.partition("=")
    parts = grid.split(":")
    if not equals or not name or len(parts) != 3:
        raise UsageError(f"--param {text!r}: expected NAME=LOW:HIGH:STEP, e.g. alpha=0.05:0.5:0.05")
    low, high, step = (_number(part, name) for part in parts)
    if step <= 0 or high < low:
        raise UsageError(f"--param {name}: need LOW ≤ HIGH and STEP > 0 (got {low:g}:{high:g}:{step:g})")
    dimension = Dimension(name, resolve_path(name), low, high, step, all(v.is_integer() for v in (low, high, step)))
    if dimension.nodes > MAX_NODES:
        raise UsageError(f"--param {name}: {dimension.nodes} grid values; at most {MAX_NODES} are allowed")
    if abs(dimension.low + (dimension.nodes - 1) * step - high) > 1e-9 * max(1.0, abs(high)):
        raise UsageError(f"--param {name}: (HIGH − LOW) must be a whole number of STEPs ({low:g}:{high:g}:{step:g})")
    return dimension


def _field(model: BaseModel, part: str) -> Any:
    for attribute, info in type(model).model_fields.items():
        if part in (attribute, info.alias):
            return getattr(model, attribute)
    raise KeyError(part)


def model_value(loaded: LoadedSpec, path: tuple[str, ...]) -> dict[str, Any]:
    """The value at ``path`` in each concerned agent's effective model (``KeyError`` if one has no such setting)."""
    agents = [path[1]] if path[0] == "agents" else list(loaded.models)
    inner = path[3:] if path[0] == "agents" else path[1:]
    found = {}
    for agent in agents:
        node: Any = loaded.models[agent]
        for part in inner:
            if not isinstance(node, BaseModel):
                raise KeyError(part)
            node = _field(node, part)
        found[agent] = node
    return found


def check_dimension(loaded: LoadedSpec, dimension: Dimension) -> float:
    """The variant's current value of ``dimension``; refuses a setting its model lacks or does not hold a number."""
    variant = loaded.variant or "the base"
    if dimension.path[0] == "agents" and dimension.path[1] not in loaded.models:
        raise UsageError(
            f"--param {dimension.name}: {variant} has no agent {dimension.path[1]!r}; "
            f"its agents: {', '.join(loaded.models)}"
        )
    try:
        values = model_value(loaded, dimension.path)
    except KeyError as err:
        raise UsageError(
            f"--param {dimension.name}: {variant}'s model has no setting {dimension.dotted} "
            f"(no {err.args[0]!r} there); tunable: {', '.join(tunable(loaded))}"
        ) from None
    found = list(values.values())
    numeric = all(isinstance(v, int | float) and not isinstance(v, bool) for v in found)
    if not numeric or len(set(found)) != 1:
        raise UsageError(
            f"--param {dimension.name}: {dimension.dotted} of {variant} is not one number "
            f"({values}); tune each agent's agents.<agent>.model path instead"
        )
    return float(found[0])


def tunable(loaded: LoadedSpec) -> list[str]:
    """The short names this variant's model has numbers for, with their current values."""
    names = []
    for alias, path in ALIASES.items():
        try:
            values = set(map(repr, model_value(loaded, path).values()))
        except KeyError:
            continue
        if len(values) == 1:
            names.append(f"{alias}={values.pop()}")
    return names
