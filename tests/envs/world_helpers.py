"""Helpers the world tests share: compiling a world, state vectors, stepping, trajectories, generated envs."""

from __future__ import annotations

import importlib
import re
import sys
from collections.abc import Callable, Iterator, Sequence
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


def pymunk_spec(tmp: Path, spec: str, problem: str, simulator: str) -> Path:
    """A copy of a shipped spec in ``tmp`` choosing ``world: pymunk``, its problem renamed ``<problem>_pymunk``."""
    text = (ROOT / "specs" / spec).read_text(encoding="utf-8")
    text = text.replace(f"\n  name: {problem}\n", f"\n  name: {problem}_pymunk\n", 1)
    text = text.replace(f"\n  name: {simulator}\n", f"\n  name: {simulator}\n  world: pymunk\n", 1)
    # The kinematic world's contact rule has no meaning for pymunk, which refuses its parameters.
    text = re.sub(r"\n    contact_(radius|angle): [^\n]*", "", text)
    path = tmp / spec
    path.write_text(text, encoding="utf-8")
    return path


def pymunk_packages(out: Path) -> Iterator[Callable[[str], ModuleType]]:
    """Generate the pymunk variants of both problems (DRL-Ind) into ``out``; yield ``importlib.import_module``."""
    from drlspec.api import generate
    from drlspec.resolved.simulators import DRIBBLING, PUSHING

    generate(str(pymunk_spec(out, "ball_pushing.yaml", "ball_pushing", PUSHING.name)), str(out), "DRL-Ind")
    generate(str(pymunk_spec(out, "dribbling.yaml", "ball_dribbling", DRIBBLING.name)), str(out), "DRL-Ind")
    sys.path.insert(0, str(out))
    yield importlib.import_module
    sys.path.remove(str(out))
