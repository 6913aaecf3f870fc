"""Located refusals of the kicking spec's new fields: the learning rules (gate, ramp, first action, abort), world."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from drlspec.api import validate

ROOT = Path(__file__).resolve().parents[2]


def _kicking() -> dict[str, Any]:
    return yaml.safe_load((ROOT / "specs" / "inwalk_kicking.yaml").read_text(encoding="utf-8"))


def _findings(tmp_path: Path, mutate: Callable[[dict[str, Any]], None]) -> list[str]:
    data = _kicking()
    data.pop("variants")
    mutate(data)
    path = tmp_path / "kicking.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return [f.format() for f in validate(str(path)) if f.severity == "error"]


def _gate(text: str) -> Callable[[dict[str, Any]], None]:
    def mutate(data: dict[str, Any]) -> None:
        data["model"]["learning"]["update_gate"]["when"] = text

    return mutate


def test_the_shipped_rules_are_valid(tmp_path: Path) -> None:
    assert _findings(tmp_path, lambda data: None) == []


@pytest.mark.parametrize(
    ("mutate", "expected"),
    [
        (_gate("ball_stat == 0"), "'ball_stat' is not a declared variable"),
        (_gate("ball_state + 1"), "must be a condition"),
        (
            lambda d: d["experiment"]["early_abort"].update(unless="hypot(ball_x, bal_y) <= 750"),
            "'bal_y' is not a declared variable",
        ),
        (
            lambda d: d["model"]["exploration"]["first_action"].update(v_y=-65),
            "model.exploration.first_action: v_y = -65 is not one of agent_y's actions",
        ),
        (
            lambda d: d["model"]["exploration"]["first_action"].pop("v_theta"),
            "model.exploration.first_action: agent_theta controls v_theta, which the first action does not give",
        ),
        (
            lambda d: d["model"]["exploration"]["first_action"].update(v_z=0),
            "model.exploration.first_action.v_z: 'v_z' is not an action dimension",
        ),
        (
            lambda d: d["actions"]["dimensions"].pop("v_x"),
            "model.exploration.first_action.v_x: 'v_x' is not an action dimension",
        ),
        (
            lambda d: d["agents"]["agent_x"].update(model={"learning": {"update_gate": {"when": "goal > 0"}}}),
            "agents.agent_x.model.learning.update_gate: 'learning.update_gate' is run-level",
        ),
        (
            lambda d: d["model"]["learning"]["alpha_ramp"].update(keep=1.0),
            "model.learning.alpha_ramp.keep: input should be less than 1",
        ),
        (
            lambda d: d["dynamics"].update(world="pymunk"),
            "dynamics.parameters.contact_radius: 'contact_radius' is read only by the kinematic world",
        ),
    ],
)
def test_a_broken_rule_is_refused_where_it_is_written(
    tmp_path: Path, mutate: Callable[[dict[str, Any]], None], expected: str
) -> None:
    findings = _findings(tmp_path, mutate)
    assert any(expected in finding and "kicking.yaml:" in finding for finding in findings), findings


def test_a_world_the_simulator_lacks_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from drlspec.envs.simulators._pymunk_worlds import PYMUNK_MODULES

    monkeypatch.delitem(PYMUNK_MODULES, "biped_kicking")
    findings = _findings(tmp_path, lambda d: d["dynamics"].update(world="pymunk"))
    assert any("dynamics.world: the 'biped_kicking' simulator has no pymunk world" in f for f in findings), findings
