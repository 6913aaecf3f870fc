"""The JSON Schema (draft 2020-12) of a spec document, for editor completion and shape checks.

Pydantic derives the shape of every section from the spec models; their docstrings and field
docstrings are the hover texts. This module adds what the models leave to the loader:

- ``model`` and ``agents.<name>.model`` are deep-merged per agent before they are validated
  (:mod:`drlspec.spec.build`), so both are *partial* models here, and the shared model must be
  complete unless every agent brings its own ``model`` (then only the merge can tell);
- ``variants.<name>.overrides`` are deep-merged over the base spec (:func:`~drlspec.spec.merge.deep_merge`):
  every section, with every key optional;
- ``dynamics: {kind: simulator}`` takes the parameters of the named built-in simulator;
- name maps (``state``, ``agents``, …) accept exactly the names the loader accepts.

What the schema cannot say (``low < high``, NaN, names that must be declared elsewhere, the
methodology's propositions) stays with ``drlspec validate``.
"""

from __future__ import annotations

import copy
import keyword
from typing import Any, get_args

from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

from drlspec.spec.common import RESERVED_NAMES, Ident
from drlspec.spec.learning import Model
from drlspec.spec.models import Spec

DIALECT = "https://json-schema.org/draft/2020-12/schema"
PARTIAL = "Partial"
REF = "#/$defs/"

Schema = dict[str, Any]

_PARTIAL_NOTE = (
    "As an override, every key is optional: mappings merge key by key into the base, lists and "
    "values replace it, and a mapping with a different `kind` replaces the base mapping whole."
)
_OVERRIDES_TEXT = (
    "Sections of the base spec that this variant changes (any section but `variants`). They are "
    "deep-merged over the base: mappings merge key by key, lists and values replace, and a mapping "
    "whose `kind` differs from the base's replaces it whole. The merged spec is validated again."
)


def ident_pattern() -> str:
    """The regular expression of a user-chosen name, as :data:`~drlspec.spec.common.Ident` declares it."""
    for meta in get_args(Ident)[1:]:
        pattern = getattr(meta, "pattern", None)
        if isinstance(pattern, str):
            return pattern
    raise AssertionError("Ident declares no pattern")


def reserved_names() -> list[str]:
    """Names that match the name pattern but are refused: Python keywords and reserved names."""
    return sorted(set(keyword.kwlist) | RESERVED_NAMES)


def spec_schema() -> Schema:
    """The JSON Schema of a spec document."""
    defs = _model_defs()
    root = defs.pop("Spec")
    for schema in (root, *defs.values()):
        _walk(schema, _tidy)
    _plug_simulators(defs)
    _plug_models(root, defs)
    _plug_overrides(root, defs)
    body = {key: value for key, value in root.items() if key != "title"}
    return {"$schema": DIALECT, "title": "Spec", **body, "$defs": dict(sorted(defs.items()))}


def _simulators() -> dict[str, type[BaseModel]]:
    """Each registered simulator's name and parameter model."""
    from drlspec.resolved.simulators import SIMULATORS

    return {name: info.parameters for name, info in sorted(SIMULATORS.items())}


def _model_defs() -> dict[str, Schema]:
    """Definitions of the spec, the stage-4.5 model and every simulator's parameters."""
    models: list[type[BaseModel]] = [Spec, Model, *_simulators().values()]
    _, top = models_json_schema([(model, "validation") for model in models], by_alias=True)
    return copy.deepcopy(top["$defs"])


_DATA_KEYWORDS = frozenset({"default", "const", "enum", "examples"})
"""Keywords whose values are instance data, not schemas."""


def _walk(schema: Any, visit: Any) -> None:
    """Call ``visit`` on every sub-schema (every dict outside instance data) of ``schema``, parents first."""
    if isinstance(schema, dict):
        visit(schema)
        for key, value in schema.items():
            if key not in _DATA_KEYWORDS:
                _walk(value, visit)
    elif isinstance(schema, list):
        for item in schema:
            _walk(item, visit)


def _tidy(schema: Schema) -> None:
    """Close name maps, refuse reserved names and drop pydantic's generated property titles."""
    for prop in schema.get("properties", {}).values():
        if isinstance(prop, dict):
            prop.pop("title", None)
    patterns = schema.get("patternProperties")
    if isinstance(patterns, dict) and len(patterns) == 1:
        # The loader refuses a key that is not a valid name, so the map is closed to other keys.
        ((pattern, values),) = patterns.items()
        del schema["patternProperties"]
        schema["propertyNames"] = {"pattern": pattern, **schema.get("propertyNames", {})}
        schema["additionalProperties"] = values
    if schema.get("pattern") == ident_pattern():
        schema["not"] = {"enum": reserved_names()}
    if isinstance(schema.get("description"), str):
        schema["description"] = _one_line_paragraphs(schema["description"])


def _one_line_paragraphs(text: str) -> str:
    """Docstring text with its line breaks joined, keeping paragraph breaks (editors wrap hovers)."""
    paragraphs = text.strip().split("\n\n")
    return "\n\n".join(" ".join(line.strip() for line in paragraph.splitlines()) for paragraph in paragraphs)


