"""drlspec: the five-stage methodology for Decentralized Reinforcement Learning, as software.

Pipeline: load YAML → pydantic spec → validate (propositions) → explain / teach.
"""

from drlspec.api import explain, has_errors, load_spec, schema, teach, validate
from drlspec.errors import DrlspecError, Finding, SpecError, UsageError

__version__ = "0.1.0"

__all__ = [
    "DrlspecError",
    "Finding",
    "SpecError",
    "UsageError",
    "explain",
    "has_errors",
    "load_spec",
    "schema",
    "teach",
    "validate",
]
