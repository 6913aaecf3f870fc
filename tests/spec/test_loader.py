"""Tests for drlspec.spec.loader: plain data, positions, and hostile input."""

from __future__ import annotations

import math
import os
import time
from pathlib import Path

import pytest
import yaml

from drlspec.errors import Finding, Position, SpecError
from drlspec.spec import loader
from drlspec.spec.loader import (
    MAX_ALIASES,
    MAX_BYTES,
    LoadedDocument,
    load_yaml_file,
    load_yaml_text,
)

SIMPLE = """\
name: demo
agents:
  vx:
    alpha: 0.5
    actions: [left, right]
    layers:
      - 64
      - size: 32
"""


def _findings(text: str | bytes) -> list[Finding]:
    with pytest.raises(SpecError) as info:
        load_yaml_text(text, "spec.yaml")
    return info.value.findings


def _only(text: str | bytes) -> Finding:
    findings = _findings(text)
    assert len(findings) == 1, findings
    return findings[0]


def test_simple_document_data_and_value_positions() -> None:
    doc = load_yaml_text(SIMPLE, "spec.yaml")
    assert isinstance(doc, LoadedDocument)
    assert doc.file == "spec.yaml"
    assert doc.data == {
        "name": "demo",
        "agents": {"vx": {"alpha": 0.5, "actions": ["left", "right"], "layers": [64, {"size": 32}]}},
    }
    assert doc.positions[()] == Position(1, 1)
    assert doc.positions[("name",)] == Position(1, 7)
    assert doc.positions[("agents",)] == Position(3, 3)
    assert doc.positions[("agents", "vx")] == Position(4, 5)
    assert doc.positions[("agents", "vx", "alpha")] == Position(4, 12)


def test_key_positions() -> None:
    doc = load_yaml_text(SIMPLE)
    assert doc.key_positions[("name",)] == Position(1, 1)
    assert doc.key_positions[("agents",)] == Position(2, 1)
    assert doc.key_positions[("agents", "vx")] == Position(3, 3)
    assert doc.key_positions[("agents", "vx", "alpha")] == Position(4, 5)
    assert doc.key_positions[("agents", "vx", "layers", 1, "size")] == Position(8, 9)
    assert () not in doc.key_positions


def test_list_item_positions() -> None:
    doc = load_yaml_text(SIMPLE)
    assert doc.positions[("agents", "vx", "actions")] == Position(5, 14)
    assert doc.positions[("agents", "vx", "actions", 0)] == Position(5, 15)
    assert doc.positions[("agents", "vx", "actions", 1)] == Position(5, 21)
    assert doc.positions[("agents", "vx", "layers", 0)] == Position(7, 9)
    assert doc.positions[("agents", "vx", "layers", 1)] == Position(8, 9)
    assert doc.positions[("agents", "vx", "layers", 1, "size")] == Position(8, 15)


def test_position_of_falls_back_to_deepest_existing_prefix() -> None:
    doc = load_yaml_text(SIMPLE)
    assert doc.position_of(["agents", "vx", "alpha"]) == Position(4, 12)
    assert doc.position_of(["agents", "vx", "alpha"], key=True) == Position(4, 5)
    assert doc.position_of(("agents", "vx", "beta", "gamma")) == Position(4, 5)
    assert doc.position_of(("agents", "vx", "beta"), key=True) == Position(3, 3)
    assert doc.position_of(("agents", "vx", "actions", 7)) == Position(5, 14)
    assert doc.position_of(("nope",)) == Position(1, 1)
    assert doc.position_of((), key=True) == Position(1, 1)


def test_scalar_types_and_exponent_floats() -> None:
    doc = load_yaml_text(
        "a: 1e-3\nb: 1E5\nc: -2.5e+3\nd: .5e3\ne: 10\nf: 0.25\ng: true\nh: null\n"
        "i: '1e-3'\nj: 2024-01-01\nk: =\nl: !!str 12\nm: !!float 3\nn: 1_000\n"
    )
    assert doc.data == {
        "a": 0.001,
        "b": 100000.0,
        "c": -2500.0,
        "d": 500.0,
        "e": 10,
        "f": 0.25,
        "g": True,
        "h": None,
        "i": "1e-3",
        "j": "2024-01-01",
        "k": "=",
        "l": "12",
        "m": 3.0,
        "n": 1000,
    }
    assert type(doc.data["a"]) is float and type(doc.data["b"]) is float
    assert type(doc.data["e"]) is int


