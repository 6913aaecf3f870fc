"""Straight-line Python from a casadi ``Function``: its instruction list, one line each.

This is how a kinematic chain's casadi forward kinematics, and a transfer source of knowledge
(comparisons and ``if_else`` included), become plain (numba-compilable) code in a generated
module: same arithmetic, no casadi at run time.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import casadi

from drlspec.codegen.pycode import number

_BINARY = {
    casadi.OP_ADD: "{0} + {1}",
    casadi.OP_SUB: "{0} - {1}",
    casadi.OP_MUL: "{0} * {1}",
    casadi.OP_DIV: "{0} / {1}",
    casadi.OP_POW: "{0} ** {1}",
    casadi.OP_ATAN2: "math.atan2({0}, {1})",
    casadi.OP_FMIN: "min({0}, {1})",
    casadi.OP_FMAX: "max({0}, {1})",
    casadi.OP_CONSTPOW: "{0} ** {1}",
    casadi.OP_LT: "1.0 if {0} < {1} else 0.0",
    casadi.OP_LE: "1.0 if {0} <= {1} else 0.0",
    casadi.OP_EQ: "1.0 if {0} == {1} else 0.0",
    casadi.OP_NE: "1.0 if {0} != {1} else 0.0",
    casadi.OP_AND: "1.0 if {0} != 0.0 and {1} != 0.0 else 0.0",
    casadi.OP_OR: "1.0 if {0} != 0.0 or {1} != 0.0 else 0.0",
    casadi.OP_IF_ELSE_ZERO: "{1} if {0} != 0.0 else 0.0",
}
_UNARY = {
    casadi.OP_NEG: "-{0}",
    casadi.OP_COS: "math.cos({0})",
    casadi.OP_SIN: "math.sin({0})",
    casadi.OP_TAN: "math.tan({0})",
    casadi.OP_SQRT: "math.sqrt({0})",
    casadi.OP_SQ: "{0} * {0}",
    casadi.OP_TWICE: "2.0 * {0}",
    casadi.OP_FABS: "abs({0})",
    casadi.OP_EXP: "math.exp({0})",
    casadi.OP_LOG: "math.log({0})",
    casadi.OP_ASSIGN: "{0}",
    casadi.OP_INV: "1.0 / {0}",
    casadi.OP_ACOS: "math.acos({0})",
    casadi.OP_ASIN: "math.asin({0})",
    casadi.OP_ATAN: "math.atan({0})",
    casadi.OP_FLOOR: "float(math.floor({0}))",
    casadi.OP_CEIL: "float(math.ceil({0}))",
    casadi.OP_NOT: "1.0 if {0} == 0.0 else 0.0",
    casadi.OP_SIGN: "(1.0 if {0} > 0.0 else (-1.0 if {0} < 0.0 else 0.0))",
}


def function_to_python(
    function: Any, inputs: Sequence[Sequence[str]], outputs: Sequence[Sequence[str]], prefix: str = "w"
) -> list[str]:
    """Assignment lines computing ``outputs[i][k]`` from ``inputs[i][k]`` (names per nonzero)."""
    lines: list[str] = []
    for k in range(function.n_instructions()):
        op = function.instruction_id(k)
        raw = function.instruction_input(k)
        args = [f"{prefix}{i}" for i in raw]
        out = function.instruction_output(k)
        if op == casadi.OP_INPUT:
            lines.append(f"{prefix}{out[0]} = {inputs[raw[0]][raw[1]]}")
        elif op == casadi.OP_OUTPUT:
            lines.append(f"{outputs[out[0]][out[1]]} = {args[0]}")
        elif op == casadi.OP_CONST:
            lines.append(f"{prefix}{out[0]} = {number(function.instruction_constant(k))}")
        elif op in _BINARY:
            lines.append(f"{prefix}{out[0]} = " + _BINARY[op].format(*args))
        elif op in _UNARY:
            lines.append(f"{prefix}{out[0]} = " + _UNARY[op].format(*args))
        else:
            raise ValueError(f"casadi operation {op} has no Python translation")
    return lines
