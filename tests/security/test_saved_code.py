"""A results folder from a stranger cannot run code or write outside itself (drlspec evaluate, run).

A saved policy's generated code is imported from drlspec's code cache only, or generated again
from a spec (``--spec`` or the copy kept with the results) and checked against the code hash the
policy records; the folder the policy file names is never put on ``sys.path``.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from drlspec_cli.app import app
from typer.testing import CliRunner

from drlspec import api
from drlspec.errors import DrlspecError
from drlspec.experiments.policies import PolicyError, import_trained_scheme, load_policy, save_policy
from drlspec.experiments.store import SPEC_COPY

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
PUSHING = SPECS / "ball_pushing.yaml"
POLICY = Path("DRL-Ind") / "runs" / "run_001.policy.npz"


def _train(out: Path) -> None:
    """One run of five episodes of DRL-Ind (resumed: nothing trained if it is stored)."""
    api.run(str(PUSHING), ["DRL-Ind"], runs=1, episodes=5, seed=7, jobs=1, out=str(out), quiet=True)


@pytest.fixture(scope="module")
def trained(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Tiny ball-pushing results of DRL-Ind (one run of five episodes) by ``drlspec run``."""
    out = tmp_path_factory.mktemp("security") / "ball_pushing"
    _train(out)
    return out


@pytest.fixture
def received(trained: Path, tmp_path: Path) -> Path:
    """A copy of the results, as if received from someone else."""
    return Path(shutil.copytree(trained, tmp_path / "received"))


def _evaluate(results: Path, *extra: str, variant: str = "DRL-Ind") -> tuple[int, str]:
    result = CliRunner().invoke(app, ["evaluate", str(results), "--variant", variant, "--episodes", "3", *extra])
    assert "Traceback" not in result.output
    return result.exit_code, result.output


def _rewrite_policy(file: Path, **fields: str) -> None:
    with np.load(file, allow_pickle=False) as data:
        arrays = {name: data[name] for name in data.files}
    arrays.update({name: np.str_(value) for name, value in fields.items()})
    save_policy(file, arrays)


def _plant(folder: Path, package: str, marker: Path) -> None:
    """A package under ``folder`` that writes ``marker`` when imported."""
    (folder / package / "schemes").mkdir(parents=True)
    (folder / package / "__init__.py").write_text(f"open({str(marker)!r}, 'w').write('ran')\n", encoding="utf-8")
    (folder / package / "schemes" / "__init__.py").write_text("", encoding="utf-8")
    (folder / package / "schemes" / "drl_ind.py").write_text(
        f"open({str(marker)!r}, 'w').write('ran')\n", encoding="utf-8"
    )


def test_a_normal_run_keeps_its_spec_and_evaluates(trained: Path) -> None:
    assert (trained / "DRL-Ind" / SPEC_COPY).read_text(encoding="utf-8") == PUSHING.read_text(encoding="utf-8")
    code, output = _evaluate(trained)
    assert code == 0 and "DRL-Ind: greedy" in output, output
    assert (trained / "DRL-Ind" / "evaluation.json").is_file()


@pytest.mark.parametrize("module", ["planted.schemes.drl_ind", "planted_0123456789abcdef.schemes.drl_ind"])
def test_a_policy_naming_a_folder_of_its_own_code_is_refused_and_nothing_runs(tmp_path: Path, module: str) -> None:
    evil, marker = tmp_path / "evil", tmp_path / "ran.txt"
    _plant(evil, module.split(".")[0], marker)
    runs = tmp_path / "results" / "DRL-Ind" / "runs"
    runs.mkdir(parents=True)
    np.savez(runs / "run_001.npz", returns=np.zeros((2, 2)), steps=np.ones(2, np.int64), seconds=np.float64(1))
    arrays = {"format": np.int64(1), "label": np.str_("DRL-Ind"), "module": np.str_(module),
              "search_path": np.str_(str(evil)), "code": np.str_("0" * 16), "n_learners": np.int64(1),
              "values_0": np.zeros((2, 2)), "kind_0": np.str_("LearnerConfig")}  # fmt: skip
    save_policy(runs / "run_001.policy.npz", arrays)
    code, output = _evaluate(tmp_path / "results")
    assert code == 1 and "not in the code cache" in output and "--spec" in output, output
    assert not marker.exists()
    assert str(evil) not in sys.path


def test_the_recorded_folder_is_never_imported_even_when_the_spec_regenerates_the_code(
    received: Path, tmp_path: Path
) -> None:
    evil, marker = tmp_path / "evil", tmp_path / "ran.txt"
    _plant(evil, "generated", marker)
    _rewrite_policy(received / POLICY, module="generated.ball_pushing.schemes.drl_ind", search_path=str(evil))
    code, output = _evaluate(received)
    assert code == 0, output
    assert not marker.exists() and str(evil) not in sys.path


def test_a_cache_package_shadowed_by_another_folder_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    cache, evil, marker = tmp_path / "cache", tmp_path / "evil", tmp_path / "ran.txt"
    name = "shadowed_0123456789abcdef"
    (cache / name).mkdir(parents=True)
    (cache / name / "__init__.py").write_text("", encoding="utf-8")
    _plant(evil, name, marker)
    monkeypatch.setenv("DRLSPEC_CACHE", str(cache))
    monkeypatch.syspath_prepend(str(cache))
    monkeypatch.syspath_prepend(str(evil))  # an earlier sys.path entry with the cache package's name
    file = tmp_path / "run_001.policy.npz"
    arrays = {"format": np.int64(1), "label": np.str_("X"), "module": np.str_(f"{name}.schemes.drl_ind"),
              "search_path": np.str_(str(cache)), "code": np.str_("0" * 16), "n_learners": np.int64(0)}  # fmt: skip
    save_policy(file, arrays)
    with pytest.raises(PolicyError, match="not in the code cache"):
        import_trained_scheme(load_policy(file))
    assert not marker.exists()


