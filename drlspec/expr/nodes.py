"""Expression tree: the frozen dataclasses every parsed expression is made of.

An expression is data, never code: :func:`drlspec.expr.parse` turns text into
these nodes and every consumer (emitters, evaluator, analyses) walks them.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Literal

from drlspec.errors import DrlspecError

UnaryOp = Literal["-", "+", "not"]
BinaryOp = Literal["+", "-", "*", "/", "**", "%"]
CompareOp = Literal["<", "<=", ">", ">=", "==", "!="]
BoolOpName = Literal["and", "or"]


class ExprError(DrlspecError, ValueError):
    """An expression is malformed or uses something outside the whitelist.

    ``offset`` is the 0-based character offset of the offending part of the
    text, or ``None`` when the error is not tied to a place in the text.
    """

    def __init__(self, message: str, offset: int | None = None):
        super().__init__(message)
        self.message = message
        self.offset = offset


@dataclass(frozen=True)
class Number:
    """A numeric literal (always stored as a float)."""

    value: float


@dataclass(frozen=True)
class Bool:
    """``True`` or ``False``."""

    value: bool


@dataclass(frozen=True)
class Name:
    """A variable, action, parameter or builtin constant (``pi``, ``e``)."""

    id: str


@dataclass(frozen=True)
class Unary:
    """``-x``, ``+x`` or ``not x``."""

    op: UnaryOp
    operand: Expr


@dataclass(frozen=True)
class Binary:
    """An arithmetic operation ``left op right``."""

    op: BinaryOp
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Compare:
    """A (possibly chained) comparison: ``operands[0] ops[0] operands[1] ...``."""

    ops: tuple[CompareOp, ...]
    operands: tuple[Expr, ...]


@dataclass(frozen=True)
class BoolOp:
    """``a and b and ...`` or ``a or b or ...``."""

    op: BoolOpName
    values: tuple[Expr, ...]


@dataclass(frozen=True)
class IfElse:
    """Python's conditional expression ``body if test else orelse``."""

    test: Expr
    body: Expr
    orelse: Expr


@dataclass(frozen=True)
class Call:
    """A call of a whitelisted function (see :data:`drlspec.expr.functions.FUNCTIONS`)."""

    func: str
    args: tuple[Expr, ...]


Expr = Number | Bool | Name | Unary | Binary | Compare | BoolOp | IfElse | Call


def children(expr: Expr) -> tuple[Expr, ...]:
    """The direct sub-expressions of ``expr``, in source order."""
    match expr:
        case Unary(operand=operand):
            return (operand,)
        case Binary(left=left, right=right):
            return (left, right)
        case Compare(operands=operands):
            return operands
        case BoolOp(values=values):
            return values
        case IfElse(test=test, body=body, orelse=orelse):
            return (body, test, orelse)
        case Call(args=args):
            return args
    return ()


def walk(expr: Expr) -> Iterator[Expr]:
    """Yield ``expr`` and all its sub-expressions (pre-order, without recursion)."""
    stack = [expr]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(children(node)))
