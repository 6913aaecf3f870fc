"""Tests for drlspec.expr parsing (whitelist, messages, offsets) and analyses."""

from __future__ import annotations

import pytest

from drlspec.expr import (
    Binary,
    Bool,
    BoolOp,
    Call,
    Compare,
    Expr,
    ExprError,
    IfElse,
    Name,
    Number,
    Unary,
    check_names,
    free_names,
    function_names,
    is_boolean,
    is_random,
    parse,
    substitute,
)

SAMPLES = [
    "0 if x >= goal_pos else -1",
    "clip(friction * (x_dot + 0.001 * fx_eff - 0.0025 * cos(3 * x)), -0.07, 0.07)",
    "x >= 0.5 and y >= 0.5",
    "uniform(-pi, pi)",
    "atan2(fy, fx)",
    "-(800 * rho + 45 * abs(gam) + 45 * abs(phi)) / 644050",
]

# --- parsing -----------------------------------------------------------------------------


def test_parse_samples() -> None:
    assert parse(SAMPLES[0]) == IfElse(Compare((">=",), (Name("x"), Name("goal_pos"))), Number(0.0), Number(-1.0))
    assert parse(SAMPLES[2]) == BoolOp(
        "and",
        (Compare((">=",), (Name("x"), Number(0.5))), Compare((">=",), (Name("y"), Number(0.5)))),
    )
    assert parse(SAMPLES[3]) == Call("uniform", (Unary("-", Name("pi")), Name("pi")))
    assert parse(SAMPLES[4]) == Call("atan2", (Name("fy"), Name("fx")))
    clip = parse(SAMPLES[1])
    assert (
        isinstance(clip, Call)
        and clip.func == "clip"
        and clip.args[1:]
        == (
            Number(-0.07),
            Number(0.07),
        )
    )
    top = parse(SAMPLES[5])
    assert isinstance(top, Binary) and top.op == "/" and top.right == Number(644050.0)
    assert isinstance(top.left, Unary) and top.left.op == "-"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("3", Number(3.0)),
        ("True", Bool(True)),
        ("not False", Unary("not", Bool(False))),
        ("+x", Unary("+", Name("x"))),
        ("2 ** 3 % 4", Binary("%", Binary("**", Number(2.0), Number(3.0)), Number(4.0))),
        ("a < b <= c", Compare(("<", "<="), (Name("a"), Name("b"), Name("c")))),
        ("a or b or c", BoolOp("or", (Name("a"), Name("b"), Name("c")))),
        ("min(1, 2, 3)", Call("min", (Number(1.0), Number(2.0), Number(3.0)))),
        ("  x  ", Name("x")),
        ("(x +\n  y)", Binary("+", Name("x"), Name("y"))),
        ("--1", Number(1.0)),
    ],
)
def test_parse_trees(text: str, expected: Expr) -> None:
    assert parse(text) == expected


REJECTIONS = [
    (
        "__import__('os').system('x')",
        "'__import__' is not allowed: names starting with '__' are reserved",
        0,
    ),
    ("1 + __builtins__", "'__builtins__' is not allowed: names starting with '__' are reserved", 4),
    ("().__class__", "attribute access is not allowed ('.__class__')", 0),
    ("x.y", "attribute access is not allowed ('.y')", 0),
    ("1 + (\n  ab.cd)", "attribute access is not allowed ('.cd')", 8),
    ("a[0]", "subscripts are not allowed", 0),
    ("lambda: 1", "'lambda' is not allowed", 0),
    ("[i for i in x]", "list comprehensions are not allowed", 0),
    ("sum(i for i in x)", "unknown function 'sum'", 0),
    ("max(i for i in x)", "'max' expects at least 2 arguments, got 1", 0),
    ("'abc'", "strings are not allowed in expressions", 0),
    ("x + b'abc'", "bytes are not allowed in expressions", 4),
    ('f"{x}"', "f-strings are not allowed in expressions", 0),
    ("cos(x, y)", "'cos' expects 1 argument, got 2", 0),
    ("clip(x, 1)", "'clip' expects 3 arguments, got 2", 0),
    ("min(x)", "'min' expects at least 2 arguments, got 1", 0),
    ("foo(1)", "unknown function 'foo' (did you mean 'floor'?)", 0),
    ("xyzzy(1)", "unknown function 'xyzzy'", 0),
    ("pi(1)", "'pi' is a constant, not a function", 0),
    ("cos(x=1)", "keyword arguments are not allowed in calls", 4),
    ("cos(*x)", "'*' unpacking is not allowed in calls", 4),
    ("cos(**x)", "'**' unpacking is not allowed in calls", 4),
    ("f(x)(y)", "unknown function 'f'", 0),
    ("(y := 1)", "assignment expressions (':=') are not allowed", 1),
    ("x // 2", "'//' (floor division) is not allowed; use floor(a / b)", 2),
    ("x @ y", "'@' (matrix multiplication) is not allowed", 2),
    ("x ** 2 ^ 3", "bitwise operator '^' is not allowed; use '**' for powers", 7),
    ("x << 1", "shift operator '<<' is not allowed", 2),
    ("~x", "bitwise operator '~' is not allowed; use 'not' or '-'", 0),
    ("a is b", "'is' is not allowed; use '==' to compare numbers", 2),
    ("a < b is not c", "'is not' is not allowed; use '!=' to compare numbers", 6),
    ("a in b", "'in' is not allowed", 2),
    ("[1, 2]", "lists are not allowed", 0),
    ("(1, 2)", "tuples are not allowed", 0),
    ("{1: 2}", "dicts are not allowed", 0),
    ("{1}", "sets are not allowed", 0),
    ("None", "'None' is not allowed", 0),
    ("...", "'...' is not allowed", 0),
    ("1j", "complex numbers are not allowed", 0),
    ("1e999", "number is too large (it overflows to infinity)", 0),
    ("(yield)", "'yield' is not allowed", 1),
    ("await x", "'await' is not allowed", 0),
    ("uniform(normal(0, 1), 2)", "the arguments of 'uniform' cannot contain random draws", 0),
    ("", "empty expression", 0),
    (" \n\t ", "empty expression", 0),
    ("x +", "syntax error: invalid syntax", 3),
    ("cos(x", "syntax error: '(' was never closed", 3),
    ("x = 1", "syntax error: invalid syntax", 2),
    ("é + 'x'", "strings are not allowed in expressions", 4),
    ("x\x00", "expressions cannot contain null characters", 1),
]


