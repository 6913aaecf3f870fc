"""Nothing in a spec is silently dropped or coerced: variant overrides and strict types.

A variant's overrides may not hold what no variant applies (nested ``variants``) or what a
centralized variant replaces with its derived agent (``agents``, ``goals.individual``,
``rewards.individual``); and a quoted number or a ``"yes"`` is not a number or a boolean.
Each is refused where it is written (``file:line:col: path: message``) and ``drlspec validate``
exits 1; what the models mean by lists, floats and expressions stays valid.
"""

from __future__ import annotations

import copy
import types
import typing
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from pydantic import BaseModel
from typer.testing import CliRunner

from drlspec.api import validate
from drlspec.errors import Finding, SpecError
from drlspec.resolved.simulators import SimulatorParameters
from drlspec.spec.build import LoadedSpec, load_spec, load_spec_text
from drlspec.spec.common import FROM_A_LIST, Strict
from drlspec.spec.variants import CENTRAL_AGENT, apply_variant

ROOT = Path(__file__).resolve().parents[2]
VARIANT_OVERRIDES = "tests/broken/variant_overrides.yaml"
LAX_TYPES = "tests/broken/lax_types.yaml"
DERIVED = (
    "the centralized counterpart is derived: one agent over every action dimension, with the joint state, the "
    "global reward and the common goal (thesis §4.2–4.3: CRL learns from the global reward toward the common goal)"
)


def spec_data(name: str) -> dict[str, Any]:
    return yaml.safe_load((ROOT / "specs" / name).read_text(encoding="utf-8"))


def build(data: dict[str, Any], variant: str | None = None) -> LoadedSpec:
    return load_spec_text(yaml.safe_dump(data, sort_keys=False), "spec.yaml", variant)


def refusal(data: dict[str, Any], variant: str | None = None) -> list[Finding]:
    with pytest.raises(SpecError) as caught:
        build(data, variant)
    return caught.value.findings


def lines(path: str) -> list[str]:
    return [finding.format() for finding in validate(path) if finding.severity == "error"]


# --- 1 and 2: override keys that a variant cannot honour ---------------------------------


def test_variant_overrides_are_refused_where_they_are_written() -> None:
    assert lines(VARIANT_OVERRIDES) == [
        f"{VARIANT_OVERRIDES}:42:7: variants.DRL-Ind.overrides.variants: in variant 'DRL-Ind': a variant cannot "
        "declare variants: only the spec's top-level variants are schemes, each applied to the base alone; move "
        "these to the top-level `variants` [variant-overrides]",
        f"{VARIANT_OVERRIDES}:47:7: variants.CRL.overrides.agents: in variant 'CRL': {DERIVED}, so these agents "
        "would be replaced by it: change its model under `overrides.model` and its joint actions with "
        "`joint_actions`, or make this variant `scheme: decentralized` [variant-overrides]",
        f"{VARIANT_OVERRIDES}:50:9: variants.CRL.overrides.goals.individual: in variant 'CRL': {DERIVED}, so "
        "individual goals would be dropped: change `overrides.goals.common` instead [variant-overrides]",
        f"{VARIANT_OVERRIDES}:53:9: variants.CRL.overrides.rewards.individual: in variant 'CRL': {DERIVED}, so "
        "individual rewards would be dropped: change `overrides.rewards.global` instead [variant-overrides]",
    ]


def test_loading_the_variant_refuses_it_and_the_base_stays_valid() -> None:
    assert list(load_spec(VARIANT_OVERRIDES).spec.variants) == ["DRL-Ind", "CRL"]
    with pytest.raises(SpecError) as caught:
        load_spec(VARIANT_OVERRIDES, "CRL")
    assert [f.path for f in caught.value.findings] == [
        "variants.CRL.overrides.agents",
        "variants.CRL.overrides.goals.individual",
        "variants.CRL.overrides.rewards.individual",
    ]
    assert {f.rule for f in caught.value.findings} == {"variant-overrides"}


def test_the_cli_exits_one_without_a_traceback() -> None:
    from drlspec_cli.app import app

    for path in (VARIANT_OVERRIDES, LAX_TYPES):
        result = CliRunner().invoke(app, ["validate", path])
        assert result.exit_code == 1, result.output
        assert "Traceback" not in result.output and f"{path}:" in result.output


CRL = ("variants", "CRL-9a", "overrides")


def _at(data: dict[str, Any], path: tuple[str, ...], value: Any) -> dict[str, Any]:
    data = copy.deepcopy(data)
    node = data
    for part in path[:-1]:
        node = node.setdefault(part, {})
    node[path[-1]] = value
    return data


