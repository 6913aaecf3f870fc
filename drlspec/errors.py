"""Errors and findings: the one vocabulary every stage uses to talk to the user.

A :class:`Finding` is one compiler-style message (``file:line:col: path: message``).
Every failure drlspec reports about a spec is a list of findings wrapped in a
:class:`SpecError`, so callers can print all of them at once.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, replace
from typing import Literal

Severity = Literal["error", "warning", "info"]


@dataclass(frozen=True, order=True)
class Position:
    """A 1-based line and column in a source file."""

    line: int
    column: int


@dataclass(frozen=True)
class Finding:
    """One message about a spec, with where it applies and which rule produced it."""

    rule: str
    severity: Severity
    path: str
    message: str
    file: str | None = None
    line: int | None = None
    column: int | None = None

    def at(self, file: str | None, position: Position | None) -> Finding:
        """Return a copy located at ``position`` in ``file``."""
        if position is None:
            return replace(self, file=file)
        return replace(self, file=file, line=position.line, column=position.column)

    def format(self) -> str:
        """Render as ``file:line:col: path: message [rule]`` (warnings say so)."""
        where = self.file or "<spec>"
        if self.line is not None:
            where += f":{self.line}:{self.column or 1}"
        label = "" if self.severity == "error" else f"{self.severity}: "
        path = f"{self.path}: " if self.path else ""
        return f"{where}: {path}{label}{self.message} [{self.rule}]"

    def to_dict(self) -> dict[str, object]:
        """Plain-data form for ``--format json``."""
        return asdict(self)


def sort_findings(findings: Iterable[Finding]) -> list[Finding]:
    """Order findings by file, line and column, keeping unlocated ones last."""
    return sorted(
        findings,
        key=lambda f: (f.file or "", f.line is None, f.line or 0, f.column or 0, f.rule, f.path),
    )


class DrlspecError(Exception):
    """Root of every error drlspec raises on purpose."""


class SpecError(DrlspecError):
    """A spec could not be loaded or is invalid; carries every finding."""

    def __init__(self, findings: Sequence[Finding]):
        self.findings = sort_findings(findings)
        super().__init__("\n".join(f.format() for f in self.findings))


class UsageError(DrlspecError):
    """The request itself is wrong (unknown variant, missing file argument, …)."""
