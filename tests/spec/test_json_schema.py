"""`drlspec schema` against the loader: shipped specs, `teach` output, broken specs and mutations.

The schema is checked with the `jsonschema` library (draft 2020-12) on the plain data the
project's YAML loader produces. A schema that rejects a spec the loader accepts would be a lie
in the editor, so every check here compares the two.
"""

from __future__ import annotations

import copy
import io
import json
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import jsonschema
import pytest
import yaml
from jsonschema import Draft202012Validator

from drlspec.api import has_errors, schema, validate
from drlspec.spec.json_schema import DIALECT, reserved_names
from drlspec.spec.loader import load_yaml_file
from drlspec.teach.walkthrough import load_example, teach

ROOT = Path(__file__).resolve().parents[2]
SPECS = sorted((ROOT / "specs").glob("*.yaml"))
BROKEN = sorted((ROOT / "tests" / "broken").glob("*.yaml"))
MC3D = ROOT / "specs" / "mountain_car_3d.yaml"

Error = tuple[str, str]
"""A schema error as (dotted instance path, failing keyword)."""


@pytest.fixture(scope="module")
def spec_schema() -> dict[str, Any]:
    return schema()


@pytest.fixture(scope="module")
def validator(spec_schema: dict[str, Any]) -> Draft202012Validator:
    return Draft202012Validator(spec_schema)


def plain(path: Path) -> Any:
    """The plain data (ints, floats, bools, strings, lists, maps) the project's loader builds."""
    return load_yaml_file(path).data


def located(error: jsonschema.ValidationError) -> set[Error]:
    """Where an error is, down to the unexpected or missing key for ``additionalProperties``/``required``."""
    where = ".".join(str(part) for part in error.absolute_path)
    keys: list[str] = []
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        keys = [k for k in error.instance if k not in error.schema.get("properties", {})]
    elif error.validator == "required" and isinstance(error.instance, dict):
        keys = [k for k in error.validator_value if k not in error.instance]
    paths = [f"{where}.{key}" if where else key for key in keys] or [where]
    return {(path, str(error.validator)) for path in paths}


def errors(validator: Draft202012Validator, data: Any) -> set[Error]:
    return {error for e in validator.iter_errors(data) for error in located(e)}


def leaf_errors(validator: Draft202012Validator, data: Any) -> set[Error]:
    """As :func:`errors`, descending into the branches of failed ``oneOf``/``anyOf``."""

    def leaves(error: jsonschema.ValidationError) -> Iterator[jsonschema.ValidationError]:
        if not error.context:
            yield error
        for child in error.context:
            yield from leaves(child)

    return {error for e in validator.iter_errors(data) for leaf in leaves(e) for error in located(leaf)}


# --- the schema itself -------------------------------------------------------------------


def test_schema_is_a_valid_2020_12_schema(spec_schema: dict[str, Any]) -> None:
    assert spec_schema["$schema"] == DIALECT == "https://json-schema.org/draft/2020-12/schema"
    Draft202012Validator.check_schema(spec_schema)


def subschemas(node: Any, where: str = "#") -> Iterator[tuple[str, dict[str, Any]]]:
    """Every schema object inside ``node`` with a JSON-pointer-like location."""
    if isinstance(node, dict):
        yield where, node
        for key, value in node.items():
            yield from subschemas(value, f"{where}/{key}")
    elif isinstance(node, list):
        for index, item in enumerate(node):
            yield from subschemas(item, f"{where}/{index}")


def conditional(where: str) -> bool:
    """Inside an ``if``/``then``/``else``: a condition on properties declared (and described) elsewhere."""
    return any(part in ("if", "then", "else") for part in where.split("/"))


def test_every_property_and_definition_is_described(spec_schema: dict[str, Any]) -> None:
    undescribed = [
        f"{where}/properties/{name}"
        for where, node in subschemas(spec_schema)
        if isinstance(node.get("properties"), dict) and not where.endswith("/properties") and not conditional(where)
        for name, prop in node["properties"].items()
        if not str(prop.get("description", "")).strip()
    ]
    undescribed += [f"#/$defs/{name}" for name, d in spec_schema["$defs"].items() if not d.get("description")]
    assert undescribed == []


def test_hover_texts_are_single_line_paragraphs(spec_schema: dict[str, Any]) -> None:
    texts = [n["description"] for _, n in subschemas(spec_schema) if isinstance(n.get("description"), str)]
    assert texts and all("\n" not in paragraph for text in texts for paragraph in text.split("\n\n"))


