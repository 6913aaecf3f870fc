"""Each reproduced figure beside the original's, and whether it is inside its band.

The bands are those the issues and ``docs/code-facts.md`` §15 name (``benchmarks/compare_*.py`` print
the same comparisons): 3DMC against the original per-run curves; ball-pushing −3…+5 points of the
original learning phase; ball-dribbling ±10 % of the original runs; SCARA ±20 % of the thesis;
kicking ±8 points of the thesis. A figure without a band is *reported* (``inside is None``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from drlspec.experiments.summary import RunCrossings, Summary, final_window, first_episode, run_crossings
from drlspec.reproduce import originals


@dataclass(frozen=True)
class Check:
    """One compared figure of a scheme (or of a table, for orderings)."""

    figure: str
    ours: str
    original: str
    band: str
    inside: bool | None
    """``None``: reported, not banded."""


@dataclass(frozen=True)
class SchemeData:
    """What a band check reads of one trained scheme."""

    label: str
    summary: Summary
    matrices: dict[str, np.ndarray]
    """``episodes.csv`` columns as runs × episodes matrices; the first is the spec's index."""
    thesis: float | None

    @property
    def performance(self) -> np.ndarray:
        """The spec's performance index (runs × episodes)."""
        return next(iter(self.matrices.values()))


def _last10(per_run: np.ndarray) -> np.ndarray:
    return per_run[:, final_window(per_run.shape[1], 0.1)].mean(axis=1)


# --- 3D mountain car (Table 5.3) ----------------------------------------------------------------

THRESHOLD_3DMC = -400.0


@dataclass(frozen=True)
class Figures3dmc:
    """The figures compared for a 3DMC scheme (``benchmarks/compare_3dmc.py`` prints the same)."""

    runs: int
    median_run: float
    first_10: float
    run_level: RunCrossings
    stuck: int


def figures_3dmc(per_run: np.ndarray) -> Figures3dmc:
    """Figures of a (runs × episodes) return matrix, last 10 % as the original counted it."""
    final = _last10(per_run)
    return Figures3dmc(
        runs=per_run.shape[0],
        median_run=float(np.median(final)),
        first_10=float(per_run.mean(axis=0)[:10].mean()),
        run_level=run_crossings(per_run, THRESHOLD_3DMC, 10, higher_is_better=True),
        stuck=int((final < THRESHOLD_3DMC).sum()),
    )


def stuck_band_3dmc(label: str) -> tuple[int, int]:
    """Stuck runs per 25 allowed for a 3DMC scheme."""
    if label.startswith("CRL") or "ObsF" in label:
        return (0, 2)
    return (5, 15) if label == "DRL-ObsL-Ind" else (0, 8)


def _speed(measure: RunCrossings) -> str:
    return "—" if measure.mean is None else f"{measure.mean:.1f} ± {measure.sem or 0.0:.1f} ({measure.never} never)"


def checks_3dmc(data: SchemeData) -> list[Check]:
    """Median run, episodes 1–10, run-level learning speed and stuck runs against the original runs."""
    if data.label not in originals.FILES_3DMC:
        return []
    mine, theirs = figures_3dmc(data.performance), figures_3dmc(originals.original_3dmc(data.label))
    median_band = None if data.label == "DRL-ObsL-Ind" else 0.15
    median_inside = (
        None
        if median_band is None
        else abs(mine.median_run - theirs.median_run) <= median_band * abs(theirs.median_run)
    )
    speed_band = max(2.0, 2.5 * math.hypot(mine.run_level.sem or 0.0, theirs.run_level.sem or 0.0))
    speed_inside = (
        mine.run_level.mean is not None
        and theirs.run_level.mean is not None
        and abs(mine.run_level.mean - theirs.run_level.mean) <= speed_band
    )
    low, high = stuck_band_3dmc(data.label)
    return [
        Check(
            "median run",
            f"{mine.median_run:.1f}",
            f"{theirs.median_run:.1f}",
            "bimodal, reported" if median_band is None else "±15 %",
            median_inside,
        ),
        Check(
            "episodes 1–10",
            f"{mine.first_10:.0f}",
            f"{theirs.first_10:.0f}",
            "±8 %",
            abs(mine.first_10 - theirs.first_10) <= 0.08 * abs(theirs.first_10),
        ),
        Check(
            "runs: first MA10 ≥ −400",
            _speed(mine.run_level),
            _speed(theirs.run_level),
            f"±{speed_band:.1f}",
            speed_inside,
        ),
        Check(
            "stuck runs",
            f"{mine.stuck}/{mine.runs}",
            f"{theirs.stuck}/{theirs.runs}",
            f"{low}–{high} per 25",
            low <= round(mine.stuck * 25 / mine.runs) <= high,
        ),
    ]


