"""The rule registry and the runner that locates findings.

Rules read a spec through its resolved view (:class:`drlspec.resolved.ResolvedSpec`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

from drlspec.errors import Finding, Severity
from drlspec.resolved import ResolvedSpec
from drlspec.spec.build import LoadedSpec
from drlspec.spec.merge import Path, dotted


@dataclass(frozen=True)
class Issue:
    """What a rule found, before it is located in the file."""

    severity: Severity
    path: Path
    message: str
    at_key: bool = False


def error(path: Path, message: str, *, at_key: bool = False) -> Issue:
    """An issue that makes the spec invalid."""
    return Issue("error", path, message, at_key)


def warning(path: Path, message: str) -> Issue:
    """An issue worth the user's attention that does not block anything."""
    return Issue("warning", path, message)


def info(path: Path, message: str) -> Issue:
    """A conclusion of the analysis (propositions, inferred subsets, resources)."""
    return Issue("info", path, message)


RuleFunction = Callable[[ResolvedSpec], Iterable[Issue]]


@dataclass(frozen=True)
class Rule:
    """A named check of one methodology stage."""

    id: str
    stage: str
    check: RuleFunction


RULES: list[Rule] = []


def rule(rule_id: str, stage: str) -> Callable[[RuleFunction], RuleFunction]:
    """Register ``check`` under the stable id ``rule_id`` for the stage it belongs to."""

    def register(check: RuleFunction) -> RuleFunction:
        RULES.append(Rule(rule_id, stage, check))
        return check

    return register


def run_rules(loaded: LoadedSpec, rules: Iterable[Rule] | None = None) -> Iterator[Finding]:
    """Every finding of every rule, located in the spec's file."""
    context = ResolvedSpec(loaded)
    for current in rules if rules is not None else RULES:
        for issue in current.check(context):
            finding = Finding(current.id, issue.severity, dotted(issue.path), issue.message)
            yield loaded.source.place(finding, issue.path, key=issue.at_key)
