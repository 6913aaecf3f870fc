"""Shared building blocks of the spec schema: strict base model, names, expressions, ranges."""

from __future__ import annotations

import keyword
from typing import Annotated

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StringConstraints,
)

from drlspec.expr import ExprError, parse

RESERVED_NAMES = frozenset({"pi", "e", "rng", "math", "np", "self"})


class Strict(BaseModel):
    """Base of every spec model: unknown keys, NaN and infinity are errors."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)


def _check_identifier(name: str) -> str:
    if keyword.iskeyword(name):
        raise ValueError(f"'{name}' is a Python keyword and cannot be used as a name")
    if name in RESERVED_NAMES:
        raise ValueError(f"'{name}' is reserved (builtin constant or generated-code name)")
    return name


Ident = Annotated[
    str,
    StringConstraints(pattern=r"^[A-Za-z][A-Za-z0-9_]*$", max_length=48),
    AfterValidator(_check_identifier),
]
"""A user-chosen name: a letter, then letters, digits or underscores (no dunders, no keywords)."""

Label = Annotated[str, StringConstraints(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$", max_length=64)]
"""A display label such as a variant name (``DRL-ObsF-Ind``)."""


def _number_to_text(value: object) -> object:
    """Let a plain YAML number (or boolean) stand for the constant expression it spells."""
    if isinstance(value, bool):
        return "True" if value else "False"
    if isinstance(value, int | float):
        return repr(value)
    return value


def _check_expression(text: str) -> str:
    try:
        parse(text)
    except ExprError as err:
        raise ValueError(f"invalid expression {text!r}: {err.message}") from None
    return text


Expression = Annotated[
    str,
    BeforeValidator(_number_to_text),
    StringConstraints(max_length=4000),
    AfterValidator(_check_expression),
]
"""Expression source text; parsed into the whitelisted AST (never evaluated as Python)."""

Number = Annotated[float, Field(allow_inf_nan=False)]
Probability = Annotated[float, Field(ge=0.0, le=1.0)]
PositiveInt = Annotated[int, Field(gt=0)]


def _check_range(bounds: tuple[float, float]) -> tuple[float, float]:
    low, high = bounds
    if not low < high:
        raise ValueError(f"range must be [low, high] with low < high (got [{low}, {high}])")
    return bounds


Range = Annotated[tuple[Number, Number], AfterValidator(_check_range)]
"""A closed interval ``[low, high]`` with ``low < high``."""
