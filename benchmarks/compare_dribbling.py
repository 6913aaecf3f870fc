"""Side by side: drlspec's ball-dribbling runs against the original runs (thesis §5.4, Table 5.7).

Usage (after ``drlspec run specs/dribbling.yaml --all``)::

    python benchmarks/compare_dribbling.py [results/ball_dribbling]

Per scheme: the fitness F = (100 − %SFmax + %TFS)/2 (lower is better), %SFmax and %TFS over the
last 10 % of the episodes of the across-run mean curve (how the thesis's tables read them,
docs/code-facts.md §6.5) and F over the last 30 % (the spec's ``final_window``, the stored
``performance`` value), the median run, and the first episode at which the mean F curve falls
below 27 (the original's time-to-threshold level thT) and below 35 (the spec's threshold);
ours beside the original's; then F in 200-episode blocks. Every run counts on both sides.

Bands (issue 7): last-10 % F within ±10 % of Lenient 17.6, CAdec 20.3, DRL-Ind 22.5, and the
ordering Lenient < CAdec < Ind. Table 5.7's CAdec value comes from the May 2016 run (α 0.2,
λ 0.8, T0 11, dec 7); the spec trains the thesis figure's run (α 0.1, λ 0.9, T0 21, dec 8), so
both originals are printed and the band uses 20.3 as the issue states. CRL (no stored run;
thesis 34.9) and CAinc (thesis 61.3) are reported, not banded. Exit status 1 if a banded figure
is outside its band.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from episode_tables import block_means, episode_matrices, last_window, print_block_table
from reference_data import original_dribbling, original_dribbling_runs

SCHEMES = ("DRL-Ind", "DRL-CAdec", "DRL-Lenient", "DRL-CAinc", "CRL", "DRL+Transfer")
BANDED = {"DRL-Lenient": 17.6, "DRL-CAdec": 20.3, "DRL-Ind": 22.5}
"""Table 5.7's last-10 % fitness of the original runs, as issue 7 states them."""
ORIGINAL_OF = {
    "DRL-Ind": ["DRL-Ind"],
    "DRL-CAdec": ["DRL-CAdec (May 2016)", "DRL-CAdec"],
    "DRL-Lenient": ["DRL-Lenient"],
}
THESIS = {"CRL": 34.93, "DRL-CAinc": 61.34, "DRL+Transfer": 16.36}
"""Table 5.7 values of schemes without a stored original run."""
BAND = 0.10
THRESHOLDS = (27.0, 35.0)
BLOCK = 200
COLUMNS = ("fitness", "SFmax_pct", "TFS_pct")


@dataclass(frozen=True)
class Figures:
    """The compared figures of one scheme."""

    runs: int | None
    last_10: dict[str, float]
    last_30: float
    median_run: float | None
    below: tuple[int | None, ...]
    blocks: np.ndarray


def ours(results: Path, label: str) -> dict[str, np.ndarray] | None:
    """Our per-run, per-episode F, %SFmax and %TFS from ``episodes.csv`` (runs × episodes each)."""
    matrices = episode_matrices(results, label)
    return None if matrices is None else {name: matrices[name] for name in COLUMNS}


def _first_below(curve: np.ndarray, level: float) -> int | None:
    hits = np.flatnonzero(curve < level)
    return int(hits[0]) + 1 if hits.size else None


def _curve_figures(curves: dict[str, np.ndarray], runs: int | None, median: float | None) -> Figures:
    fitness = curves["fitness"]
    last = last_window(fitness.size, 0.1)
    return Figures(
        runs=runs,
        last_10={name: float(curves[name][last].mean()) for name in COLUMNS},
        last_30=float(fitness[last_window(fitness.size, 0.3)].mean()),
        median_run=median,
        below=tuple(_first_below(fitness, level) for level in THRESHOLDS),
        blocks=block_means(fitness, BLOCK),
    )


def our_figures(matrices: dict[str, np.ndarray]) -> Figures:
    """Figures of our runs: the across-run mean curves, and the median run's last-10 % F."""
    fitness = matrices["fitness"]
    per_run = fitness[:, last_window(fitness.shape[1], 0.1)].mean(axis=1)
    curves = {name: matrix.mean(axis=0) for name, matrix in matrices.items()}
    return _curve_figures(curves, fitness.shape[0], float(np.median(per_run)))


def original_figures(label: str) -> Figures:
    """Figures of an original run (curves and per-run finals)."""
    stored = original_dribbling(label)
    curves = {name: stored[f"{name}_mean"] for name in COLUMNS}
    per_run = original_dribbling_runs(label)["fitness_last10"]
    return _curve_figures(curves, per_run.size, float(np.median(per_run)))


