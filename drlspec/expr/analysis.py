"""Questions about an expression tree: which names, which functions, random, boolean."""

from __future__ import annotations

import difflib
from collections.abc import Collection, Mapping

from drlspec.expr.functions import CONSTANTS, FUNCTIONS
from drlspec.expr.nodes import (
    Binary,
    Bool,
    BoolOp,
    Call,
    Compare,
    Expr,
    IfElse,
    Name,
    Number,
    Unary,
    walk,
)


def free_names(expr: Expr) -> frozenset[str]:
    """Every name the expression reads, except the builtin constants ``pi`` and ``e``."""
    return frozenset(n.id for n in walk(expr) if isinstance(n, Name) and n.id not in CONSTANTS)


def function_names(expr: Expr) -> frozenset[str]:
    """Every function the expression calls."""
    return frozenset(n.func for n in walk(expr) if isinstance(n, Call))


def is_random(expr: Expr) -> bool:
    """Whether evaluating the expression draws random numbers (``uniform``, ``normal``)."""
    return any(isinstance(n, Call) and n.func in FUNCTIONS and FUNCTIONS[n.func].random for n in walk(expr))


def check_names(expr: Expr, declared: Collection[str]) -> list[str]:
    """One message per free name that is not in ``declared``, sorted by name.

    A close declared name, if any, is suggested: ``... (did you mean 'rho_th'?)``.
    """
    unknown = sorted(name for name in free_names(expr) if name not in declared)
    candidates = sorted(declared) if unknown else []  # only sorted when a suggestion is needed
    messages = []
    for name in unknown:
        close = difflib.get_close_matches(name, candidates, n=1, cutoff=0.6)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        messages.append(f"name '{name}' is not a declared variable, action or parameter{hint}")
    return messages


def is_boolean(expr: Expr) -> bool:
    """Whether the expression is a truth value at its top (comparison, and/or/not, bool)."""
    match expr:
        case Compare() | BoolOp() | Bool() | Unary(op="not"):
            return True
        case IfElse(body=body, orelse=orelse):
            return is_boolean(body) and is_boolean(orelse)
    return False


def substitute(expr: Expr, mapping: Mapping[str, Expr]) -> Expr:
    """Replace free names found in ``mapping`` by their expressions (constants are kept)."""

    def sub(node: Expr) -> Expr:
        match node:
            case Name(id=ident) if ident in mapping and ident not in CONSTANTS:
                return mapping[ident]
            case Number() | Bool() | Name():
                return node
            case Unary(op=op, operand=operand):
                return Unary(op, sub(operand))
            case Binary(op=op, left=left, right=right):
                return Binary(op, sub(left), sub(right))
            case Compare(ops=ops, operands=operands):
                return Compare(ops, tuple(sub(o) for o in operands))
            case BoolOp(op=op, values=values):
                return BoolOp(op, tuple(sub(v) for v in values))
            case IfElse(test=test, body=body, orelse=orelse):
                return IfElse(sub(test), sub(body), sub(orelse))
            case Call(func=func, args=args):
                return Call(func, tuple(sub(a) for a in args))
        raise TypeError(f"not an expression node: {node!r}")

    return sub(expr)
