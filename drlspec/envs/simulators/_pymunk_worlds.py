"""Which module implements each simulator in each fidelity (``dynamics.world``), without importing pymunk.

Generated environments import ``drlspec.envs.simulators.<module> as simulator`` and call its
``make_reset`` / ``make_step``. A simulator without a pymunk world maps to its own module; the
validator refuses ``world: pymunk`` for it (``simulator-world-available``).
"""

from __future__ import annotations

PYMUNK_MODULES = {
    "differential_robot_pushing": "pymunk_pushing",
    "biped_dribbling": "pymunk_dribbling",
    "biped_kicking": "pymunk_kicking",
}
"""Simulator name → the module of its pymunk world."""


def world_module(simulator: str, world: str) -> str:
    """The module (in :mod:`drlspec.envs.simulators`) of ``simulator`` in fidelity ``world``."""
    return PYMUNK_MODULES.get(simulator, simulator) if world == "pymunk" else simulator
