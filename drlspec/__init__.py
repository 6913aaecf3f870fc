"""drlspec: the five-stage methodology for Decentralized Reinforcement Learning, as software.

Pipeline: load YAML → pydantic spec → validate (propositions) → generate (jinja2 modules)
→ run (the generated code on the compiled learning kernel) → results and report.
"""

from drlspec.api import explain, generate, has_errors, load_spec, report, run, schema, teach, validate
from drlspec.errors import DrlspecError, Finding, SpecError, UsageError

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