def main(results: Path) -> int:
    """Print the comparison tables; 1 if a banded figure is outside its band."""
    print(
        "| scheme | runs | F last 10 % (ours vs orig.) [band] | %SFmax / %TFS last 10 % (ours vs orig.) "
        "| F last 30 % | median run | ep. F < 27, < 35 (mean curve) | in band |"
    )
    print("|---|---|---|---|---|---|---|---|")
    finals: dict[str, float] = {}
    failures = 0
    blocks: dict[str, list[np.ndarray]] = {}
    for label in SCHEMES:
        matrices = ours(results, label)
        if matrices is None:
            print(f"| {label} | (no results) | | | | | | |")
            continue
        mine = our_figures(matrices)
        finals[label] = mine.last_10["fitness"]
        originals = [(name, original_figures(name)) for name in ORIGINAL_OF.get(label, [])]
        blocks[label] = [mine.blocks] + [theirs.blocks for _, theirs in originals[-1:]]
        verdict = _verdict(label, mine)
        failures += verdict.startswith("no")
        print(_row(label, mine, originals, verdict))
    failures += _print_ordering(finals)
    _print_blocks(blocks)
    return 1 if failures else 0


def _verdict(label: str, mine: Figures) -> str:
    if label not in BANDED:
        return "reported"
    target = BANDED[label]
    return "yes" if abs(mine.last_10["fitness"] - target) <= BAND * target else "no"


def _row(label: str, mine: Figures, originals: list[tuple[str, Figures]], verdict: str) -> str:
    def both(ours_text: str, theirs: list[str]) -> str:
        return f"{ours_text} vs {'; '.join(theirs) or '—'}"

    names = [f"{t.last_10['fitness']:.1f}" + (" (May 2016)" if "May" in n else "") for n, t in originals]
    if label in THESIS:
        names.append(f"thesis {THESIS[label]:.1f}")
    band = ""
    if label in BANDED:
        target = BANDED[label]
        band = f" [{target * (1 - BAND):.1f}, {target * (1 + BAND):.1f}]"
    sf_tfs = f"{mine.last_10['SFmax_pct']:.1f} / {mine.last_10['TFS_pct']:.1f}"
    orig_sf = [f"{t.last_10['SFmax_pct']:.1f} / {t.last_10['TFS_pct']:.1f}" for _, t in originals]
    thresholds = both(
        ", ".join(str(x) if x is not None else "never" for x in mine.below),
        [", ".join(str(x) if x is not None else "never" for x in t.below) for _, t in originals],
    )
    fitness = f"{mine.last_10['fitness']:.1f}"
    return (
        f"| {label} | {mine.runs} | {both(fitness, names)}{band} | "
        f"{both(sf_tfs, orig_sf)} | {both(f'{mine.last_30:.1f}', [f'{t.last_30:.1f}' for _, t in originals])} | "
        f"{both(f'{mine.median_run:.1f}', [f'{t.median_run:.1f}' for _, t in originals])} | {thresholds} | "
        f"{verdict} |"
    )


def _print_ordering(finals: dict[str, float]) -> int:
    """The thesis's ordering Lenient < CAdec < Ind of the last-10 % F; 1 if it does not hold."""
    if not all(label in finals for label in ("DRL-Lenient", "DRL-CAdec", "DRL-Ind")):
        return 0
    holds = finals["DRL-Lenient"] < finals["DRL-CAdec"] < finals["DRL-Ind"]
    print(
        f"\nOrdering Lenient < CAdec < Ind (last-10 % F {finals['DRL-Lenient']:.1f} < "
        f"{finals['DRL-CAdec']:.1f} < {finals['DRL-Ind']:.1f}): {'holds' if holds else 'does not hold'}."
    )
    return 0 if holds else 1


def _print_blocks(blocks: dict[str, list[np.ndarray]]) -> None:
    """Mean F in 200-episode blocks, ours / the original (the spec's parameters where both exist)."""
    cells = {label: _block_cells(curves[0], curves[1] if len(curves) > 1 else None) for label, curves in blocks.items()}
    print_block_table(f"F per {BLOCK}-episode block, ours / original", BLOCK, cells)


def _block_cells(mine: np.ndarray, theirs: np.ndarray | None) -> list[str]:
    return [f"{f:.1f}" + (f" / {theirs[k]:.1f}" if theirs is not None else "") for k, f in enumerate(mine)]


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("results/ball_dribbling")))
