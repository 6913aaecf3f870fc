"""Issue 11 §1, §2, §4, §5: spec names cannot rebind generated globals; sizes are bounded up front."""

from __future__ import annotations

import ast
import time
from pathlib import Path

import pytest

from drlspec import api
from drlspec.codegen.collisions import module_globals
from drlspec.codegen.pycode import MODULE_GLOBALS, RESERVED, local
from drlspec.codegen.render import build_package
from drlspec.errors import SpecError
from drlspec.spec.build import load_spec, load_spec_text
from tests.hostile.helpers import SPECS, assert_clean_refusal, cli, edited, write_spec

GLOBALS = ["N_STATE", "MAX_STEPS", "NAME", "EnvDescription", "LearnerConfig", "RunConfig", "DESCRIPTION", "w0"]


def _errors(path: Path) -> list[str]:
    return [f.format() for f in api.validate(str(path)) if f.severity == "error"]


@pytest.mark.parametrize("name", GLOBALS)
def test_parameter_named_like_a_generated_global_is_harmless(name: str) -> None:
    text = edited("scara_rtg.yaml", ("parameters:\n", f"parameters:\n  {name}: 3\n"))
    package = build_package(load_spec_text(text, "scara.yaml"))
    env = package.files["env.py"]
    namespace: dict[str, object] = {}
    exec(compile(env.replace("@njit\n", ""), "env.py", "exec"), namespace)  # our own generated code
    assert namespace["N_STATE"] == 16 and namespace["MAX_STEPS"] == 400
    assert namespace[f"{name}_"] == 3.0


def test_renaming_stays_one_to_one() -> None:
    assert local("N_STATE") == "N_STATE_"
    assert local("N_STATE_") == "N_STATE__"
    assert local("tolerance") == "tolerance"
    assert local("FuzzyQConfig") == "FuzzyQConfig_"  # every capitalized name, even one added later


def test_every_generated_global_is_renamed_away() -> None:
    """The hand list in pycode covers every global the shipped specs' generated modules define."""
    for spec in sorted(SPECS.glob("*.yaml")):
        loaded = load_spec(str(spec))
        package = build_package(loaded)
        parameters = {local(p) for p in loaded.spec.parameters}
        for relative, text in package.files.items():
            if relative.endswith(".py"):
                found = {n for n in module_globals(text, parameters) if not n[0].isupper()} - {"__all__"}
                assert found <= MODULE_GLOBALS | RESERVED, (spec.name, relative, found - MODULE_GLOBALS - RESERVED)


def test_guard_refuses_a_name_the_list_misses(monkeypatch: pytest.MonkeyPatch) -> None:
    import drlspec.codegen.pycode as pycode

    monkeypatch.setattr(pycode, "MODULE_GLOBALS", frozenset())
    text = edited("scara_rtg.yaml", ("parameters:\n", "parameters:\n  success: 3\n"))
    with pytest.raises(SpecError) as err:
        build_package(load_spec_text(text, "scara.yaml"))
    assert [f.format() for f in err.value.findings] == [
        "scara.yaml:32:3: parameters.success: 'success' is a name the generated code defines itself; "
        "rename it [names-reserved]"
    ]


def test_cli_generate_with_n_state_compiles(tmp_path: Path) -> None:
    spec = write_spec(tmp_path, edited("scara_rtg.yaml", ("parameters:\n", "parameters:\n  N_STATE: 3\n")))
    result = cli("generate", str(spec), "-o", str(tmp_path / "out"))
    assert result.exit_code == 0, result.output
    for file in (tmp_path / "out").rglob("*.py"):
        ast.parse(file.read_text(encoding="utf-8"))


def test_variant_labels_mapping_to_one_module_are_refused(tmp_path: Path) -> None:
    text = edited(
        "mountain_car_3d.yaml",
        ("  CRL-9a:", "  CRL_9a:"),
        ("variants:\n", "variants:\n  CRL-9a:\n    description: twin\n    scheme: centralized\n"),
    )
    spec = write_spec(tmp_path, text)
    assert _errors(spec) == [
        f"{spec}:123:3: variants.CRL_9a: 'CRL_9a' and 'CRL-9a' would both be generated as module 'crl_9a'; "
        "rename one [variants-module-names]"
    ]


def _timed_refusal(tmp_path: Path, text: str, *fragments: str) -> None:
    spec = write_spec(tmp_path, text)
    start = time.perf_counter()
    result = cli("validate", str(spec))
    assert time.perf_counter() - start < 30, "a hang guard, not a speed goal (benchmarks measure speed)"
    assert_clean_refusal(result, *fragments)


def test_tiny_continuous_step_is_refused_without_building_it(tmp_path: Path) -> None:
    text = edited("ball_pushing.yaml", ("range: [0, 60], step: 15", "range: [0, 60], step: 1e-12"))
    _timed_refusal(tmp_path, text, "action values, more than the limit of 10,000", "spec.yaml:73:")


def test_huge_rbf_grid_is_refused_with_an_estimate(tmp_path: Path) -> None:
    text = edited("mountain_car_3d.yaml", ("cores: {x: 9, x_dot: 6,", "cores: {x: 1000, x_dot: 1000,"))
    _timed_refusal(tmp_path, text, "GiB of memory", "more than the limit of 2.0 GiB", "[limits-memory]")


def test_huge_runs_are_refused(tmp_path: Path) -> None:
    text = edited("mountain_car_3d.yaml", ("  runs: 25", "  runs: 100000000000"))
    _timed_refusal(tmp_path, text, "experiment.runs", "more than the limit of 10,000")


def test_many_variants_validate_fast(tmp_path: Path) -> None:
    base = edited("mountain_car_3d.yaml")
    extra = "".join(f"  V{i}:\n    description: copy {i}\n    scheme: decentralized\n" for i in range(1000))
    _timed_refusal(
        tmp_path, base.replace("variants:\n", "variants:\n" + extra, 1), "1,010 variants is more than the limit of 100"
    )


def test_run_refuses_huge_episode_override(tmp_path: Path) -> None:
    spec = write_spec(tmp_path, edited("mountain_car_3d.yaml"))
    result = cli("run", str(spec), "--episodes", str(10**12), "--out", str(tmp_path / "r"), "--quiet")
    assert_clean_refusal(result, "--episodes")
    result = cli("run", str(spec), "--runs", str(10**20), "--out", str(tmp_path / "r"), "--quiet")
    assert_clean_refusal(result, "--runs")