def test_nan_and_inf_load_as_floats() -> None:
    doc = load_yaml_text("a: .nan\nb: .inf\nc: -.inf\nd: [.NaN, +.Inf]\n")
    assert math.isnan(doc.data["a"])
    assert doc.data["b"] == math.inf
    assert doc.data["c"] == -math.inf
    assert math.isnan(doc.data["d"][0]) and doc.data["d"][1] == math.inf


def test_duplicate_keys_all_reported() -> None:
    text = "alpha: 1\nbeta: 2\nalpha: 3\nnested:\n  beta: 1\n  beta: 2\n"
    findings = _findings(text)
    assert [(f.rule, f.path, f.message, f.file, f.line, f.column) for f in findings] == [
        ("yaml-duplicate-key", "alpha", "duplicate key 'alpha' (first defined at line 1)", "spec.yaml", 3, 1),
        ("yaml-duplicate-key", "nested.beta", "duplicate key 'beta' (first defined at line 5)", "spec.yaml", 6, 3),
    ]
    assert all(f.severity == "error" for f in findings)


def test_duplicate_key_on_one_line_names_the_column() -> None:
    finding = _only("{a: 1, a: 2}")
    assert finding.message == "duplicate key 'a' (first defined at line 1, column 2)"
    assert (finding.line, finding.column) == (1, 8)


def test_custom_tag_is_rejected() -> None:
    finding = _only("a: 1\nb: !foo bar\n")
    assert (finding.rule, finding.path, finding.message) == ("yaml-tag", "b", "unsupported tag '!foo'")
    assert (finding.file, finding.line, finding.column) == ("spec.yaml", 2, 4)


def test_python_tag_is_rejected_without_constructing_anything() -> None:
    text = "a: !!python/object/apply:os.system ['echo pwned']\n"
    finding = _only(text)
    assert finding.rule == "yaml-tag"
    assert finding.message == "unsupported tag '!!python/object/apply:os.system'"
    assert (finding.line, finding.column) == (1, 4)


@pytest.mark.parametrize(
    ("text", "tag"),
    [
        ("a: !!binary aGk=", "!!binary"),
        ("a: !!set {x}", "!!set"),
        ("a: !!omap [x: 1]", "!!omap"),
        ("a: !!timestamp 2024-01-01", "!!timestamp"),
    ],
)
def test_non_plain_standard_tags_are_rejected(text: str, tag: str) -> None:
    assert _only(text).message == f"unsupported tag '{tag}'"


def test_invalid_value_for_explicit_tag() -> None:
    finding = _only("a: !!int abc\n")
    assert (finding.rule, finding.message) == ("yaml-tag", "'abc' is not a valid !!int")


def test_merge_key_is_rejected() -> None:
    finding = _only("base: &b {x: 1}\nother:\n  <<: *b\n  y: 2\n")
    assert finding.rule == "yaml-merge"
    assert finding.message == "merge keys ('<<') are not supported; write the keys out"
    assert (finding.path, finding.line, finding.column) == ("other", 3, 3)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("1: x\n", "mapping key '1' is read as an integer, not a string; quote it"),
        ("on: x\n", "mapping key 'on' is read as a boolean, not a string; quote it"),
        ("[a, b]: x\n", "mapping keys must be strings, got a list"),
    ],
)
def test_non_string_keys_are_rejected(text: str, message: str) -> None:
    finding = _only(text)
    assert (finding.rule, finding.message, finding.line, finding.column) == ("yaml-key", message, 1, 1)


def test_syntax_error_has_problem_text_and_position() -> None:
    finding = _only("a: 1\nb: c: d\n")
    assert (finding.rule, finding.message) == ("yaml-syntax", "mapping values are not allowed here")
    assert (finding.file, finding.line, finding.column) == ("spec.yaml", 2, 5)


def test_undefined_alias_is_a_syntax_error() -> None:
    finding = _only("a: *nope\n")
    assert (finding.rule, finding.message, finding.line, finding.column) == (
        "yaml-syntax",
        "found undefined alias 'nope'",
        1,
        4,
    )


