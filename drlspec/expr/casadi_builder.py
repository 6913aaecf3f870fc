"""Casadi builder behind :func:`drlspec.expr.emit.to_casadi` (imported lazily with casadi)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from functools import reduce
from typing import Any

from drlspec.expr.functions import CONSTANTS
from drlspec.expr.nodes import (
    Binary,
    Bool,
    BoolOp,
    Call,
    Compare,
    Expr,
    ExprError,
    IfElse,
    Name,
    Number,
    Unary,
)

_COMPARE_FUNCTIONS = {"<": "lt", "<=": "le", ">": "gt", ">=": "ge", "==": "eq", "!=": "ne"}
_SAME_NAME = ("cos", "sin", "tan", "acos", "asin", "atan", "exp", "log", "sqrt", "floor", "sign")


class CasadiBuilder:
    """Recursive builder of casadi expressions; ``ca`` is the casadi module."""

    def __init__(self, ca: Any, env: Mapping[str, Any]):
        self.ca = ca
        self.env = env
        self.compare: dict[str, Callable[[Any, Any], Any]] = {
            op: getattr(ca, fn) for op, fn in _COMPARE_FUNCTIONS.items()
        }
        self.unary: dict[str, Callable[[Any], Any]] = {n: getattr(ca, n) for n in _SAME_NAME}
        self.unary |= {
            "abs": ca.fabs,
            "wrap_angle": lambda x: ca.atan2(ca.sin(x), ca.cos(x)),
            "wrap_deg": lambda x: x - 360.0 * ca.floor((x + 180.0) / 360.0),
            "deg": lambda x: x * (180.0 / math.pi),
            "rad": lambda x: x * (math.pi / 180.0),
            "round": lambda x: ca.sign(x) * ca.floor(ca.fabs(x) + 0.5),
        }

    def build(self, expr: Expr) -> Any:
        """Casadi value of ``expr``."""
        ca = self.ca
        match expr:
            case Number(value=value) | Bool(value=value):
                return ca.DM(float(value))
            case Name(id=ident):
                return self.lookup(ident)
            case Unary(op=op, operand=operand):
                value = self.build(operand)
                return ca.logic_not(value) if op == "not" else (-value if op == "-" else value)
            case Binary(op=op, left=left, right=right):
                return self.binary(op, self.build(left), self.build(right))
            case Compare(ops=ops, operands=operands):
                values = [self.build(o) for o in operands]
                pairs = zip(ops, values, values[1:], strict=False)
                tests = [self.compare[op](a, b) for op, a, b in pairs]
                return reduce(ca.logic_and, tests)
            case BoolOp(op=op, values=values):
                logic = ca.logic_and if op == "and" else ca.logic_or
                return reduce(logic, [self.build(v) for v in values])
            case IfElse(test=test, body=body, orelse=orelse):
                return ca.if_else(self.build(test), self.build(body), self.build(orelse))
            case Call(func=func, args=args):
                return self.call(func, [self.build(a) for a in args])
        raise TypeError(f"not an expression node: {expr!r}")

    def lookup(self, ident: str) -> Any:
        """Value of a name: builtin constant or ``env`` entry."""
        if ident in CONSTANTS:
            return self.ca.DM(CONSTANTS[ident])
        if ident not in self.env:
            raise ExprError(f"name '{ident}' has no value in the casadi environment")
        value = self.env[ident]
        return self.ca.DM(float(value)) if isinstance(value, int | float) else value

    def binary(self, op: str, a: Any, b: Any) -> Any:
        """Arithmetic; ``%`` keeps Python's sign convention (``a - b*floor(a/b)``)."""
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "*":
            return a * b
        if op == "/":
            return a / b
        if op == "**":
            return self.ca.power(a, b)
        return a - b * self.ca.floor(a / b)

    def call(self, func: str, args: list[Any]) -> Any:
        """A whitelisted function applied to casadi arguments."""
        ca = self.ca
        if func in self.unary:
            return self.unary[func](args[0])
        if func in ("min", "max"):
            return reduce(ca.fmin if func == "min" else ca.fmax, args)
        if func == "clip":
            return ca.fmin(ca.fmax(args[0], args[1]), args[2])
        if func == "atan2":
            return ca.atan2(args[0], args[1])
        if func == "hypot":
            return ca.sqrt(args[0] * args[0] + args[1] * args[1])
        if func in ("uniform", "normal"):
            raise ExprError("random draws cannot be used in casadi expressions")
        raise ExprError(f"unknown function '{func}'")
