"""Load a YAML spec into plain data, remembering where every key and value came from.

Only PyYAML's node graph is used (pure-Python ``SafeLoader``, so messages and positions
do not depend on libyaml); plain data is built by hand, so no tag can construct objects.
Hostile input (huge files, alias bombs, deep nesting, bad bytes) fails fast with a
:class:`~drlspec.errors.SpecError`: depth and node limits are checked on libyaml's event
stream when available and again while composing; an "alias use" is one ``*name``
expanded (its contents are not counted again), and expansion is bounded by MAX_NODES.
``1e-3`` is a float; timestamps and ``=`` stay plain strings; explicit ``!!timestamp``/
``!!binary``/``!!set``/``!!omap`` and non-standard tags are ``yaml-tag`` errors.
Through an alias, a value's position is the anchored node's.
"""

from __future__ import annotations

import os
import re
import stat
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from drlspec.errors import Finding, Position, SpecError

MAX_BYTES = 1_000_000
MAX_NODES = 200_000
MAX_DEPTH = 64
MAX_ALIASES = 100

Path = tuple[str | int, ...]
_Edge = tuple[int, int]  # (id of the parent node, list index or id of the mapping key node)
_STD = "tag:yaml.org,2002:"
_DEPTH_MSG = f"nesting is deeper than {MAX_DEPTH} levels"
_NODES_MSG = f"too many nodes: the document has more than {MAX_NODES:,} values"
_ALIAS_MSG = f"too many aliases: anchors/aliases are limited to {MAX_ALIASES} uses"
_KINDS = {
    "str": "a string",
    "int": "an integer",
    "float": "a float",
    "bool": "a boolean",
    "null": "null",
    "seq": "a list",
    "map": "a mapping",
}


@dataclass(frozen=True)
class LoadedDocument:
    """A loaded spec: plain data plus the source position of every value and key."""

    data: Any
    file: str
    positions: dict[Path, Position]
    key_positions: dict[Path, Position]

    def position_of(self, path: Sequence[str | int], *, key: bool = False) -> Position | None:
        """Position of the deepest existing prefix of `path`.

        With ``key=True`` the key's position is preferred where there is one.
        """
        for length in range(len(path), -1, -1):
            prefix = tuple(path[:length])
            if key and prefix in self.key_positions:
                return self.key_positions[prefix]
            if prefix in self.positions:
                return self.positions[prefix]
        return None


class _Fatal(Exception):
    """Internal: one finding that stops loading at once."""

    def __init__(self, rule: str, message: str, position: Position | None = None):
        super().__init__(message)
        self.finding = Finding(rule, "error", "", message)
        self.position = position


def _pos(mark: Any) -> Position:
    """Convert a 0-based PyYAML mark to a 1-based :class:`Position`."""
    return Position(mark.line + 1, mark.column + 1)


def _locate(text: str, index: int) -> Position:
    """The 1-based line and column of character ``index`` in ``text``."""
    return Position(text.count("\n", 0, index) + 1, index - text.rfind("\n", 0, index))


