"""Lay out generated statements the way ``ruff format`` does, without running ruff.

Generated code must be ruff-formatted, but ruff is no runtime dependency of ``drlspec
generate``. Rendered expressions come from a small whitelisted syntax, so this module
re-prints a statement's Python syntax tree with ruff's rules for that syntax: a line that
fits stays flat; otherwise the right-hand side goes into parentheses, binary chains break
before their loosest operators (operator first, same indentation), a bracket that breaks
puts its content on indented lines, and ``**`` hugs simple operands. Printing from the tree
keeps the evaluation order exactly, so the numbers a formatted expression computes are
bit-identical to the unformatted one.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass, field

from drlspec.codegen.layoutdoc import Doc, Group, IfBreak, Indent, Line, render_doc
from drlspec.codegen.pygrammar import (
    AND,
    ATOM,
    BINARY,
    COMPARE,
    COMPARISON,
    IFEXP,
    UNARY,
    bool_terms,
    is_simple_power_operand,
    needs_parentheses,
    precedence,
)
from drlspec.codegen.pysplits import can_omit_parentheses

WIDTH = 120


def parenthesized(content: Doc) -> Doc:
    """``( content )``: flat, or the content on its own indented lines."""
    return Group(["(", Indent([Line(soft=True), content]), Line(soft=True), ")"])


@dataclass
class _Chain:
    """A flattened run of operators of one precedence: operands and the operator before each."""

    operands: list[ast.expr] = field(default_factory=list)
    operators: list[str] = field(default_factory=list)


def _operand(node: ast.expr, parent: int, breakable: bool, *, right: bool = False, unary: bool = False) -> Doc:
    """An operand, in parentheses where the grammar (or ruff) wants them."""
    if needs_parentheses(node, parent, right=right, unary=unary):
        return parenthesized(expression(node))
    return expression(node, breakable)


def _break(breakable: bool) -> Doc:
    """A line break between operands, only possible inside parentheses."""
    return Line() if breakable else " "


def _binary_chain(node: ast.BinOp) -> _Chain:
    """``a + b - c`` as one chain (left-nested operations of the same precedence)."""
    level = precedence(node)
    chain = _Chain()
    current: ast.expr = node
    pending: list[tuple[str, ast.expr]] = []
    while isinstance(current, ast.BinOp) and precedence(current) == level and not isinstance(current.op, ast.Pow):
        pending.append((BINARY[type(current.op)][0], current.right))
        current = current.left
    chain.operands.append(current)
    for operator, operand in reversed(pending):
        chain.operators.append(operator)
        chain.operands.append(operand)
    return chain


def _chain_doc(chain: _Chain, level: int, breakable: bool) -> Doc:
    """Operands joined by their operators; when the group breaks, one operand per line."""
    first, *rest = chain.operands
    parts: list[Doc] = [_operand(first, level, breakable)]
    for operator, operand in zip(chain.operators, rest, strict=True):
        parts += [_break(breakable), f"{operator} ", _operand(operand, level, breakable, right=True)]
    return Group(parts)


def _power(node: ast.BinOp, breakable: bool) -> Doc:
    level = precedence(node)
    left = _operand(node.left, level + 1, breakable)  # ** is right-associative: a left ** operand needs them
    right = _operand(node.right, level - 1 if isinstance(node.right, ast.UnaryOp) else level, breakable)
    simple_left = is_simple_power_operand(node.left) and not needs_parentheses(node.left, level + 1)
    if simple_left and is_simple_power_operand(node.right):
        return [left, "**", right]
    return Group([left, _break(breakable), "** ", right])


def _compare(node: ast.Compare, breakable: bool) -> Doc:
    parts: list[Doc] = [_operand(node.left, COMPARISON + 1, breakable)]
    for operator, operand in zip(node.ops, node.comparators, strict=True):
        parts += [_break(breakable), f"{COMPARE[type(operator)]} ", _operand(operand, COMPARISON + 1, breakable)]
    return Group(parts)


def _bool(node: ast.BoolOp, breakable: bool) -> Doc:
    (_, first), *rest = bool_terms(node)
    parts: list[Doc] = [_operand(first, AND + 1, breakable)]
    for word, value in rest:
        parts += [_break(breakable), f"{word} ", _operand(value, AND + 1, breakable)]
    return Group(parts)


def _if(node: ast.IfExp, breakable: bool) -> Doc:
    """``a if c else b``; a conditional in the ``else`` branch continues the same chain (ruff's layout)."""
    parts: list[Doc] = []
    current: ast.expr = node
    while isinstance(current, ast.IfExp):
        parts += [_operand(current.body, IFEXP + 1, breakable), _break(breakable), "if "]
        parts += [_operand(current.test, IFEXP + 1, breakable), _break(breakable), "else "]
        current = current.orelse
    parts.append(_operand(current, IFEXP, breakable))
    return Group(parts)


def arguments(items: list[Doc]) -> Doc:
    """Comma-separated items inside brackets: flat, all on one indented line, or one per line."""
    if not items:
        return []
    joined: list[Doc] = [items[0]]
    for item in items[1:]:
        joined += [",", Line(), item]
    return Group([Indent([Line(soft=True), Group([*joined, IfBreak(",")])]), Line(soft=True)])


def _call(node: ast.Call) -> Doc:
    items: list[Doc] = [expression(arg) for arg in node.args]
    items += [[f"{kw.arg}=", expression(kw.value)] for kw in node.keywords]
    return [expression(node.func), "(", arguments(items), ")"]


def expression(node: ast.expr, breakable: bool = True) -> Doc:
    """The layout document of one expression (``breakable``: inside parentheses, operators may break)."""
    if isinstance(node, ast.BinOp):
        if isinstance(node.op, ast.Pow):
            return _power(node, breakable)
        return _chain_doc(_binary_chain(node), precedence(node), breakable)
    if isinstance(node, ast.Compare):
        return _compare(node, breakable)
    if isinstance(node, ast.BoolOp):
        return _bool(node, breakable)
    if isinstance(node, ast.IfExp):
        return _if(node, breakable)
    if isinstance(node, ast.UnaryOp):
        symbol, level = UNARY[type(node.op)]
        return [symbol, _operand(node.operand, level, breakable, unary=True)]
    return _atom(node, breakable)


def _atom(node: ast.expr, breakable: bool) -> Doc:
    if isinstance(node, ast.Call):
        return _call(node)
    if isinstance(node, ast.Attribute):
        return [_operand(node.value, ATOM, breakable), f".{node.attr}"]
    if isinstance(node, ast.Subscript):
        return [_operand(node.value, ATOM, breakable), "[", expression(node.slice), "]"]
    if isinstance(node, ast.Tuple | ast.List):
        opening, closing = ("(", ")") if isinstance(node, ast.Tuple) else ("[", "]")
        items = [expression(item) for item in node.elts]
        if isinstance(node, ast.Tuple) and len(items) == 1:
            return [opening, items[0], ",", closing]
        return [opening, arguments(items), closing]
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Constant):
        return repr(node.value)
    raise TypeError(f"cannot lay out {type(node).__name__} in generated code")


