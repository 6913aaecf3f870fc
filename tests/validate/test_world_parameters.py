"""Parameters only the kinematic world reads are refused for the pymunk world, where they would be ignored."""

from __future__ import annotations

import re
from pathlib import Path

from drlspec import api

ROOT = Path(__file__).resolve().parents[2]


def _pushing(tmp_path: Path, world: str, *, keep_contact: bool) -> list[str]:
    text = (ROOT / "specs" / "ball_pushing.yaml").read_text(encoding="utf-8")
    text = text.replace(
        "  name: differential_robot_pushing\n", f"  name: differential_robot_pushing\n  world: {world}\n", 1
    )
    if not keep_contact:
        text = re.sub(r"\n    contact_(radius|angle): [^\n]*", "", text)
    path = tmp_path / "pushing.yaml"
    path.write_text(text, encoding="utf-8")
    return [f.format() for f in api.validate(str(path)) if f.rule == "simulator-parameters-world"]


def test_contact_parameters_given_for_pymunk_are_refused_where_they_are_written(tmp_path: Path) -> None:
    found = _pushing(tmp_path, "pymunk", keep_contact=True)
    assert sorted(line.split(": ")[1] for line in found) == [
        "dynamics.parameters.contact_angle",
        "dynamics.parameters.contact_radius",
    ]
    assert all(re.match(r".*pushing\.yaml:\d+:\d+: ", line) for line in found)
    assert "the pymunk world contacts by collision" in found[0]


def test_the_kinematic_world_and_pymunk_defaults_are_accepted(tmp_path: Path) -> None:
    assert _pushing(tmp_path, "kinematic", keep_contact=True) == []
    assert _pushing(tmp_path, "pymunk", keep_contact=False) == []
