"""Pure-Python scalar helpers behind the whitelisted functions that ``math`` lacks.

They are written in the subset of Python that numba compiles, so
:mod:`drlspec.expr.runtime_helpers` can wrap them with ``numba.njit``; the
evaluator uses them directly (this module does not import numba).
"""

from __future__ import annotations

import math

_PI = math.pi
_TWO_PI = 2.0 * math.pi


def clip(x: float, lo: float, hi: float) -> float:
    """``x`` limited to ``[lo, hi]`` (NaN stays NaN)."""
    return min(max(x, lo), hi)


def wrap_angle(x: float) -> float:
    """Angle ``x`` in radians wrapped to ``[-pi, pi)``."""
    y = (x + _PI) % _TWO_PI - _PI
    if y >= _PI:
        y -= _TWO_PI
    return y


def wrap_deg(x: float) -> float:
    """Angle ``x`` in degrees wrapped to ``[-180, 180)``."""
    y = (x + 180.0) % 360.0 - 180.0
    if y >= 180.0:
        y -= 360.0
    return y


def sign(x: float) -> float:
    """``1.0``, ``-1.0`` or ``0.0`` according to the sign of ``x`` (NaN stays NaN)."""
    if x > 0:
        return 1.0
    if x < 0:
        return -1.0
    return x * 0.0


def deg(x: float) -> float:
    """Radians to degrees."""
    return math.degrees(x)


def rad(x: float) -> float:
    """Degrees to radians."""
    return math.radians(x)


def round_half_away(x: float) -> float:
    """Nearest integer as a float, halves rounded away from zero (like MATLAB's ``round``)."""
    ax = abs(x)
    if not ax < 4.5e15:  # already integral, infinite or NaN
        return x * 1.0
    whole = float(math.floor(ax))
    if ax - whole >= 0.5:
        whole += 1.0
    return whole if x >= 0 else -whole