# --- ball-pushing (Table 5.5) -------------------------------------------------------------------

PUSHING_LAST_BAND = (-3.0, 5.0)
PUSHING_CUMULATIVE_BAND = 3.0
PUSHING_CUMULATIVE_BANDED = ("DRL-Ind", "CRL")
PUSHING_NOT_BANDED = ("DRL-Lenient-b0.7",)
"""The β 0.7 run is the thesis figure's curve; Table 5.5's learning-phase band uses the β 0.6 run."""


def checks_pushing(data: SchemeData) -> list[Check]:
    """Learning-phase % goals (last 10 %, cumulative at the end) against the original's curves."""
    if data.label not in originals.FILES_PUSHING:
        return []
    goals = data.performance
    per_run = _last10(goals)
    sem = per_run.std(ddof=1) / math.sqrt(per_run.size) if per_run.size > 1 else 0.0
    stored = originals.original_pushing(data.label)
    curve = stored["per_episode_goal_pct_mean_over_runs"]
    theirs_last = float(curve[final_window(curve.size, 0.1)].mean())
    theirs_cumulative = float(stored["cum_goal_pct_mean"][-1])
    low, high = PUSHING_LAST_BAND
    difference = float(per_run.mean()) - theirs_last
    banded = data.label not in PUSHING_NOT_BANDED
    checks = [
        Check(
            "% goals, last 10 %",
            f"{per_run.mean():.1f} ± {sem:.1f}",
            f"{theirs_last:.1f}",
            f"{theirs_last + low:.1f}…{theirs_last + high:.1f}",
            (low <= difference <= high) if banded else None,
        ),
    ]
    cumulative = float(goals.mean())
    inside = abs(cumulative - theirs_cumulative) <= PUSHING_CUMULATIVE_BAND
    checks.append(
        Check(
            "cumulative % at the end",
            f"{cumulative:.1f}",
            f"{theirs_cumulative:.1f}",
            "±3" if data.label in PUSHING_CUMULATIVE_BANDED else "reported",
            inside if data.label in PUSHING_CUMULATIVE_BANDED else None,
        )
    )
    return checks


# --- ball-dribbling (Tables 5.7, 6.4) -----------------------------------------------------------

DRIBBLING_BANDED = {"DRL-Lenient": 17.6, "DRL-CAdec": 20.3, "DRL-Ind": 22.5}
"""Table 5.7's last-10 % fitness of the original runs, as issue 7 states them."""
DRIBBLING_ORIGINAL = {"DRL-Ind": "DRL-Ind", "DRL-CAdec": "DRL-CAdec (May 2016)", "DRL-Lenient": "DRL-Lenient"}
DRIBBLING_BAND = 0.10


def dribbling_last10(data: SchemeData) -> float:
    """Last-10 % of the across-run mean F curve (how the thesis's tables read it)."""
    curve = data.performance.mean(axis=0)
    return float(curve[final_window(curve.size, 0.1)].mean())


