"""When ruff lets a statement's value go without optional parentheses (splitting its own brackets)."""

from __future__ import annotations

import ast
from dataclasses import dataclass

from drlspec.codegen.pygrammar import AND, ATOM, IFEXP, bool_terms, needs_parentheses, precedence


@dataclass
class _Splits:
    """What ruff looks at to decide whether a statement's value may go without optional parentheses."""

    loosest: int = ATOM + 1
    count: int = 0
    any_parentheses: bool = False
    first: ast.expr | None = None
    last: ast.expr | None = None
    starts_with_token: bool = False
    """The value starts with an operator (``-x``), not with an expression that could split."""

    def operator(self, level: int, count: int = 1) -> None:
        if level < self.loosest:
            self.loosest, self.count = level, count
        elif level == self.loosest:
            self.count += count

    def visit(self, node: ast.expr, parent: int, *, right: bool = False, unary: bool = False) -> None:
        self.last = node
        if needs_parentheses(node, parent, right=right, unary=unary):
            self.any_parentheses = True
        else:
            self.visit_inside(node)
        if self.first is None:
            self.first = node

    def visit_inside(self, node: ast.expr) -> None:
        level = precedence(node)
        if isinstance(node, ast.BinOp):
            self.operator(level)
            self.visit(node.left, level + (1 if isinstance(node.op, ast.Pow) else 0))
            self.visit(node.right, level, right=not isinstance(node.op, ast.Pow))
        elif isinstance(node, ast.BoolOp):
            terms = bool_terms(node)
            self.operator(level, len(terms) - 1)
            for _, value in terms:
                self.visit(value, AND + 1)
        elif isinstance(node, ast.Compare):
            self.operator(level, len(node.ops))
            for value in (node.left, *node.comparators):
                self.visit(value, level + 1)
        elif isinstance(node, ast.IfExp):
            self.operator(IFEXP, 2)
            for value in (node.body, node.test, node.orelse):
                self.visit(value, IFEXP + 1)
        elif isinstance(node, ast.UnaryOp):
            self.starts_with_token = self.starts_with_token or self.first is None
            self.visit(node.operand, level, unary=True)
        elif isinstance(node, ast.Call):
            self.any_parentheses = True
            self.visit(node.func, ATOM)
            self.last = node
        elif isinstance(node, ast.List | ast.Tuple):
            self.any_parentheses = True


def _own_parentheses(node: ast.expr | None) -> bool:
    """Non-empty brackets of its own: a call with arguments, a display, or grammar-required parentheses."""
    if node is None or isinstance(node, ast.Subscript):
        return False
    if isinstance(node, ast.Call):
        return bool(node.args or node.keywords)
    if isinstance(node, ast.List | ast.Tuple):
        return bool(node.elts)
    return precedence(node) < ATOM  # an operand that is not an atom was printed in parentheses


def can_omit_parentheses(node: ast.expr) -> bool:
    """ruff's rule: split the value's own first or last brackets rather than add parentheses."""
    splits = _Splits()
    splits.visit_inside(node)
    if not splits.any_parentheses or splits.count > 1:
        return False
    if splits.count == 0:
        return True
    first = None if splits.starts_with_token else splits.first
    return _own_parentheses(splits.last) or _own_parentheses(first)
