"""The real case of ``drlspec tune`` (slow: a few minutes): SCARA DRL-Ind from α 0.7, ε 0.1 back to within one
standard error of the shipped parameters' 25-run performance (``benchmarks/tune_real_check.py``)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _benchmark():
    spec = importlib.util.spec_from_file_location("tune_real_check", ROOT / "benchmarks" / "tune_real_check.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules["tune_real_check"] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_tune_brings_scara_back_to_the_shipped_performance(tmp_path: Path) -> None:
    benchmark = _benchmark()
    check = benchmark.real_check("scara", tmp_path)
    assert check.passed, (check.tuned.mean, check.tuned.sem, check.shipped.mean, check.shipped.sem)
    assert check.needed is not None and check.needed <= check.evaluations <= benchmark.CASES["scara"].budget
    poor = (tmp_path / "TUNE.md").read_text(encoding="utf-8").splitlines()[2]
    assert poor.startswith("- start alpha=0.7,epsilon=0.1:")
    assert float(poor.split(": ")[1].split(" ")[0]) > check.shipped.mean + 3 * check.shipped.sem  # the start is poor
