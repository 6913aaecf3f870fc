"""The band checks of ``drlspec reproduce``: the original runs pass their own bands, shifted results do not,
and the 3DMC verdicts agree with ``benchmarks/compare_3dmc.py`` figure by figure."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.experiments.summary import summarize
from drlspec.reproduce import bands, originals
from drlspec.reproduce.orderings import table_5_2, table_5_7

ROOT = Path(__file__).resolve().parents[2]


def _data(label: str, performance: np.ndarray, thesis: float | None = None, **columns: np.ndarray) -> bands.SchemeData:
    summary = summarize(label, performance, fraction=0.1, threshold=None, higher_is_better=True, wall_time_s=1.0)
    return bands.SchemeData(label, summary, {"index": performance, **columns}, thesis)


def _compare_3dmc():
    spec = importlib.util.spec_from_file_location("compare_3dmc", ROOT / "benchmarks" / "compare_3dmc.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules["compare_3dmc"] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("label", list(originals.FILES_3DMC))
def test_original_3dmc_runs_are_inside_their_own_bands(label: str) -> None:
    checks = bands.checks_3dmc(_data(label, originals.original_3dmc(label)))
    assert [c.figure for c in checks if c.inside is False] == []


@pytest.mark.parametrize("label", ["CRL-5a", "DRL-ObsF-Ind", "DRL-ObsL-Ind", "DRL-ObsL-CAdec"])
@pytest.mark.parametrize("shift", [0.0, 0.12, 0.3])
def test_3dmc_verdicts_agree_with_the_benchmark_script(label: str, shift: float) -> None:
    compare = _compare_3dmc()
    ours = originals.original_3dmc(label) * (1 + shift)
    failed = compare.check(label, compare.figures(ours), compare.figures(compare.original(label)))
    checks = bands.checks_3dmc(_data(label, ours))
    names = {
        "median run": "median",
        "episodes 1–10": "ep1-10",
        "runs: first MA10 ≥ −400": "runs MA10>-400",
        "stuck runs": "stuck",
    }
    assert sorted(names[c.figure] for c in checks if c.inside is False) == sorted(failed)
    if shift == 0.3:
        assert failed  # the comparison can fail


def _pushing_goals(label: str, offset: float) -> np.ndarray:
    curve = originals.original_pushing(label)["per_episode_goal_pct_mean_over_runs"]
    return np.tile(curve + offset, (25, 1))


@pytest.mark.parametrize(("offset", "inside"), [(0.0, True), (4.0, True), (-2.5, True), (6.0, False), (-4.0, False)])
def test_pushing_band_is_minus_three_to_plus_five_points(offset: float, inside: bool) -> None:
    checks = bands.checks_pushing(_data("DRL-CAdec", _pushing_goals("DRL-CAdec", offset)))
    assert checks[0].inside is inside
    assert checks[1].inside is None  # the cumulative figure is banded for DRL-Ind and CRL only


def test_pushing_cumulative_band_and_the_unbanded_lenient_run() -> None:
    assert bands.checks_pushing(_data("DRL-Ind", _pushing_goals("DRL-Ind", 3.5)))[1].inside is False
    assert all(c.inside is None for c in bands.checks_pushing(_data("DRL-Lenient-b0.7", _pushing_goals("CRL", 20))))


@pytest.mark.parametrize(("factor", "inside"), [(1.0, True), (1.09, True), (0.92, True), (1.12, False), (0.85, False)])
def test_dribbling_band_is_ten_percent_of_the_original(factor: float, inside: bool) -> None:
    fitness = np.full((25, 2000), 17.6 * factor)
    checks = bands.checks_dribbling(_data("DRL-Lenient", fitness))
    assert checks[0].inside is inside
    assert bands.checks_dribbling(_data("DRL-CAinc", fitness))[0].inside is None


def test_dribbling_ordering_and_transfer_below_independent() -> None:
    schemes = {
        label: _data(label, np.full((3, 200), value))
        for label, value in [("DRL-Lenient", 17.0), ("DRL-CAdec", 20.0), ("DRL-Ind", 22.0), ("DRL+Transfer", 23.0)]
    }
    checks = table_5_7(schemes, 35.0)
    assert [c.inside for c in checks] == [True, False]


@pytest.mark.parametrize(("factor", "inside"), [(1.0, True), (1.19, True), (0.81, True), (1.25, False)])
def test_scara_band_is_twenty_percent_of_the_thesis(factor: float, inside: bool) -> None:
    data = _data("DRL-Ind", np.full((25, 100), 184.77 * factor), thesis=184.77)
    assert bands.checks_scara(data)[0].inside is inside


@pytest.mark.parametrize(("value", "inside"), [(40.16, True), (47.0, True), (32.5, True), (48.5, False)])
def test_kicking_band_is_eight_points(value: float, inside: bool) -> None:
    assert bands.checks_kicking(_data("DRL-Ind", np.full((4, 100), value), thesis=40.16))[0].inside is inside


def test_table_5_2_memory_is_exact() -> None:
    drl = _data("DRL-ObsF-Ind", np.zeros((2, 10)), thesis=17496)
    crl = _data("CRL-9a", np.zeros((2, 10)), thesis=26244)
    drl = bands.SchemeData(drl.label, _with_cells(drl, 17496, 1.0), drl.matrices, drl.thesis)
    crl = bands.SchemeData(crl.label, _with_cells(crl, 26000, 2.0), crl.matrices, crl.thesis)
    checks = table_5_2({"DRL-ObsF-Ind": drl, "CRL-9a": crl}, None)
    assert [c.inside for c in checks] == [True, False, True]


def _with_cells(data: bands.SchemeData, cells: int, seconds: float):
    from dataclasses import replace

    return replace(data.summary, memory_cells=cells, wall_time_s=seconds)