@pytest.mark.parametrize(("text", "message", "offset"), REJECTIONS)
def test_rejections(text: str, message: str, offset: int) -> None:
    with pytest.raises(ExprError) as caught:
        parse(text)
    assert caught.value.message == message
    assert caught.value.offset == offset
    assert str(caught.value) == message
    assert isinstance(caught.value, ValueError)


def test_too_deeply_nested() -> None:
    for text in ("(" * 500 + "1" + ")" * 500, "-" * 3000 + "1"):
        with pytest.raises(ExprError, match=r"^expression is too deeply nested$"):
            parse(text)
    with pytest.raises(ExprError) as caught:
        parse("-" * 150 + "x")
    assert caught.value.message == "expression is too deeply nested (more than 100 levels)"
    assert caught.value.offset == 100
    with pytest.raises(ExprError, match="too deeply nested"):
        parse("+".join(["1"] * 1500))
    assert parse("(" * 150 + "x" + ")" * 150) == Name("x")  # parentheses alone do not nest
    assert parse("-" * 99 + "x") is not None


def test_too_long() -> None:
    parse("+".join(["x"] * 50))
    with pytest.raises(ExprError) as caught:
        parse("x" * 4001)
    assert caught.value.message == "expression is too long (4001 characters; the limit is 4000)"
    assert caught.value.offset == 4000


# --- analyses ----------------------------------------------------------------------------


def test_free_names_and_functions() -> None:
    expr = parse(SAMPLES[1])
    assert free_names(expr) == {"friction", "x_dot", "fx_eff", "x"}
    assert function_names(expr) == {"clip", "cos"}
    assert free_names(parse("pi * e + pie")) == {"pie"}
    assert not is_random(expr)
    assert is_random(parse("1 + (0 if x > 0 else normal(0, 1))"))
    assert is_random(parse(SAMPLES[3]))


def test_check_names() -> None:
    expr = parse("rho_max * x + y")
    messages = check_names(expr, ["rho_th", "x"])
    assert messages == [
        "name 'rho_max' is not a declared variable, action or parameter (did you mean 'rho_th'?)",
        "name 'y' is not a declared variable, action or parameter",
    ]
    assert check_names(parse("pi * x"), {"x"}) == []


@pytest.mark.parametrize(
    ("text", "boolean"),
    [
        ("x >= 0.5 and y >= 0.5", True),
        ("x > 1", True),
        ("not x", True),
        ("True", True),
        ("(x > 1) if c else (y < 2)", True),
        ("(x > 1) if c else 0", False),
        ("x + 1", False),
        ("-x", False),
        ("x", False),
    ],
)
def test_is_boolean(text: str, boolean: bool) -> None:
    assert is_boolean(parse(text)) is boolean


def test_substitute() -> None:
    expr = parse("x + pi * cos(y) if x > 0 else y")
    result = substitute(expr, {"x": parse("a - 1"), "pi": Number(3.0)})
    assert result == parse("(a - 1) + pi * cos(y) if a - 1 > 0 else y")