@pytest.mark.parametrize(
    ("keys", "value"),
    [
        (("agents",), {}),  # even an empty mapping: the key means nothing in a derived scheme
        (("agents",), {"agent_x": {"model": {"learning": {"alpha": 0.5}}}}),
        (("goals", "individual"), {"agent_x": "x >= 0.5"}),
        (("rewards", "individual"), {"agent_x": -1}),
    ],
    ids=["empty agents", "agents", "individual goals", "individual rewards"],
)
def test_a_centralized_variant_refuses_what_the_derived_agent_replaces(keys: tuple[str, ...], value: Any) -> None:
    data = _at(spec_data("mountain_car_3d.yaml"), (*CRL, *keys), value)
    (finding,) = refusal(data, "CRL-9a")
    assert finding.path == ".".join(("variants", "CRL-9a", "overrides", *keys))
    assert finding.rule == "variant-overrides" and finding.message.startswith(DERIVED)
    assert finding.line is not None
    assert build(data).spec.variants["CRL-9a"].overrides  # the base itself is valid


def test_a_decentralized_variant_keeps_its_agents_goals_and_rewards() -> None:
    obsf = ("variants", "DRL-ObsF-Ind", "overrides")
    data = _at(spec_data("mountain_car_3d.yaml"), (*obsf, "rewards", "individual", "agent_x"), "-2 + x")
    loaded = build(data, "DRL-ObsF-Ind")
    assert loaded.spec.rewards.individual["agent_x"] == "-2 + x"


def test_a_centralized_variant_honours_the_common_goal_the_global_reward_and_the_model() -> None:
    data = spec_data("mountain_car_3d.yaml")
    data = _at(data, (*CRL, "goals", "common"), "x >= 0.4 and y >= 0.4")
    data = _at(data, (*CRL, "rewards", "global"), "-2")
    loaded = build(data, "CRL-9a")
    assert list(loaded.spec.agents) == [CENTRAL_AGENT]
    assert (loaded.spec.goals.common, loaded.spec.rewards.global_) == ("x >= 0.4 and y >= 0.4", "-2")
    alpha = data["variants"]["CRL-9a"]["overrides"]["model"]["learning"]["alpha"]
    assert loaded.models[CENTRAL_AGENT].learning.alpha == alpha


def test_nested_variants_are_refused_beside_the_variants_other_findings() -> None:
    obsf = ("variants", "DRL-ObsF-Ind", "overrides")
    data = _at(spec_data("mountain_car_3d.yaml"), (*obsf, "variants"), {"nested": {"overrides": {}}})
    data = _at(data, (*obsf, "model", "learning", "alpah"), 0.1)
    findings = refusal(data, "DRL-ObsF-Ind")
    assert {(f.rule, f.path) for f in findings} == {
        ("variant-overrides", "variants.DRL-ObsF-Ind.overrides.variants"),
        ("schema", "model.learning.alpah"),
    }
    base = build(data)
    merged, _ = apply_variant(base.spec, base.data, base.source, "DRL-ObsF-Ind")
    assert "variants" not in merged and "alpah" in merged["model"]["learning"]  # refused keys are left out


# --- 3: strict numbers and booleans --------------------------------------------------------

# (where, written value, message)
LAX: list[tuple[tuple[str, ...], Any, str]] = [
    (("model", "learning", "alpha"), "0.2", "expected a number, got the string '0.2': write 0.2 without quotes"),
    (("model", "learning", "alpha"), True, "expected a number, got the boolean true"),
    (
        ("actions", "parallel"),
        "yes",
        "expected a boolean (true or false), got the string 'yes': write true without quotes",
    ),
    (
        ("state", "y_dot", "observable"),
        "no",
        "expected a boolean (true or false), got the string 'no': write false without quotes",
    ),
    (("model", "exploration", "synchronized"), 1, "expected a boolean (true or false), got 1"),
    (("experiment", "episodes"), "300", "expected an integer, got the string '300': write 300 without quotes"),
    (("experiment", "episodes"), 300.0, "expected an integer, got 300.0: write 300"),
    (("experiment", "seed"), False, "expected an integer, got the boolean false"),
    (("problem", "max_steps"), "ten", "expected an integer, got the string 'ten'"),
    (("drlspec",), True, "expected a number, got the boolean true"),
]


@pytest.mark.parametrize(("where", "value", "message"), LAX, ids=[f"{'.'.join(w)}={v!r}" for w, v, _ in LAX])
def test_a_value_of_another_type_is_refused_where_it_is_written(
    where: tuple[str, ...], value: Any, message: str
) -> None:
    data = _at(spec_data("mountain_car_3d.yaml"), where, value)
    findings = refusal(data)
    assert [(f.path, f.message) for f in findings] == [(".".join(where), message)]
    text = yaml.safe_dump(data, sort_keys=False).splitlines()
    (finding,) = findings
    assert finding.line is not None and where[-1] in text[finding.line - 1]


def test_a_quoted_number_in_a_variant_override_is_refused_in_that_variant() -> None:
    obsf = ("variants", "DRL-ObsF-Ind", "overrides", "model", "learning", "alpha")
    data = _at(spec_data("mountain_car_3d.yaml"), obsf, "0.25")
    (finding,) = refusal(data, "DRL-ObsF-Ind")
    assert (finding.path, finding.rule) == ("model.learning.alpha", "schema")
    assert finding.message.startswith("expected a number, got the string '0.25'")