def test_non_utf8_bytes_are_located() -> None:
    finding = _only(b"a: 1\nb: 2\nc: \xc3\xa9\xff\n")
    assert finding.rule == "yaml-encoding"
    assert finding.message == "file is not valid UTF-8 (byte 0xff at line 3, column 5)"
    assert (finding.line, finding.column) == (3, 5)


def test_control_character_is_rejected() -> None:
    finding = _only("a: 1\nb: x\x07\n")
    assert finding.rule == "yaml-encoding"
    assert finding.message == "unacceptable character #x0007: special characters are not allowed"
    assert (finding.line, finding.column) == (2, 5)


def test_utf8_bom_is_accepted() -> None:
    doc = load_yaml_text(b"\xef\xbb\xbfa: caf\xc3\xa9\n")
    assert doc.data == {"a": "café"}
    assert doc.key_positions[("a",)] == Position(1, 1)
    assert load_yaml_text("\ufeffa: 1\n").data == {"a": 1}


def test_too_large_is_refused_before_parsing() -> None:
    finding = _only(b"a: [" + b"[" * 5_000_000)
    assert finding.rule == "yaml-too-large"
    assert finding.message == "document is 5,000,004 bytes; the limit is 1,000,000"
    assert finding.line is None and finding.file == "spec.yaml"


