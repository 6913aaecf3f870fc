"""Side by side: drlspec's 3D mountain car results against the original experiments.

Usage (after ``drlspec run specs/mountain_car_3d.yaml --all``)::

    python benchmarks/compare_3dmc.py [results/mountain_car_3d]

For every scheme it prints the median run, the mean of episodes 1–10, the first episode
whose mean curve exceeds −400, the run-level learning speed (each run's first episode whose
10-episode moving average reaches −400 — ≥, as ``drlspec.experiments.summary.run_crossings``
defines it —: mean ± SE over runs, and the runs that never did),
and the number of stuck runs, for drlspec and for the original per-run curves (reached
through ``reference_data.py``), and whether each figure lands inside the agreed bands.
Every run counts on both sides. Exit status 1 if any figure is outside its band.

The learning speed is banded run by run, not on the mean curve: the mean curve's first
episode above −400 is mostly noise (CRL-5a's original curve touches −400 at episode 61 and
falls back until 80; faithful 25-run batches put it anywhere in 55–88), so it is reported
but not banded. The run-level band is max(2, 2.5·√(SE_ours² + SE_orig²)) episodes.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drlspec.experiments.summary import RunCrossings, run_crossings

sys.path.insert(0, str(Path(__file__).resolve().parent))
from episode_tables import episode_matrices
from reference_data import FILES_3DMC, original_3dmc

ORIGINAL = FILES_3DMC
THRESHOLD = -400.0
WINDOW = 10
"""Episodes in the moving average of the run-level learning speed."""


@dataclass(frozen=True)
class Figures:
    """The compared figures of one scheme (per 25 runs for the stuck count)."""

    runs: int
    median_run: float
    first_10: float
    first_above: int | None
    run_level: RunCrossings
    stuck: int


def figures(per_run: np.ndarray) -> Figures:
    """Figures of a (runs × episodes) return matrix, last 10 % as the original counted it."""
    runs, episodes = per_run.shape
    start = math.ceil(round(0.9 * episodes, 9)) - 1
    final = per_run[:, start:].mean(axis=1)
    curve = per_run.mean(axis=0)
    above = np.flatnonzero(curve > THRESHOLD)
    return Figures(
        runs=runs,
        median_run=float(np.median(final)),
        first_10=float(curve[:10].mean()),
        first_above=int(above[0]) + 1 if above.size else None,
        run_level=run_level(per_run),
        stuck=int((final < THRESHOLD).sum()),
    )


def run_level(per_run: np.ndarray) -> RunCrossings:
    """Each run's first episode whose 10-episode moving average reaches −400, over the runs."""
    return run_crossings(per_run, THRESHOLD, WINDOW, higher_is_better=True)


def run_level_band(mine: RunCrossings, theirs: RunCrossings) -> float:
    """Allowed difference of the two means: max(2, 2.5 combined standard errors) episodes."""
    return max(2.0, 2.5 * math.hypot(mine.sem or 0.0, theirs.sem or 0.0))


def run_level_within_band(mine: RunCrossings, theirs: RunCrossings) -> bool:
    """True if both sides' run-level means exist and differ by at most :func:`run_level_band`."""
    if mine.mean is None or theirs.mean is None:
        return False
    return abs(mine.mean - theirs.mean) <= run_level_band(mine, theirs)


def original(label: str) -> np.ndarray:
    """The original per-run returns (runs × episodes)."""
    return original_3dmc(label)


def ours(results: Path, label: str) -> np.ndarray:
    """drlspec's per-run performance from ``episodes.csv`` (runs × episodes)."""
    matrices = episode_matrices(results, label)
    if matrices is None:
        raise FileNotFoundError(results / label / "episodes.csv")
    return next(iter(matrices.values()))


def bands(label: str) -> dict[str, object]:
    """The agreed bands (docs/code-facts.md §15) for one scheme."""
    family = "CRL" if label.startswith("CRL") else "ObsF" if "ObsF" in label else "ObsL"
    stuck = {"CRL": (0, 2), "ObsF": (0, 2)}.get(family, (5, 15) if label == "DRL-ObsL-Ind" else (0, 8))
    return {"median": None if label == "DRL-ObsL-Ind" else 0.15, "first_10": 0.08, "stuck": stuck}