def test_lax_types_spec_lists_every_coercion_at_once() -> None:
    assert [line.split(": ", 2)[1] for line in lines(LAX_TYPES)] == [
        "problem.max_steps",
        "state.x.observable",
        "actions.parallel",
        "actions.dimensions.ux.values[1]",
        "model.features.cells.x",
        "model.features.cells.y",
        "model.exploration.synchronized",
        "model.learning.alpha",
        "experiment.seed",
    ]


def test_simulator_parameters_are_strict_too(tmp_path: Path) -> None:
    data = _at(spec_data("dribbling.yaml"), ("dynamics", "parameters", "noise"), "0.1")
    path = tmp_path / "dribbling.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    errors = [f for f in validate(str(path)) if f.severity == "error"]
    assert [(f.path, f.message) for f in errors] == [
        ("dynamics.parameters.noise", "expected a number, got the string '0.1': write 0.1 without quotes")
    ]


# --- what stays valid ---------------------------------------------------------------------

KEPT: list[tuple[str, tuple[str, ...], Any]] = [
    ("mountain_car_3d.yaml", ("model", "learning", "alpha"), 1),  # an integer where a float goes
    ("mountain_car_3d.yaml", ("state", "x", "range"), [-2, 1]),  # a YAML list for a tuple of bounds
    ("mountain_car_3d.yaml", ("state", "x", "range"), ["-pi / 2", 1]),  # a constant expression bound
    ("mountain_car_3d.yaml", ("rewards", "global"), -1),  # expressions take numbers,
    ("mountain_car_3d.yaml", ("problem", "terminal", "failure"), False),  # booleans
    ("mountain_car_3d.yaml", ("problem", "reset", "x"), "-0.5"),  # and strings
    ("scara_rtg.yaml", ("dynamics", "base"), [0, 0, 5]),
    ("ball_pushing.yaml", ("dynamics", "parameters", "max_speed"), [60, 5]),
    ("ball_pushing.yaml", ("model", "coordination"), {"kind": "cadec", "clip": [0, 1]}),
]


@pytest.mark.parametrize(("spec", "where", "value"), KEPT, ids=[f"{'.'.join(w)}={v!r}" for _, w, v in KEPT])
def test_lists_integers_and_expressions_stay_valid(spec: str, where: tuple[str, ...], value: Any) -> None:
    build(_at(spec_data(spec), where, value))


def test_what_stays_valid_means_what_it_says() -> None:
    data = _at(spec_data("scara_rtg.yaml"), ("dynamics", "base"), [0, 0, 5])
    data = _at(data, ("model", "learning", "alpha"), 1)
    loaded = build(data, "DRL-Ind")
    assert loaded.spec.dynamics.base == (0.0, 0.0, 5.0)  # type: ignore[union-attr]
    alpha = loaded.models[next(iter(loaded.models))].learning.alpha
    assert alpha == 1.0 and isinstance(alpha, float)
    crl = build(_at(spec_data("mountain_car_3d.yaml"), ("rewards", "global"), -1), "CRL-9a")
    assert crl.spec.rewards.global_ == "-1"


def test_every_shipped_spec_and_variant_still_loads() -> None:
    for path in sorted((ROOT / "specs").glob("*.yaml")):
        base = load_spec(str(path))
        for name in base.spec.variants:
            assert load_spec(str(path), name).variant == name


def _subclasses(cls: type) -> Iterator[type]:
    sub: type
    for sub in cls.__subclasses__():
        yield sub
        yield from _subclasses(sub)


def _bare_tuples(annotation: Any, marked: bool) -> Iterator[Any]:
    """Tuple types inside ``annotation`` that no enclosing ``Annotated[..., FROM_A_LIST]`` marks."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        inner, *metadata = typing.get_args(annotation)
        yield from _bare_tuples(inner, marked or FROM_A_LIST in metadata)
    elif origin is tuple:
        if not marked:
            yield annotation
    elif origin in (typing.Union, types.UnionType, list, dict):
        for arg in typing.get_args(annotation):
            yield from _bare_tuples(arg, False)


def test_every_tuple_field_takes_a_yaml_list() -> None:
    """Strict mode wants a tuple where a model says tuple; YAML has lists, so each tuple is marked."""
    models = [m for m in (*_subclasses(Strict), *_subclasses(SimulatorParameters)) if issubclass(m, BaseModel)]
    bare = [
        f"{model.__name__}.{name}"
        for model in models
        for name, field in model.model_fields.items()
        if list(_bare_tuples(field.annotation, FROM_A_LIST in field.metadata))
    ]
    assert bare == []
    assert sum(1 for m in models for f in m.model_fields.values() if FROM_A_LIST in f.metadata) >= 10