def test_size_limit_counts_utf8_bytes_of_text() -> None:
    text = "a: '" + "é" * (MAX_BYTES // 2) + "'"
    assert _only(text).rule == "yaml-too-large"


def _lol_bomb() -> str:
    lines = ['l0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, 10):
        refs = ", ".join([f"*l{i - 1}"] * 9)
        lines.append(f"l{i}: &l{i} [{refs}]")
    return "\n".join(lines) + "\n"


def test_billion_laughs_fails_fast() -> None:
    start = time.perf_counter()
    finding = _only(_lol_bomb())
    elapsed = time.perf_counter() - start
    assert finding.rule == "yaml-limits"
    assert finding.message == "too many aliases: anchors/aliases are limited to 100 uses"
    assert elapsed < 30.0, "a hang guard against alias expansion, not a speed goal"


def test_a_few_aliases_are_fine() -> None:
    doc = load_yaml_text("base: &b {x: 1}\ncopy: *b\nn: &n 3\nm: *n\n")
    assert doc.data == {"base": {"x": 1}, "copy": {"x": 1}, "n": 3, "m": 3}
    assert doc.positions[("copy", "x")] == doc.positions[("base", "x")]


def test_wide_alias_fanout_hits_node_limit() -> None:
    big = "[" + ", ".join(["1"] * 5000) + "]"
    text = f"a: &a {big}\n" + "".join(f"k{i}: *a\n" for i in range(60))
    finding = _only(text)
    assert (finding.rule, finding.message) == (
        "yaml-limits",
        "too many nodes: the document has more than 200,000 values",
    )


def test_too_many_nodes_in_the_raw_document() -> None:
    finding = _only("a: [" + ",".join(["1"] * 200_001) + "]")
    assert finding.rule == "yaml-limits"
    assert finding.message.startswith("too many nodes")


@pytest.mark.parametrize("text", ["a: &x [*x]\n", "a: &x {b: [1, *x]}\n"])
def test_recursive_alias_is_rejected(text: str) -> None:
    finding = _only(text)
    assert (finding.rule, finding.message) == ("yaml-limits", "recursive alias: a node contains itself")


@pytest.mark.parametrize(
    "text",
    ["[" * 10000, "a: " + "[" * 100 + "]" * 100, "".join(" " * i + "k:\n" for i in range(200)) + " " * 200 + "k: 1\n"],
)
def test_deep_nesting_is_rejected(text: str) -> None:
    finding = _only(text)
    assert (finding.rule, finding.message) == ("yaml-limits", "nesting is deeper than 64 levels")


def test_depth_limit_also_applies_through_aliases() -> None:
    deep = "[" * 40 + "]" * 40
    text = f"a: &a {deep}\nb: {'[' * 30}*a{']' * 30}\n"
    assert _only(text).message == "nesting is deeper than 64 levels"


def test_nesting_at_the_limit_is_fine() -> None:
    value = load_yaml_text("a: " + "[" * 63 + "]" * 63).data["a"]
    levels = 1  # the top-level mapping
    while isinstance(value, list):
        levels += 1
        value = value[0] if value else None
    assert levels == 64


def test_alias_limit_counts_alias_uses_not_aliased_values() -> None:
    base = "base: &b\n" + "".join(f"  k{i}: {{x: [1, 2]}}\n" for i in range(150))
    doc = load_yaml_text(base + "".join(f"copy{j}: *b\n" for j in range(MAX_ALIASES)))
    assert doc.data["copy99"]["k149"] == {"x": [1, 2]}
    assert len(doc.data) == MAX_ALIASES + 1


def test_one_alias_too_many() -> None:
    text = "a: &a 1\nb: [" + ", ".join(["*a"] * (MAX_ALIASES + 1)) + "]\n"
    finding = _only(text)
    assert (finding.rule, finding.line, finding.column) == ("yaml-limits", 1, 4)
    assert finding.message == "too many aliases: anchors/aliases are limited to 100 uses"


def test_limits_hold_without_libyaml(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(yaml, "__with_libyaml__", False)
    assert _only("[" * 10000).message == "nesting is deeper than 64 levels"
    monkeypatch.setattr(loader, "MAX_NODES", 1000)
    finding = _only("a: [" + ",".join(["1"] * 1000) + "]")
    assert (finding.rule, finding.line, finding.column) == ("yaml-limits", 1, 1999)
    assert finding.message.startswith("too many nodes")


@pytest.mark.parametrize("text", ["", "   \n", "# only a comment\n", "---\n", b""])
def test_empty_document(text: str | bytes) -> None:
    finding = _only(text)
    assert (finding.rule, finding.message) == ("yaml-empty", "the file is empty; expected a mapping at the top level")


@pytest.mark.parametrize(
    ("text", "got"),
    [("- a\n- b\n", "a list"), ("42\n", "an integer"), ("hello\n", "a string"), ("null\n", "null")],
)
def test_root_must_be_a_mapping(text: str, got: str) -> None:
    finding = _only(text)
    assert (finding.rule, finding.message) == ("yaml-root", f"expected a mapping at the top level, got {got}")
    assert (finding.line, finding.column) == (1, 1)


def test_multiple_documents_are_rejected() -> None:
    finding = _only("a: 1\n---\nb: 2\n")
    assert finding.rule == "yaml-multiple-documents"
    assert finding.message == ("the file holds more than one YAML document ('---'); expected exactly one")
    assert (finding.line, finding.column) == (2, 1)


def test_load_yaml_file_keeps_the_given_name(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "spec.yaml").write_bytes(b"a:\n  b: 1\n")
    monkeypatch.chdir(tmp_path)
    doc = load_yaml_file("spec.yaml")
    assert (doc.file, doc.data) == ("spec.yaml", {"a": {"b": 1}})
    assert load_yaml_file(Path("spec.yaml")).positions[("a", "b")] == Position(2, 6)
    (tmp_path / "bad.yaml").write_text("a: [\n")
    with pytest.raises(SpecError) as info:
        load_yaml_file(Path("bad.yaml"))
    assert info.value.findings[0].file == "bad.yaml"


def test_load_yaml_file_missing(tmp_path: Path) -> None:
    missing = tmp_path / "missing.yaml"
    with pytest.raises(SpecError) as info:
        load_yaml_file(missing)
    [finding] = info.value.findings
    assert (finding.rule, finding.message, finding.file) == ("file-not-found", "no such file", str(missing))


def test_load_yaml_file_directory(tmp_path: Path) -> None:
    with pytest.raises(SpecError) as info:
        load_yaml_file(tmp_path)
    [finding] = info.value.findings
    assert (finding.rule, finding.message, finding.file) == ("file-not-found", "is a directory", str(tmp_path))


def test_load_yaml_file_too_large(tmp_path: Path) -> None:
    big = tmp_path / "big.yaml"
    with open(big, "wb") as handle:
        handle.truncate(5_000_000)
    with pytest.raises(SpecError) as info:
        load_yaml_file(os.fspath(big))
    [finding] = info.value.findings
    assert (finding.rule, finding.message) == ("yaml-too-large", "document is 5,000,000 bytes; the limit is 1,000,000")
