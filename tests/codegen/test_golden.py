"""generated/ holds exactly what `drlspec generate specs/*.yaml -o generated` writes."""

from __future__ import annotations

import difflib
import re
import subprocess
import sys
from pathlib import Path

import pytest

from drlspec.codegen.render import build_package, write_package
from drlspec.spec.build import load_spec, load_spec_text

ROOT = Path(__file__).resolve().parents[2]
SPECS = sorted(f"specs/{p.name}" for p in (ROOT / "specs").glob("*.yaml"))
REFRESH = "drlspec generate specs/*.yaml -o generated"


@pytest.mark.parametrize("spec", SPECS)
def test_generated_folder_is_up_to_date(spec: str) -> None:
    package = build_package(load_spec(spec))
    folder = ROOT / "generated" / package.name
    on_disk = {
        str(p.relative_to(folder)): p.read_text(encoding="utf-8")
        for p in folder.rglob("*")
        if p.is_file() and "__pycache__" not in p.parts
    }
    problems = []
    for name in sorted(set(on_disk) | set(package.files)):
        expected, actual = package.files.get(name), on_disk.get(name)
        if expected != actual:
            diff = difflib.unified_diff(
                (actual or "").splitlines(),
                (expected or "").splitlines(),
                f"generated/{package.name}/{name}",
                "expected",
                lineterm="",
                n=1,
            )
            problems.append("\n".join(list(diff)[:40]))
    assert not problems, "generated/ is stale; refresh it with `" + REFRESH + "`\n" + "\n".join(problems)


def test_generation_is_deterministic() -> None:
    first = build_package(load_spec("specs/mountain_car_3d.yaml")).files
    second = build_package(load_spec("specs/mountain_car_3d.yaml")).files
    assert first == second


def _ruff(*args: str, folder: Path = ROOT / "generated") -> subprocess.CompletedProcess[str]:
    """ruff (a test dependency only) over a folder of generated code, with generated/ruff.toml's rules."""
    command = [sys.executable, "-m", "ruff", *args, "--no-cache", "--config", str(ROOT / "generated" / "ruff.toml")]
    return subprocess.run([*command, "."], cwd=folder, capture_output=True, text=True, check=False)


def test_generated_code_is_ruff_clean() -> None:
    result = _ruff("check")
    assert result.returncode == 0, result.stdout + result.stderr


def test_generated_code_is_ruff_formatted() -> None:
    """The generator lays code out as `ruff format` does, so formatting it changes nothing."""
    result = _ruff("format", "--check", "--diff")
    assert result.returncode == 0, result.stdout[:4000] + result.stderr


def test_no_timestamps_or_absolute_paths() -> None:
    for path in (ROOT / "generated").rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert str(ROOT) not in text, path
        assert "/home/" not in text and "/tmp/" not in text, path


def test_a_shared_reward_is_computed_once() -> None:
    """SCARA's four agents share rewards.global: one expression, assigned to each learner's slot."""
    files = build_package(load_spec("specs/scara_rtg.yaml")).files
    for name in ("env.py", "schemes/drl_ind.py"):
        text = files[name]
        rewards = text[text.index("def dimension_rewards" if name == "env.py" else "def rewards") :]
        assert rewards.count("100000000.0 /") == 1, name
        assert all(f"    r[{i}] = reward\n" in rewards for i in range(4)), name
    individual = build_package(load_spec("specs/mountain_car_3d.yaml")).files["schemes/drl_obsl_ind.py"]
    assert "reward = " not in individual and "r[0] = 0.0 if x >= goal_position else -1.0" in individual


LONG_NAMES = {
    "x_dot": "horizontal_velocity_of_the_car",
    "y_dot": "vertical_velocity_of_the_car",
    "x": "horizontal_position_of_the_car",
    "y": "vertical_position_of_the_car",
    "goal_position": "position_of_the_goal_on_each_axis",
}


def test_code_for_long_names_is_still_ruff_formatted_and_clean(tmp_path: Path) -> None:
    """Not only the shipped specs: long names force every statement and docstring to wrap."""
    text = (ROOT / "specs" / "mountain_car_3d.yaml").read_text(encoding="utf-8")
    text = text.replace(
        "  max_steps: 5000\n", "  max_steps: 5000\n  accept_reset: x <= goal_position and y <= goal_position\n"
    )
    for short, long in LONG_NAMES.items():
        text = re.sub(rf"\b{short}\b", long, text)
    package = build_package(load_spec_text(text, "long_names.yaml"))
    write_package(package, tmp_path)
    env = package.files["env.py"]
    assert max(len(line) for line in env.splitlines()) > 100 and "for _attempt in range(" in env
    for args in (("format", "--check", "--diff"), ("check",)):
        result = _ruff(*args, folder=tmp_path)
        assert result.returncode == 0, result.stdout[:4000] + result.stderr
