"""Slow: 8-run batches of 3DMC DRL-ObsF-Ind and CRL-9a against the original results.

Loose bands for 8 runs (docs/code-facts.md §15 gives the 25-run bands ±15 % median, ±8 %
episodes 1–10); the learning speed is compared run by run (first episode whose 10-episode
moving average exceeds −400), banded by the two sides' standard errors.
Run with ``pytest -m slow tests/runtime``.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.runtime.api import final_window, run_many

from .reference_configs import schemes_3dmc as schemes

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow


def _benchmark_module(name: str):
    path = ROOT / "benchmarks" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("label", ["DRL-ObsF-Ind", "CRL-9a"])
def test_eight_runs_match_original(label):
    reference = _benchmark_module("reference_data")
    compare = _benchmark_module("compare_3dmc")
    res = run_many(schemes.env_for(label), schemes.scheme(label), 300, 8, seed=11, label=label, processes=2)
    per_run = np.stack([r.performance for r in res])
    final = per_run[:, final_window(300)].mean(axis=1)
    original = reference.original_3dmc(label)
    median = float(np.median(final))
    assert abs(median / reference.MEDIANS_3DMC[label] - 1) < 0.15, median
    assert int((final < -1000).sum()) <= 1
    first10, ref10 = per_run[:, :10].mean(), original[:, :10].mean()
    assert abs(first10 / ref10 - 1) < 0.10, (first10, ref10)
    ours, theirs = compare.run_level(per_run), compare.run_level(original)
    assert compare.run_level_within_band(ours, theirs), (ours, theirs)
