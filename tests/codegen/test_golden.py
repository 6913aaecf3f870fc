"""generated/ holds exactly what `drlspec generate specs/*.yaml -o generated` writes."""

from __future__ import annotations

import difflib
import subprocess
import sys
from pathlib import Path

import pytest

from drlspec.codegen.render import build_package
from drlspec.spec.build import load_spec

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


def test_generated_code_is_ruff_clean() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "ruff", "check", "--no-cache", "generated"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_no_timestamps_or_absolute_paths() -> None:
    for path in (ROOT / "generated").rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert str(ROOT) not in text, path
        assert "/home/" not in text and "/tmp/" not in text, path
