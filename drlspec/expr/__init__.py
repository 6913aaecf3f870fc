"""Safe math expressions for specs: parse to a whitelisted tree, analyse, emit, evaluate.

Expressions are data and are never executed: :func:`parse` uses Python's parser
only to build a syntax tree and rejects everything outside the whitelist in
:data:`FUNCTIONS`; the emitters write code from the tree alone.
"""

from drlspec.expr.analysis import (
    check_names,
    free_names,
    function_names,
    is_boolean,
    is_random,
    substitute,
)
from drlspec.expr.emit import required_imports, to_casadi, to_python, to_source
from drlspec.expr.evaluate import evaluate
from drlspec.expr.functions import CONSTANTS, FUNCTIONS, FunctionInfo
from drlspec.expr.nodes import (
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
    walk,
)
from drlspec.expr.parse import MAX_DEPTH, MAX_LENGTH, parse

__all__ = [
    "CONSTANTS",
    "FUNCTIONS",
    "MAX_DEPTH",
    "MAX_LENGTH",
    "Binary",
    "Bool",
    "BoolOp",
    "Call",
    "Compare",
    "Expr",
    "ExprError",
    "FunctionInfo",
    "IfElse",
    "Name",
    "Number",
    "Unary",
    "check_names",
    "evaluate",
    "free_names",
    "function_names",
    "is_boolean",
    "is_random",
    "parse",
    "required_imports",
    "substitute",
    "to_casadi",
    "to_python",
    "to_source",
    "walk",
]
