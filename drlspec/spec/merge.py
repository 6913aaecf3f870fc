"""Deep merge of plain YAML data, used for per-agent model overrides and variants."""

from __future__ import annotations

from typing import Any

Path = tuple[str | int, ...]


def deep_merge(base: Any, override: Any) -> Any:
    """Return ``base`` with ``override`` laid over it; mappings merge key by key.

    A mapping that changes ``kind`` replaces the base mapping instead of merging, so
    switching e.g. exploration from ε-greedy to softmax does not keep stale keys.
    """
    if not isinstance(base, dict) or not isinstance(override, dict):
        return override
    if "kind" in override and override.get("kind") != base.get("kind"):
        return dict(override)
    merged = dict(base)
    for key, value in override.items():
        merged[key] = deep_merge(base[key], value) if key in base else value
    return merged


def leaf_paths(data: Any, prefix: Path = ()) -> list[Path]:
    """Every path to a non-mapping value inside ``data`` (mappings are walked)."""
    if not isinstance(data, dict) or not data:
        return [prefix]
    paths: list[Path] = []
    for key, value in data.items():
        paths.extend(leaf_paths(value, (*prefix, key)))
    return paths


def dotted(path: Path) -> str:
    """``agents.vx.model.learning.alpha`` style rendering (``update[2]`` for indices)."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text
