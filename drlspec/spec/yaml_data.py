"""Plain data from a composed YAML node graph, with the position of every key and value.

Used by :mod:`drlspec.spec.loader`; nothing here constructs Python objects from tags.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from drlspec.errors import Finding, Position
from drlspec.spec.merge import dotted

MAX_BYTES = 1_000_000
MAX_NODES = 200_000
MAX_DEPTH = 64
MAX_ALIASES = 100

Path = tuple[str | int, ...]
Edge = tuple[int, int]  # (id of the parent node, list index or id of the mapping key node)
STD = "tag:yaml.org,2002:"
DEPTH_MSG = f"nesting is deeper than {MAX_DEPTH} levels"
NODES_MSG = f"too many nodes: the document has more than {MAX_NODES:,} values"
ALIAS_MSG = f"too many aliases: anchors/aliases are limited to {MAX_ALIASES} uses"
KINDS = {
    "str": "a string",
    "int": "an integer",
    "float": "a float",
    "bool": "a boolean",
    "null": "null",
    "seq": "a list",
    "map": "a mapping",
}


class Fatal(Exception):
    """Internal: one finding that stops loading at once."""

    def __init__(self, rule: str, message: str, position: Position | None = None):
        super().__init__(message)
        self.finding = Finding(rule, "error", "", message)
        self.position = position


def mark_position(mark: Any) -> Position:
    """Convert a 0-based PyYAML mark to a 1-based :class:`Position`."""
    return Position(mark.line + 1, mark.column + 1)


SURROGATE_MSG = "text holds a lone surrogate (an escape such as \\ud800), which no file can store as UTF-8"
_YAML11_OCTAL = re.compile(r"[-+]?0[0-7_]+")
_YAML11_SEXAGESIMAL = re.compile(r"[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+(\.[0-9_]*)?")


def has_surrogate(text: str) -> bool:
    """Whether ``text`` holds a lone surrogate code point (only a YAML escape can make one)."""
    return any("\ud800" <= char <= "\udfff" for char in text)


def yaml11_quirk(node: ScalarNode) -> str | None:
    """Why a plain scalar means something surprising in YAML 1.1 (``017`` is 15, ``1:30`` is 90), or None."""
    if node.style or node.tag not in (STD + "int", STD + "float"):  # plain style is None or ""
        return None
    value = node.value
    if _YAML11_OCTAL.fullmatch(value):
        sign = value[0] if value[0] in "+-" else ""
        return f"{value} is read as an octal number in YAML 1.1; write {sign}{value.lstrip('+-0_') or '0'} or quote it"
    if _YAML11_SEXAGESIMAL.fullmatch(value):
        return f'{value} is read as a base-60 number in YAML 1.1; quote it ("{value}") or write the number'
    return None


_CONSTRUCTOR = yaml.constructor.SafeConstructor()
_SCALARS: dict[str, Callable[[ScalarNode], Any]] = {
    STD + name: getattr(_CONSTRUCTOR, f"construct_yaml_{name}") for name in ("str", "int", "float", "bool", "null")
}


def show_tag(tag: str) -> str:
    """Render a tag the way the user would write it (``!!int``, ``!foo``)."""
    return "!!" + tag[len(STD) :] if tag.startswith(STD) else tag


def describe(node: Node) -> str:
    """Describe what a node holds, e.g. 'a list'."""
    return KINDS.get(node.tag[len(STD) :], f"a {show_tag(node.tag)} value")


class Builder:
    """Expands a node graph into plain data, counting nodes and alias uses."""

    def __init__(self, file: str, alias_edges: set[Edge]):
        self.file = file
        self._edges = alias_edges
        self.positions: dict[Path, Position] = {}
        self.key_positions: dict[Path, Position] = {}
        self.findings: list[Finding] = []
        self._active: set[int] = set()
        self._nodes = 0
        self._aliases = 0

    def add(self, rule: str, path: Path, message: str, node: Node) -> None:
        """Record a non-fatal finding at ``node``."""
        self.findings.append(
            Finding(rule, "error", dotted(path), message).at(self.file, mark_position(node.start_mark))
        )

    def unsupported(self, node: Node, path: Path) -> None:
        """Record a ``yaml-tag`` finding for a tag drlspec does not read."""
        self.add("yaml-tag", path, f"unsupported tag '{show_tag(node.tag)}'", node)

    def build(self, node: Node, path: Path, edge: Edge | None = None) -> Any:
        """Build the plain value of ``node`` found at ``path`` (reached by ``edge``)."""
        self._enter(node, path, edge in self._edges)
        self.positions[path] = mark_position(node.start_mark)
        self._active.add(id(node))
        try:
            if isinstance(node, ScalarNode):
                return self._scalar(node, path)
            if node.tag != STD + ("seq" if isinstance(node, SequenceNode) else "map"):
                self.unsupported(node, path)
                return None
            if isinstance(node, SequenceNode):
                return [self.build(child, (*path, i), (id(node), i)) for i, child in enumerate(node.value)]
            assert isinstance(node, MappingNode)  # the tag check above leaves only mappings
            return self._mapping(node, path)
        finally:
            self._active.discard(id(node))

    def _enter(self, node: Node, path: Path, via_alias: bool) -> None:
        """Enforce the alias, node-count, recursion and depth limits."""
        where = mark_position(node.start_mark)
        if id(node) in self._active:
            raise Fatal("yaml-limits", "recursive alias: a node contains itself", where)
        if via_alias:
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise Fatal("yaml-limits", ALIAS_MSG, where)
        self._nodes += 1
        if self._nodes > MAX_NODES:
            raise Fatal("yaml-limits", NODES_MSG, where)
        if not isinstance(node, ScalarNode) and len(path) >= MAX_DEPTH:
            raise Fatal("yaml-limits", DEPTH_MSG, where)

    def _scalar(self, node: ScalarNode, path: Path) -> Any:
        """Convert a scalar by its resolved tag."""
        convert = _SCALARS.get(node.tag)
        if convert is None:
            self.unsupported(node, path)
            return None
        quirk = yaml11_quirk(node)
        if quirk:
            self.add("yaml-1.1", path, quirk, node)
            return None
        if has_surrogate(node.value):
            self.add("yaml-encoding", path, SURROGATE_MSG, node)
            return None
        try:
            return convert(node)
        except (ValueError, KeyError, IndexError):
            shown = node.value if len(node.value) <= 40 else node.value[:37] + "..."
            self.add("yaml-tag", path, f"{shown!r} is not a valid {show_tag(node.tag)}", node)
            return None

    def _mapping(self, node: MappingNode, path: Path) -> dict[str, Any]:
        """Build a mapping, reporting every duplicate key."""
        result: dict[str, Any] = {}
        first: dict[str, Position] = {}
        for key_node, value_node in node.value:
            key = self._key(key_node, path)
            if key is None:
                continue
            where = mark_position(key_node.start_mark)
            if key in first:
                seen = first[key]
                loc = f"line {seen.line}"
                if seen.line == where.line:
                    loc += f", column {seen.column}"
                self.add(
                    "yaml-duplicate-key",
                    (*path, key),
                    f"duplicate key {key!r} (first defined at {loc})",
                    key_node,
                )
                continue
            first[key] = where
            self.key_positions[(*path, key)] = where
            result[key] = self.build(value_node, (*path, key), (id(node), id(key_node)))
        return result

    def _key(self, node: Node, path: Path) -> str | None:
        """Return a mapping key as a string, or record why it is not one."""
        if node.tag == STD + "merge":
            self.add("yaml-merge", path, "merge keys ('<<') are not supported; write the keys out", node)
        elif not isinstance(node, ScalarNode):
            self.add("yaml-key", path, f"mapping keys must be strings, got {describe(node)}", node)
        elif node.tag == STD + "str" and has_surrogate(node.value):
            self.add("yaml-encoding", path, SURROGATE_MSG, node)
        elif node.tag == STD + "str":
            return str(node.value)
        elif node.tag in _SCALARS:
            self.add(
                "yaml-key",
                path,
                f"mapping key {node.value!r} is read as {describe(node)}, not a string; quote it",
                node,
            )
        else:
            self.unsupported(node, path)
        return None
