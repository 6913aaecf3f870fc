"""Tests for drlspec.expr emitters (Python, source, casadi), the evaluator and runtime helpers."""

from __future__ import annotations

import math

import casadi
import numpy as np
import pytest

from drlspec.expr import (
    FUNCTIONS,
    Binary,
    Call,
    Expr,
    ExprError,
    Name,
    Number,
    evaluate,
    free_names,
    parse,
    required_imports,
    runtime_helpers,
    scalar,
    to_casadi,
    to_python,
    to_source,
)

SAMPLES = [
    "0 if x >= goal_pos else -1",
    "clip(friction * (x_dot + 0.001 * fx_eff - 0.0025 * cos(3 * x)), -0.07, 0.07)",
    "x >= 0.5 and y >= 0.5",
    "uniform(-pi, pi)",
    "atan2(fy, fx)",
    "-(800 * rho + 45 * abs(gam) + 45 * abs(phi)) / 644050",
]

# Deterministic expressions used for emitter/evaluator equivalence checks (names a, b, c).
NUMERIC = [
    "a + b * c - a / (1 + b * b)",
    "(a - b) ** 2 + -a ** 2 + 2 ** -b",
    "a % 0.7 - b % -1.3",
    "cos(a) * sin(b) + tan(c / 10) + atan(a) + exp(-b * b) + log(1 + c * c) + sqrt(abs(a))",
    "acos(clip(a, -1, 1)) + asin(clip(b / 3, -1, 1))",
    "floor(a) + sign(b) + round(c * 2) + hypot(a, b) + atan2(b, a)",
    "min(a, b, c) + max(a, b) + clip(c, -0.5, 0.5)",
    "wrap_angle(7 * a) + wrap_deg(100 * b) + deg(c) + rad(a)",
    "pi * a + e * b",
    "a if b > c else -c",
    "1 if a < b < c else 0",
    "a > 0 and b > 0 or not c > 0",
    "(a if a > 0 else b) if c > 0 else (1 if a != b else 2)",
    "-(800 * a + 45 * abs(b) + 45 * abs(c)) / 644050",
    "not (a <= b) and a == a and b != c",
]


def names(expr: Expr) -> dict[str, float]:
    """A fixed random point for every free name."""
    rng = np.random.default_rng(len(free_names(expr)))
    return {n: float(rng.uniform(-2.5, 2.5)) for n in sorted(free_names(expr))}


# --- Python emitter ----------------------------------------------------------------------

INDEX = {"x": 0, "goal_pos": 1, "friction": 2, "x_dot": 3, "fx_eff": 4, "fy": 5, "fx": 6}


def s(name: str) -> str:
    return f"s[{INDEX[name]}]"


@pytest.mark.parametrize(
    ("text", "python"),
    [
        (SAMPLES[0], "0.0 if s[0] >= s[1] else -1.0"),
        (
            SAMPLES[1],
            "clip(s[2] * (s[3] + 0.001 * s[4] - 0.0025 * math.cos(3.0 * s[0])), -0.07, 0.07)",
        ),
        ("x >= 0.5 and fx >= 0.5", "s[0] >= 0.5 and s[6] >= 0.5"),
        (SAMPLES[3], "(-math.pi + (math.pi - -math.pi) * rng.random())"),
        ("normal(x, 0.1 + fx)", "(s[0] + (0.1 + s[6]) * rng.standard_normal())"),
        (SAMPLES[4], "math.atan2(s[5], s[6])"),
        ("(-2) ** x", "(-2.0) ** s[0]"),
        ("-x ** 2", "-s[0] ** 2.0"),
        ("x ** -fx ** 2", "s[0] ** -s[6] ** 2.0"),
        ("(x ** fx) ** 2", "(s[0] ** s[6]) ** 2.0"),
        ("x - (fx - 1)", "s[0] - (s[6] - 1.0)"),
        ("x - fx - 1", "s[0] - s[6] - 1.0"),
        ("x / (fx * 2)", "s[0] / (s[6] * 2.0)"),
        ("(x < fx) < 1", "(s[0] < s[6]) < 1.0"),
        ("x < fx < 1", "s[0] < s[6] < 1.0"),
        ("not (x > 0 and fx > 0)", "not (s[0] > 0.0 and s[6] > 0.0)"),
        ("(x > 0 or fx > 0) and x != 1", "(s[0] > 0.0 or s[6] > 0.0) and s[0] != 1.0"),
        ("x if (fx if x else 1) else 2", "s[0] if (s[6] if s[0] else 1.0) else 2.0"),
        ("(1 if x else 2) + 3", "(1.0 if s[0] else 2.0) + 3.0"),
        (
            "round(x) + sign(fx) + wrap_angle(x)",
            "round_half_away(s[0]) + sign(s[6]) + wrap_angle(s[0])",
        ),
        ("min(x, fx, 1) * abs(x) + max(x, 0)", "min(s[0], s[6], 1.0) * abs(s[0]) + max(s[0], 0.0)"),
        ("e ** x", "math.e ** s[0]"),
        ("-(x + 1)", "-(s[0] + 1.0)"),
        ("-(-x)", "--s[0]"),
        ("True and not False", "True and not False"),
    ],
)
def test_to_python(text: str, python: str) -> None:
    assert to_python(parse(text), s) == python


