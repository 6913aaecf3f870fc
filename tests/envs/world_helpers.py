"""Helpers the world tests share: compiling a world, state vectors, stepping, trajectories, generated envs."""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from drlspec.runtime.kernel import ENV_SIGS

ROOT = Path(__file__).resolve().parents[2]
Step = Callable[..., None]


def compiled(world: ModuleType, **parameters: Any) -> tuple[Step, Step]:
    """reset and step of ``world`` with these parameters, compiled to the kernel's signatures."""
    reset, step = world.make_reset(parameters), world.make_step(parameters)
    reset.compile(ENV_SIGS["reset"].args)  # type: ignore[attr-defined]
    step.compile(ENV_SIGS["step"].args)  # type: ignore[attr-defined]
    return reset, step


def vector(slots: dict[str, int], values: dict[str, float]) -> np.ndarray:
    """A state vector with the named slots set to ``values`` (the rest 0)."""
    s = np.zeros(len(slots))
    for name, value in values.items():
        s[slots[name]] = value
    return s


def advance(step: Step, s: np.ndarray, action: Sequence[float], seed: int = 0) -> np.ndarray:
    """The state after one step from ``s`` under ``action`` with a generator seeded by ``seed``."""
    out = np.zeros(s.size)
    step(s, np.array(action), np.random.default_rng(seed), out)
    return out


def trajectory(
    reset: Step,
    step: Step,
    size: int,
    seed: int,
    action: Callable[[int, np.ndarray], Sequence[float]],
    steps: int,
    episodes: int = 1,
) -> np.ndarray:
    """Every state of ``episodes`` episodes of ``steps`` steps from one seed; ``action(t, s)`` picks each action."""
    rng = np.random.default_rng(seed)
    s, out, rows = np.zeros(size), np.zeros(size), []
    for _ in range(episodes):
        reset(s, rng)
        for t in range(steps):
            step(s, np.array(action(t, s)), rng, out)
            s[:] = out
            rows.append(s.copy())
    return np.array(rows)


def kinematic_env(problem: str) -> Any:
    """The checked-in generated ``env`` module of ``problem`` (kinematic world)."""
    sys.path.insert(0, str(ROOT / "generated"))
    try:
        return importlib.import_module(f"{problem}.env")
    finally:
        sys.path.remove(str(ROOT / "generated"))
