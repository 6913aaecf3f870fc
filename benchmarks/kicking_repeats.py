"""Table 6.3 batch by batch: how much one 28-run batch of in-walk kicking moves with its seed.

Usage::

    python benchmarks/kicking_repeats.py OUT [--seeds 2017 2018 2019 2020] [--jobs 2]

For each seed this trains every scheme of ``specs/inwalk_kicking.yaml`` into ``OUT/s<seed>``
(``drlspec run --all --seed S``; finished batches are resumed, not retrained), then prints per
scheme the final % goals of every batch beside the thesis's value, whether each batch is inside
issue 8's band (±8 points), and all batches pooled (mean ± SE over every run of every batch).

Why: the original log holds two 28-run repeats of both NeASh configurations, 5–15 points apart,
and the thesis reports the better one (``../shared/research/kicking-facts.md`` §0).  One seed's
verdict is therefore a coin toss for schemes near a band edge; this prints the spread instead of
one draw.  Every batch and every run counts: nothing here picks a seed.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_kicking import BAND_POINTS, THESIS, WINDOW, Figures, figures
from episode_tables import episode_matrices

from drlspec.experiments.summary import trailing_mean

SPEC = Path(__file__).resolve().parent.parent / "specs" / "inwalk_kicking.yaml"
OTHER_REPEAT = {"DRL+NeASh-SrcHQ": 49.22, "DRL+NeASh-SrcLQ": 33.96}
"""The original log's other 28-run repeat of the same configuration (the thesis kept the better one)."""


def train(out: Path, seed: int, jobs: int) -> Path:
    """``drlspec run --all`` with ``seed`` into ``out/s<seed>`` (resumes a finished batch)."""
    folder = out / f"s{seed}"
    command = ["drlspec", "run", str(SPEC), "--all", "--seed", str(seed), "--out", str(folder)]
    subprocess.run([*command, "--jobs", str(jobs), "--quiet"], check=True, stdout=subprocess.DEVNULL)
    return folder


def pooled_finals(folders: list[Path], label: str) -> np.ndarray:
    """Every run's final % goals over all batches of ``label``."""
    finals = []
    for folder in folders:
        matrices = episode_matrices(folder, label)
        if matrices is not None:
            finals.append(trailing_mean(next(iter(matrices.values())), WINDOW)[:, -1])
    return np.concatenate(finals) if finals else np.empty(0)


def _cell(mine: Figures | None, thesis: float) -> str:
    if mine is None:
        return "—"
    mark = "in" if abs(mine.final - thesis) <= BAND_POINTS else "out"
    return f"{mine.final:.1f} ± {mine.sem:.1f} ({mark})"


def report(folders: list[Path], seeds: list[int]) -> None:
    """The per-batch table and the pooled column."""
    batches = " | ".join(f"seed {s}" for s in seeds)
    print(f"| scheme | Table 6.3 | original's other repeat | {batches} | batches in band | all runs pooled |")
    print("|---|---|---|" + "---|" * len(seeds) + "---|---|")
    for label, (thesis, _) in THESIS.items():
        found = [figures(folder, label) for folder in folders]
        inside = sum(f is not None and abs(f.final - thesis) <= BAND_POINTS for f in found)
        finals = pooled_finals(folders, label)
        pooled = "—"
        if finals.size > 1:
            pooled = f"{finals.mean():.1f} ± {finals.std(ddof=1) / math.sqrt(finals.size):.1f} ({finals.size} runs)"
        other = f"{OTHER_REPEAT[label]:.2f}" if label in OTHER_REPEAT else "—"
        cells = " | ".join(_cell(f, thesis) for f in found)
        print(f"| {label} | {thesis:.2f} | {other} | {cells} | {inside}/{len(found)} | {pooled} |")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--seeds", type=int, nargs="+", default=[2017, 2018, 2019, 2020])
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    folders = [train(args.out, seed, args.jobs) for seed in args.seeds]
    report(folders, args.seeds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