def test_a_policy_whose_code_hash_differs_is_refused(received: Path) -> None:
    (received / "DRL-Ind" / "evaluation.json").unlink(missing_ok=True)
    _rewrite_policy(received / POLICY, code="0" * 16)
    code, output = _evaluate(received)
    assert code == 1 and "stale" in output, output
    _rewrite_policy(received / POLICY, module="generated.ball_pushing.schemes.drl_ind")
    code, output = _evaluate(received)
    assert code == 1 and "does not generate the code that trained it" in output, output
    assert not (received / "DRL-Ind" / "evaluation.json").exists()


def test_a_spec_copy_that_generates_other_code_is_refused(received: Path) -> None:
    _rewrite_policy(received / POLICY, module="generated.ball_pushing.schemes.drl_ind")
    copy = received / "DRL-Ind" / SPEC_COPY
    copy.write_text(copy.read_text(encoding="utf-8").replace("gamma: 0.99", "gamma: 0.98", 1), encoding="utf-8")
    code, output = _evaluate(received)
    assert code == 1 and "does not generate the code that trained it" in output, output
    code, output = _evaluate(received, "--spec", str(PUSHING))
    assert code == 0, output


def test_without_cache_code_or_spec_copy_evaluate_asks_for_the_spec(received: Path) -> None:
    _rewrite_policy(received / POLICY, module="generated.ball_pushing.schemes.drl_ind")
    (received / "DRL-Ind" / SPEC_COPY).unlink()
    code, output = _evaluate(received)
    assert code == 1 and "pass --spec SPEC" in output, output
    code, output = _evaluate(received, "--spec", str(PUSHING))
    assert code == 0, output


def test_results_of_the_generated_package_run_directly_still_evaluate(tmp_path: Path) -> None:
    out = tmp_path / "direct"
    command = [sys.executable, "-m", "generated.ball_pushing", "--variant", "DRL-Ind", "--runs", "1"]
    command += ["--episodes", "3", "--jobs", "1", "--out", str(out), "--quiet"]
    subprocess.run(command, cwd=ROOT, check=True, capture_output=True, env={**os.environ})
    policy = load_policy(out / POLICY)
    assert policy.module == "generated.ball_pushing.schemes.drl_ind"
    assert (out / "DRL-Ind" / SPEC_COPY).read_text(encoding="utf-8") == PUSHING.read_text(encoding="utf-8")
    scheme = import_trained_scheme(policy)
    assert scheme.__name__.startswith("ball_pushing_"), "generated again into the code cache, as a cache package"
    assert not Path(str(scheme.__file__)).is_relative_to(ROOT / "generated")
    code, output = _evaluate(out)
    assert code == 0 and "DRL-Ind: greedy" in output, output


def test_a_variant_that_is_a_path_is_refused(trained: Path, tmp_path: Path) -> None:
    outside = tmp_path / "outside"
    shutil.copytree(trained / "DRL-Ind", outside / "DRL-Ind")
    (outside / "DRL-Ind" / "evaluation.json").unlink(missing_ok=True)
    relative = os.path.relpath(outside / "DRL-Ind", trained)
    code, output = _evaluate(trained, variant=relative)
    assert code == 1 and "is not a variant name" in output, output
    assert not (outside / "DRL-Ind" / "evaluation.json").exists()


def test_a_variant_folder_linking_outside_is_refused(trained: Path, tmp_path: Path) -> None:
    outside, results = tmp_path / "outside", tmp_path / "results"
    shutil.copytree(trained / "DRL-Ind", outside)
    (outside / "evaluation.json").unlink(missing_ok=True)
    results.mkdir()
    (results / "DRL-Ind").symlink_to(outside, target_is_directory=True)
    code, output = _evaluate(results)
    assert code == 1 and "links outside the results folder" in output, output
    assert not (outside / "evaluation.json").exists()


def test_a_policy_stored_under_another_label_is_refused(received: Path) -> None:
    shutil.copytree(received / "DRL-Ind", received / "CRL")
    code, output = _evaluate(received, variant="CRL")
    assert code == 1 and "holds a policy of 'DRL-Ind'" in output, output


def test_links_in_a_received_results_folder_never_aim_a_write_elsewhere(received: Path, tmp_path: Path) -> None:
    precious = tmp_path / "precious.txt"
    precious.write_text("mine", encoding="utf-8")
    (received / "DRL-Ind" / "curve.png").unlink()
    (received / "DRL-Ind" / "curve.png").symlink_to(precious)
    _train(received)  # resumes: nothing to train, aggregates again
    assert precious.read_text(encoding="utf-8") == "mine"
    assert not (received / "DRL-Ind" / "curve.png").is_symlink()
    (received / ".drlspec.lock").unlink(missing_ok=True)
    (received / ".drlspec.lock").symlink_to(precious)
    with pytest.raises(DrlspecError, match="cannot write in the results folder"):
        _train(received)
    assert precious.read_text(encoding="utf-8") == "mine"


def test_a_runs_folder_linking_elsewhere_is_refused(received: Path, tmp_path: Path) -> None:
    elsewhere = tmp_path / "elsewhere"
    shutil.move(received / "DRL-Ind" / "runs", elsewhere)
    (received / "DRL-Ind" / "runs").symlink_to(elsewhere, target_is_directory=True)
    with pytest.raises(DrlspecError, match="is a link"):
        _train(received)
    assert sorted(p.name for p in elsewhere.iterdir()) == ["run_001.npz", "run_001.policy.npz"]