def _plug_simulators(defs: dict[str, Schema]) -> None:
    """``dynamics.name`` is a registered simulator and ``parameters`` are that simulator's."""
    simulator = defs["SimulatorDynamics"]
    simulator["properties"]["name"] = {**simulator["properties"]["name"], "enum": list(_simulators())}
    simulator["properties"]["name"].pop("type", None)
    conditions = []
    for name, parameters in _simulators().items():
        conditions.append(
            {
                "if": {"required": ["name"], "properties": {"name": {"const": name}}},
                "then": {"properties": {"parameters": {"$ref": REF + parameters.__name__}}},
            }
        )
    simulator["allOf"] = conditions


def _retyped(prop: Schema, schema: Schema) -> Schema:
    """``schema`` with the annotations (description, default) of ``prop``."""
    kept: Schema = {key: prop[key] for key in ("description", "default") if key in prop}
    return {**schema, **kept}


def _plug_models(root: Schema, defs: dict[str, Schema]) -> None:
    """The shared and per-agent models are partial models merged per agent."""
    partial_model = {"$ref": _partial_ref(REF + "Model", defs)}
    properties = root["properties"]
    properties["model"] = _retyped(properties["model"], partial_model)
    properties["model"]["description"] += (
        f" The shared model must be complete ({', '.join(_required_model_keys(defs))}) unless every agent "
        "declares its own `model` that completes it."
    )
    agent = defs["Agent"]["properties"]
    agent["model"] = _retyped(agent["model"], partial_model)
    every_agent_has_a_model = {
        "required": ["agents"],
        "properties": {"agents": {"type": "object", "additionalProperties": {"required": ["model"]}}},
    }
    root["if"] = every_agent_has_a_model
    root["else"] = {"properties": {"model": {"$ref": REF + "Model"}}}


def _required_model_keys(defs: dict[str, Schema]) -> list[str]:
    """The keys a complete model needs, one level into sections (``learning.alpha``)."""
    model = defs["Model"]
    keys = []
    for key in model["required"]:
        section = defs.get(str(model["properties"][key].get("$ref", "")).removeprefix(REF), {})
        keys += [f"{key}.{inner}" for inner in section.get("required", [])] or [key]
    return keys


def _plug_overrides(root: Schema, defs: dict[str, Schema]) -> None:
    """A variant's overrides: every base section but ``variants``, all keys optional.

    Nested ``variants`` and, in a centralized variant, ``agents``, ``goals.individual`` and
    ``rewards.individual`` are refused, as the loader refuses them: they would mean nothing.
    """
    sections = {name: _partial(prop, defs) for name, prop in root["properties"].items() if name != "variants"}
    defs["Overrides"] = {
        "description": _OVERRIDES_TEXT,
        "type": "object",
        "properties": sections,
        "additionalProperties": False,
    }
    variant = defs["Variant"]["properties"]
    variant["overrides"] = _retyped(variant["overrides"], {"$ref": REF + "Overrides"})
    # A centralized variant derives its one agent from the merged spec, so agents there would be ignored.
    defs["Variant"]["if"] = {"required": ["scheme"], "properties": {"scheme": {"const": "centralized"}}}
    derived = {"agents": False, "goals": _without_individual(), "rewards": _without_individual()}
    defs["Variant"]["then"] = {"properties": {"overrides": {"properties": derived}}}


def _without_individual() -> Schema:
    """A section of a centralized variant's overrides: no ``individual`` key (the CRL agent ignores it)."""
    return {"properties": {"individual": False}}


_DROPPED_IN_PARTIAL = frozenset({"required", "minProperties", "default", "discriminator"})
_SCHEMA_VALUED = frozenset({"additionalProperties", "then", "else"})


def _partial(schema: Any, defs: dict[str, Schema]) -> Any:
    """The all-optional counterpart of ``schema`` as an override may state it.

    Objects lose ``required``, ``minProperties`` and defaults, recursively through properties,
    map values and union members; a ``kind`` union becomes ``anyOf`` (an override may omit
    ``kind``). Array items stay complete: a list in an override replaces the base list.
    """
    if isinstance(schema, list):
        return [_partial(item, defs) for item in schema]
    if not isinstance(schema, dict):
        return schema
    result: Schema = {}
    for key, value in schema.items():
        if key in _DROPPED_IN_PARTIAL:
            continue
        if key == "$ref":
            result[key] = _partial_ref(value, defs)
        elif key == "properties":
            result[key] = {name: _partial(prop, defs) for name, prop in value.items()}
        elif key in _SCHEMA_VALUED or key in ("anyOf", "allOf"):
            result[key] = _partial(value, defs)
        elif key == "oneOf":
            result["anyOf"] = _partial(value, defs)
        else:
            result[key] = value
    return result


def _partial_ref(ref: str, defs: dict[str, Schema]) -> str:
    """The reference to the partial counterpart of the definition ``ref``, created on first use."""
    name = ref.removeprefix(REF)
    if name.startswith(PARTIAL):
        return ref
    partial_name = PARTIAL + name
    if partial_name not in defs:
        defs[partial_name] = {}  # placeholder, in case a definition refers to itself
        partial = _partial(defs[name], defs)
        partial["description"] = f"{defs[name].get('description', '')}\n\n{_PARTIAL_NOTE}".strip()
        partial["title"] = partial_name
        defs[partial_name] = partial
    return REF + partial_name