def test_every_object_is_closed_as_the_loader_closes_it(spec_schema: dict[str, Any]) -> None:
    """Models refuse unknown keys; name maps refuse keys that are not names; one map is closed per case."""
    open_objects = []
    for where, node in subschemas(spec_schema):
        if node.get("type") != "object" or conditional(where):
            continue
        if "properties" in node:
            ok = node.get("additionalProperties") is False
        elif "propertyNames" in node:
            ok = isinstance(node.get("additionalProperties"), dict)
        else:  # simulator parameters: closed by the simulator's name (the if/then below)
            ok = where.endswith("SimulatorDynamics/properties/parameters")
        if not ok:
            open_objects.append(where)
    assert open_objects == []
    conditions = spec_schema["$defs"]["SimulatorDynamics"]["allOf"]
    assert {c["if"]["properties"]["name"]["const"] for c in conditions} == set(
        spec_schema["$defs"]["SimulatorDynamics"]["properties"]["name"]["enum"]
    )


def test_every_spec_model_is_a_closed_definition(spec_schema: dict[str, Any]) -> None:
    from drlspec.spec.common import Strict

    def subclasses(cls: type[Strict]) -> Iterator[type[Strict]]:
        for sub in cls.__subclasses__():
            yield sub
            yield from subclasses(sub)

    defs = spec_schema["$defs"]
    models = {cls.__name__ for cls in subclasses(Strict) if cls.__module__.startswith("drlspec.spec.")} - {"Spec"}
    assert models <= set(defs), sorted(models - set(defs))
    for name in models:
        for definition in (defs[name], defs.get("Partial" + name, {"additionalProperties": False})):
            assert definition["additionalProperties"] is False, name
    assert spec_schema["additionalProperties"] is False and defs["Overrides"]["additionalProperties"] is False


def test_tagged_unions_are_one_of_with_a_kind_discriminator(spec_schema: dict[str, Any]) -> None:
    defs = spec_schema["$defs"]
    unions = {
        "features": defs["Model"]["properties"]["features"],
        "exploration": defs["Model"]["properties"]["exploration"],
        "coordination": defs["Model"]["properties"]["coordination"],
        "transfer": defs["Model"]["properties"]["transfer"],
        "source": defs["Transfer"]["properties"]["source"],
        "dynamics": spec_schema["properties"]["dynamics"],
        "dimension": defs["Actions"]["properties"]["dimensions"]["additionalProperties"],
    }
    for name, union in unions.items():
        assert union["discriminator"]["propertyName"] == "kind", name
        assert len(union["oneOf"]) >= 2, name
    partial = defs["PartialModel"]["properties"]["exploration"]
    assert "discriminator" not in partial and len(partial["anyOf"]) == 3  # an override may omit `kind`


def test_the_model_sections_are_described_in_full(spec_schema: dict[str, Any]) -> None:
    defs = spec_schema["$defs"]
    assert spec_schema["properties"]["model"]["$ref"] == "#/$defs/PartialModel"
    assert defs["Agent"]["properties"]["model"]["$ref"] == "#/$defs/PartialModel"
    assert defs["Variant"]["properties"]["overrides"]["$ref"] == "#/$defs/Overrides"
    assert set(defs["PartialModel"]["properties"]) == set(defs["Model"]["properties"])
    assert set(defs["Overrides"]["properties"]) == set(spec_schema["properties"]) - {"variants"}
    assert "required" not in defs["PartialModel"] and defs["Model"]["required"]


# --- specs that must pass ----------------------------------------------------------------


def test_the_five_shipped_specs_are_found() -> None:
    assert len(SPECS) == 5


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.name)
def test_every_shipped_spec_is_valid(path: Path, validator: Draft202012Validator) -> None:
    assert errors(validator, plain(path)) == set()


def _teach(answers: list[str] | None, path: Path) -> Path:
    out = io.StringIO()
    if answers is None:
        code = teach(io.StringIO(""), out, example="mountain-car-3d", output_path=str(path))
    else:
        code = teach(io.StringIO("".join(f"{a}\n" for a in answers)), out, output_path=str(path))
    assert code == 0, out.getvalue()
    return path


