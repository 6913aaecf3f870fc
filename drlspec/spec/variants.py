"""Variants: small overrides of a base spec, and the derived centralized (CRL) counterpart."""

from __future__ import annotations

import copy
import difflib
from typing import TYPE_CHECKING, Any

from drlspec.errors import UsageError
from drlspec.spec.merge import deep_merge

if TYPE_CHECKING:
    from drlspec.spec.build import SourceMap
    from drlspec.spec.models import Spec

CENTRAL_AGENT = "central"


def unknown_variant(spec: Spec, name: str) -> UsageError:
    """The error for a variant name the spec does not declare."""
    close = difflib.get_close_matches(name, list(spec.variants), n=1, cutoff=0.5)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    known = ", ".join(spec.variants) or "none"
    return UsageError(f"unknown variant '{name}'{hint}; the spec declares: {known}")


def apply_variant(spec: Spec, data: dict[str, Any], source: SourceMap, name: str) -> tuple[dict[str, Any], SourceMap]:
    """The data of variant ``name``: base data with its overrides, centralized if it says so."""
    if name not in spec.variants:
        raise unknown_variant(spec, name)
    variant = spec.variants[name]
    base = {key: value for key, value in data.items() if key != "variants"}
    merged = deep_merge(copy.deepcopy(base), copy.deepcopy(variant.overrides))
    if variant.scheme == "centralized":
        merged = centralize(merged, variant.joint_actions)
    return merged, source.overlay(("variants", name, "overrides"))


def centralize(data: dict[str, Any], joint_actions: str = "product") -> dict[str, Any]:
    """The CRL counterpart: one agent over all action dimensions, joint state, global reward.

    ``joint_actions`` is ``product`` (every combination) or the name of an exclusive set.
    """
    result = copy.deepcopy(data)
    dimensions = list(result.get("actions", {}).get("dimensions", {}))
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
    result.setdefault("goals", {})["individual"] = {}
    result.setdefault("rewards", {})["individual"] = {}
    return result
