"""A mutation fuzzer over the shipped specs: load → validate → generate → ``compile()``.

Every input must end in a clean finding (a :class:`DrlspecError`, its findings located in the
fuzzed file) or in generated modules that compile; no other exception, and no input may take
more than 30 s (a hang guard against blow-ups, not a speed goal: generous because a shared CI
machine may be loaded). The default run has a short budget; ``-m slow`` runs the long one.
"""

from __future__ import annotations

import copy
import time
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from drlspec.codegen.render import build_package
from drlspec.errors import DrlspecError, SpecError
from drlspec.spec.build import load_spec_text
from drlspec.spec.loader import load_yaml_text

SPECS = sorted((Path(__file__).resolve().parents[2] / "specs").glob("*.yaml"))
TEXTS = {spec.name: spec.read_text(encoding="utf-8") for spec in SPECS}
FILE = "fuzz.yaml"
PER_INPUT_SECONDS = 30.0
NAMES = ["N_STATE", "MAX_STEPS", "NAME", "RUN", "EnvDescription", "LearnerConfig", "reset", "s", "w0", "np", "DRL_Ind"]
"""Names a renamed key takes: generated globals and locals, and a label twin."""

SHORT = settings(max_examples=20, deadline=None, database=None, suppress_health_check=list(HealthCheck))
LONG = settings(max_examples=400, deadline=None, database=None, suppress_health_check=list(HealthCheck))

_scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["", "x", "N_STATE", "MAX_STEPS", "1e309", "10 ** 10 ** 10", "__import__('os')", "a\u2028b"]),
    st.text(max_size=12),
)
VALUES = st.recursive(
    _scalars,
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner, max_size=3),
    max_leaves=6,
)


def paths(data: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every path to a value inside ``data`` (mapping keys and list indices)."""
    found = [prefix] if prefix else []
    if isinstance(data, dict):
        for key, value in data.items():
            found += paths(value, (*prefix, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            found += paths(value, (*prefix, index))
    return found


def _parent(data: Any, path: tuple[Any, ...]) -> Any:
    for part in path[:-1]:
        data = data[part]
    return data


def mutate(data: dict[str, Any], path: tuple[Any, ...], operation: str, value: Any) -> dict[str, Any]:
    """``data`` with one edit at ``path``: the value deleted, replaced, or its type swapped."""
    result = copy.deepcopy(data)
    parent, last = _parent(result, path), path[-1]
    if operation == "delete":
        del parent[last]
    elif operation == "rename" and isinstance(parent, dict):
        parent[str(value)] = parent.pop(last)
    elif operation == "swap":
        old = parent[last]
        parent[last] = str(old) if not isinstance(old, str) else [old]
    else:
        parent[last] = value
    return result


def check_pipeline(text: str) -> str:
    """Run one input through every stage; return how it ended (a refusal or ``compiled``)."""
    start = time.perf_counter()
    try:
        package = build_package(load_spec_text(text, FILE))
        for name, source in package.files.items():
            if name.endswith(".py"):
                compile(source, name, "exec")
        outcome = "compiled"
    except SpecError as err:
        assert err.findings, "a SpecError without findings"
        for finding in err.findings:
            assert finding.format().startswith(FILE), finding.format()
        outcome = "refused"
    except DrlspecError:
        outcome = "refused"
    elapsed = time.perf_counter() - start
    assert elapsed < PER_INPUT_SECONDS, f"{elapsed:.1f} s for one input"
    return outcome


@st.composite
def data_mutations(draw: st.DrawFn, spec: str) -> str:
    data = load_yaml_text(TEXTS[spec], spec).data
    path = draw(st.sampled_from(paths(data)))
    operation = draw(st.sampled_from(["delete", "replace", "swap", "rename"]))
    value = draw(st.sampled_from(NAMES) | st.text(max_size=8)) if operation == "rename" else draw(VALUES)
    mutated = mutate(data, path, operation, value)
    return yaml.safe_dump(mutated, allow_unicode=True, sort_keys=False)


@st.composite
def text_edits(draw: st.DrawFn, spec: str) -> str:
    text = TEXTS[spec]
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, len(text)))
        cut = draw(st.integers(0, 8))
        insert = draw(
            st.sampled_from(["", ":", "-", " ", "\n", "  ", "{", "]", "'", "!!python/object", "&a", "*a", "0"])
        )
        insert += draw(st.text(max_size=3))
        text = text[:at] + insert + text[at + cut :]
    return text


@pytest.mark.parametrize("spec", list(TEXTS))
@SHORT
@given(data=st.data())
def test_data_mutations_end_cleanly(spec: str, data: st.DataObject) -> None:
    check_pipeline(data.draw(data_mutations(spec)))


@SHORT
@given(data=st.data())
def test_text_edits_end_cleanly(data: st.DataObject) -> None:
    spec = data.draw(st.sampled_from(list(TEXTS)))
    check_pipeline(data.draw(text_edits(spec)))


def test_the_fuzzer_reaches_generated_code() -> None:
    """The pipeline check is not vacuous: an unmutated spec compiles, a broken one is refused."""
    assert check_pipeline(TEXTS["mountain_car_3d.yaml"]) == "compiled"
    assert check_pipeline(TEXTS["mountain_car_3d.yaml"].replace("max_steps: 5000", "max_steps: -1")) == "refused"


@pytest.mark.slow
@pytest.mark.parametrize("spec", list(TEXTS))
@LONG
@given(data=st.data())
def test_data_mutations_long(spec: str, data: st.DataObject) -> None:
    check_pipeline(data.draw(data_mutations(spec)))


@pytest.mark.slow
@LONG
@given(data=st.data())
def test_text_edits_long(data: st.DataObject) -> None:
    spec = data.draw(st.sampled_from(list(TEXTS)))
    check_pipeline(data.draw(text_edits(spec)))


@pytest.mark.parametrize("section", ["actions", "goals", "rewards", "agents", "state"])
@pytest.mark.parametrize("value", ["x", [1], 3, None, {"dimensions": "x"}])
def test_wrong_types_in_a_centralized_override(section: str, value: Any) -> None:
    """Found by the fuzzer: a centralized variant's override of the wrong type crashed the merge."""
    data = load_yaml_text(TEXTS["mountain_car_3d.yaml"], FILE).data
    data["variants"]["CRL-9a"].setdefault("overrides", {})[section] = value
    assert check_pipeline(yaml.safe_dump(data, allow_unicode=True, sort_keys=False)) == "refused"
