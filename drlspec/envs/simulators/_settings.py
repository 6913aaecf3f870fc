"""Reading a kinematic or pymunk world's parameters: the simulator's validated ones and the time step."""

from __future__ import annotations

from typing import Any, TypeVar

from drlspec.resolved.simulators import SimulatorParameters

P = TypeVar("P", bound=SimulatorParameters)

WORLD_KEYS = ("time_step", "layout")
"""Entries the generated env adds for the world itself; every other entry is a simulator parameter."""


def world_settings(model: type[P], parameters: dict[str, Any], default_time_step: float) -> tuple[P, float]:
    """The simulator parameters validated by ``model`` and the time step (``default_time_step`` unless given)."""
    given = {k: v for k, v in parameters.items() if k not in WORLD_KEYS}
    return model.model_validate(given), float(parameters.get("time_step", default_time_step))
