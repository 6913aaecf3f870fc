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
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node

from drlspec.errors import Finding, Position, SpecError
from drlspec.spec.yaml_data import (
    DEPTH_MSG,
    MAX_ALIASES,
    MAX_BYTES,
    MAX_DEPTH,
    MAX_NODES,
    NODES_MSG,
    STD,
    Builder,
    Edge,
    Fatal,
    Path,
    describe,
    mark_position,
)

__all__ = ["MAX_ALIASES", "MAX_BYTES", "MAX_DEPTH", "MAX_NODES", "LoadedDocument", "load_yaml_file", "load_yaml_text"]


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


def _locate(text: str, index: int) -> Position:
    """The 1-based line and column of character ``index`` in ``text``."""
    return Position(text.count("\n", 0, index) + 1, index - text.rfind("\n", 0, index))


class _Loader(yaml.SafeLoader):
    """SafeLoader whose composer bounds depth and node count and records alias edges."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self._depth = 0
        self._events = 0
        self.alias_edges: set[Edge] = set()

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        """Compose one node, refusing too many nodes or too deep nesting."""
        event = self.peek_event()
        self._events += 1
        if isinstance(event, yaml.AliasEvent) and index is not None:
            self.alias_edges.add((id(parent), index if isinstance(index, int) else id(index)))
        if self._events > MAX_NODES:
            raise Fatal("yaml-limits", NODES_MSG, mark_position(event.start_mark))
        if not isinstance(event, yaml.CollectionStartEvent):
            return super().compose_node(parent, index)
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise Fatal("yaml-limits", DEPTH_MSG, mark_position(event.start_mark))
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag not in {STD + "timestamp", STD + "value"}]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    STD + "float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def _too_large(size: int) -> Fatal:
    """The finding for a document over :data:`MAX_BYTES`."""
    return Fatal("yaml-too-large", f"document is {size:,} bytes; the limit is {MAX_BYTES:,}")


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
        message = f"file is not valid UTF-8 (byte 0x{raw[exc.start]:02x} at line {where.line}, column {where.column})"
        raise Fatal("yaml-encoding", message, where) from None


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
                    message = NODES_MSG if nodes > MAX_NODES else DEPTH_MSG
                    raise Fatal("yaml-limits", message, mark_position(event.start_mark))
    except yaml.YAMLError:
        return  # reported in PyYAML's own words by _compose


_CPARSER: Any = vars(vars(yaml).get("cyaml") or object()).get("CParser")
"""libyaml's parser class, when PyYAML was built with it."""

if _CPARSER is not None:

    class _FastLoader(_CPARSER, _Loader):
        """:class:`_Loader` over libyaml's scanner and parser (about 5× faster on large files)."""

        def __init__(self, stream: str):
            _CPARSER.__init__(self, stream)
            yaml.composer.Composer.__init__(self)
            yaml.constructor.SafeConstructor.__init__(self)
            yaml.resolver.Resolver.__init__(self)
            self._depth = 0
            self._events = 0
            self.alias_edges = set()


def _compose(source: str) -> tuple[Node | None, set[Edge]]:
    """Compose the single document of ``source``: its root node (None if empty), alias edges.

    A document is composed with libyaml's parser when present; one it rejects is composed again
    by PyYAML's, whose messages the findings quote.
    """
    if _CPARSER is not None:
        try:
            return _compose_with(_FastLoader, source)
        except Fatal as fatal:
            if fatal.finding.rule not in ("yaml-syntax", "yaml-encoding"):
                raise
    return _compose_with(_Loader, source)


def _compose_with(loader_class: type[_Loader], source: str) -> tuple[Node | None, set[Edge]]:
    try:
        loader = loader_class(source)
        loader.get_event()  # StreamStartEvent
        node = None if loader.check_event(yaml.StreamEndEvent) else loader.compose_document()
        if not loader.check_event(yaml.StreamEndEvent):
            raise Fatal(
                "yaml-multiple-documents",
                "the file holds more than one YAML document ('---'); expected exactly one",
                mark_position(loader.peek_event().start_mark),
            )
        return node, loader.alias_edges
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        message = exc.problem or exc.context or "invalid YAML"
        raise Fatal("yaml-syntax", message, mark_position(mark) if mark else None) from None
    except yaml.reader.ReaderError as exc:
        message = f"unacceptable character #x{exc.character:04x}: {exc.reason}"
        raise Fatal("yaml-encoding", message, _locate(source, exc.position)) from None
    except yaml.YAMLError as exc:
        raise Fatal("yaml-syntax", str(exc)) from None


def _load(text: str | bytes, file: str) -> LoadedDocument:
    """Decode, compose, check the root and build; raises :class:`Fatal` or SpecError."""
    source = _decode(text)
    _prescan(source)
    node, alias_edges = _compose(source)
    if node is None or (node.tag == STD + "null" and node.value == ""):
        raise Fatal("yaml-empty", "the file is empty; expected a mapping at the top level")
    if not isinstance(node, MappingNode):
        raise Fatal(
            "yaml-root",
            f"expected a mapping at the top level, got {describe(node)}",
            mark_position(node.start_mark),
        )
    builder = Builder(file, alias_edges)
    data = builder.build(node, ())
    if builder.findings:
        raise SpecError(builder.findings)
    return LoadedDocument(data, file, builder.positions, builder.key_positions)


def load_yaml_text(text: str | bytes, file: str = "<string>") -> LoadedDocument:
    """Load one YAML document whose top level is a mapping; raise SpecError on any problem."""
    try:
        return _load(text, file)
    except Fatal as fatal:
        raise SpecError([fatal.finding.at(file, fatal.position)]) from None
    except RecursionError:
        raise SpecError([Finding("yaml-limits", "error", "", DEPTH_MSG, file)]) from None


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