def _optional_parentheses(node: ast.expr, head: Doc, tail: str, indent: str, width: int) -> list[str]:
    """``head value tail``; the value gets parentheses only when it does not fit otherwise."""
    if can_omit_parentheses(node):
        lines = render_doc([head, expression(node, breakable=False), tail], indent, width)
        if all(len(line) <= width for line in lines):
            return lines
    wrapped = Group([IfBreak("("), Indent([Line(soft=True), expression(node)]), Line(soft=True), IfBreak(")")])
    return render_doc([head, wrapped, tail], indent, width)


def format_statement(line: str, width: int = WIDTH) -> list[str]:
    """``line`` (one simple statement, or an ``if …:``/``elif …:`` header) laid out like ruff."""
    indent = line[: len(line) - len(line.lstrip())]
    text = line.strip()
    keyword = text.split(" ", 1)[0]
    header = keyword in ("if", "elif", "while") and text.endswith(":")
    try:
        statement = ast.parse(f"if {text[len(keyword) + 1 :]} pass" if header else text).body[0]
    except SyntaxError:  # another block header (``for …:``, ``else:``): short, written as is
        return [line]
    if header:
        assert isinstance(statement, ast.If)
        return _optional_parentheses(statement.test, f"{keyword} ", ":", indent, width)
    if isinstance(statement, ast.Return) and statement.value is not None:
        return _optional_parentheses(statement.value, "return ", "", indent, width)
    if isinstance(statement, ast.Assign) and len(statement.targets) == 1:
        return _optional_parentheses(statement.value, [expression(statement.targets[0]), " = "], "", indent, width)
    if isinstance(statement, ast.Expr):
        return _optional_parentheses(statement.value, "", "", indent, width)
    return [line]
