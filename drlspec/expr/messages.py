"""The parser's error messages for everything outside the whitelist."""

from __future__ import annotations

import ast
import difflib

from drlspec.expr.functions import CONSTANTS, FUNCTIONS

BAD_BINARY: dict[type[ast.operator], tuple[str, str]] = {
    ast.FloorDiv: ("//", "'//' (floor division) is not allowed; use floor(a / b)"),
    ast.MatMult: ("@", "'@' (matrix multiplication) is not allowed"),
    ast.BitAnd: ("&", "bitwise operator '&' is not allowed; use 'and'"),
    ast.BitOr: ("|", "bitwise operator '|' is not allowed; use 'or'"),
    ast.BitXor: ("^", "bitwise operator '^' is not allowed; use '**' for powers"),
    ast.LShift: ("<<", "shift operator '<<' is not allowed"),
    ast.RShift: (">>", "shift operator '>>' is not allowed"),
}
BAD_COMPARE: dict[type[ast.cmpop], tuple[str, str]] = {
    ast.Is: ("is", "'is' is not allowed; use '==' to compare numbers"),
    ast.IsNot: ("is", "'is not' is not allowed; use '!=' to compare numbers"),
    ast.In: ("in", "'in' is not allowed"),
    ast.NotIn: ("not", "'not in' is not allowed"),
}
REJECTED: dict[type[ast.AST], str] = {
    ast.Subscript: "subscripts are not allowed",
    ast.Slice: "slices are not allowed",
    ast.Lambda: "'lambda' is not allowed",
    ast.ListComp: "list comprehensions are not allowed",
    ast.SetComp: "set comprehensions are not allowed",
    ast.DictComp: "dict comprehensions are not allowed",
    ast.GeneratorExp: "generator expressions are not allowed",
    ast.NamedExpr: "assignment expressions (':=') are not allowed",
    ast.JoinedStr: "f-strings are not allowed in expressions",
    ast.FormattedValue: "f-strings are not allowed in expressions",
    ast.List: "lists are not allowed",
    ast.Tuple: "tuples are not allowed",
    ast.Dict: "dicts are not allowed",
    ast.Set: "sets are not allowed",
    ast.Starred: "'*' unpacking is not allowed",
    ast.Await: "'await' is not allowed",
    ast.Yield: "'yield' is not allowed",
    ast.YieldFrom: "'yield' is not allowed",
}
CONSTANT_KINDS: dict[type, str] = {
    str: "strings are not allowed in expressions",
    bytes: "bytes are not allowed in expressions",
    complex: "complex numbers are not allowed",
    type(None): "'None' is not allowed",
    type(Ellipsis): "'...' is not allowed",
}


def dunder_message(name: str) -> str:
    """The message for a reserved ``__name__``."""
    return f"'{name}' is not allowed: names starting with '__' are reserved"


def unknown_function_message(name: str) -> str:
    """The message for a call of a function not in the whitelist, with a suggestion."""
    if name in CONSTANTS:
        return f"'{name}' is a constant, not a function"
    close = difflib.get_close_matches(name, sorted(FUNCTIONS), n=1, cutoff=0.6)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    return f"unknown function '{name}'{hint}"
