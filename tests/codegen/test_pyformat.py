"""The statement layout of generated code is what `ruff format` produces, and computes the same."""

from __future__ import annotations

import ast
import math
import random
import subprocess
import sys

import pytest

from drlspec.codegen.pyformat import format_statement

NAMES = ["x", "x_dot", "goal_position", "rho", "gamma_threshold", "v", "tolerance", "angle_max"]
FUNCTIONS = ["abs", "clip", "math.cos", "math.exp", "min", "max", "sign"]


def _random_expression(rng: random.Random, depth: int) -> str:
    """A random expression in the spirit of rendered spec expressions (fully parenthesized)."""
    if depth == 0 or rng.random() < 0.2:
        return rng.choice([rng.choice(NAMES), repr(round(rng.uniform(-100, 100), rng.randint(0, 3))), "math.pi"])
    kind = rng.randrange(7)
    a, b = (_random_expression(rng, depth - 1) for _ in range(2))
    if kind == 0:
        return f"({a} {rng.choice(['+', '-', '*', '/'])} {b})"
    if kind == 1:
        return f"({a} ** {rng.choice(['2.0', '0.5', 'x'])})"
    if kind == 2:
        return f"({a} {rng.choice(['<', '<=', '>', '>=', '=='])} {b})"
    if kind == 3:
        return f"({a} {rng.choice(['and', 'or'])} {b})"
    if kind == 4:
        return f"({a} if {_random_expression(rng, depth - 1)} else {b})"
    if kind == 5:
        return f"(-{a})" if rng.random() < 0.7 else f"(not {a})"
    function = rng.choice(FUNCTIONS)
    count = 3 if function == "clip" else 2 if function in ("min", "max") else 1
    return f"{function}({', '.join(_random_expression(rng, depth - 1) for _ in range(count))})"


def _statements(seed: int, count: int) -> list[str]:
    rng = random.Random(seed)
    heads = ["r[0] = ", "value = ", "return ", "if "]
    lines = []
    for _ in range(count):
        head = rng.choice(heads)
        body = _random_expression(rng, rng.randint(1, 6))
        lines.append(f"{head}{body}:" if head == "if " else f"{head}{body}")
    return lines


def _as_module(lines: list[list[str]]) -> str:
    body = []
    for statement in lines:
        body += ["    " + line for line in statement]
        if statement[0].lstrip().startswith("if "):
            body.append("        pass")
    return (
        "def f(x, x_dot, goal_position, rho, gamma_threshold, v, tolerance, angle_max, r):\n" + "\n".join(body) + "\n"
    )


def test_layout_matches_ruff_format_on_random_expressions() -> None:
    statements = [format_statement(line, 116) for line in _statements(seed=7, count=300)]
    module = _as_module(statements)
    result = subprocess.run(
        [sys.executable, "-m", "ruff", "format", "--no-cache", "--line-length", "120", "-"],
        input=module,
        capture_output=True,
        text=True,
        check=True,
    )
    assert sum(len(s) > 1 for s in statements) > 50, "the sample must exercise line breaking"
    assert result.stdout == module


@pytest.mark.parametrize("seed", range(3))
def test_layout_keeps_the_syntax_tree(seed: int) -> None:
    """Re-laying out never changes what a statement computes (same tree, same evaluation order)."""
    for line in _statements(seed, 100):
        formatted = "\n".join(format_statement(line, 116))
        wrap = (lambda s: s + " pass") if line.startswith("if ") else (lambda s: s)
        assert ast.dump(ast.parse(wrap(formatted))) == ast.dump(ast.parse(wrap(line)))


def test_power_hugs_simple_operands_only() -> None:
    assert format_statement("y = x ** 2.0 + (x - 1.0) ** 2.0 + -x ** math.pi + x ** -1.0 + (-x) ** 2.0") == [
        "y = x**2.0 + (x - 1.0) ** 2.0 + -(x**math.pi) + x**-1.0 + (-x) ** 2.0"
    ]


def test_long_statements_break_like_ruff() -> None:
    condition = " or ".join(f"abs(variable_{i}) > limit_{i}" for i in range(8))
    assert format_statement(f"    return {condition}") == [
        "    return (",
        *(f"        {'or ' if i else ''}abs(variable_{i}) > limit_{i}" for i in range(8)),
        "    )",
    ]


def test_redundant_parentheses_go_and_values_stay() -> None:
    assert format_statement("    goal = (20.0 + (38.0 - 20.0) * rng.random())") == [
        "    goal = 20.0 + (38.0 - 20.0) * rng.random()"
    ]
    assert eval(format_statement("z = -(2.0 ** -1.0) - (3.0 - (1.0 - 0.5))")[0][4:]) == -(2.0**-1.0) - 2.5
    assert math.isclose(eval(format_statement("z = (1.0 / 3.0) * 3.0")[0][4:]), 1.0)


@pytest.mark.parametrize("line", ["    for attempt in range(10000):", "    else:", "        break", "    pass"])
def test_other_statements_are_kept(line: str) -> None:
    assert format_statement(line) == [line]


def test_block_headers_and_returns_share_the_layout() -> None:
    text = " and ".join(f"state_variable_{i} <= upper_limit_{i}" for i in range(6))
    lines = format_statement(f"        if {text}:")
    assert lines[0] == "        if (" and lines[-1] == "        ):" and lines[2].startswith("            and ")
