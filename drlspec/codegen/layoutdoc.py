"""A small layout-document printer (Wadler's "prettier printer", as ruff and prettier use it).

A document is text, lists (concatenation), :class:`Group`, :class:`Indent`, :class:`Line`
and :class:`IfBreak`. A group is printed flat when it fits in the remaining width (with
everything after it up to the next possible line break); otherwise its lines break.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

Doc = Union[str, list["Doc"], "Group", "Indent", "Line", "IfBreak"]
_FLAT, _BREAK = False, True
_Command = tuple[str, bool, Doc]


@dataclass(frozen=True)
class Group:
    """Content printed flat if it fits, else with its lines broken."""

    contents: Doc


@dataclass(frozen=True)
class Indent:
    """Content whose broken lines are indented four more spaces."""

    contents: Doc


@dataclass(frozen=True)
class Line:
    """A possible line break: a space (nothing when ``soft``) in a flat group."""

    soft: bool = False


@dataclass(frozen=True)
class IfBreak:
    """Text that depends on whether the enclosing group breaks (a trailing comma, optional parentheses)."""

    broken: str
    flat: str = ""


def _push_children(stack: list[_Command], indent: str, mode: bool, doc: Doc) -> bool:
    """Expand a list or an indent onto ``stack``; False for the other kinds."""
    if isinstance(doc, list):
        stack.extend((indent, mode, child) for child in reversed(doc))
    elif isinstance(doc, Indent):
        stack.append((indent + "    ", mode, doc.contents))
    else:
        return False
    return True


def _fits(command: _Command, rest: list[_Command], width: int) -> bool:
    """Whether ``command`` printed flat, and what follows up to the next line break, fit in ``width``."""
    stack = [command]
    remaining = len(rest)
    while width >= 0:
        if not stack:
            if remaining == 0:
                return True
            remaining -= 1
            stack.append(rest[remaining])
            continue
        indent, mode, doc = stack.pop()
        if isinstance(doc, str):
            width -= len(doc)
        elif _push_children(stack, indent, mode, doc):
            continue
        elif isinstance(doc, Group):
            stack.append((indent, mode, doc.contents))
        elif isinstance(doc, IfBreak):
            width -= len(doc.broken if mode == _BREAK else doc.flat)
        elif isinstance(doc, Line):
            if mode == _BREAK:
                return True
            width -= 0 if doc.soft else 1
    return False


def render_doc(doc: Doc, indent: str = "", width: int = 120) -> list[str]:
    """The lines of ``doc`` laid out within ``width`` columns, the first starting at ``indent``."""
    out = [indent]
    column = len(indent)
    stack: list[_Command] = [(indent, _BREAK, doc)]
    while stack:
        current, mode, item = stack.pop()
        if isinstance(item, str):
            out.append(item)
            column += len(item)
        elif _push_children(stack, current, mode, item):
            continue
        elif isinstance(item, Group):
            flat = mode == _FLAT or _fits((current, _FLAT, item.contents), stack, width - column)
            stack.append((current, _FLAT if flat else _BREAK, item.contents))
        elif isinstance(item, IfBreak):
            text = item.broken if mode == _BREAK else item.flat
            out.append(text)
            column += len(text)
        elif isinstance(item, Line):
            if mode == _FLAT:
                out.append("" if item.soft else " ")
                column += 0 if item.soft else 1
            else:
                out.append("\n" + current)
                column = len(current)
    return [line.rstrip() for line in "".join(out).split("\n")]
