"""``drlspec tune``: which keys ``--param`` may name, the validator on every point, the report, and resume."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from drlspec.errors import SpecError, UsageError
from drlspec.spec.build import load_spec
from drlspec.tune import Options, Request, tune
from drlspec.tune.params import check_dimension, parse_param

ROOT = Path(__file__).resolve().parents[2]
SCARA = "specs/scara_rtg.yaml"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("alpha", "expected NAME=LOW:HIGH:STEP"),
        ("alpha=0.1:0.5", "expected NAME=LOW:HIGH:STEP"),
        ("alpha=0.5:0.1:0.1", "LOW ≤ HIGH and STEP > 0"),
        ("alpha=0.1:0.5:0", "LOW ≤ HIGH and STEP > 0"),
        ("alpha=0.1:0.55:0.1", "whole number of STEPs"),
        ("alpha=0.1:x:0.1", "'x' is not a number"),
        ("speed=0.1:0.5:0.1", "unknown parameter; use one of alpha (model.learning.alpha)"),
        ("problem.max_steps=1:5:1", "unknown parameter"),
    ],
)
def test_malformed_or_unknown_params_are_refused(text: str, message: str) -> None:
    with pytest.raises(UsageError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_param(text)


def test_grid_values_snap_and_stay_on_the_grid() -> None:
    alpha = parse_param("alpha=0.05:0.5:0.05")
    assert (alpha.nodes, alpha.path, alpha.value(3), alpha.snap(0.3), alpha.snap(9)) == (
        10,
        ("model", "learning", "alpha"),
        0.2,
        5,
        9,
    )
    decay = parse_param("decay=2:12:1")
    assert decay.integer and decay.value(4) == 6 and isinstance(decay.value(4), int)


def test_a_setting_the_variants_model_lacks_is_refused_with_what_can_be_tuned() -> None:
    loaded = load_spec(SCARA, "DRL-Ind")
    assert check_dimension(loaded, parse_param("alpha=0.1:0.7:0.1")) == 0.3
    assert check_dimension(loaded, parse_param("model.exploration.epsilon=0.01:0.1:0.01")) == 0.01
    with pytest.raises(
        UsageError, match=r"DRL-Ind's model has no setting model.coordination.kappa.*tunable: alpha=0.3"
    ):
        check_dimension(loaded, parse_param("kappa=1:3:0.5"))
    assert check_dimension(load_spec(SCARA, "DRL-Lenient"), parse_param("kappa=1:3:0.5")) == 2.1


def _request(out: Path, *params: str, **changes: object) -> Request:
    options = changes.pop("options", Options(runs=2, budget=4, peaks=1))
    fields = {
        "spec": SCARA,
        "variant": "DRL-Ind",
        "params": params,
        "options": options,
        "out": out,
        "episodes": 5,
        "quiet": True,
        **changes,
    }
    return Request(**fields)  # type: ignore[arg-type]


def test_every_point_passes_the_validator_before_anything_trains(tmp_path: Path) -> None:
    with pytest.raises(SpecError) as caught:
        tune(_request(tmp_path, "epsilon=0:0.1:0.01"))
    (finding,) = caught.value.findings
    assert (
        finding.format().startswith("specs/scara_rtg.yaml:")
        and "epsilon: must be in (0, 1] (got 0)" in finding.format()
    )
    assert not (tmp_path / "points").exists()


def _scara_with_agent_alpha(tmp_path: Path, alpha: float) -> str:
    text = (
        (ROOT / SCARA)
        .read_text(encoding="utf-8")
        .replace(
            "agent_1: {controls: [u1], state: [sign_x, sign_y, sign_z], reward: global, goal: common}",
            "agent_1: {controls: [u1], state: [sign_x, sign_y, sign_z], reward: global, goal: common, "
            f"model: {{learning: {{alpha: {alpha}}}}}}}",
        )
    )
    spec = tmp_path / f"scara_{alpha}.yaml"
    spec.write_text(text, encoding="utf-8")
    return str(spec)


def test_an_agent_override_the_shared_setting_would_not_reach_is_refused(tmp_path: Path) -> None:
    differing = _scara_with_agent_alpha(tmp_path, 0.2)
    with pytest.raises(UsageError, match=r"model.learning.alpha of DRL-Ind is not one number \({'agent_1': 0.2"):
        tune(_request(tmp_path / "out", "alpha=0.1:0.7:0.1", spec=differing))
    same = _scara_with_agent_alpha(tmp_path, 0.3)  # equal at the start, but a new value would not reach agent_1
    with pytest.raises(UsageError, match=r"agents\.agent_1\.model sets learning\.alpha itself"):
        tune(_request(tmp_path / "out1", "alpha=0.1:0.7:0.1", spec=same))
    outcome = tune(_request(tmp_path / "out2", "agents.agent_1.model.learning.alpha=0.1:0.7:0.1", spec=differing))
    assert outcome.point_name(outcome.start) == "agents.agent_1.model.learning.alpha=0.2"


def test_tune_writes_the_path_and_resumes_from_the_points_on_disk(tmp_path: Path) -> None:
    request = _request(tmp_path, "alpha=0.1:0.7:0.1", "epsilon=0.01:0.05:0.01", start={"alpha": 0.6})
    first = tune(request)
    report = (tmp_path / "TUNE.md").read_text(encoding="utf-8")
    assert "| # | point | kind | objective | incumbent |" in report
    assert (tmp_path / "path.png").stat().st_size > 1000
    assert len(first.climb.evaluations) == 4
    assert first.point_name(first.start) == "alpha=0.6,epsilon=0.01"
    runs = {p: p.stat().st_mtime_ns for p in tmp_path.glob("points/*/DRL-Ind/runs/run_???.npz")}
    assert len(runs) == 2 * len({e.point for e in first.climb.evaluations})
    again = tune(request)
    assert {p: p.stat().st_mtime_ns for p in tmp_path.glob("points/*/DRL-Ind/runs/run_???.npz")} == runs
    assert [(e.point, e.estimate) for e in again.climb.evaluations] == [
        (e.point, e.estimate) for e in first.climb.evaluations
    ]
    data = json.loads((tmp_path / "tune.json").read_text(encoding="utf-8"))
    assert data["start"] == "alpha=0.6,epsilon=0.01" and len(data["evaluations"]) == 4


def test_the_command_refuses_an_unknown_key_cleanly(tmp_path: Path) -> None:
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "drlspec_cli.app",
            "tune",
            SCARA,
            "--variant",
            "DRL-Ind",
            "--param",
            "speed=1:2:1",
            "--out",
            str(tmp_path),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2, done.stderr
    assert "unknown parameter" in done.stderr and "Traceback" not in done.stderr