def _own_state_vectors() -> list[str]:
    answers = load_example("mountain-car-3d")[0]
    first = answers.index("joint")
    second = answers.index("joint", first + 1)
    return [*answers[:first], "x, x_dot", *answers[first + 1 : second], "y y_dot", *answers[second + 1 :]]


def _one_centralized_agent() -> list[str]:
    """Stage 4.1 answered "the pushes cannot act together": one agent over an exclusive set."""
    answers = load_example("mountain-car-3d")[0]
    start = answers.index("heading = atan2(fy, fx)")
    rest = [
        *answers[start : start + 12],
        "x >= goal_position and y >= goal_position", "",  # 4.2: one agent, no individual goals
        "",  # 4.3: the global reward
        "", "", "x=9 x_dot=6 y=9 y_dot=6", "", "0.06", "0.99", "0.2", "", "0.95",  # 4.5
        "", "300", "2015",  # experiment
    ]  # fmt: skip
    return [*answers[: answers.index("yes")], "no", "", "car", *rest]


# run: (its answers, None for the packaged replay; what the written spec must show)
TEACH_RUNS: dict[str, tuple[Callable[[], list[str] | None], Callable[[dict[str, Any]], bool]]] = {
    "example-replay": (lambda: None, lambda spec: spec["agents"]["agent_x"]["state"] == "joint"),
    "own-state-vectors": (_own_state_vectors, lambda spec: spec["agents"]["agent_y"]["state"] == ["y", "y_dot"]),
    "one-centralized-agent": (_one_centralized_agent, lambda spec: list(spec["agents"]) == ["car"]),
}


@pytest.mark.parametrize("run", TEACH_RUNS, ids=str)
def test_every_teach_output_is_valid(run: str, tmp_path: Path, validator: Draft202012Validator) -> None:
    answers, shows = TEACH_RUNS[run]
    path = _teach(answers(), tmp_path / "taught.yaml")
    assert shows(plain(path))
    assert not has_errors(validate(str(path)))
    assert errors(validator, plain(path)) == set()


# --- broken specs: what the schema is expected to catch ------------------------------------

SEMANTIC: tuple[set[Error], set[str]] = (set(), set())
"""A broken spec whose every error is about meaning: it must pass the schema."""

# file: (errors the schema reports, paths of drlspec validate's errors the schema cannot catch), why
BROKEN_EXPECTED: dict[str, tuple[tuple[set[Error], set[str]], str]] = {
    "typos.yaml": (
        (
            {
                ("problem.terminal.sucess", "additionalProperties"),
                ("actions.dimensions.uy", "oneOf"),  # kind 'discreet' matches no dimension kind
                ("model.learning.alpah", "additionalProperties"),
                ("model.learning.alpha", "required"),
                ("experiment.episodes", "exclusiveMinimum"),  # 0 episodes
            },
            {"state.y.range", "model.exploration.epsilon"},
        ),
        "low < high is not expressible in JSON Schema, and it has no notion of NaN (.nan compares false)",
    ),
    "quiet_messages.yaml": (
        (
            {
                ("dynamics", "oneOf"),  # 'update' belongs to kind equations, not simulator
                ("actions.dimensions.uy", "oneOf"),  # no 'kind'
                ("rewards.y)", "additionalProperties"),  # a comma in a flow mapping split the expression
                ("model.features", "oneOf"),  # 'cores' with kind tabular, 'cells' missing: as a full model,
                ("model.features", "anyOf"),  # and as a partial one
            },
            {"rewards.global"},
        ),
        "'max(x' is a string to the schema: an expression's syntax is the parser's business",
    ),
    "meaning.yaml": (SEMANTIC, "names, observability, goal implication and parameter ranges are semantic rules"),
    "model_meaning.yaml": (SEMANTIC, "run-level keys per agent and algorithm/trace consistency are semantic rules"),
    "episode_limit.yaml": (SEMANTIC, "max_steps and max_time are each optional; needing one is a semantic rule"),
    "one_agent_schemes.yaml": (SEMANTIC, "Proposition 1 over a variant's agents is a semantic rule"),
    "undeclared_rewards.yaml": (SEMANTIC, "rewards and goals named by agents but not declared: cross-references"),
    "world_meaning.yaml": (SEMANTIC, "reset values against ranges and random draws in derived are semantic rules"),
    "hostile_expressions.yaml": (SEMANTIC, "expressions are strings to the schema; the whitelist parser refuses them"),
    "mountain_car_1d_drl.yaml": (SEMANTIC, "Proposition 1 (one dimension, two agents on it) is a semantic rule"),
    "mountain_car_1d_exclusive.yaml": (SEMANTIC, "Proposition 1 (exclusive dimensions) is a semantic rule"),
    "variant_overrides.yaml": (
        (
            {
                ("variants.DRL-Ind.overrides.variants", "additionalProperties"),
                ("variants.CRL.overrides", "None"),  # `agents: false` under `scheme: centralized` (no keyword)
                ("variants.CRL.overrides.goals", "None"),  # `individual: false`
                ("variants.CRL.overrides.rewards", "None"),  # `individual: false`
            },
            set(),
        ),
        "nested variants and a centralized variant's agents and individual goals and rewards are refused by both",
    ),
    "lax_types.yaml": (
        (
            {
                ("problem.max_steps", "anyOf"),  # '50': an integer or null
                ("state.x.observable", "type"),  # 'yes'
                ("actions.parallel", "type"),  # 'yes'
                ("actions.dimensions.ux", "oneOf"),  # the value '1'
                ("model.features", "oneOf"),  # cells '11' (as a full model,
                ("model.features", "anyOf"),  # and as a partial one)
                ("model.exploration", "oneOf"),  # synchronized: 1
                ("model.exploration", "anyOf"),
                ("model.learning.alpha", "type"),  # '0.1'
                ("experiment.seed", "type"),  # true
            },
            set(),
        ),
        "quoted numbers and booleans: both are strict (JSON Schema reads 11.0 as an integer, the loader does not)",
    ),
}


