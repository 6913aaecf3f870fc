"""Shared building blocks of the spec schema: strict base model, names, expressions, ranges."""

from __future__ import annotations

import keyword
import math
from typing import Annotated, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StringConstraints,
    WithJsonSchema,
)
from pydantic import Strict as StrictType

from drlspec.expr import ExprError, parse

RESERVED_NAMES = frozenset({"pi", "e", "rng", "math", "np", "self"})


class Strict(BaseModel):
    """Base of every spec model: unknown keys, NaN, infinity and values of another type are errors.

    Types are strict (pydantic strict mode): a quoted number (``alpha: "0.2"``) is not a number
    and ``"yes"`` or ``1`` is not a boolean. An integer still goes where a float goes, a YAML list
    where a tuple goes (:data:`FROM_A_LIST`), and expressions take numbers, booleans and strings.
    """

    model_config = ConfigDict(
        extra="forbid", allow_inf_nan=False, frozen=True, use_attribute_docstrings=True, strict=True
    )


FROM_A_LIST = StrictType(False)
"""Metadata of a tuple field: a YAML list stands for the tuple (strict mode wants a tuple); its items stay strict."""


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
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError("this number is not finite (a 64-bit float overflows to infinity beyond about 1.8e308)")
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
    WithJsonSchema(
        {
            "type": ["string", "number", "boolean"],
            "maxLength": 4000,
            "description": "An expression over the spec's names, or a plain number or boolean.",
        }
    ),
]
"""Expression source text; parsed into the whitelisted AST (never evaluated as Python)."""


def _not_a_boolean(value: object) -> object:
    """Refuse ``true``/``false`` where a literal number goes (a boolean equals 1 or 0 to pydantic)."""
    if isinstance(value, bool):
        raise ValueError(f"expected a number, got the boolean {str(value).lower()}")
    return value


FormatVersion = Annotated[Literal[1], BeforeValidator(_not_a_boolean)]
"""The spec format version, the number 1 (not ``true``)."""

Number = Annotated[float, Field(allow_inf_nan=False)]
Probability = Annotated[float, Field(ge=0.0, le=1.0)]
PositiveInt = Annotated[int, Field(gt=0)]


def _constant_bound(value: object) -> object:
    """Let a range bound be a constant expression (``pi``, ``-pi / 2``, ``2 * 0.6``)."""
    if not isinstance(value, str):
        return value
    from drlspec.expr import evaluate

    try:
        result = evaluate(parse(value), {})
    except (ExprError, ArithmeticError, ValueError, TypeError) as err:
        message = err.message if isinstance(err, ExprError) else str(err)
        raise ValueError(f"a bound must be a number or a constant expression such as pi / 2 ({message})") from None
    if isinstance(result, bool) or not isinstance(result, int | float):
        raise ValueError(f"a bound must be a number, got {value!r}")
    return float(result)


Bound = Annotated[
    float,
    BeforeValidator(_constant_bound),
    Field(allow_inf_nan=False),
    WithJsonSchema({"anyOf": [{"type": "number"}, {"type": "string", "description": "a constant expression"}]}),
]
"""A range bound: a number or a constant expression of numbers, ``pi`` and ``e``."""


def _check_range(bounds: tuple[float, float]) -> tuple[float, float]:
    low, high = bounds
    if not low < high:
        raise ValueError(f"range must be [low, high] with low < high (got [{low}, {high}])")
    return bounds


Range = Annotated[tuple[Bound, Bound], FROM_A_LIST, AfterValidator(_check_range)]
"""A closed interval ``[low, high]`` with ``low < high``: declared bounds, not a clipping bound."""


class Schedule(Strict):
    """How an exploration quantity changes after every episode ``i`` of ``E``.

    ``multiplicative``: x ← rate·x; ``exponential``: x0·exp(−rate·i/E);
    ``five_percent``: x0·0.05^(rate·i/E) (reaches 5 % of x0 after E/rate episodes).
    """

    kind: Literal["constant", "multiplicative", "exponential", "five_percent"] = "constant"
    """`constant`, `multiplicative` (x ← rate·x), `exponential` or `five_percent` (formulas in the schedule text)."""
    rate: Annotated[float, Field(ge=0)] = 1.0
    """The schedule's rate: the factor of `multiplicative`, the speed of `exponential` and `five_percent`."""