class _Loader(yaml.SafeLoader):
    """SafeLoader whose composer bounds depth and node count and records alias edges."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self._depth = 0
        self._events = 0
        self.alias_edges: set[_Edge] = set()

    def compose_node(self, parent: Node | None, index: Any) -> Node:
        """Compose one node, refusing too many nodes or too deep nesting."""
        event = self.peek_event()
        self._events += 1
        if isinstance(event, yaml.AliasEvent) and index is not None:
            self.alias_edges.add((id(parent), index if isinstance(index, int) else id(index)))
        if self._events > MAX_NODES:
            raise _Fatal("yaml-limits", _NODES_MSG, _pos(event.start_mark))
        if not isinstance(event, yaml.CollectionStartEvent):
            return super().compose_node(parent, index)
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise _Fatal("yaml-limits", _DEPTH_MSG, _pos(event.start_mark))
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag not in {_STD + "timestamp", _STD + "value"}]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    _STD + "float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)
_CONSTRUCTOR = yaml.constructor.SafeConstructor()
_SCALARS: dict[str, Callable[[ScalarNode], Any]] = {
    _STD + name: getattr(_CONSTRUCTOR, f"construct_yaml_{name}")
    for name in ("str", "int", "float", "bool", "null")
}


def _show_tag(tag: str) -> str:
    """Render a tag the way the user would write it (``!!int``, ``!foo``)."""
    return "!!" + tag[len(_STD) :] if tag.startswith(_STD) else tag


def _kind(node: Node) -> str:
    """Describe what a node holds, e.g. 'a list'."""
    return _KINDS.get(node.tag[len(_STD) :], f"a {_show_tag(node.tag)} value")


def _dotted(path: Path) -> str:
    """Render a path as ``agents.vx.alpha`` / ``items[0].name``."""
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path).lstrip(".")


class _Builder:
    """Expands a node graph into plain data, counting nodes and alias uses."""

    def __init__(self, file: str, alias_edges: set[_Edge]):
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
            Finding(rule, "error", _dotted(path), message).at(self.file, _pos(node.start_mark))
        )

    def unsupported(self, node: Node, path: Path) -> None:
        """Record a ``yaml-tag`` finding for a tag drlspec does not read."""
        self.add("yaml-tag", path, f"unsupported tag '{_show_tag(node.tag)}'", node)

    def build(self, node: Node, path: Path, edge: _Edge | None = None) -> Any:
        """Build the plain value of ``node`` found at ``path`` (reached by ``edge``)."""
        self._enter(node, path, edge in self._edges)
        self.positions[path] = _pos(node.start_mark)
        self._active.add(id(node))
        try:
            if isinstance(node, ScalarNode):
                return self._scalar(node, path)
            if node.tag != _STD + ("seq" if isinstance(node, SequenceNode) else "map"):
                self.unsupported(node, path)
                return None
            if isinstance(node, SequenceNode):
                return [self.build(child, (*path, i), (id(node), i)) for i, child in enumerate(node.value)]
            return self._mapping(node, path)
        finally:
            self._active.discard(id(node))

    def _enter(self, node: Node, path: Path, via_alias: bool) -> None:
        """Enforce the alias, node-count, recursion and depth limits."""
        where = _pos(node.start_mark)
        if id(node) in self._active:
            raise _Fatal("yaml-limits", "recursive alias: a node contains itself", where)
        if via_alias:
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise _Fatal("yaml-limits", _ALIAS_MSG, where)
        self._nodes += 1
        if self._nodes > MAX_NODES:
            raise _Fatal("yaml-limits", _NODES_MSG, where)
        if not isinstance(node, ScalarNode) and len(path) >= MAX_DEPTH:
            raise _Fatal("yaml-limits", _DEPTH_MSG, where)

    def _scalar(self, node: ScalarNode, path: Path) -> Any:
        """Convert a scalar by its resolved tag."""
        convert = _SCALARS.get(node.tag)
        if convert is None:
            self.unsupported(node, path)
            return None
        try:
            return convert(node)
        except (ValueError, KeyError, IndexError):
            shown = node.value if len(node.value) <= 40 else node.value[:37] + "..."
            self.add("yaml-tag", path, f"{shown!r} is not a valid {_show_tag(node.tag)}", node)
            return None

    def _mapping(self, node: MappingNode, path: Path) -> dict[str, Any]:
        """Build a mapping, reporting every duplicate key."""
        result: dict[str, Any] = {}
        first: dict[str, Position] = {}
        for key_node, value_node in node.value:
            key = self._key(key_node, path)
            if key is None:
                continue
            where = _pos(key_node.start_mark)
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
        if node.tag == _STD + "merge":
            self.add("yaml-merge", path, "merge keys ('<<') are not supported; write the keys out", node)
        elif not isinstance(node, ScalarNode):
            self.add("yaml-key", path, f"mapping keys must be strings, got {_kind(node)}", node)
        elif node.tag == _STD + "str":
            return str(node.value)
        elif node.tag in _SCALARS:
            self.add(
                "yaml-key",
                path,
                f"mapping key {node.value!r} is read as {_kind(node)}, not a string; quote it",
                node,
            )
        else:
            self.unsupported(node, path)
        return None


def _too_large(size: int) -> _Fatal:
    """The finding for a document over :data:`MAX_BYTES`."""
    return _Fatal("yaml-too-large", f"document is {size:,} bytes; the limit is {MAX_BYTES:,}")


def _decode(text: str | bytes) -> str:
    """Check the size and decode UTF-8 (BOM allowed), locating the first bad byte."""
    raw = text.encode("utf-8", "surrogatepass") if isinstance(text, str) else bytes(text)
    if len(raw) > MAX_BYTES:
        raise _too_large(len(raw))
    if isinstance(text, str):
        return text.removeprefix("\ufeff")
    raw = raw.removeprefix(b"\xef\xbb\xbf")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        prefix = raw[: exc.start].decode("utf-8")
        where = _locate(prefix, len(prefix))
        message = (
            f"file is not valid UTF-8 (byte 0x{raw[exc.start]:02x} "
            f"at line {where.line}, column {where.column})"
        )
        raise _Fatal("yaml-encoding", message, where) from None


def _prescan(source: str) -> None:
    """Reject over-deep or over-large documents quickly with libyaml's parser, if present."""
    if not getattr(yaml, "__with_libyaml__", False):
        return  # the composer's own guards apply
    depth = nodes = 0
    try:
        for event in yaml.parse(source, Loader=yaml.CSafeLoader):
            if isinstance(event, yaml.CollectionEndEvent):
                depth -= 1
            elif isinstance(event, yaml.NodeEvent):
                nodes += 1
                depth += isinstance(event, yaml.CollectionStartEvent)
                if nodes > MAX_NODES or depth > MAX_DEPTH:
                    message = _NODES_MSG if nodes > MAX_NODES else _DEPTH_MSG
                    raise _Fatal("yaml-limits", message, _pos(event.start_mark))
    except yaml.YAMLError:
        return  # reported in PyYAML's own words by _compose


