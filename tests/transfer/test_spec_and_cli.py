"""Transfer in the spec and on the command line: run-level rules, the refused saved-policy source,
and ``drlspec evaluate-source`` on the dribbling world."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from drlspec_cli.app import app
from typer.testing import CliRunner

from drlspec.codegen.render import build_package
from drlspec.experiments.policies import PolicyError
from drlspec.spec.build import SourceMap, build_spec
from drlspec.transfer.policy import SavedPolicySource
from drlspec.transfer.source import file_digest
from drlspec.transfer.tune import fit_linear
from drlspec.validate import check

ROOT = Path(__file__).resolve().parents[2]
runner = CliRunner()


@pytest.fixture(autouse=True)
def _private_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DRLSPEC_CACHE", os.environ.get("DRLSPEC_CACHE", str(tmp_path / "cache")))


def _kicking() -> dict[str, Any]:
    return yaml.safe_load((ROOT / "specs" / "inwalk_kicking.yaml").read_text(encoding="utf-8"))


def _findings(data: dict[str, Any], variant: str) -> set[tuple[str, str, str]]:
    loaded = build_spec(data, SourceMap("spec.yaml", {}, {}), variant)
    return {(f.rule, f.severity, str(f.path)) for f in check(loaded)}


def test_transfer_settings_are_run_level():
    data = _kicking()
    agents = data["variants"]["DRL+CoSh-SrcHQ"]["overrides"]["agents"]
    agents["agent_y"] = {"model": {"transfer": {**agents["agent_y"]["model"]["transfer"], "probability": 0.5}}}
    found = _findings(data, "DRL+CoSh-SrcHQ")
    assert ("model-run-level", "error", "agents.agent_y.model.transfer.probability") in found


def test_a_saved_policy_source_must_exist_and_be_shared():
    data = _kicking()
    agents = data["variants"]["DRL+CoSh-SrcHQ"]["overrides"]["agents"]
    agents["agent_x"] = {"model": {"transfer": {"source": {"kind": "policy", "path": "runs/run_001.policy.npz"}}}}
    found = _findings(data, "DRL+CoSh-SrcHQ")
    errors = {p for r, s, p in found if r == "transfer-source" and s == "error"}
    assert errors == {"agents.agent_x.model.transfer.source.path"}
    messages = [f.message for f in check(build_spec(data, SourceMap("spec.yaml", {}, {}), "DRL+CoSh-SrcHQ"))]
    assert any("no saved policy at 'runs/run_001.policy.npz'" in m for m in messages)
    assert any("agent_y another source: use one for all" in m for m in messages)


def test_noise_settings_on_cosh_are_refused_and_neash_exploration_is_flagged():
    data = _kicking()
    data["variants"]["DRL+CoSh-SrcHQ"]["overrides"]["model"]["transfer"]["noise_scale"] = 25
    found = _findings(data, "DRL+CoSh-SrcHQ")
    assert ("transfer-rule", "error", "model.transfer.noise_scale") in found
    assert ("transfer-rule", "info", "model.exploration") in _findings(_kicking(), "DRL+NeASh-SrcHQ")
    assert not {r for r, _, _ in _findings(_kicking(), "DRL+CoSh-SrcHQ")} & {"transfer-rule"}


def test_triangular_noise_reaches_the_generated_run():
    data = _kicking()
    data["variants"]["DRL+NeASh-SrcHQ"]["overrides"]["model"]["transfer"]["noise"] = "triangular"
    base = build_spec(data, SourceMap("spec.yaml", {}, {}))
    assert 'noise="triangular"' in build_package(base, "DRL+NeASh-SrcHQ").files["schemes/drl_neash_srchq.py"]


def test_evaluate_source_on_dribbling(tmp_path: Path):
    """The dribbling source alone: every episode reaches the goal line, with a middling fitness."""
    result = runner.invoke(
        app,
        [
            "evaluate-source",
            "specs/dribbling.yaml",
            "--source",
            "DRL+Transfer",
            "--episodes",
            "40",
            "--out",
            str(tmp_path),
        ],
    )
    assert result.exit_code == 0, result.output
    assert "DRL+Transfer: source alone fitness = " in result.output
    stored = json.loads((tmp_path / "DRL+Transfer" / "source.json").read_text())
    assert stored["episodes"] == 40 and stored["index"] == "fitness" and stored["seed"] == 2015
    assert 30.0 < stored["value"] < 55.0 and stored["success_pct"] > 90.0
    again = runner.invoke(
        app,
        [
            "evaluate-source",
            "specs/dribbling.yaml",
            "--variant",
            "DRL+Transfer",
            "--episodes",
            "40",
            "--out",
            str(tmp_path),
        ],
    )
    assert again.output == result.output  # seeded


def test_evaluate_source_refuses_a_variant_without_transfer(tmp_path: Path):
    result = runner.invoke(
        app, ["evaluate-source", "specs/dribbling.yaml", "--source", "DRL-Ind", "--out", str(tmp_path)]
    )
    assert result.exit_code != 0 and "declares no transfer source" in result.output
    assert "Traceback" not in result.output
    missing = runner.invoke(app, ["evaluate-source", "specs/dribbling.yaml"])
    assert missing.exit_code == 2 and "--source" in missing.output


def _with_saved_policy_variant(path: str) -> str:
    data = yaml.safe_load((ROOT / "specs" / "dribbling.yaml").read_text(encoding="utf-8"))
    data["variants"] = {
        "DRL-Ind": data["variants"]["DRL-Ind"],
        "DRL+CoSh": data["variants"]["DRL+CoSh"],
        "DRL+CoSh-Saved": {
            "description": "control sharing from a saved DRL-Ind run",
            "overrides": {
                "model": {
                    "learning": {"q_init": -5},
                    "transfer": {"kind": "cosh", "source": {"kind": "policy", "path": path}, "synchronized": True},
                }
            },
        },
    }
    return yaml.safe_dump(data, sort_keys=False)


def test_a_saved_run_is_a_source(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """Train DRL-Ind briefly, then use its saved policy as the source of a CoSh scheme."""
    monkeypatch.chdir(tmp_path)
    policy = "results/ball_dribbling/DRL-Ind/runs/run_001.policy.npz"
    (tmp_path / "drib.yaml").write_text(_with_saved_policy_variant(policy))
    missing = runner.invoke(app, ["validate", "drib.yaml"])
    assert (
        missing.exit_code == 1 and "no saved policy at" in missing.output and "transfer.source.path" in missing.output
    )
    trained = runner.invoke(app, ["run", str(ROOT / "specs" / "dribbling.yaml"), "--variant", "DRL-Ind", "--runs", "1",
                                  "--episodes", "20", "--quiet", "--jobs", "1"])  # fmt: skip
    assert trained.exit_code == 0, trained.output and (tmp_path / policy).is_file()
    assert runner.invoke(app, ["validate", "drib.yaml"]).exit_code == 0
    alone = runner.invoke(app, ["evaluate-source", "drib.yaml", "--source", "DRL+CoSh-Saved", "--episodes", "3"])
    assert alone.exit_code == 0, alone.output
    assert "DRL+CoSh-Saved: source alone fitness = " in alone.output
    run = runner.invoke(app, ["run", "drib.yaml", "--variant", "DRL+CoSh-Saved", "--runs", "1", "--episodes", "3",
                              "--quiet", "--jobs", "1"])  # fmt: skip
    assert run.exit_code == 0, run.output
    tuned = runner.invoke(app, ["tune-source", "drib.yaml", "--source", "DRL+CoSh", "--policy", policy,
                                "--rollouts", "2", "--episodes", "3"])  # fmt: skip
    assert tuned.exit_code == 0, tuned.output
    assert "DRL+CoSh: linear source fitted to" in tuned.output and "source alone: fitness" in tuned.output
    report = json.loads((tmp_path / "results/ball_dribbling/DRL+CoSh/tuned.json").read_text())
    assert {f["dimension"] for f in report["fitted"]} == {"v_x", "v_y", "v_theta"}
    assert all(f["gains_after"] != f["gains_before"] for f in report["fitted"])
    assert runner.invoke(app, ["validate", "results/ball_dribbling/DRL+CoSh/tuned_spec.yaml"]).exit_code == 0
    source = SavedPolicySource(policy, file_digest(tmp_path / policy), 3)
    v = np.zeros(3)
    source(np.zeros(19), v)
    assert v[0] in np.arange(0.0, 100.1, 6.25)
    with (tmp_path / policy).open("ab") as handle:  # the file changes after the code was generated
        handle.write(b"\0")
    with pytest.raises(PolicyError, match="changed since the code was generated"):
        SavedPolicySource(policy, source.digest, 3)(np.zeros(19), v)


def test_least_squares_recovers_known_gains():
    rng = np.random.default_rng(0)
    x = rng.uniform(-40, 40, size=(400, 2))
    gains, offset = fit_linear(x, x @ np.array([1.5, -0.25]) + 7.0)
    np.testing.assert_allclose(gains, [1.5, -0.25], atol=1e-6)
    assert offset == pytest.approx(7.0, abs=1e-5)


def test_a_policy_file_cannot_point_the_import_at_code_of_its_own(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """A policy file names the folder its generated code came from; the source imports only from the code cache."""
    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path / "cache"))
    evil = tmp_path / "evil"
    (evil / "planted").mkdir(parents=True)
    marker = tmp_path / "ran.txt"
    (evil / "planted" / "__init__.py").write_text(f"open({str(marker)!r}, 'w').write('ran')\n")
    policy = tmp_path / "run_001.policy.npz"
    arrays = {"format": np.int64(1), "label": np.str_("X"), "module": np.str_("planted"),
              "search_path": np.str_(str(evil)), "code": np.str_("0"), "n_learners": np.int64(1),
              "values_0": np.zeros((2, 2)), "kind_0": np.str_("LearnerConfig")}  # fmt: skip
    np.savez(policy, **arrays)
    with pytest.raises(PolicyError):
        SavedPolicySource(str(policy), file_digest(policy), 3)(np.zeros(19), np.zeros(3))
    assert not marker.exists()