def test_to_python_rng_name_and_imports() -> None:
    expr = parse("uniform(0, 1) + clip(round(x), 0, 1) + cos(pi)")
    assert to_python(expr, s, rng="self.rng") == (
        "(0.0 + (1.0 - 0.0) * self.rng.random()) + clip(round_half_away(s[0]), 0.0, 1.0) + math.cos(math.pi)"
    )
    assert required_imports(expr) == {"math", "clip", "round_half_away"}
    assert required_imports(parse("abs(x) + min(x, 1)")) == frozenset()
    assert required_imports(Number(math.inf)) == {"math"}


def test_to_python_hostile_names_and_numbers() -> None:
    hostile = Binary("+", Name("__import__('os').system('rm -rf /')"), Number(1e308))
    code = to_python(hostile, lambda n: "s[0]")
    assert code == "s[0] + 1e+308"
    assert parse(code.replace("s[0]", "x")) == Binary("+", Name("x"), Number(1e308))
    assert to_python(Number(5e-324), str) == "5e-324"
    inf_code = to_python(Binary("**", Number(-math.inf), Number(math.nan)), str)
    assert inf_code == "(-math.inf) ** math.nan"
    # a callback result that is not a plain identifier or subscript gets parenthesized
    assert to_python(parse("x * 2"), lambda n: f"{n} + 1") == "(x + 1) * 2.0"
    assert to_python(parse("x * 2"), lambda n: f"self.s[{n!r}]") == "self.s['x'] * 2.0"


def as_parsable(python: str) -> str:
    """Turn emitted Python (deterministic, identity names) back into drlspec syntax."""
    return python.replace("math.", "").replace("round_half_away", "round")


