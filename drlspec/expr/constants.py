"""Constant sub-expressions must have a finite real value: ``10 ** 10 ** 10`` is refused, not infinite.

The check folds only the parts of an expression without names, in float arithmetic (``math.pow``),
so it never builds a huge Python integer however the constants are written.
"""

from __future__ import annotations

import math

from drlspec.expr.nodes import Binary, Expr, Number, Unary

OVERFLOW_MSG = "this constant expression has no finite real value in 64-bit floats (it overflows, or is not real)"
ZERO_MSG = "division by zero in a constant expression"


def fold(op: str, left: float, right: float) -> float:
    """``left op right`` in float arithmetic: never a huge Python integer, a complex or an infinite value."""
    if op == "**":
        return math.pow(left, right)
    if op == "%":
        return left % right
    if op == "/":
        return left / right
    return {"+": left + right, "-": left - right, "*": left * right}[op]


class _Problem(Exception):
    pass


def _value(expr: Expr) -> float | None:
    """The value of a constant (sub-)expression, ``None`` when it has names or calls."""
    if isinstance(expr, Number):
        return expr.value
    if isinstance(expr, Unary) and expr.op != "not":
        inner = _value(expr.operand)
        return None if inner is None else (-inner if expr.op == "-" else inner)
    if isinstance(expr, Binary):
        left, right = _value(expr.left), _value(expr.right)
        if left is None or right is None:
            return None
        try:
            value = fold(expr.op, left, right)
        except ZeroDivisionError:
            raise _Problem(ZERO_MSG) from None
        except (OverflowError, ValueError):
            raise _Problem(OVERFLOW_MSG) from None
        if not math.isfinite(value):
            raise _Problem(OVERFLOW_MSG)
        return value
    return None


def constant_problem(expr: Expr) -> str | None:
    """Why a constant part of ``expr`` has no finite value (overflow, division by zero), or ``None``."""
    from drlspec.expr.nodes import walk

    for node in walk(expr):
        if isinstance(node, Binary):
            try:
                _value(node)
            except _Problem as problem:
                return str(problem)
    return None
