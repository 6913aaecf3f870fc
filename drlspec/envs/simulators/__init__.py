"""The built-in simulators behind ``dynamics: {kind: simulator}``.

Their names, variables and parameter schemas are registered in
:mod:`drlspec.resolved.simulators`, so specs using them validate and generate. Ball-pushing
and ball-dribbling have two worlds each, chosen by ``dynamics.world``: ``kinematic`` (the
original code's models, compiled) and ``pymunk`` (``pymunk_pushing``, ``pymunk_dribbling``:
contact by collision with the robot's outline, on the Python path), and so has in-walk
kicking (``pymunk_kicking``: the touch by collision, the kick speed by the code's law).
:func:`factory` makes the functions of a registered simulator whose physics is pending: they
raise :class:`SimulatorUnavailable`.
"""

from __future__ import annotations

from typing import Any, NoReturn

from numba import njit

from drlspec.errors import DrlspecError


class SimulatorUnavailable(DrlspecError, NotImplementedError):
    """The simulator is registered but its physics is not available in this version."""


def unavailable_message(name: str) -> str:
    """Why simulator ``name`` cannot run."""
    return (
        f"the '{name}' simulator is registered (its specs validate and generate) but its "
        "physics is not implemented in this version of drlspec, so it cannot be trained yet"
    )


def unavailable(name: str) -> NoReturn:
    """Raise the explanation for simulator ``name``."""
    raise SimulatorUnavailable(unavailable_message(name))


def factory(name: str) -> tuple[Any, Any]:
    """``make_reset`` and ``make_step`` for a pending simulator.

    They succeed, so a generated module imports (tools that import every module keep
    working); the functions they make raise :class:`SimulatorUnavailable` when called, and
    the Gymnasium and PettingZoo views raise it when built (the module's ``UNAVAILABLE``).
    """
    message = unavailable_message(name)

    @njit
    def pending_reset(s: Any, rng: Any) -> None:
        raise SimulatorUnavailable(message)

    @njit
    def pending_step(s: Any, a: Any, rng: Any, s_next: Any) -> None:
        raise SimulatorUnavailable(message)

    def make_reset(parameters: dict[str, Any]) -> Any:
        return pending_reset

    def make_step(parameters: dict[str, Any]) -> Any:
        return pending_step

    return make_reset, make_step
