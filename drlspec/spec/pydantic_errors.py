"""Turn pydantic validation errors into located, human-worded findings."""

from __future__ import annotations

import difflib
import math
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


def _annotation_at(root: type[BaseModel], path: Path, data: Any) -> tuple[Any, Any]:
    """The schema annotation at ``path`` and the data found there."""
    annotation: Any = root
    node = data
    for part in path:
        annotation = _step(annotation, part, node)
        node = _child(node, part) if isinstance(node, dict | list) else None
        node = None if node is _MISSING else node
    return annotation, node


def _models(annotation: Any) -> list[type[BaseModel]]:
    return [m for m in _members(annotation) if isinstance(m, type) and issubclass(m, BaseModel)]


def _tags(model: type[BaseModel]) -> tuple[str, ...]:
    kind_field = model.model_fields.get("kind")
    return tuple(typing.get_args(kind_field.annotation)) if kind_field else ()


def _keys(model: type[BaseModel]) -> list[str]:
    return [field.alias or name for name, field in model.model_fields.items()]


def allowed_keys(root: type[BaseModel], path: Path, data: Any) -> list[str]:
    """Keys the schema accepts in the mapping at ``path`` (of the ``kind`` it declares, if any)."""
    annotation, node = _annotation_at(root, path, data)
    members = _models(annotation)
    kind = node.get("kind") if isinstance(node, dict) else None
    chosen = [m for m in members if kind in _tags(m)] or members
    return [key for member in chosen for key in _keys(member)]


def expected_kinds(root: type[BaseModel], path: Path, data: Any) -> list[str]:
    """The ``kind`` values a tagged union at ``path`` accepts."""
    annotation, _ = _annotation_at(root, path, data)
    return [tag for member in _models(annotation) for tag in _tags(member)]


def _unknown_key(path: Path, root: type[BaseModel], data: Any) -> str:
    """``unknown key`` with a close allowed key, or where a key valid elsewhere belongs."""
    key = str(path[-1])
    allowed = allowed_keys(root, path[:-1], data)
    annotation, node = _annotation_at(root, path[:-1], data)
    owners = [tag for m in _models(annotation) if key in _keys(m) for tag in _tags(m)]
    listing = ", ".join(allowed)
    if owners:
        kind = node.get("kind") if isinstance(node, dict) else None
        return (
            f"'{key}' is not allowed with kind '{kind}' (it belongs to kind "
            f"{' or '.join(repr(o) for o in owners)}); allowed here: {listing}"
        )
    close = difflib.get_close_matches(key, allowed, n=1)
    hint = f" (did you mean '{close[0]}'?)" if close else ""
    return f"unknown key '{key}'{hint}; allowed here: {listing}" if not close else f"unknown key '{key}'{hint}"


def _describe(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return repr(value)


def _message(error: ErrorDetails, path: Path, root: type[BaseModel], data: Any) -> str:
    kind, msg, value = error["type"], error["msg"], error.get("input")
    if kind == "extra_forbidden":
        return _unknown_key(path, root, data)
    if kind == "missing":
        return "required key is missing"
    if kind == "union_tag_not_found":
        return f"missing 'kind' (one of: {', '.join(expected_kinds(root, path, data))})"
    if kind == "union_tag_invalid":
        return _tag_message(error)
    if kind in ("value_error", "assertion_error"):
        return _flow_hint(msg.removeprefix("Value error, "))
    if kind == "finite_number":
        return f"must be a finite number (got {value!r})"
    if kind in _STRICT_TYPES:
        return _strict_type_message(kind, value)
    msg = msg.removeprefix("Value error, ")
    msg = msg[0].lower() + msg[1:] if msg else msg
    return f"{msg} (got {_describe(value)})"


_STRICT_TYPES = {"float_type": "a number", "int_type": "an integer", "bool_type": "a boolean (true or false)"}
_YAML_BOOLEANS = {"yes": "true", "on": "true", "true": "true", "no": "false", "off": "false", "false": "false"}


def _strict_type_message(kind: str, value: Any) -> str:
    """Types are strict: say what was written instead and, for a quoted value, what to write."""
    expected = _STRICT_TYPES[kind]
    if isinstance(value, bool):
        return f"expected {expected}, got the boolean {str(value).lower()}"
    if not isinstance(value, str):
        whole = kind == "int_type" and isinstance(value, float) and value.is_integer()
        return f"expected {expected}, got {_describe(value)}" + (f": write {int(value)}" if whole else "")
    plain = _YAML_BOOLEANS.get(value.strip().lower()) if kind == "bool_type" else _as_number(value, kind)
    hint = f": write {plain} without quotes" if plain is not None else ""
    return f"expected {expected}, got the string {value!r}{hint}"


def _as_number(text: str, kind: str) -> str | None:
    """``text`` as the number it spells (an integer for ``int_type``), or None."""
    try:
        number = float(text) if kind == "float_type" else int(text)
    except ValueError:
        return None
    return text.strip() if math.isfinite(number) else None


def _flow_hint(message: str) -> str:
    """An unclosed bracket is usually a comma that ended the value inside a YAML ``{...}``/``[...]``."""
    if message.startswith("invalid expression") and "was never closed" in message:
        return (
            f"{message} (inside a YAML flow mapping {{...}} or list [...], a comma ends the value: "
            'quote the expression, e.g. "max(x, 1)")'
        )
    return message


def _tag_message(error: ErrorDetails) -> str:
    context = error.get("ctx") or {}
    expected = [t.strip(" '") for t in str(context.get("expected_tags", "")).split(",")]
    listing = ", ".join(expected)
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
