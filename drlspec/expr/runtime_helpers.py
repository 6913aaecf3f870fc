"""Scalar helpers that generated modules import (``from drlspec.expr.runtime_helpers import ...``).

Each is a :mod:`drlspec.expr.scalar` function compiled with ``numba.njit`` when
numba is installed, so generated code can call it from jitted and plain Python
alike; without numba the plain functions are exported unchanged. Compilation
happens lazily, on the first call with given argument types.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Callable
from typing import Any, TypeVar, cast

from drlspec.expr import scalar

F = TypeVar("F", bound=Callable[..., Any])

HAVE_NUMBA = importlib.util.find_spec("numba") is not None
"""Whether the helpers below are numba-compiled."""


def _jit(func: F) -> F:
    """``numba.njit(cache=False)(func)`` if numba is available, else ``func`` unchanged."""
    if not HAVE_NUMBA:  # pragma: no cover - numba is optional
        return func
    import numba

    return cast(F, numba.njit(cache=False)(func))


clip = _jit(scalar.clip)
wrap_angle = _jit(scalar.wrap_angle)
wrap_deg = _jit(scalar.wrap_deg)
sign = _jit(scalar.sign)
deg = _jit(scalar.deg)
rad = _jit(scalar.rad)
round_half_away = _jit(scalar.round_half_away)

__all__ = [
    "HAVE_NUMBA",
    "clip",
    "deg",
    "rad",
    "round_half_away",
    "sign",
    "wrap_angle",
    "wrap_deg",
]
