"""Meaning checks on a shape-valid spec: one small pure function per rule, each with an id."""

from __future__ import annotations

from drlspec.errors import Finding, sort_findings
from drlspec.spec.build import LoadedSpec, build_spec
from drlspec.validate import (  # noqa: F401
    goals,
    learning_rules,
    limits,
    meaning,
    names,
    parameters,
    propositions,
    resources,
    transfer_space,
    world,
)
from drlspec.validate.core import RULES, Rule, run_rules

__all__ = ["RULES", "Rule", "check", "check_all_variants"]


def check(loaded: LoadedSpec) -> list[Finding]:
    """Every finding of every rule for one (variant of a) spec, deduplicated and sorted."""
    unique = {finding.format(): finding for finding in run_rules(loaded)}
    return sort_findings(unique.values())


def check_all_variants(base: LoadedSpec, raw: dict | None = None) -> dict[str | None, list[Finding]]:
    """Findings of the base spec and of each declared variant (``None`` is the base)."""
    data = raw if raw is not None else base.data
    results: dict[str | None, list[Finding]] = {None: check(base)}
    for name in base.spec.variants:
        results[name] = check(build_spec(data, base.source, name))
    return results
