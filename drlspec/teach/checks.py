"""Checks of the walk-through's answers: each returns the parsed value or raises :class:`Invalid`."""

from __future__ import annotations

import keyword
import math
import re
from collections.abc import Callable, Collection

from drlspec.expr import CONSTANTS, FUNCTIONS, Expr, ExprError, check_names, is_boolean, parse
from drlspec.spec.common import RESERVED_NAMES
from drlspec.teach.session import COMMANDS, Invalid

_IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


def identifier(text: str, taken: Collection[str] = (), what: str = "name") -> str:
    """A new name: a letter, then letters, digits or underscores; not reserved or taken."""
    if not text:
        raise Invalid(f"the {what} cannot be empty")
    if len(text) > 48:
        raise Invalid(f"the {what} '{text[:20]}…' is longer than 48 characters")
    if not _IDENT.match(text):
        raise Invalid(f"'{text}' is not a valid {what}: use a letter, then letters, digits or '_' (e.g. x_dot)")
    if keyword.iskeyword(text):
        raise Invalid(f"'{text}' is a Python keyword and cannot be a {what}")
    if text.lower() in COMMANDS:
        raise Invalid(f"'{text}' is a command of the walk-through ({', '.join(COMMANDS)}) and cannot be a {what}")
    if text in RESERVED_NAMES or text in CONSTANTS:
        raise Invalid(f"'{text}' is reserved and cannot be a {what}")
    if text in FUNCTIONS:
        raise Invalid(f"'{text}' is a built-in function of the expression language")
    if text in taken:
        raise Invalid(f"'{text}' is already declared")
    return text


def free_text(text: str) -> str:
    """A short line of prose (a title or description): printable, at most 200 characters."""
    if len(text) > 200:
        raise Invalid("keep it under 200 characters")
    if not text.isprintable():
        raise Invalid("use printable characters only")
    return text


def number(text: str, what: str = "value") -> float:
    """A finite decimal number."""
    try:
        value = float(text)
    except ValueError:
        raise Invalid(f"'{text}' is not a number (the {what} must be a number like 0.5)") from None
    if not math.isfinite(value):
        raise Invalid(f"the {what} must be a finite number")
    return value


def plain(value: float) -> int | float:
    """``value`` as an int when it is whole, so the YAML reads ``-1`` rather than ``-1.0``."""
    return int(value) if value.is_integer() and abs(value) < 2**53 else value


def number_in(
    low: float | None, high: float | None, *, low_open: bool = False, high_open: bool = False, what: str = "value"
) -> Callable[[str], float]:
    """A check for a number in an interval (``None`` = unbounded on that side)."""
    left = "(" if low_open or low is None else "["
    right = ")" if high_open or high is None else "]"
    interval = f"{left}{'-∞' if low is None else f'{low:g}'}, {'∞' if high is None else f'{high:g}'}{right}"

    def check(text: str) -> float:
        value = number(text, what)
        below = low is not None and (value < low or (low_open and value == low))
        above = high is not None and (value > high or (high_open and value == high))
        if below or above:
            raise Invalid(f"the {what} must be in {interval} (got {value:g})")
        return value

    return check


def integer_in(low: int, high: int, what: str = "value") -> Callable[[str], int]:
    """A check for a whole number in ``[low, high]``."""

    def check(text: str) -> int:
        if not re.fullmatch(r"[+-]?\d+", text):
            raise Invalid(f"'{text}' is not a whole number (the {what} must be like 25)")
        value = int(text)
        if not low <= value <= high:
            raise Invalid(f"the {what} must be between {low:,} and {high:,} (got {value:,})")
        return value

    return check


def choice(options: Collection[str]) -> Callable[[str], str]:
    """A check for one of ``options`` (case-insensitive)."""

    def check(text: str) -> str:
        lowered = text.lower()
        if lowered not in options:
            raise Invalid(f"'{text}' is not one of: {', '.join(options)}")
        return lowered

    return check


def yes_no(text: str) -> bool:
    """``yes``/``y`` or ``no``/``n``."""
    lowered = text.lower()
    if lowered in ("y", "yes"):
        return True
    if lowered in ("n", "no"):
        return False
    raise Invalid(f"please answer yes or no (got '{text}')")


def expression(text: str, scope: Collection[str], *, condition: bool | None = None, what: str = "expression") -> Expr:
    """Parse ``text`` through the whitelist and check its names against ``scope``.

    ``condition=True`` requires a truth value (goals), ``False`` forbids one (rewards).
    """
    if not text:
        raise Invalid(f"the {what} cannot be empty")
    try:
        tree = parse(text)
    except ExprError as err:
        detail = ""
        if err.offset is not None and len(text) < 70:
            detail = f"      {text}\n      {' ' * min(err.offset, len(text))}^"
        raise Invalid(f"not a valid {what}: {err.message}", detail) from None
    problems = check_names(tree, scope)
    if problems:
        known = sorted(scope)
        hint = f" (known names: {', '.join(known)})" if 0 < len(known) <= 20 else ""
        raise Invalid("; ".join(problems) + hint)
    if condition is True and not is_boolean(tree):
        raise Invalid(
            f"the {what} must be a condition (a comparison joined with and/or/not), e.g. x >= 0.5; got {text!r}"
        )
    if condition is False and is_boolean(tree):
        raise Invalid(f"the {what} must be a number, not a condition; write e.g. '0 if {text} else -1'")
    return tree
