"""Python's expression grammar, as the layout of generated code needs it: precedence and parentheses."""

from __future__ import annotations

import ast

BINARY = {
    ast.Add: ("+", 11),
    ast.Sub: ("-", 11),
    ast.Mult: ("*", 12),
    ast.Div: ("/", 12),
    ast.FloorDiv: ("//", 12),
    ast.Mod: ("%", 12),
    ast.Pow: ("**", 14),
    ast.BitOr: ("|", 7),
    ast.BitXor: ("^", 8),
    ast.BitAnd: ("&", 9),
    ast.LShift: ("<<", 10),
    ast.RShift: (">>", 10),
}
COMPARE = {
    ast.Eq: "==",
    ast.NotEq: "!=",
    ast.Lt: "<",
    ast.LtE: "<=",
    ast.Gt: ">",
    ast.GtE: ">=",
    ast.Is: "is",
    ast.IsNot: "is not",
    ast.In: "in",
    ast.NotIn: "not in",
}
UNARY = {ast.USub: ("-", 13), ast.UAdd: ("+", 13), ast.Invert: ("~", 13), ast.Not: ("not ", 5)}
IFEXP, OR, AND, COMPARISON, ATOM = 2, 3, 4, 6, 16


def precedence(node: ast.expr) -> int:
    """How tightly ``node`` binds (higher binds tighter), as Python's grammar defines it."""
    if isinstance(node, ast.IfExp):
        return IFEXP
    if isinstance(node, ast.BoolOp):
        return OR if isinstance(node.op, ast.Or) else AND
    if isinstance(node, ast.Compare):
        return COMPARISON
    if isinstance(node, ast.BinOp):
        return BINARY[type(node.op)][1]
    if isinstance(node, ast.UnaryOp):
        return UNARY[type(node.op)][1]
    return ATOM


def is_simple_power_operand(node: ast.expr) -> bool:
    """Names, numbers and attribute chains (optionally negated): ``**`` is written without spaces."""
    if isinstance(node, ast.UnaryOp) and not isinstance(node.op, ast.Not):
        return is_simple_power_operand(node.operand)
    if isinstance(node, ast.Constant):
        return isinstance(node.value, int | float) and not isinstance(node.value, bool)
    if isinstance(node, ast.Attribute):
        return is_simple_power_operand(node.value) if not isinstance(node.value, ast.Name) else True
    return isinstance(node, ast.Name)


def needs_parentheses(node: ast.expr, parent: int, *, right: bool = False, unary: bool = False) -> bool:
    """Whether ``node`` binds looser than its parent (or equally, on the right), or is a power under a sign."""
    own = precedence(node)
    if unary and isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
        return True  # ruff writes -(x**2) and not (x**2)
    return own < parent or (own == parent and right) or (own == parent == COMPARISON)


def bool_terms(node: ast.BoolOp) -> list[tuple[str, ast.expr]]:
    """The operands of ``a and b or c``, each with the word before it: ruff breaks them all together."""
    word = "or" if isinstance(node.op, ast.Or) else "and"
    terms: list[tuple[str, ast.expr]] = []
    for index, value in enumerate(node.values):
        before = word if index else ""
        if isinstance(value, ast.BoolOp) and precedence(value) > precedence(node):
            inner = bool_terms(value)
            terms += [(before, inner[0][1]), *inner[1:]]
        else:
            terms.append((before, value))
    return terms
