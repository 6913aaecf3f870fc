"""Slow: 8-run batches of 3DMC DRL-ObsF-Ind and CRL-9a against the original results.

Loose bands for 8 runs (facts §15 gives the 25-run bands ±15 % median, ±8 % episodes 1–10).
Run with ``pytest -m slow tests/runtime``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from drlspec.runtime import _testing_schemes as schemes
from drlspec.runtime.api import final_window, run_many

REF_DIR = Path(__file__).resolve().parents[2] / "benchmarks" / "reference" / "3dmc"
pytestmark = pytest.mark.slow


def _ref_curve(label: str) -> np.ndarray:
    data = np.genfromtxt(REF_DIR / schemes.REF_FILES[label], delimiter=",", names=True)
    return np.asarray(data["mean"])


def _first_above(curve: np.ndarray, level: float = -400.0) -> int:
    return int(np.nonzero(curve > level)[0][0]) + 1


@pytest.mark.parametrize(("label", "ep_tol"), [("DRL-ObsF-Ind", 8), ("CRL-9a", 20)])
def test_eight_runs_match_original(label, ep_tol):
    if not REF_DIR.exists():
        pytest.skip("reference results not available")
    res = run_many(schemes.env_for(label), schemes.scheme(label), 300, 8, seed=11,
                   processes=2)
    curves = np.stack([r.performance for r in res], axis=1)
    final = curves[final_window(300)].mean(axis=0)
    ref = _ref_curve(label)
    median = float(np.median(final))
    assert abs(median / schemes.ORIGINAL_MEDIANS[label] - 1) < 0.15, median
    assert int((final < -1000).sum()) <= 1
    first10, ref10 = curves[:10].mean(), ref[:10].mean()
    assert abs(first10 / ref10 - 1) < 0.10, (first10, ref10)
    ours_ep, ref_ep = _first_above(curves.mean(axis=1)), _first_above(ref)
    assert abs(ours_ep - ref_ep) <= ep_tol, (ours_ep, ref_ep)
