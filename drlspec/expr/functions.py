"""The whitelist: every function and constant an expression may use.

Anything not listed here is rejected by the parser. The table is also the
source for error messages ("'cos' expects 1 argument, got 2") and docs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

CONSTANTS: dict[str, float] = {"pi": math.pi, "e": math.e}
"""Builtin constant names; a ``Name`` with one of these ids is not a free variable."""


@dataclass(frozen=True)
class FunctionInfo:
    """Arity, randomness and a one-line description of one whitelisted function."""

    name: str
    min_args: int
    max_args: int | None
    doc: str
    random: bool = False

    @property
    def arity(self) -> tuple[int, int | None]:
        """``(min, max)`` argument count; ``max`` is ``None`` for variadic functions."""
        return self.min_args, self.max_args

    @property
    def signature(self) -> str:
        """A short call signature for docs, e.g. ``clip(x, lo, hi)``."""
        return _SIGNATURES.get(self.name, f"{self.name}(x)")

    def arity_text(self) -> str:
        """Describe the accepted argument count: ``1 argument``, ``at least 2 arguments``."""
        lo, hi = self.min_args, self.max_args
        if hi is None:
            return f"at least {lo} argument{'s' if lo != 1 else ''}"
        if lo == hi:
            return f"{lo} argument{'s' if lo != 1 else ''}"
        return f"between {lo} and {hi} arguments"

    def accepts(self, count: int) -> bool:
        """Whether ``count`` positional arguments are allowed."""
        return count >= self.min_args and (self.max_args is None or count <= self.max_args)


def _fn(name: str, arity: tuple[int, int | None], doc: str, random: bool = False) -> FunctionInfo:
    return FunctionInfo(name, arity[0], arity[1], doc, random)


_ONE = (1, 1)
_TWO = (2, 2)

FUNCTIONS: dict[str, FunctionInfo] = {
    f.name: f
    for f in (
        _fn("cos", _ONE, "cosine of an angle in radians"),
        _fn("sin", _ONE, "sine of an angle in radians"),
        _fn("tan", _ONE, "tangent of an angle in radians"),
        _fn("acos", _ONE, "arc cosine, in radians"),
        _fn("asin", _ONE, "arc sine, in radians"),
        _fn("atan", _ONE, "arc tangent, in radians"),
        _fn("exp", _ONE, "e raised to the power x"),
        _fn("log", _ONE, "natural logarithm"),
        _fn("sqrt", _ONE, "square root"),
        _fn("abs", _ONE, "absolute value"),
        _fn("floor", _ONE, "largest integer not greater than x"),
        _fn("sign", _ONE, "-1, 0 or 1 according to the sign of x"),
        _fn("atan2", _TWO, "angle of the point (x, y) in radians, atan2(y, x)"),
        _fn("hypot", _TWO, "Euclidean length sqrt(x*x + y*y)"),
        _fn("min", (2, None), "smallest of the arguments"),
        _fn("max", (2, None), "largest of the arguments"),
        _fn("clip", (3, 3), "x limited to the interval [lo, hi]"),
        _fn("wrap_angle", _ONE, "angle in radians wrapped to [-pi, pi)"),
        _fn("wrap_deg", _ONE, "angle in degrees wrapped to [-180, 180)"),
        _fn("deg", _ONE, "radians converted to degrees"),
        _fn("rad", _ONE, "degrees converted to radians"),
        _fn("round", _ONE, "nearest integer, halves rounded away from zero"),
        _fn("uniform", _TWO, "random draw, uniform on [lo, hi)", random=True),
        _fn("normal", _TWO, "random draw, normal with mean mu and std sigma", random=True),
    )
}
"""Every function an expression may call, by name."""

_SIGNATURES = {
    "atan2": "atan2(y, x)",
    "hypot": "hypot(x, y)",
    "min": "min(a, b, ...)",
    "max": "max(a, b, ...)",
    "clip": "clip(x, lo, hi)",
    "uniform": "uniform(lo, hi)",
    "normal": "normal(mu, sigma)",
}


def random_functions() -> frozenset[str]:
    """Names of the functions that are random draws."""
    return frozenset(name for name, info in FUNCTIONS.items() if info.random)
