"""Text to expression tree, through a strict whitelist.

Python's own parser (``ast.parse`` in ``"eval"`` mode) is used only to build a
syntax tree; nothing is compiled or run. The tree is then converted node by
node into :mod:`drlspec.expr.nodes`, and anything not on the whitelist raises
an :class:`ExprError` pointing at the offending character.
"""

from __future__ import annotations

import ast
import math
import re
from typing import NoReturn, get_args

from drlspec.expr.analysis import is_random
from drlspec.expr.functions import FUNCTIONS
from drlspec.expr.messages import (
    BAD_BINARY,
    BAD_COMPARE,
    CONSTANT_KINDS,
    REJECTED,
    dunder_message,
    unknown_function_message,
)
from drlspec.expr.nodes import (
    Binary,
    BinaryOp,
    Bool,
    BoolOp,
    BoolOpName,
    Call,
    Compare,
    CompareOp,
    Expr,
    ExprError,
    IfElse,
    Name,
    Number,
    Unary,
    UnaryOp,
)

MAX_LENGTH = 4000
"""Longest accepted expression text, in characters."""
MAX_DEPTH = 100
"""Deepest accepted nesting of the expression tree."""

_TOO_DEEP = "expression is too deeply nested"
_UNARY: dict[type[ast.unaryop], UnaryOp] = {ast.USub: "-", ast.UAdd: "+", ast.Not: "not"}
_BINARY: dict[type[ast.operator], BinaryOp] = dict(
    zip((ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.Mod), get_args(BinaryOp), strict=True)
)
_COMPARE: dict[type[ast.cmpop], CompareOp] = dict(
    zip((ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.Eq, ast.NotEq), get_args(CompareOp), strict=True)
)
_NEWLINE = re.compile(r"\r\n|\r|\n")


def parse(text: str) -> Expr:
    """Parse expression ``text`` into a tree; raise :class:`ExprError` if it is not allowed."""
    if not isinstance(text, str):
        raise ExprError(f"an expression must be text, got {type(text).__name__}", 0)
    if len(text) > MAX_LENGTH:
        raise ExprError(
            f"expression is too long ({len(text)} characters; the limit is {MAX_LENGTH})",
            MAX_LENGTH,
        )
    if "\x00" in text:
        raise ExprError("expressions cannot contain null characters", text.index("\x00"))
    body = text.lstrip()
    if not body.strip():
        raise ExprError("empty expression", 0)
    source = _Source(body, len(text) - len(body))
    tree = source.parse()
    _reject_dunders(tree, source)
    return _Converter(source).convert(tree.body, 1)


class _Source:
    """The text being parsed, with line/column to character-offset conversion."""

    def __init__(self, text: str, lead: int):
        self.text = text
        self.lead = lead
        self.starts = [0] + [m.end() for m in _NEWLINE.finditer(text)]

    def parse(self) -> ast.Expression:
        """Run Python's parser, turning its failures into :class:`ExprError`."""
        try:
            return ast.parse(self.text, mode="eval")
        except SyntaxError as err:
            if "too many nested" in (err.msg or ""):
                raise ExprError(_TOO_DEEP, self.lead) from None
            raise ExprError(f"syntax error: {err.msg}", self.error_offset(err)) from None
        except (RecursionError, MemoryError):
            raise ExprError(_TOO_DEEP, self.lead) from None
        except ValueError as err:
            raise ExprError(f"syntax error: {err}", self.lead) from None

    def error_offset(self, err: SyntaxError) -> int:
        """Character offset of a syntax error (the end of the text if Python gives none)."""
        if not err.offset or not err.lineno:
            return self.lead + len(self.text.rstrip())
        return self.offset(err.lineno, err.offset - 1, chars=True)

    def offset(self, lineno: int, col: int, *, chars: bool = False) -> int:
        """Absolute character offset of 1-based ``lineno`` and (UTF-8 byte) column ``col``."""
        line_no = min(max(lineno, 1), len(self.starts)) - 1
        start = self.starts[line_no]
        end = self.starts[line_no + 1] if line_no + 1 < len(self.starts) else len(self.text)
        line = self.text[start:end]
        if not chars:
            col = len(line.encode("utf-8", "surrogatepass")[:col].decode("utf-8", "ignore"))
        return self.lead + min(start + col, len(self.text))

    def node_offset(self, node: ast.AST) -> int:
        """Character offset where ``node`` starts."""
        return self.offset(getattr(node, "lineno", 1), getattr(node, "col_offset", 0))

    def node_end(self, node: ast.expr) -> int:
        """Character offset just after ``node``."""
        end_col = node.end_col_offset
        return self.offset(node.end_lineno or node.lineno, node.col_offset if end_col is None else end_col)

    def find_between(self, left: ast.expr, right: ast.expr, token: str) -> int | None:
        """Offset of ``token`` between the end of ``left`` and the start of ``right``."""
        start, stop = self.node_end(left) - self.lead, self.node_offset(right) - self.lead
        found = self.text.find(token, start, stop)
        return None if found < 0 else found + self.lead