def test_every_broken_spec_has_an_expectation() -> None:
    assert sorted(p.name for p in BROKEN) == sorted(BROKEN_EXPECTED)


@pytest.mark.parametrize("path", BROKEN, ids=lambda p: p.name)
def test_broken_specs_fail_exactly_where_expected(path: Path, validator: Draft202012Validator) -> None:
    (expected, missed), _why = BROKEN_EXPECTED[path.name]
    found = errors(validator, plain(path))
    assert found == expected
    refused = {f.path for f in validate(str(path.relative_to(ROOT))) if f.severity == "error"}
    assert refused, "a broken spec must be refused by drlspec validate"

    def caught(where: str) -> bool:
        return any(where == at or where.startswith(at + ".") for at, _keyword in found)

    for at, _keyword in found:  # drlspec validate refuses at the same place (or below it)
        assert any(where == at or where.startswith(at + ".") for where in refused), at
    if found:  # a shape-error file: every finding is caught by the schema or listed as not catchable
        assert {where for where in refused if not caught(where)} == missed


# --- mutations: the schema never refuses what the loader accepts ----------------------------


def _set(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    def mutate(data: dict[str, Any]) -> None:
        *parents, last = path.split("/")
        node = data
        for part in parents:
            node = node[part]
        node[last] = value

    return mutate


def _shared_exploration_to(agents: list[str]) -> Callable[[dict[str, Any]], None]:
    def mutate(data: dict[str, Any]) -> None:
        exploration = data["model"].pop("exploration")
        data["variants"] = {}
        for agent in agents:
            data["agents"][agent]["model"] = {"exploration": exploration}

    return mutate


def _rename_state(new: str) -> Callable[[dict[str, Any]], None]:
    def mutate(data: dict[str, Any]) -> None:
        data["state"][new] = data["state"].pop("y_dot")

    return mutate


OVERRIDES = "variants/DRL-ObsF-Ind/overrides"
CRL = "variants/CRL-9a/overrides"

# (mutation, schema refuses, drlspec validate refuses)
MUTATIONS: dict[str, tuple[Callable[[dict[str, Any]], None], bool, bool]] = {
    "numbers and booleans as expressions": (_set("rewards/global", -1), False, False),
    "every agent completes the shared model": (_shared_exploration_to(["agent_x", "agent_y"]), False, False),
    "one agent left with an incomplete model": (_shared_exploration_to(["agent_x"]), True, True),
    "partial per-agent override": (_set("agents/agent_x/model", {"learning": {"alpha": 0.1}}), False, False),
    "typo in a per-agent override": (_set("agents/agent_x/model", {"learning": {"alpah": 0.1}}), True, True),
    "typo in a variant override": (_set(OVERRIDES, {"model": {"exploration": {"epsilom": 0.1}}}), True, True),
    "unknown section in a variant override": (_set(OVERRIDES, {"modle": {}}), True, True),
    "override switching kind without its keys": (
        _set(OVERRIDES, {"model": {"exploration": {"kind": "softmax"}}}),
        False,  # the schema cannot know the base's kind; the merge can
        True,
    ),
    "a keyword as a state name": (_rename_state("lambda"), True, True),
    "a name that is not an identifier": (_rename_state("2y"), True, True),
    "unknown top-level section": (_set("experimnet", {}), True, True),
    "unknown simulator": (_set("dynamics", {"kind": "simulator", "name": "cartpole"}), True, True),
    "variants inside a variant": (_set(OVERRIDES, {"variants": {"nested": {}}}), True, True),
    "agents in a centralized variant": (_set(f"{CRL}/agents", {"agent_x": {}}), True, True),
    "individual goals in a centralized variant": (_set(f"{CRL}/goals", {"individual": {"agent_x": "x"}}), True, True),
    "individual rewards in a centralized variant": (_set(f"{CRL}/rewards", {"individual": {"agent_x": 0}}), True, True),
    "the common goal in a centralized variant": (_set(f"{CRL}/goals", {"common": "x >= 0.5"}), False, False),
    "a quoted number": (_set("model/learning/alpha", "0.2"), True, True),
    "a quoted yes for a boolean": (_set("actions/parallel", "yes"), True, True),
    "an integer for a boolean": (_set("actions/parallel", 1), True, True),
    "a boolean for a number": (_set("experiment/episodes", True), True, True),
    "an integer where a float goes": (_set("model/learning/alpha", 1), False, False),
    "a quoted number in an override": (_set(OVERRIDES, {"model": {"learning": {"alpha": "0.2"}}}), True, True),
}


@pytest.mark.parametrize("name", MUTATIONS, ids=str)
def test_schema_and_loader_agree_on_mutations(name: str, tmp_path: Path, validator: Draft202012Validator) -> None:
    mutate, schema_refuses, loader_refuses = MUTATIONS[name]
    data = copy.deepcopy(plain(MC3D))
    mutate(data)
    path = tmp_path / "mutated.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    assert bool(errors(validator, plain(path))) is schema_refuses
    assert has_errors(validate(str(path))) is loader_refuses
    assert loader_refuses or not schema_refuses  # the schema is never stricter than the loader


def test_simulator_parameters_follow_the_named_simulator(validator: Draft202012Validator) -> None:
    data = plain(ROOT / "specs" / "dribbling.yaml")
    assert errors(validator, data) == set()
    data["dynamics"]["parameters"] = {"nosie": 0.1}
    assert errors(validator, data) == {("dynamics", "oneOf")}
    assert ("dynamics.parameters.nosie", "additionalProperties") in leaf_errors(validator, data)


def test_reserved_names_are_refused_everywhere_a_name_goes(validator: Draft202012Validator) -> None:
    assert {"lambda", "pi", "True"} <= set(reserved_names())
    data = plain(MC3D)
    data["agents"]["agent_x"]["controls"] = ["pi"]
    data["parameters"]["self"] = 1.0
    assert errors(validator, data) == {("agents.agent_x.controls.0", "not"), ("parameters", "not")}


def test_an_error_message_points_at_the_typo(validator: Draft202012Validator) -> None:
    data = plain(MC3D)
    data["problem"]["terminal"]["sucess"] = data["problem"]["terminal"].pop("success")
    best = jsonschema.exceptions.best_match(validator.iter_errors(data))
    assert best is not None and list(best.absolute_path) == ["problem", "terminal"] and "'sucess'" in best.message


def test_the_cli_prints_the_same_schema_every_time(spec_schema: dict[str, Any]) -> None:
    from drlspec_cli.app import app
    from typer.testing import CliRunner

    outputs = [CliRunner().invoke(app, ["schema"]) for _ in range(2)]
    assert all(result.exit_code == 0 for result in outputs)
    assert outputs[0].stdout == outputs[1].stdout
    assert json.loads(outputs[0].stdout) == spec_schema


def test_the_readme_tells_how_to_use_the_schema() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "`drlspec schema > drlspec.schema.json`" in readme
    assert "# yaml-language-server: $schema=drlspec.schema.json" in readme
    assert "JSON Schema 2020-12" in readme
