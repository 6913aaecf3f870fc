"""Turn pydantic validation errors into located, human-worded findings."""

from __future__ import annotations

import difflib
import types
import typing
from collections.abc import Iterator
from typing import Any

from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from drlspec.errors import Finding
from drlspec.spec.merge import Path, dotted

RULE = "schema"


_MISSING = object()


def _child(node: Any, part: str | int) -> Any:
    """``node[part]`` for a mapping key or an in-range list index, else ``_MISSING``."""
    if isinstance(node, dict):
        return node.get(part, _MISSING)
    if isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
        return node[part]
    return _MISSING


def data_path(loc: tuple[str | int, ...], data: Any) -> Path:
    """Map a pydantic ``loc`` to a path in the data, dropping union/discriminator tags."""
    path: list[str | int] = []
    node = data
    for part in loc:
        child = _child(node, part)
        if child is not _MISSING:
            node = child
        elif isinstance(node, dict) and node.get("kind") == part:
            continue
        elif isinstance(node, dict | list):
            node = None
        else:
            continue
        path.append(part)
    return tuple(path)


def _members(annotation: Any) -> Iterator[Any]:
    """The concrete types inside Annotated/Optional/Union wrappers."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        yield from _members(typing.get_args(annotation)[0])
    elif origin in (typing.Union, types.UnionType):
        for arg in typing.get_args(annotation):
            yield from _members(arg)
    else:
        yield annotation


def _step(annotation: Any, part: str | int, value: Any) -> Any:
    """The annotation one level below ``annotation`` along ``part`` (``value`` picks the tag)."""
    for member in _members(annotation):
        origin = typing.get_origin(member)
        if isinstance(member, type) and issubclass(member, BaseModel):
            kind_field = member.model_fields.get("kind")
            tags = typing.get_args(kind_field.annotation) if kind_field else ()
            if kind_field is not None and isinstance(value, dict) and value.get("kind") not in tags:
                continue
            for name, field in member.model_fields.items():
                if part in (name, field.alias):
                    return field.annotation
        elif origin is dict and isinstance(part, str):
            return typing.get_args(member)[1]
        elif origin in (list, tuple) and isinstance(part, int):
            return typing.get_args(member)[0]
    return None


def allowed_keys(root: type[BaseModel], path: Path, data: Any) -> list[str]:
    """Keys the schema accepts in the mapping at ``path`` (for "did you mean")."""
    annotation: Any = root
    node = data
    for part in path:
        annotation = _step(annotation, part, node)
        node = node.get(part) if isinstance(node, dict) else None
    keys: list[str] = []
    for member in _members(annotation):
        if isinstance(member, type) and issubclass(member, BaseModel):
            keys.extend(field.alias or name for name, field in member.model_fields.items())
    return keys


def _describe(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return repr(value)


def _message(error: ErrorDetails, path: Path, root: type[BaseModel], data: Any) -> str:
    kind, msg, value = error["type"], error["msg"], error.get("input")
    if kind == "extra_forbidden":
        key = str(path[-1])
        close = difflib.get_close_matches(key, allowed_keys(root, path[:-1], data), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        return f"unknown key '{key}'{hint}"
    if kind == "missing":
        return "required key is missing"
    if kind in ("union_tag_invalid", "union_tag_not_found"):
        return _tag_message(error)
    if kind in ("value_error", "assertion_error"):
        return msg.removeprefix("Value error, ")
    if kind == "finite_number":
        return f"must be a finite number (got {value!r})"
    msg = msg.removeprefix("Value error, ")
    msg = msg[0].lower() + msg[1:] if msg else msg
    return f"{msg} (got {_describe(value)})"


def _tag_message(error: ErrorDetails) -> str:
    context = error.get("ctx") or {}
    expected = [t.strip(" '") for t in str(context.get("expected_tags", "")).split(",")]
    listing = ", ".join(expected)
    if error["type"] == "union_tag_not_found":
        return f"missing 'kind' (one of: {listing})"
    tag = str(context.get("tag", ""))
    close = difflib.get_close_matches(tag, expected, n=1)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    return f"unknown kind '{tag}'{hint}; expected one of: {listing}"


def findings_from_validation(
    err: ValidationError, root: type[BaseModel], data: Any, prefix: Path = ()
) -> list[tuple[Path, Finding, bool]]:
    """Findings for every pydantic error, as ``(path, finding, locate_at_key)`` triples.

    Several union branches failing at the same path are merged into one finding.
    """
    by_path: dict[Path, tuple[list[str], bool]] = {}
    for error in err.errors():
        path = data_path(tuple(error["loc"]), data)
        if error["type"] == "union_tag_invalid":
            path = (*path, "kind")
        message = _message(error, path, root, data)
        messages, at_key = by_path.setdefault(path, ([], error["type"] == "extra_forbidden"))
        if message not in messages:
            messages.append(message)
    results = []
    for path, (messages, at_key) in by_path.items():
        full = (*prefix, *path)
        text = "; or ".join(messages)
        rule = "expression" if text.startswith("invalid expression") else RULE
        results.append((full, Finding(rule, "error", dotted(full), text), at_key))
    return results
