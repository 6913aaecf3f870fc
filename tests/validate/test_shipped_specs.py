"""Every shipped spec validates, and the validator reaches the thesis's conclusions on it."""

from __future__ import annotations

from pathlib import Path

import pytest

from drlspec.api import explain, validate

SPECS = sorted(f"specs/{p.name}" for p in (Path(__file__).resolve().parents[2] / "specs").glob("*.yaml"))


def messages(path: str, severity: str | None = None) -> list[str]:
    return [f.message for f in validate(path) if severity is None or f.severity == severity]


@pytest.mark.parametrize("path", SPECS)
def test_shipped_spec_has_no_errors(path: str) -> None:
    assert messages(path, "error") == []


def test_all_five_problems_are_shipped() -> None:
    names = {Path(p).stem for p in SPECS}
    assert {"mountain_car_3d", "ball_pushing", "dribbling", "scara_rtg", "inwalk_kicking"} <= names


def test_scara_third_joint_cannot_move_the_tool() -> None:
    found = [m for m in messages("specs/scara_rtg.yaml", "warning") if "structurally zero" in m]
    assert len(found) == 1
    assert "with respect to the joint(s) t3" in found[0]


def test_dribbling_crl_joint_action_space_is_impractical() -> None:
    found = messages("specs/dribbling.yaml", "warning")
    assert any("4,913 actions (17 × 17 × 17)" in m for m in found)


def test_dribbling_is_not_fully_decentralizable() -> None:
    found = messages("specs/dribbling.yaml", "info")
    assert any(m.startswith("Proposition 2 (inferred): not fully decentralizable") for m in found)


def test_explain_dribbling_prints_five_stages() -> None:
    report = explain("specs/dribbling.yaml")
    stages = [line for line in report.splitlines() if line.startswith("## Stage 4.")]
    assert [s.split()[2] for s in stages] == ["4.1", "4.2", "4.3", "4.4", "4.5"]


def test_scara_agents_share_the_sign_observations() -> None:
    found = messages("specs/scara_rtg.yaml", "info")
    assert any(m.startswith("Proposition 2 (declared): not fully decentralized, every agent observes") for m in found)
    assert any("agent_1: [sign_x, sign_y, sign_z]" in m for m in found)
    assert any("total 540 vs 16,875 for the CRL counterpart" in m for m in found)