def checks_dribbling(data: SchemeData) -> list[Check]:
    """Last-10 % F against Table 5.7's original runs (±10 %), the others reported."""
    mine = dribbling_last10(data)
    median = float(np.median(_last10(data.performance)))
    target = DRIBBLING_BANDED.get(data.label)
    if target is None:
        return [Check("F, last 10 %", f"{mine:.1f}", "—", "reported", None)]
    stored = originals.original_dribbling(DRIBBLING_ORIGINAL[data.label])["fitness_mean"]
    theirs = float(stored[final_window(stored.size, 0.1)].mean())
    runs = originals.original_dribbling_runs(DRIBBLING_ORIGINAL[data.label])["fitness_last10"]
    return [
        Check(
            "F, last 10 %",
            f"{mine:.1f}",
            f"{theirs:.1f}",
            f"{target * (1 - DRIBBLING_BAND):.1f}…{target * (1 + DRIBBLING_BAND):.1f}",
            abs(mine - target) <= DRIBBLING_BAND * target,
        ),
        Check("median run, last 10 %", f"{median:.1f}", f"{float(np.median(runs)):.1f}", "reported", None),
    ]


# --- SCARA (Table 5.8) and kicking (Table 6.3) --------------------------------------------------

SCARA_BAND = 0.20
KICKING_BAND = 8.0
KICKING_TIME_BAND = 0.20
KICKING_TIMED = {"DRL+NeASh-SrcHQ": 775.0}


def checks_scara(data: SchemeData) -> list[Check]:
    """Final steps within ±20 % of the thesis (= the original runs)."""
    if data.thesis is None:
        return []
    mine, target = data.summary.final_mean, data.thesis
    return [
        Check(
            "steps, last 10 %",
            f"{mine:.1f} ± {data.summary.final_sem:.1f}",
            f"{target:.1f}",
            f"{target * (1 - SCARA_BAND):.1f}…{target * (1 + SCARA_BAND):.1f}",
            abs(mine - target) <= SCARA_BAND * target,
        ),
    ]


def checks_kicking(data: SchemeData) -> list[Check]:
    """Final % goals within ±8 points of the thesis; NeASh-SrcHQ's time to 40 % within ±20 % of 775."""
    checks: list[Check] = []
    if data.thesis is not None:
        mine = data.summary.final_mean
        checks.append(
            Check(
                "% goals, last 10 %",
                f"{mine:.1f} ± {data.summary.final_sem:.1f}",
                f"thesis {data.thesis:.1f}",
                f"±{KICKING_BAND:g} points",
                abs(mine - data.thesis) <= KICKING_BAND,
            )
        )
    target = KICKING_TIMED.get(data.label)
    if target is not None:
        reached = data.summary.episodes_to_threshold
        checks.append(
            Check(
                "episodes to 40 % (mean curve)",
                "never" if reached is None else str(reached),
                f"thesis {target:g}",
                "±20 %",
                reached is not None and abs(reached - target) <= KICKING_TIME_BAND * target,
            )
        )
    return checks


CHECKS: dict[str, Callable[[SchemeData], list[Check]]] = {
    "mountain_car_3d": checks_3dmc,
    "ball_pushing": checks_pushing,
    "ball_dribbling": checks_dribbling,
    "scara_rtg": checks_scara,
    "inwalk_kicking": checks_kicking,
}
"""Per problem (the spec's ``problem.name``): the figure checks of one scheme."""


def scheme_checks(problem: str, data: SchemeData) -> list[Check]:
    """The checks of one scheme of ``problem`` (none for a problem without bands)."""
    check = CHECKS.get(problem)
    return check(data) if check else []


def time_to(data: SchemeData, threshold: float | None) -> int | None:
    """First episode at which the mean curve reaches ``threshold`` (the spec's direction).

    At the spec's own threshold this is the summary's figure, which follows the spec's rule (its
    curve window, strictness and count); another level is read off the plain mean curve.
    """
    if threshold is None:
        return None
    if threshold == data.summary.threshold:
        return data.summary.episodes_to_threshold
    higher = bool(data.summary.higher_is_better if data.summary.higher_is_better is not None else True)
    return first_episode(data.performance.mean(axis=0), threshold, higher)
