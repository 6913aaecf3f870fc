"""Publishable plots: labelled by the index and its direction, thesis value and threshold drawn, zoomed."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from drlspec import api
from drlspec.experiments.plots import Curve, index_label, learning_figure, plot_title, zoomed_limits
from drlspec.experiments.report import comparison_figure, load_summaries, report

MC3D = "specs/mountain_car_3d.yaml"
SCARA = "specs/scara_rtg.yaml"
TINY = {"runs": 2, "episodes": 3, "jobs": 1, "quiet": True}


@pytest.fixture(autouse=True)
def _private_cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def learning(start: float, end: float, episodes: int = 100) -> np.ndarray:
    """A curve rising from ``start`` towards ``end``, like a return curve of 3DMC."""
    return end + (start - end) * np.exp(-np.arange(episodes) / 8.0)


def mc3d_curves() -> list[Curve]:
    sem = np.full(100, 5.0)
    return [
        Curve("A", learning(-5000, -190), sem, runs=25, window=10, reference=-197.12),
        Curve("B", learning(-4000, -270), sem, runs=25, window=10, reference=-217.58),
    ]


def lines_by_gid(axes, gid: str) -> list:
    return [line for line in axes.get_lines() if line.get_gid() == gid]


def test_figure_labels_title_and_thesis_lines() -> None:
    curves = mc3d_curves()
    figure = learning_figure(
        curves,
        title=plot_title("3DMC", curves),
        ylabel=index_label("return", True),
        threshold=-400.0,
    )
    main, early = figure.axes
    assert figure.get_suptitle() == "3DMC — mean ± SE over 25 runs × 100 episodes"
    assert main.get_ylabel() == early.get_ylabel() == "return (higher is better)"
    assert main.get_xlabel() == "episode"
    for axes in (main, early):
        references = sorted(line.get_ydata()[0] for line in lines_by_gid(axes, "reference"))
        assert references == [-217.58, -197.12]
        assert [line.get_ydata()[0] for line in lines_by_gid(axes, "threshold")] == [-400.0]


def test_main_panel_zooms_to_the_final_window_and_early_panel_shows_the_start() -> None:
    curves = mc3d_curves()
    figure = learning_figure(curves, title="t", ylabel="return", threshold=-400.0)
    main, early = figure.axes
    low, high = main.get_ylim()
    finals = np.concatenate([c.mean[-10:] for c in curves])
    assert low <= finals.min() - 5.0 and high >= finals.max() + 5.0
    assert low >= -600.0 and high <= -150.0  # zoomed: the −5000 start is far off the main panel
    assert early.get_ylim()[0] <= -5000.0  # the early panel keeps the full scale
    assert early.get_xlim()[1] <= 25.0


def test_far_threshold_does_not_undo_the_zoom() -> None:
    curves = mc3d_curves()
    low, _ = zoomed_limits(curves, threshold=-4000.0)
    assert low > -600.0
    near_low, _ = zoomed_limits(curves, threshold=-600.0)
    assert near_low < -600.0


def test_a_converged_curve_is_not_blown_up_to_its_noise() -> None:
    flat = learning(-5000, -190) + 0.5 * np.sin(np.arange(100))
    low, high = zoomed_limits([Curve("A", flat, np.zeros(100), runs=1, window=10)])
    assert high - low >= 0.05 * (flat.max() - flat.min())
    assert high < -150.0  # widened towards the start, not into returns that cannot occur


def test_lower_is_better_label() -> None:
    assert index_label("steps", False) == "steps (lower is better)"
    assert index_label("performance", None) == "performance"


def test_agents_csv_is_tidy(tmp_path: Path) -> None:
    api.run(MC3D, ["DRL-ObsF-Ind"], out=str(tmp_path), **TINY)
    folder = tmp_path / "DRL-ObsF-Ind"
    with folder.joinpath("agents.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert list(rows[0]) == ["run", "episode", "agent", "return", "steps"]
    assert len(rows) == 2 * 3 * 2
    assert {(r["run"], r["episode"]) for r in rows} == {(str(r), str(e)) for r in (1, 2) for e in (1, 2, 3)}
    with np.load(folder / "runs" / "run_002.npz") as data:
        returns, steps = data["returns"], data["steps"]
    from generated.mountain_car_3d.schemes.drl_obsf_ind import AGENTS

    assert [r["agent"] for r in rows[:2]] == AGENTS and len(AGENTS) == 2
    second = [r for r in rows if r["run"] == "2"]
    assert [float(r["return"]) for r in second] == returns.ravel().tolist()
    assert [int(r["steps"]) for r in second] == np.repeat(steps, 2).tolist()


def test_scara_tables_and_plot_say_steps_lower_is_better(tmp_path: Path) -> None:
    (summary,) = api.run(SCARA, ["DRL-CAdec"], out=str(tmp_path), **TINY)
    folder = tmp_path / "DRL-CAdec"
    assert folder.joinpath("episodes.csv").read_text().splitlines()[0].split(",")[:3] == ["run", "episode", "steps"]
    assert summary.index_name == "steps" and summary.higher_is_better is False
    plot = tmp_path / "comparison.png"
    report([tmp_path], plot)
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_comparison_figure_names_index_direction_and_runs(tmp_path: Path) -> None:
    api.run(SCARA, ["DRL-CAdec", "DRL-CAinc"], out=str(tmp_path), **TINY)
    found = load_summaries([tmp_path])
    main, _ = comparison_figure(found).axes
    assert main.get_ylabel() == "steps (lower is better)"
    assert main.figure.get_suptitle() == "learning curves — mean ± SE over 2 runs × 3 episodes"
    assert [line.get_ydata()[0] for line in lines_by_gid(main, "threshold")] == [found[0][1].threshold]
    assert len(lines_by_gid(main, "reference")) == 2
