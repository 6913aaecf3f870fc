"""Side by side: drlspec's 3D mountain car results against the original experiments.

Usage (after ``drlspec run specs/mountain_car_3d.yaml --all``)::

    python benchmarks/compare_3dmc.py [results/mountain_car_3d]

For every scheme it prints the median run, the mean of episodes 1–10, the first episode
whose mean exceeds −400, and the number of stuck runs, for drlspec and for the original
per-run curves (``benchmarks/reference/3dmc``, extracted from the thesis repository), and
whether each figure lands inside the agreed bands. Every run counts on both sides.
Exit status 1 if any figure is outside its band.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REFERENCE = Path(__file__).resolve().parent / "reference" / "3dmc"
ORIGINAL = {
    "CRL-5a": "3dmc_CRL_5actions",
    "CRL-9a": "3dmc_CRL_9actions",
    "DRL-ObsF-Ind": "3dmc_DRL-Ind_jointState",
    "DRL-ObsF-CAdec": "3dmc_DRL-CAdec_jointState",
    "DRL-ObsF-CAinc": "3dmc_DRL-CAinc_jointState",
    "DRL-ObsF-Lenient": "3dmc_DRL-Lenient_jointState",
    "DRL-ObsL-Ind": "3dmc_DRL-Ind_indivState",
    "DRL-ObsL-CAdec": "3dmc_DRL-CAdec_indivState",
    "DRL-ObsL-CAinc": "3dmc_DRL-CAinc_indivState",
    "DRL-ObsL-Lenient": "3dmc_DRL-Lenient_indivState",
}
THRESHOLD = -400.0


@dataclass(frozen=True)
class Figures:
    """The compared figures of one scheme (per 25 runs for the stuck count)."""

    runs: int
    median_run: float
    first_10: float
    first_above: int | None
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
        stuck=int((final < THRESHOLD).sum()),
    )


def original(label: str) -> np.ndarray:
    """The original per-run returns (runs × episodes)."""
    path = REFERENCE / f"{ORIGINAL[label]}.csv"
    header = path.read_text(encoding="utf-8").splitlines()[0].split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    columns = [i for i, name in enumerate(header) if name.startswith("run")]
    return data[:, columns].T


def ours(results: Path, label: str) -> np.ndarray:
    """drlspec's per-run performance from ``episodes.csv`` (runs × episodes)."""
    data = np.loadtxt(results / label / "episodes.csv", delimiter=",", skiprows=1)
    runs, episodes = int(data[:, 0].max()), int(data[:, 1].max())
    matrix = np.empty((runs, episodes))
    matrix[data[:, 0].astype(int) - 1, data[:, 1].astype(int) - 1] = data[:, 2]
    return matrix


def bands(label: str) -> dict[str, object]:
    """The agreed bands (thesis-code-facts §15) for one scheme."""
    family = "CRL" if label.startswith("CRL") else "ObsF" if "ObsF" in label else "ObsL"
    stuck = {"CRL": (0, 2), "ObsF": (0, 2)}.get(family, (5, 15) if label == "DRL-ObsL-Ind" else (0, 8))
    return {
        "median": None if label == "DRL-ObsL-Ind" else 0.15,
        "first_10": 0.08,
        "first_above": {"CRL": 12, "ObsF": 8, "ObsL": 2}[family],
        "stuck": stuck,
    }


def check(label: str, mine: Figures, theirs: Figures) -> list[str]:
    """The names of the figures outside their band."""
    band = bands(label)
    failed = []
    median = band["median"]
    if isinstance(median, float) and abs(mine.median_run - theirs.median_run) > median * abs(theirs.median_run):
        failed.append("median")
    if abs(mine.first_10 - theirs.first_10) > 0.08 * abs(theirs.first_10):
        failed.append("ep1-10")
    if (
        mine.first_above is None
        or theirs.first_above is None
        or abs(mine.first_above - theirs.first_above) > int(band["first_above"])
    ):
        failed.append("first>-400")
    low, high = band["stuck"]  # type: ignore[misc]
    if not low <= round(mine.stuck * 25 / mine.runs) <= high:
        failed.append("stuck")
    return failed


def main(results: Path) -> int:
    """Print the comparison table; 1 if a figure is outside its band."""
    print("| scheme | median run (ours / orig.) | ep. 1–10 | first > −400 | stuck (ours / orig.) | in bands |")
    print("|---|---|---|---|---|---|")
    outside = 0
    first_above = {}
    for label in ORIGINAL:
        if not (results / label / "episodes.csv").exists():
            print(f"| {label} | (no results) | | | | |")
            continue
        mine, theirs = figures(ours(results, label)), figures(original(label))
        first_above[label] = mine.first_above
        failed = check(label, mine, theirs)
        outside += bool(failed)
        print(
            f"| {label} | {mine.median_run:.1f} / {theirs.median_run:.1f} | {mine.first_10:.0f} / "
            f"{theirs.first_10:.0f} | {mine.first_above} / {theirs.first_above} | "
            f"{mine.stuck}/{mine.runs} / {theirs.stuck}/{theirs.runs} | {'yes' if not failed else ', '.join(failed)} |"
        )
    drl, crl = first_above.get("DRL-ObsF-Ind"), first_above.get("CRL-9a")
    if drl is not None and crl is not None:
        print(f"\nDRL-ObsF-Ind first exceeds −400 at episode {drl}, CRL-9a at {crl} ({crl / drl:.1f}× later).")
    table_5_2(results)
    return 1 if outside else 0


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
