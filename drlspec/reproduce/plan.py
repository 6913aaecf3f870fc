"""Which shipped scheme reproduces which thesis row, and whether it can be trained today.

Every spec in the shipped ``specs/`` folder is loaded and generated (into the code cache, as
``drlspec run`` does). A scheme is trainable unless its generated module lists parts the runtime
does not implement (``UNSUPPORTED``), its simulator's physics is not available, or its spec does
not generate; each of these is the reason shown in the report.
"""

from __future__ import annotations

import importlib
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

from drlspec.errors import DrlspecError, SpecError
from drlspec.reproduce.tables import TABLES, VALUE_TOLERANCE, ThesisRow, ThesisTable


def specs_folder() -> Path:
    """``$DRLSPEC_SPECS``, else the repository's ``specs/`` beside this package, else ``./specs``."""
    configured = os.environ.get("DRLSPEC_SPECS")
    if configured:
        return Path(configured)
    shipped = Path(__file__).resolve().parents[2] / "specs"
    return shipped if shipped.is_dir() else Path("specs")


@dataclass(frozen=True)
class Scheme:
    """One shipped variant as a row of a table."""

    problem: str
    label: str
    thesis: ThesisRow | None
    """The thesis row it reproduces (``None``: a companion the table compares with)."""
    reason: str = ""
    """Why it cannot be trained (empty: trainable)."""
    note: str = ""

    @property
    def trainable(self) -> bool:
        """Whether this scheme can be trained now."""
        return not self.reason


@dataclass
class Problem:
    """A shipped spec, generated: where its package is and each variant's status."""

    name: str
    spec: Path
    folder: Path | None = None
    package: str = ""
    references: dict[str, tuple[str, float | None]] = field(default_factory=dict)
    """Variant label → (reference table, reference value)."""
    reasons: dict[str, str] = field(default_factory=dict)
    """Variant label → why it is not trainable (absent: trainable)."""
    modules: dict[str, ModuleType] = field(default_factory=dict)


@dataclass(frozen=True)
class TablePlan:
    """A table's schemes and the thesis rows nothing trains, with the reasons."""

    table: ThesisTable
    schemes: list[Scheme]
    missing: list[tuple[ThesisRow, str]]


def _first_line(err: Exception) -> str:
    if isinstance(err, SpecError) and err.findings:
        text = err.findings[0].format()
        more = len(err.findings) - 1
        return text + (f" (and {more} more)" if more else "")
    return str(err).splitlines()[0] if str(err) else type(err).__name__


def _simulator_reason(scheme: ModuleType) -> str:
    """The simulator's own explanation when its physics is not available (as the environment views raise it)."""
    reset = getattr(scheme.reset, "py_func", scheme.reset)
    env = sys.modules.get(reset.__module__)
    return str(getattr(getattr(env, "simulator", None), "UNAVAILABLE", "") or "")


def load_problem(path: Path) -> Problem | None:
    """Load and generate one spec; ``None`` if the file is not a spec at all (a broken spec is kept, with why)."""
    from drlspec.codegen.render import build_package
    from drlspec.experiments.cache import cached_package
    from drlspec.experiments.package import import_package
    from drlspec.spec.build import load_spec

    try:
        loaded = load_spec(str(path))
    except SpecError as err:
        return _broken(path, err)
    problem = Problem(loaded.spec.problem.name, path)
    problem.references = {
        label: (variant.reference.table, variant.reference.value) for label, variant in loaded.spec.variants.items()
    }
    try:
        problem.folder, problem.package = cached_package(build_package(loaded))
        root = import_package(problem.folder, problem.package)
    except (DrlspecError, ImportError, OSError) as err:
        problem.reasons = dict.fromkeys(loaded.spec.variants, f"its spec does not generate: {_first_line(err)}")
        return problem
    for label, module in root.SCHEMES.items():
        scheme = importlib.import_module(f"{problem.package}.schemes.{module}")
        problem.modules[label] = scheme
        if scheme.UNSUPPORTED:
            problem.reasons[label] = "not implemented in the learning runtime yet: " + ", ".join(scheme.UNSUPPORTED)
        elif reason := _simulator_reason(scheme):
            problem.reasons[label] = reason
    return problem


def _broken(path: Path, err: SpecError) -> Problem | None:
    """A shipped spec that does not load: its variants (as far as its YAML shows them) with the first error."""
    from drlspec.spec.loader import load_yaml_file

    try:
        data = load_yaml_file(str(path)).data
        name, variants = data["problem"]["name"], data.get("variants") or {}
        references: dict[str, tuple[str, float | None]] = {
            str(label): (str(entry["reference"]["table"]), float(entry["reference"]["value"]))
            for label, entry in variants.items()
            if isinstance(entry, dict) and isinstance(entry.get("reference"), dict) and "value" in entry["reference"]
        }
    except (SpecError, KeyError, TypeError, ValueError, AttributeError):
        return None  # not a spec at all
    reason = f"its spec does not load: {_first_line(err)}"
    return Problem(str(name), path, references=references, reasons=dict.fromkeys(references, reason))


def load_problems(folder: Path | None = None) -> dict[str, Problem]:
    """Every shipped spec by problem name."""
    found: dict[str, Problem] = {}
    for path in sorted((folder or specs_folder()).glob("*.yaml")):
        problem = load_problem(path)
        if problem is not None:
            found[problem.name] = problem
    return found


def _carrier(problem: Problem, table: str, row: ThesisRow) -> str | None:
    """The variant whose reference is this row's (table, value), or its stand-in."""
    for label, (ref_table, value) in problem.references.items():
        matches = ref_table == table and value is not None and row.value is not None
        if matches and abs(value - row.value) <= VALUE_TOLERANCE:  # type: ignore[operator]
            return label
    return row.stand_in if row.stand_in in problem.references else None


def plan_table(table: ThesisTable, problems: dict[str, Problem]) -> TablePlan:
    """Match the table's rows to the shipped variants of its problem."""
    problem = problems.get(table.problem)
    schemes: list[Scheme] = []
    missing: list[tuple[ThesisRow, str]] = []
    claimed: set[str] = set()
    for row in table.rows:
        label = None if problem is None or row.not_trained else _carrier(problem, table.id, row)
        if label is None:
            reason = row.not_trained or (
                f"no shipped spec declares the problem '{table.problem}'"
                if problem is None
                else f"no variant of {problem.spec.name} carries reference {{table: '{table.id}', value: {row.value}}}"
            )
            missing.append((row, reason))
            continue
        assert problem is not None
        claimed.add(label)
        note = "" if problem.references[label][0] == table.id else f"the scheme of Table {problem.references[label][0]}"
        schemes.append(Scheme(problem.name, label, row, problem.reasons.get(label, ""), note))
    if problem is not None:
        for label, (ref_table, _) in problem.references.items():
            if ref_table == table.id and label not in claimed:
                schemes.append(Scheme(problem.name, label, None, problem.reasons.get(label, ""), "not a thesis row"))
        for companion in table.companions:
            if companion.label in problem.references and companion.label not in claimed:
                reason = problem.reasons.get(companion.label, "")
                schemes.append(Scheme(problem.name, companion.label, None, reason, companion.why))
    return TablePlan(table, schemes, missing)


def plan(tables: list[str], problems: dict[str, Problem]) -> list[TablePlan]:
    """The plans of ``tables`` (thesis numbers, in the order given)."""
    return [plan_table(TABLES[table], problems) for table in tables]