def _compose(source: str) -> tuple[Node | None, set[_Edge]]:
    """Compose the single document of ``source``: its root node (None if empty), alias edges."""
    try:
        loader = _Loader(source)
        loader.get_event()  # StreamStartEvent
        node = None if loader.check_event(yaml.StreamEndEvent) else loader.compose_document()
        if not loader.check_event(yaml.StreamEndEvent):
            raise _Fatal(
                "yaml-multiple-documents",
                "the file holds more than one YAML document ('---'); expected exactly one",
                _pos(loader.peek_event().start_mark),
            )
        return node, loader.alias_edges
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        message = exc.problem or exc.context or "invalid YAML"
        raise _Fatal("yaml-syntax", message, _pos(mark) if mark else None) from None
    except yaml.reader.ReaderError as exc:
        message = f"unacceptable character #x{exc.character:04x}: {exc.reason}"
        raise _Fatal("yaml-encoding", message, _locate(source, exc.position)) from None
    except yaml.YAMLError as exc:
        raise _Fatal("yaml-syntax", str(exc)) from None


def _load(text: str | bytes, file: str) -> LoadedDocument:
    """Decode, compose, check the root and build; raises :class:`_Fatal` or SpecError."""
    source = _decode(text)
    _prescan(source)
    node, alias_edges = _compose(source)
    if node is None or (node.tag == _STD + "null" and node.value == ""):
        raise _Fatal("yaml-empty", "the file is empty; expected a mapping at the top level")
    if not isinstance(node, MappingNode):
        raise _Fatal(
            "yaml-root",
            f"expected a mapping at the top level, got {_kind(node)}",
            _pos(node.start_mark),
        )
    builder = _Builder(file, alias_edges)
    data = builder.build(node, ())
    if builder.findings:
        raise SpecError(builder.findings)
    return LoadedDocument(data, file, builder.positions, builder.key_positions)


def load_yaml_text(text: str | bytes, file: str = "<string>") -> LoadedDocument:
    """Load one YAML document whose top level is a mapping; raise SpecError on any problem."""
    try:
        return _load(text, file)
    except _Fatal as fatal:
        raise SpecError([fatal.finding.at(file, fatal.position)]) from None
    except RecursionError:
        raise SpecError([Finding("yaml-limits", "error", "", _DEPTH_MSG, file)]) from None


def load_yaml_file(path: str | os.PathLike[str]) -> LoadedDocument:
    """Read and load a YAML file, named in findings exactly as ``path`` was given."""
    name = str(path)

    def fail(rule: str, message: str) -> SpecError:
        return SpecError([Finding(rule, "error", "", message, name)])

    try:
        info = os.stat(path)
        if stat.S_ISDIR(info.st_mode):
            raise fail("file-not-found", "is a directory")
        if info.st_size > MAX_BYTES:
            raise SpecError([_too_large(info.st_size).finding.at(name, None)])
        with open(path, "rb") as handle:
            data = handle.read(MAX_BYTES + 1)
    except FileNotFoundError:
        raise fail("file-not-found", "no such file") from None
    except OSError as exc:
        raise fail("file-unreadable", f"cannot read the file: {exc.strerror or exc}") from None
    return load_yaml_text(data, name)
