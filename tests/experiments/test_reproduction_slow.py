"""The full 3D mountain car reproduction against the original runs (slow: about a minute).

Run with ``python3 -m pytest -m slow``. The bands are those of README "The 3D mountain car,
reproduced" as ``benchmarks/compare_3dmc.py`` checks them; the learning speed is banded run by
run (each run's first episode whose 10-episode moving average exceeds −400), not by the mean
curve's noisy first episode above −400.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

from drlspec import api

ROOT = Path(__file__).resolve().parents[2]


def _compare_module():
    spec = importlib.util.spec_from_file_location("compare_3dmc", ROOT / "benchmarks" / "compare_3dmc.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules["compare_3dmc"] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_table_5_3_within_bands(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path / "cache"))
    api.run("specs/mountain_car_3d.yaml", jobs=2, out=str(tmp_path / "results"), quiet=True)
    compare = _compare_module()
    first_above = {}
    for label in compare.ORIGINAL:
        mine = compare.figures(compare.ours(tmp_path / "results", label))
        theirs = compare.figures(compare.original(label))
        failed = compare.check(label, mine, theirs)
        assert failed == [], (label, mine, theirs)
        first_above[label] = mine.first_above
    assert first_above["CRL-9a"] >= 3 * first_above["DRL-ObsF-Ind"]