@pytest.mark.parametrize("text", NUMERIC)
def test_to_python_is_equivalent(text: str) -> None:
    expr = parse(text)
    back = parse(as_parsable(to_python(expr, lambda n: n)))
    env = names(expr)
    assert evaluate(back, env) == pytest.approx(evaluate(expr, env), rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("text", [*SAMPLES, *NUMERIC, "x ** -y ** z", "a if b else c if d else e"])
def test_to_source_round_trips(text: str) -> None:
    expr = parse(text)
    assert parse(to_source(expr)) == expr


# --- casadi emitter ----------------------------------------------------------------------


def casadi_value(expr: Expr, env: dict[str, float]) -> float:
    symbols = {n: casadi.SX.sym(n) for n in env}
    out = to_casadi(expr, symbols)
    function = casadi.Function("f", list(symbols.values()), [out])
    return float(function(*env.values()))


@pytest.mark.parametrize("text", [*NUMERIC, *(t for t in SAMPLES if "uniform" not in t)])
def test_to_casadi_matches_evaluate(text: str) -> None:
    expr = parse(text)
    for seed in range(5):
        rng = np.random.default_rng(seed)
        env = {n: float(rng.uniform(-2.5, 2.5)) for n in sorted(free_names(expr))}
        expected = float(evaluate(expr, env))
        assert casadi_value(expr, env) == pytest.approx(expected, rel=1e-9, abs=1e-12)


def test_to_casadi_constants_and_errors() -> None:
    assert float(to_casadi(parse("2 * pi + 1 / 0 * 0 + 3"), {})) != 0  # numeric-only gives DM
    assert float(to_casadi(parse("x + 1"), {"x": 2})) == 3.0
    with pytest.raises(ExprError, match="random draws cannot be used in casadi expressions"):
        to_casadi(parse("x + uniform(0, 1)"), {"x": casadi.SX.sym("x")})
    with pytest.raises(ExprError, match="name 'y' has no value"):
        to_casadi(parse("y"), {})


# --- evaluator ---------------------------------------------------------------------------


def test_evaluate_basics() -> None:
    assert evaluate(parse(SAMPLES[0]), {"x": 0.6, "goal_pos": 0.5}) == 0
    assert evaluate(parse(SAMPLES[0]), {"x": 0.4, "goal_pos": 0.5}) == -1
    assert evaluate(parse(SAMPLES[2]), {"x": 0.6, "y": 0.7}) is True
    assert evaluate(parse("round(2.5) + round(-2.5) + round(0.49999999999999994)"), {}) == 0.0
    assert evaluate(parse("wrap_angle(3 * pi / 2)"), {}) == pytest.approx(-math.pi / 2)
    assert evaluate(parse("wrap_deg(190)"), {}) == -170.0
    assert evaluate(parse("-7 % 3"), {}) == 2.0


def test_evaluate_short_circuits_like_python() -> None:
    assert evaluate(parse("x != 0 and 1 / x > 2"), {"x": 0.0}) is False
    assert evaluate(parse("1 / x if x != 0 else 0"), {"x": 0.0}) == 0
    assert evaluate(parse("x == 0 or log(x) > 0"), {"x": 0.0}) is True
    with pytest.raises(ZeroDivisionError):
        evaluate(parse("1 / x"), {"x": 0.0})
    with pytest.raises(ValueError, match="math domain error"):
        evaluate(parse("(-8) ** (1 / 3)"), {})


def test_evaluate_random_draws() -> None:
    expr = parse("uniform(-pi, pi) + normal(0, 0.1)")
    first = evaluate(expr, {}, np.random.default_rng(42))
    assert first == evaluate(expr, {}, np.random.default_rng(42))
    assert first != evaluate(expr, {}, np.random.default_rng(43))
    rng = np.random.default_rng(42)
    assert first == -math.pi + 2 * math.pi * rng.random() + 0.1 * rng.standard_normal()
    draws = [evaluate(parse("uniform(1, 2)"), {}, np.random.default_rng(i)) for i in range(50)]
    assert all(1 <= d < 2 for d in draws)
    with pytest.raises(ExprError, match="needs an rng"):
        evaluate(expr, {})
    with pytest.raises(ExprError, match="name 'x' has no value"):
        evaluate(parse("x"), {})


# --- whitelist table and runtime helpers --------------------------------------------------


def test_every_function_is_supported_everywhere() -> None:
    for name, info in FUNCTIONS.items():
        assert info.doc and info.name == name
        assert info.arity == (info.min_args, info.max_args)
        args = tuple(Number(0.25 + i / 10) for i in range(info.min_args))
        call = Call(name, args)
        assert parse(to_source(call)) == call
        to_python(call, str)
        value = evaluate(call, {}, np.random.default_rng(0))
        assert math.isfinite(value)
        if not info.random:
            assert float(to_casadi(call, {})) == pytest.approx(value)


@pytest.mark.parametrize("x", [-7.5, -3.141592653589793, -2.5, -0.5, 0.0, 0.49999999999999994, 2.5, 1e20])
def test_runtime_helpers_match_scalar(x: float) -> None:
    for name in ("wrap_angle", "wrap_deg", "sign", "deg", "rad", "round_half_away"):
        assert getattr(runtime_helpers, name)(x) == getattr(scalar, name)(x)
    assert runtime_helpers.clip(x, -1.0, 1.0) == scalar.clip(x, -1.0, 1.0)
    assert -math.pi <= scalar.wrap_angle(x) < math.pi
    assert -180 <= scalar.wrap_deg(x * 100) < 180
