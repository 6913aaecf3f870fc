"""drlspec: the five-stage methodology for Decentralized Reinforcement Learning, as software.

Pipeline: load YAML → pydantic spec → validate (propositions) → generate (jinja2 modules)
→ run (the generated code on the compiled learning kernel) → results and report.

The verbs (``from drlspec import run``, ``drlspec.validate(...)``) come from :mod:`drlspec.api`
on first use, so a process that only runs generated code (a pool or Ray worker) does not import
pydantic, jinja2 and the spec models.
"""

from __future__ import annotations

import importlib
import sys
from types import ModuleType
from typing import TYPE_CHECKING, Any

from drlspec.errors import DrlspecError, Finding, SpecError, UsageError

if TYPE_CHECKING:
    from drlspec.api import explain, generate, has_errors, load_spec, report, run, schema, teach, validate

__version__ = "0.1.0"

__all__ = [
    "DrlspecError",
    "Finding",
    "SpecError",
    "UsageError",
    "explain",
    "generate",
    "has_errors",
    "load_spec",
    "report",
    "run",
    "schema",
    "teach",
    "validate",
]

VERBS = frozenset(__all__) - {"DrlspecError", "Finding", "SpecError", "UsageError"}
"""The names :mod:`drlspec.api` provides at the package's top level."""


class _Package(ModuleType):
    """This package's module: a verb is always :mod:`drlspec.api`'s function, imported when first asked for.

    ``validate`` and ``teach`` are also subpackages, whose import binds the module to the name; the
    verb wins, as it did when this package imported the verbs eagerly.
    """

    def __getattribute__(self, name: str) -> Any:
        if name in VERBS:
            return getattr(importlib.import_module("drlspec.api"), name)
        return super().__getattribute__(name)

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | VERBS)


sys.modules[__name__].__class__ = _Package
