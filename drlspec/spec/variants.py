"""Variants: small overrides of a base spec, and the derived centralized (CRL) counterpart."""

from __future__ import annotations

import copy
import difflib
from typing import TYPE_CHECKING, Any

from drlspec.errors import Finding, UsageError
from drlspec.spec.merge import Path, deep_merge, dotted

if TYPE_CHECKING:
    from drlspec.spec.build import SourceMap
    from drlspec.spec.models import Spec, Variant

CENTRAL_AGENT = "central"
RULE = "variant-overrides"

_DERIVED = (
    "the centralized counterpart is derived: one agent over every action dimension, with the joint state, "
    "the global reward and the common goal (thesis §4.2–4.3: CRL learns from the global reward toward the "
    "common goal)"
)
NESTED_VARIANTS = (
    "a variant cannot declare variants: only the spec's top-level variants are schemes, each applied to the "
    "base alone; move these to the top-level `variants`"
)
CENTRALIZED_REFUSALS: dict[Path, str] = {
    ("agents",): (
        f"{_DERIVED}, so these agents would be replaced by it: change its model under `overrides.model` and "
        "its joint actions with `joint_actions`, or make this variant `scheme: decentralized`"
    ),
    ("goals", "individual"): (
        f"{_DERIVED}, so individual goals would be dropped: change `overrides.goals.common` instead"
    ),
    ("rewards", "individual"): (
        f"{_DERIVED}, so individual rewards would be dropped: change `overrides.rewards.global` instead"
    ),
}
"""Override keys a centralized variant refuses, with what to write instead."""


def unknown_variant(spec: Spec, name: str) -> UsageError:
    """The error for a variant name the spec does not declare."""
    close = difflib.get_close_matches(name, list(spec.variants), n=1, cutoff=0.5)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    known = ", ".join(spec.variants) or "none"
    return UsageError(f"unknown variant '{name}'{hint}; the spec declares: {known}")


def apply_variant(spec: Spec, data: dict[str, Any], source: SourceMap, name: str) -> tuple[dict[str, Any], SourceMap]:
    """The data of variant ``name``: base data with its overrides, centralized if it says so.

    Keys that :func:`refused_overrides` refuses are left out, so the merged spec's own findings
    can be reported beside the refusals.
    """
    if name not in spec.variants:
        raise unknown_variant(spec, name)
    variant = spec.variants[name]
    base = {key: value for key, value in data.items() if key != "variants"}
    overrides = copy.deepcopy(variant.overrides)
    for keys in _refusals(variant):
        _remove(overrides, keys)
    # deep_merge builds new mappings along the overridden paths and shares the rest with the
    # base; nothing downstream mutates spec data, so copying the whole spec per variant (the
    # dominant cost of validating a large spec) is unnecessary.
    merged = deep_merge(base, overrides)
    if variant.scheme == "centralized":
        merged = centralize(merged, variant.joint_actions)
    return merged, source.overlay(("variants", name, "overrides"))


def centralize(data: dict[str, Any], joint_actions: str = "product") -> dict[str, Any]:
    """The CRL counterpart: one agent over all action dimensions, joint state, global reward.

    ``joint_actions`` is ``product`` (every combination) or the name of an exclusive set.
    """
    result = dict(data)
    actions = result.get("actions")
    declared = actions.get("dimensions") if isinstance(actions, dict) else None
    dimensions = list(declared) if isinstance(declared, dict) else []  # a malformed spec is refused later
    result["agents"] = {
        CENTRAL_AGENT: {
            "controls": dimensions,
            "actions": joint_actions,
            "state": "joint",
            "reward": "global",
            "goal": "common",
            "description": "centralized counterpart, derived from the decentralized model",
        }
    }
    for section in ("goals", "rewards"):
        if isinstance(result.setdefault(section, {}), dict):  # another type is refused by the schema
            result[section] = {**result[section], "individual": {}}
    return result


def refused_overrides(spec: Spec, source: SourceMap, name: str) -> list[Finding]:
    """Findings for the override keys variant ``name`` cannot honour, each located at its key.

    Nested ``variants`` are never applied, and in a centralized variant ``agents``,
    ``goals.individual`` and ``rewards.individual`` would be replaced by the derived agent.
    """
    variant = spec.variants[name]
    findings = []
    for keys, message in _refusals(variant).items():
        if _present(variant.overrides, keys):
            path = ("variants", name, "overrides", *keys)
            findings.append(source.place(Finding(RULE, "error", dotted(path), message), path, key=True))
    return findings


def _refusals(variant: Variant) -> dict[Path, str]:
    """The override keys ``variant`` refuses, with the reason and what to write instead."""
    refusals: dict[Path, str] = {("variants",): NESTED_VARIANTS}
    if variant.scheme == "centralized":
        refusals |= CENTRALIZED_REFUSALS
    return refusals


def _present(data: dict[str, Any], keys: Path) -> bool:
    """Whether the mapping ``data`` has a value (even an empty one) at ``keys``."""
    node: Any = data
    for key in keys:
        if not isinstance(node, dict) or key not in node:
            return False
        node = node[key]
    return True


def _remove(data: dict[str, Any], keys: Path) -> None:
    """Delete the value at ``keys`` from the mapping ``data`` if it is there."""
    *parents, last = keys
    node: Any = data
    for key in parents:
        node = node.get(key) if isinstance(node, dict) else None
    if isinstance(node, dict):
        node.pop(last, None)
