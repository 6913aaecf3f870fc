"""drlspec.resolved sits below validate, codegen and teach, and answers their shared questions."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.envs.kinematics import evaluate_tool
from drlspec.resolved import ResolvedSpec, variable_ranges
from drlspec.resolved.ranges import tool_ranges
from drlspec.spec.build import load_spec
from drlspec.spec.problem import KinematicChainDynamics
from drlspec.validate import core as validate_core

ROOT = Path(__file__).resolve().parents[2]
LAYER = ROOT / "drlspec" / "resolved"
ABOVE = ("drlspec.validate", "drlspec.codegen", "drlspec.teach", "drlspec.experiments", "drlspec.api")


def _imports(path: Path) -> set[str]:
    """Absolute names of every module ``path`` imports (relative imports resolved)."""
    package = "drlspec.resolved"
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level else ""
            found.add(".".join(part for part in (base, node.module or "") if part))
    return found


def test_the_layer_imports_nothing_above_it() -> None:
    modules = sorted(LAYER.glob("*.py"))
    assert len(modules) >= 4
    offending = {
        path.name: sorted(name for name in _imports(path) if name.startswith(ABOVE))
        for path in modules
        if any(name.startswith(ABOVE) for name in _imports(path))
    }
    assert not offending, offending


PROBE = """
import sys, types
package = types.ModuleType("drlspec")  # skip drlspec/__init__.py, which imports the public API
package.__path__ = [{folder!r}]
sys.modules["drlspec"] = package
import drlspec.resolved
print(sorted(m for m in sys.modules if m.startswith({above!r})))
"""


def test_importing_the_layer_loads_nothing_above_it() -> None:
    probe = PROBE.format(folder=str(ROOT / "drlspec"), above=ABOVE)
    result = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True, cwd=ROOT)
    assert result.stdout.strip() == "[]", result.stdout


def test_the_import_check_sees_relative_and_absolute_imports(tmp_path: Path) -> None:
    module = tmp_path / "probe.py"
    module.write_text("from ..validate import check\nimport drlspec.codegen.render\nfrom .graph import names_in\n")
    assert _imports(module) == {"drlspec.validate", "drlspec.codegen.render", "drlspec.resolved.graph"}


def test_validation_reads_the_resolved_view() -> None:
    assert not hasattr(validate_core, "Context")
    view = ResolvedSpec(load_spec("specs/mountain_car_3d.yaml", "DRL-ObsL-Ind"))
    assert view.owner_of("fx") == "agent_x"
    assert view.state_of("agent_x") == ["x", "x_dot"]
    assert view.reward_of("agent_y")[0] == ("rewards", "individual", "agent_y")


def test_reward_visibility_splits_unseen_names_by_influence() -> None:
    car = ResolvedSpec(load_spec("specs/mountain_car_3d.yaml", "DRL-ObsL-Ind"))
    assert car.unseen("agent_x", ["x", "y"]) == ([], ["y"])  # fx reaches y through the force rescaling
    arm = ResolvedSpec(load_spec("specs/scara_rtg.yaml"))
    assert arm.unseen("agent_3", ["t1", "tool_x", "d4"], state=["sign_z"]) == (["t1", "tool_x"], [])
    assert arm.unseen("agent_1", ["t1", "tool_x"], state=["sign_z"]) == ([], ["t1", "tool_x"])
    assert arm.unseen("agent_3", ["tool_x"], state=["t1", "t2"]) == ([], [])  # computed from what it sees


def test_tool_ranges_enclose_every_reachable_position() -> None:
    spec = load_spec("specs/scara_rtg.yaml").spec
    chain = spec.dynamics
    assert isinstance(chain, KinematicChainDynamics)
    ranges = variable_ranges(spec)
    bounds = np.array([ranges[name] for name in chain.tool])
    assert np.all(np.isfinite(bounds))
    assert bounds[2].tolist() == [2.0, 4.0]  # z = 4 − d4 with d4 in [0, 2]
    rng = np.random.default_rng(0)
    joints = ("t1", "t2", "t3", "d4")
    lows, highs = (np.array([spec.state[j].range[i] for j in joints]) for i in (0, 1))
    tools = np.array([evaluate_tool(chain, rng.uniform(lows, highs)) for _ in range(300)])
    assert np.all(tools >= bounds[:, 0] - 1e-9) and np.all(tools <= bounds[:, 1] + 1e-9)
    assert np.max(np.abs(tools[:, 0])) > 0.9 * 40  # the x bound is not loose by much


def test_tool_ranges_follow_restricted_joint_ranges() -> None:
    """A planar two-link arm whose base joint only sweeps a quarter turn stays in that quadrant."""
    chain = KinematicChainDynamics.model_validate(
        {
            "kind": "kinematic_chain",
            "joints": [
                {"variable": "q1", "type": "revolute", "a": 1.0},
                {"variable": "q2", "type": "revolute", "a": 1.0},
            ],
            "actuation": {"q1": "u1", "q2": "u2"},
            "tool": ["px", "py", "pz"],
        }
    )
    ranges = tool_ranges(chain, {"q1": (0.0, np.pi / 2), "q2": (0.0, 0.0)})
    assert ranges["px"] == pytest.approx((0.0, 2.0)) and ranges["py"] == pytest.approx((0.0, 2.0))
    assert ranges["pz"] == (0.0, 0.0)
    rng = np.random.default_rng(1)
    wide = tool_ranges(chain, {"q1": (-1.0, 2.5), "q2": (-0.5, 0.5)})
    for q in rng.uniform([-1.0, -0.5], [2.5, 0.5], size=(500, 2)):
        x, y, _ = evaluate_tool(chain, q)
        assert wide["px"][0] - 1e-9 <= x <= wide["px"][1] + 1e-9
        assert wide["py"][0] - 1e-9 <= y <= wide["py"][1] + 1e-9
