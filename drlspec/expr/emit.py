"""Emitters: expression tree to Python source, to drlspec syntax, and to casadi.

The Python emitter writes only what it builds itself: names come from the
caller's ``name`` callback, numbers from ``repr(float(value))``, functions from
fixed tables; no user text is ever copied into the output.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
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
    walk,
)

# Precedence levels, loosest first (as in Python's grammar).
_IF, _OR, _AND, _NOT, _CMP, _ADD, _MUL, _UNARY, _POW, _ATOM = range(10)
_BINARY_PREC = {"+": _ADD, "-": _ADD, "*": _MUL, "/": _MUL, "%": _MUL, "**": _POW}
_MATH = frozenset({"cos", "sin", "tan", "acos", "asin", "atan", "exp", "log", "sqrt", "floor", "atan2", "hypot"})
_BUILTINS = frozenset({"abs", "min", "max"})
_HELPERS = {n: n for n in ("clip", "wrap_angle", "wrap_deg", "sign", "deg", "rad")} | {"round": "round_half_away"}
_ATOMIC = re.compile(r"[A-Za-z_][\w.]*(\[[^\[\]]*\])*")


class _Printer:
    """Renders a tree with minimal parentheses; subclasses choose names, numbers and calls."""

    def text(self, expr: Expr) -> str:
        """The source text of ``expr``, without outer parentheses."""
        return self.render(expr)[0]

    def wrap(self, expr: Expr, min_prec: int) -> str:
        """Render ``expr`` in a position that needs at least ``min_prec``."""
        text, prec = self.render(expr)
        return f"({text})" if prec < min_prec else text

    def args(self, args: tuple[Expr, ...]) -> str:
        """Comma-separated call arguments."""
        return ", ".join(self.wrap(a, _IF) for a in args)

    def render(self, expr: Expr) -> tuple[str, int]:
        """Text and precedence level of ``expr``."""
        match expr:
            case Number(value=value):
                return self.number(value)
            case Bool(value=value):
                return ("True" if value else "False"), _ATOM
            case Name(id=ident):
                return self.name(ident), _ATOM
            case Unary(op="not", operand=operand):
                return f"not {self.wrap(operand, _NOT)}", _NOT
            case Unary(op=op, operand=operand):
                return f"{op}{self.wrap(operand, _UNARY)}", _UNARY
            case Binary(op="**", left=left, right=right):
                return f"{self.wrap(left, _ATOM)} ** {self.wrap(right, _UNARY)}", _POW
            case Binary(op=op, left=left, right=right):
                prec = _BINARY_PREC[op]
                return f"{self.wrap(left, prec)} {op} {self.wrap(right, prec + 1)}", prec
            case Compare(ops=ops, operands=operands):
                rest = "".join(f" {op} {self.wrap(o, _ADD)}" for op, o in zip(ops, operands[1:], strict=True))
                return self.wrap(operands[0], _ADD) + rest, _CMP
            case BoolOp(op=op, values=values):
                prec = _AND if op == "and" else _OR
                return f" {op} ".join(self.wrap(v, prec + 1) for v in values), prec
            case IfElse(test=test, body=body, orelse=orelse):
                parts = (self.wrap(body, _OR), self.wrap(test, _OR), self.wrap(orelse, _IF))
                return "{} if {} else {}".format(*parts), _IF
            case Call():
                return self.call(expr), _ATOM
        raise TypeError(f"not an expression node: {expr!r}")

    def number(self, value: float) -> tuple[str, int]:
        """Text and precedence of a number (negative numbers bind like unary minus)."""
        text = repr(float(value))
        return text, _UNARY if math.copysign(1.0, value) < 0 else _ATOM

    def name(self, ident: str) -> str:
        """Text of a name."""
        return ident

    def call(self, node: Call) -> str:
        """Text of a call."""
        return f"{node.func}({self.args(node.args)})"


class _PythonPrinter(_Printer):
    def __init__(self, name: Callable[[str], str], rng: str):
        self.name_of = name
        self.rng = rng

    def number(self, value: float) -> tuple[str, int]:
        if math.isnan(value):
            return "math.nan", _ATOM
        if math.isinf(value):
            return ("math.inf", _ATOM) if value > 0 else ("-math.inf", _UNARY)
        return super().number(value)

    def name(self, ident: str) -> str:
        if ident in CONSTANTS:
            return f"math.{ident}"
        text = self.name_of(ident)
        return text if _ATOMIC.fullmatch(text) else f"({text})"

    def call(self, node: Call) -> str:
        func, args = node.func, node.args
        if func == "uniform":
            lo, hi = args
            low, high, low2 = self.wrap(lo, _ADD), self.wrap(hi, _ADD), self.wrap(lo, _MUL)
            return f"({low} + ({high} - {low2}) * {self.rng}.random())"
        if func == "normal":
            mu, sigma = self.wrap(args[0], _ADD), self.wrap(args[1], _MUL)
            return f"({mu} + {sigma} * {self.rng}.standard_normal())"
        if func in _MATH:
            return f"math.{func}({self.args(args)})"
        if func in _BUILTINS:
            return f"{func}({self.args(args)})"
        if func in _HELPERS:
            return f"{_HELPERS[func]}({self.args(args)})"
        raise ExprError(f"unknown function '{func}'")


class _SourcePrinter(_Printer):
    def number(self, value: float) -> tuple[str, int]:
        if math.isfinite(value) and value.is_integer() and abs(value) < 1e16:
            return str(int(value)), _UNARY if value < 0 else _ATOM
        return super().number(value)


def to_python(expr: Expr, name: Callable[[str], str], *, rng: str = "rng") -> str:
    """Python source for ``expr`` in a generated module.

    ``name`` renders each free name (e.g. ``lambda n: f"s[{idx[n]}]"``); a result
    that is not a plain identifier or subscript is parenthesized. Random draws use
    the ``numpy.random.Generator`` variable ``rng``. The code needs the imports
    listed by :func:`required_imports`.
    """
    return _PythonPrinter(name, rng).text(expr)


def to_source(expr: Expr) -> str:
    """The expression in drlspec's own syntax (``parse(to_source(e)) == e``)."""
    return _SourcePrinter().text(expr)


def required_imports(expr: Expr) -> frozenset[str]:
    """What :func:`to_python` code needs: ``"math"`` and/or ``runtime_helpers`` names."""
    needed: set[str] = set()
    for node in walk(expr):
        match node:
            case Name(id=ident) if ident in CONSTANTS:
                needed.add("math")
            case Number(value=value) if not math.isfinite(value):
                needed.add("math")
            case Call(func=func) if func in _MATH:
                needed.add("math")
            case Call(func=func) if func in _HELPERS:
                needed.add(_HELPERS[func])
    return frozenset(needed)


def to_casadi(expr: Expr, env: Mapping[str, Any]) -> Any:
    """Build the casadi expression (``SX``/``MX``/``DM``) for ``expr``.

    ``env`` maps every free name to a casadi symbol or number. Comparisons and
    ``and``/``or``/``not`` give 0/1; random draws raise :class:`ExprError`.
    """
    import casadi

    from drlspec.expr.casadi_builder import CasadiBuilder

    return CasadiBuilder(casadi, env).build(expr)