def check(label: str, mine: Figures, theirs: Figures) -> list[str]:
    """The names of the figures outside their band."""
    band = bands(label)
    failed = []
    median = band["median"]
    if isinstance(median, float) and abs(mine.median_run - theirs.median_run) > median * abs(theirs.median_run):
        failed.append("median")
    if abs(mine.first_10 - theirs.first_10) > 0.08 * abs(theirs.first_10):
        failed.append("ep1-10")
    if not run_level_within_band(mine.run_level, theirs.run_level):
        failed.append("runs MA10>-400")
    low, high = band["stuck"]  # type: ignore[misc]
    if not low <= round(mine.stuck * 25 / mine.runs) <= high:
        failed.append("stuck")
    return failed


def main(results: Path) -> int:
    """Print the comparison table; 1 if a figure is outside its band."""
    print(
        "| scheme | median run (ours / orig.) | ep. 1–10 | first > −400 (curve) "
        "| runs: MA10 > −400, mean ± SE (never) ours / orig. [band] | stuck (ours / orig.) | in bands |"
    )
    print("|---|---|---|---|---|---|---|")
    outside = 0
    first_above = {}
    for label in ORIGINAL:
        if not (results / label / "episodes.csv").exists():
            print(f"| {label} | (no results) | | | | | |")
            continue
        mine, theirs = figures(ours(results, label)), figures(original(label))
        first_above[label] = mine.first_above
        failed = check(label, mine, theirs)
        outside += bool(failed)
        print(
            f"| {label} | {mine.median_run:.1f} / {theirs.median_run:.1f} | {mine.first_10:.0f} / "
            f"{theirs.first_10:.0f} | {mine.first_above} / {theirs.first_above} | "
            f"{_run_level_text(mine.run_level)} / {_run_level_text(theirs.run_level)} "
            f"[±{run_level_band(mine.run_level, theirs.run_level):.1f}] | "
            f"{mine.stuck}/{mine.runs} / {theirs.stuck}/{theirs.runs} | {'yes' if not failed else ', '.join(failed)} |"
        )
    drl, crl = first_above.get("DRL-ObsF-Ind"), first_above.get("CRL-9a")
    if drl is not None and crl is not None:
        print(f"\nDRL-ObsF-Ind first exceeds −400 at episode {drl}, CRL-9a at {crl} ({crl / drl:.1f}× later).")
    table_5_2(results)
    return 1 if outside else 0


def _run_level_text(measure: RunCrossings) -> str:
    if measure.mean is None:
        return f"— ({measure.never})"
    return f"{measure.mean:.1f} ± {measure.sem or 0.0:.1f} ({measure.never})"


def table_5_2(results: Path) -> None:
    """Memory cells and learning time of DRL-ObsF-Ind against CRL-9a (thesis Table 5.2)."""
    found = {}
    for label in ("DRL-ObsF-Ind", "CRL-9a"):
        path = results / label / "summary.json"
        if path.exists():
            found[label] = json.loads(path.read_text(encoding="utf-8"))
    if len(found) < 2:
        return
    drl, crl = found["DRL-ObsF-Ind"], found["CRL-9a"]
    print("\n| Table 5.2 | memory cells (ours / thesis) | learning time, all runs |")
    print("|---|---|---|")
    print(f"| DRL-ObsF-Ind | {drl['memory_cells']:,} / 17,496 | {drl['wall_time_s']:.1f} s |")
    print(f"| CRL-9a | {crl['memory_cells']:,} / 26,244 | {crl['wall_time_s']:.1f} s |")
    ratio = crl["wall_time_s"] / drl["wall_time_s"]
    print(f"\nCRL-9a / DRL-ObsF-Ind learning time: {ratio:.2f} (thesis: 0.97 h / 0.62 h = 1.56).")


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("results/mountain_car_3d")))
