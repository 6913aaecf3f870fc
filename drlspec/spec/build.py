"""From a loaded YAML document to a checked :class:`Spec`, per variant, with positions kept."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, ValidationError

from drlspec.errors import Finding, Position, SpecError
from drlspec.spec.learning import Model
from drlspec.spec.loader import LoadedDocument, load_yaml_file, load_yaml_text
from drlspec.spec.merge import Path, deep_merge, dotted
from drlspec.spec.models import Spec, Variant
from drlspec.spec.pydantic_errors import findings_from_validation


@dataclass(frozen=True)
class SourceMap:
    """Where each path of a (possibly merged) spec came from in its YAML file."""

    file: str
    positions: dict[Path, Position]
    key_positions: dict[Path, Position]

    def locate(self, path: Path, *, key: bool = False) -> Position | None:
        """Position of ``path`` or of its deepest located prefix."""
        for end in range(len(path), -1, -1):
            prefix = tuple(path[:end])
            if key and end == len(path) and prefix in self.key_positions:
                return self.key_positions[prefix]
            if prefix in self.positions:
                return self.positions[prefix]
        return None

    def place(self, finding: Finding, path: Path, *, key: bool = False) -> Finding:
        """``finding`` located at ``path`` in this file."""
        return finding.at(self.file, self.locate(path, key=key))

    def overlay(self, prefix: Path) -> SourceMap:
        """A map in which the subtree at ``prefix`` also answers for the root paths."""
        positions = dict(self.positions)
        keys = dict(self.key_positions)
        for table, target in ((self.positions, positions), (self.key_positions, keys)):
            for path, position in table.items():
                if path[: len(prefix)] == prefix and len(path) > len(prefix):
                    target[path[len(prefix) :]] = position
        return SourceMap(self.file, positions, keys)


@dataclass(frozen=True)
class LoadedSpec:
    """A validated spec (one variant of it, or the base) with its source and agent models."""

    spec: Spec
    source: SourceMap
    data: dict[str, Any]
    variant: str | None
    models: dict[str, Model]
    variant_info: Variant | None = None

    @property
    def file(self) -> str:
        """The file the spec came from, as the user named it."""
        return self.source.file


def _validate(model: type[BaseModel], data: Any, source: SourceMap, prefix: Path = ()) -> Any:
    try:
        return model.model_validate(data)
    except ValidationError as err:
        triples = findings_from_validation(err, model, data, prefix)
        raise SpecError([source.place(f, path, key=at_key) for path, f, at_key in triples]) from None


def _raw_models(data: Any) -> dict[str, tuple[Any, Any]]:
    """Each agent's (shared model, override) pair, read from raw data as far as it is shaped."""
    if not isinstance(data, dict) or not isinstance(data.get("agents"), dict):
        return {}
    shared = data.get("model") if isinstance(data.get("model"), dict) else {}
    pairs = {}
    for name, agent in data["agents"].items():
        override = agent.get("model", {}) if isinstance(agent, dict) else {}
        pairs[str(name)] = (shared, override if isinstance(override, dict) else {})
    return pairs


def _agent_models(data: Any, source: SourceMap) -> dict[str, Model]:
    """Validate every agent's effective model, blaming the override or the shared default."""
    models: dict[str, Model] = {}
    findings: dict[str, Finding] = {}
    for name, (shared, override) in _raw_models(data).items():
        merged = deep_merge(shared, override)
        try:
            models[name] = Model.model_validate(merged)
        except ValidationError as err:
            for path, finding, at_key in findings_from_validation(err, Model, merged):
                owner: Path = ("agents", name, "model") if _has(override, path) else ("model",)
                full = (*owner, *path)
                located = source.place(finding, full, key=at_key)
                findings[located.format()] = _renamed(located, full)
    if findings:
        raise SpecError(list(findings.values()))
    return models


def _renamed(finding: Finding, path: Path) -> Finding:
    from dataclasses import replace

    return replace(finding, path=dotted(path))


def _has(data: Any, path: Path) -> bool:
    node = data
    for part in path:
        if isinstance(node, dict) and part in node:
            node = node[part]
        else:
            return False
    return True


def build_spec(data: Any, source: SourceMap, variant: str | None = None) -> LoadedSpec:
    """Validate ``data`` as a spec, optionally applying the variant named ``variant``."""
    from drlspec.spec.variants import apply_variant, refused_overrides

    spec: Spec = _validate_with_models(data, source)
    info = None
    if variant is not None:
        merged, merged_source = apply_variant(spec, data, source, variant)
        refused = refused_overrides(spec, source, variant)
        data, source, info = merged, merged_source, spec.variants[variant]
        spec = _validate_with_models(data, source, refused)
    return LoadedSpec(spec, source, data, variant, _agent_models(data, source), info)


def _validate_with_models(data: Any, source: SourceMap, refused: list[Finding] | None = None) -> Spec:
    """The spec, or one error listing the spec's and the agents' models' findings (and ``refused``) together."""
    findings: list[Finding] = list(refused or [])
    spec = None
    try:
        spec = _validate(Spec, data, source)
    except SpecError as err:
        findings += err.findings
    try:
        _agent_models(data, source)
    except SpecError as err:
        findings += err.findings
    if findings or spec is None:
        raise SpecError(findings)
    return spec


def source_map(document: LoadedDocument) -> SourceMap:
    """The positions of a freshly loaded document."""
    return SourceMap(document.file, dict(document.positions), dict(document.key_positions))


def load_spec(path: str, variant: str | None = None) -> LoadedSpec:
    """Load, shape-check and (optionally) specialize the spec in ``path``."""
    document = load_yaml_file(path)
    return build_spec(document.data, source_map(document), variant)


def load_spec_text(text: str, file: str = "<string>", variant: str | None = None) -> LoadedSpec:
    """As :func:`load_spec`, from YAML text."""
    document = load_yaml_text(text, file)
    return build_spec(document.data, source_map(document), variant)