def _reject_dunders(tree: ast.AST, source: _Source) -> None:
    """Reject the first ``__dunder__`` name anywhere in the tree, before anything else."""
    dunders = [n for n in ast.walk(tree) if isinstance(n, ast.Name) and n.id.startswith("__")]
    if dunders:
        first = min(dunders, key=source.node_offset)
        raise ExprError(dunder_message(first.id), source.node_offset(first))


class _Converter:
    """Converts a stdlib syntax tree into expression nodes, enforcing the whitelist."""

    def __init__(self, source: _Source):
        self.source = source

    def fail(self, node: ast.AST, message: str, offset: int | None = None) -> NoReturn:
        """Raise an :class:`ExprError` at ``node`` (or at ``offset`` if given)."""
        raise ExprError(message, self.source.node_offset(node) if offset is None else offset)

    def convert(self, node: ast.expr, depth: int) -> Expr:
        """Convert one node (at nesting ``depth``) and, recursively, its children."""
        if depth > MAX_DEPTH:
            self.fail(node, f"{_TOO_DEEP} (more than {MAX_DEPTH} levels)")
        match node:
            case ast.Constant():
                return self._constant(node)
            case ast.Name():
                return self._name(node)
            case ast.UnaryOp():
                return self._unary(node, depth + 1)
            case ast.BinOp():
                return self._binary(node, depth + 1)
            case ast.Compare():
                return self._compare(node, depth + 1)
            case ast.BoolOp():
                op: BoolOpName = "and" if isinstance(node.op, ast.And) else "or"
                return BoolOp(op, tuple(self.convert(v, depth + 1) for v in node.values))
            case ast.IfExp():
                parts = (self.convert(n, depth + 1) for n in (node.test, node.body, node.orelse))
                return IfElse(*parts)
            case ast.Call():
                return self._call(node, depth + 1)
            case ast.Attribute():
                self.fail(node, f"attribute access is not allowed ('.{node.attr}')")
        self.fail(node, REJECTED.get(type(node), f"'{type(node).__name__}' is not allowed"))

    def _constant(self, node: ast.Constant) -> Expr:
        value = node.value
        if isinstance(value, bool):
            return Bool(value)
        if isinstance(value, int | float):
            try:
                number = float(value)
            except OverflowError:
                number = math.inf
            if not math.isfinite(number):
                self.fail(node, "number is too large (it overflows to infinity)")
            return Number(number)
        self.fail(node, CONSTANT_KINDS.get(type(value), "this literal is not allowed"))

    def _name(self, node: ast.Name) -> Expr:
        if node.id.startswith("__"):
            self.fail(node, dunder_message(node.id))
        return Name(node.id)

    def _unary(self, node: ast.UnaryOp, depth: int) -> Expr:
        op = _UNARY.get(type(node.op))
        if op is None:
            self.fail(node, "bitwise operator '~' is not allowed; use 'not' or '-'")
        operand = self.convert(node.operand, depth)
        if isinstance(operand, Number) and op != "not":
            return Number(-operand.value if op == "-" else operand.value)
        return Unary(op, operand)

    def _binary(self, node: ast.BinOp, depth: int) -> Expr:
        op = _BINARY.get(type(node.op))
        if op is None:
            token, message = BAD_BINARY[type(node.op)]
            self.fail(node, message, self.source.find_between(node.left, node.right, token))
        return Binary(op, self.convert(node.left, depth), self.convert(node.right, depth))

    def _compare(self, node: ast.Compare, depth: int) -> Expr:
        operands = [node.left, *node.comparators]
        ops: list[CompareOp] = []
        for i, cmp in enumerate(node.ops):
            op = _COMPARE.get(type(cmp))
            if op is None:
                token, message = BAD_COMPARE[type(cmp)]
                where = self.source.find_between(operands[i], operands[i + 1], token)
                self.fail(node, message, where)
            ops.append(op)
        return Compare(tuple(ops), tuple(self.convert(n, depth) for n in operands))

    def _call(self, node: ast.Call, depth: int) -> Expr:
        if not isinstance(node.func, ast.Name):
            self.convert(node.func, depth)
            self.fail(node, "only whitelisted functions can be called, by name")
        name = node.func.id
        info = FUNCTIONS.get(name)
        if info is None:
            self.fail(node, unknown_function_message(name))
        if node.keywords:
            keyword = node.keywords[0]
            kind = "keyword arguments are" if keyword.arg else "'**' unpacking is"
            self.fail(keyword, f"{kind} not allowed in calls")
        for arg in node.args:
            if isinstance(arg, ast.Starred):
                self.fail(arg, "'*' unpacking is not allowed in calls")
        if not info.accepts(len(node.args)):
            self.fail(node, f"'{name}' expects {info.arity_text()}, got {len(node.args)}")
        args = tuple(self.convert(a, depth) for a in node.args)
        if info.random and any(is_random(a) for a in args):
            self.fail(node, f"the arguments of '{name}' cannot contain random draws")
        return Call(name, args)
