"""A small numeric evaluator over plain floats, for tests and the validator's sampling checks.

It follows the semantics of the code :func:`drlspec.expr.emit.to_python`
generates: Python operators and ``math`` functions, short-circuit
``and``/``or``, only the taken branch of ``a if c else b``, and random draws
consuming the generator in the same order (so the same seed gives the same
values). Math errors (``ZeroDivisionError``, domain ``ValueError``,
``OverflowError``) propagate as they would in generated code.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Mapping
from typing import Any, get_args

import numpy as np

from drlspec.expr import scalar
from drlspec.expr.functions import CONSTANTS
from drlspec.expr.nodes import (
    Binary,
    BinaryOp,
    Bool,
    BoolOp,
    Call,
    Compare,
    CompareOp,
    Expr,
    ExprError,
    IfElse,
    Name,
    Number,
    Unary,
)

Value = float | bool


def _operators(names: str) -> tuple[Callable[[Any, Any], Any], ...]:
    return tuple(getattr(operator, name) for name in names.split())


_BINARY: dict[str, Callable[[Any, Any], Any]] = dict(
    zip(get_args(BinaryOp), _operators("add sub mul truediv pow mod"), strict=True)
)
_COMPARE: dict[str, Callable[[Any, Any], bool]] = dict(
    zip(get_args(CompareOp), _operators("lt le gt ge eq ne"), strict=True)
)
_MATH = ("cos", "sin", "tan", "acos", "asin", "atan", "exp", "log", "sqrt", "floor", "atan2")
_SCALAR = ("sign", "clip", "wrap_angle", "wrap_deg", "deg", "rad")
_FUNCTIONS: dict[str, Callable[..., Any]] = (
    {name: getattr(math, name) for name in (*_MATH, "hypot")}
    | {name: getattr(scalar, name) for name in _SCALAR}
    | {"abs": abs, "min": min, "max": max, "round": scalar.round_half_away}
)


def evaluate(expr: Expr, env: Mapping[str, float], rng: np.random.Generator | None = None) -> Value:
    """Value of ``expr`` with free names bound by ``env``; ``rng`` is needed for random draws."""
    return _Evaluator(env, rng).value(expr)


class _Evaluator:
    def __init__(self, env: Mapping[str, float], rng: np.random.Generator | None):
        self.env = env
        self.rng = rng

    def value(self, expr: Expr) -> Any:
        """Recursive evaluation of one node."""
        match expr:
            case Number(value=value) | Bool(value=value):
                return value
            case Name(id=ident):
                return self.lookup(ident)
            case Unary(op=op, operand=operand):
                inner = self.value(operand)
                return (not inner) if op == "not" else (-inner if op == "-" else +inner)
            case Binary(op=op, left=left, right=right):
                return self.binary(op, self.value(left), self.value(right))
            case Compare():
                return self.compare(expr)
            case BoolOp(op=op, values=values):
                return self.boolean(op, values)
            case IfElse(test=test, body=body, orelse=orelse):
                return self.value(body) if self.value(test) else self.value(orelse)
            case Call(func=func, args=args):
                return self.call(func, [self.value(a) for a in args])
        raise TypeError(f"not an expression node: {expr!r}")

    def lookup(self, ident: str) -> Any:
        """A builtin constant or a value from ``env``."""
        if ident in CONSTANTS:
            return CONSTANTS[ident]
        try:
            return self.env[ident]
        except KeyError:
            raise ExprError(f"name '{ident}' has no value") from None

    @staticmethod
    def binary(op: str, left: Any, right: Any) -> Any:
        """Python arithmetic; a complex result (negative ** fractional) is a domain error."""
        result = _BINARY[op](left, right)
        if isinstance(result, complex):
            raise ValueError("math domain error: negative number raised to a fractional power")
        return result

    def compare(self, expr: Compare) -> bool:
        """A chained comparison, evaluating each operand at most once, left to right."""
        left = self.value(expr.operands[0])
        for cmp, operand in zip(expr.ops, expr.operands[1:], strict=True):
            right = self.value(operand)
            if not _COMPARE[cmp](left, right):
                return False
            left = right
        return True

    def boolean(self, op: str, values: tuple[Expr, ...]) -> Any:
        """Python's short-circuit ``and``/``or``, returning the deciding operand."""
        result: Any = None
        for node in values:
            result = self.value(node)
            if (op == "and") != bool(result):
                return result
        return result

    def call(self, func: str, args: list[Any]) -> Any:
        """A whitelisted function, or a random draw from ``rng``."""
        if func in ("uniform", "normal"):
            if self.rng is None:
                raise ExprError(f"'{func}' is a random draw: evaluating it needs an rng")
            lo, hi = args
            if func == "uniform":
                return lo + (hi - lo) * float(self.rng.random())
            return lo + hi * float(self.rng.standard_normal())
        function = _FUNCTIONS.get(func)
        if function is None:
            raise ExprError(f"unknown function '{func}'")
        return function(*args)
