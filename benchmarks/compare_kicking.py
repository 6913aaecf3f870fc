"""Side by side: drlspec's in-walk kicking runs against the thesis's Table 6.3 (2D simulator).

Usage (after ``drlspec run specs/inwalk_kicking.yaml --all``)::

    python benchmarks/compare_kicking.py [results/inwalk_kicking]

Per scheme, as the original code measured (``../shared/research/kicking-facts.md`` fact 5): each
run's % goals over the trailing 201 episodes (the cumulative mean before episode 201), the final
value = that curve at the last episode (mean over runs, SE, 95 % CI, median run), and the time to
threshold = the first episode where the run-mean curve is above 40 %, provided at least two
episodes are; ours beside Table 6.3. Every run counts. Then the ranking: the thesis's order with,
per neighbouring pair, our difference and whether our runs support it, and the run-mean curve
every 200 episodes.

The code's time-to-threshold rule reads the curve from episode 1, where each run's value is
0 or 100, so a scheme whose source scores from the start (HiQ, about 33 %) can cross 40 % in the
first episodes by chance (kicking-facts fact 5, note on T_th); the time ignoring the first 200
episodes is printed beside it.

Bands (issue 8): final % goals within ±8 points of Table 6.3; DRL+NeASh-SrcHQ's time to 40 %
within ±20 % of 775. The thesis kept the better of two 28-run repeats for both NeASh schemes
(repeats differ by 5–15 points), so the bands are wide and the ranking is reported, not banded.
Exit status 1 if a banded figure of a scheme with results is outside its band.
"""

from __future__ import annotations

import itertools
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from episode_tables import episode_matrices

from drlspec.experiments.summary import ThresholdRule, first_episode, trailing_mean

THESIS = {
    "DRL+NeASh-SrcHQ": (54.55, 775),
    "DRL+CoSh-SrcHQ": (50.28, 915),
    "DRL+NeASh-SrcLQ": (49.63, 1165),
    "DRL+CoSh-SrcLQ": (45.22, 1592),
    "DRL-Ind": (40.16, 1631),
}
"""Table 6.3 (2D): final % goals and time to 40 %, in the thesis's ranking."""
BAND_POINTS = 8.0
TIME_BAND = {"DRL+NeASh-SrcHQ": 0.20}
WINDOW, THRESHOLD, RULE = 201, 40.0, ThresholdRule(strict=True, count=2)
Z95 = 1.96
CHECKPOINTS = range(200, 2001, 200)
START = 200
"""Episodes whose curve is the cumulative mean of a few 0/100 values (see the module docstring)."""


@dataclass(frozen=True)
class Figures:
    """Our figures of one scheme."""

    runs: int
    final: float
    sem: float
    median: float
    below_5: int
    time_to: int | None
    time_after_start: int | None
    curve: np.ndarray
    seconds: float | None


def figures(results: Path, label: str) -> Figures | None:
    """Our figures from ``results/label/episodes.csv`` (``None``: no results)."""
    matrices = episode_matrices(results, label)
    if matrices is None:
        return None
    scored = next(iter(matrices.values()))
    curves = trailing_mean(scored, WINDOW)
    finals = curves[:, -1]
    sem = finals.std(ddof=1) / math.sqrt(finals.size) if finals.size > 1 else 0.0
    curve = curves.mean(axis=0)
    summary = results / label / "summary.json"
    seconds = json.loads(summary.read_text(encoding="utf-8")).get("wall_time_s") if summary.exists() else None
    return Figures(
        runs=finals.size,
        final=float(finals.mean()),
        sem=float(sem),
        median=float(np.median(finals)),
        below_5=int((finals < 5.0).sum()),
        time_to=first_episode(curve, THRESHOLD, True, RULE),
        time_after_start=_after_start(curve),
        curve=curve,
        seconds=seconds,
    )


def _after_start(curve: np.ndarray) -> int | None:
    """The time to threshold ignoring the first :data:`START` episodes (see the module docstring)."""
    later = first_episode(curve[START:], THRESHOLD, True, RULE)
    return None if later is None else later + START


def _verdict(label: str, mine: Figures) -> tuple[str, bool]:
    final, time_to = THESIS[label]
    inside = abs(mine.final - final) <= BAND_POINTS
    text = f"final {'yes' if inside else 'no'}"
    if label in TIME_BAND:
        spread = TIME_BAND[label] * time_to
        on_time = mine.time_to is not None and abs(mine.time_to - time_to) <= spread
        inside = inside and on_time
        later = mine.time_after_start is not None and abs(mine.time_after_start - time_to) <= spread
        text += (
            f", time {'yes' if on_time else 'no'} [{time_to - spread:.0f}, {time_to + spread:.0f}] "
            f"(after ep. 200: {'yes' if later else 'no'})"
        )
    return text, inside


def _row(label: str, mine: Figures) -> str:
    final, time_to = THESIS[label]
    low, high = mine.final - Z95 * mine.sem, mine.final + Z95 * mine.sem
    verdict, _ = _verdict(label, mine)
    seconds = "—" if mine.seconds is None else f"{mine.seconds:.0f}"
    return (
        f"| {label} | {mine.runs} | {mine.final:.1f} ± {mine.sem:.1f} [{low:.1f}, {high:.1f}] | {final:.2f} "
        f"[{final - BAND_POINTS:.1f}, {final + BAND_POINTS:.1f}] | {mine.median:.1f} | {mine.below_5} | "
        f"{mine.time_to or 'never'} ({mine.time_after_start or 'never'}) | {time_to} | {seconds} | {verdict} |"
    )


def _ranking(found: dict[str, Figures]) -> None:
    """The thesis's order, pair by pair: our difference ± its SE and what our runs say."""
    labels = [label for label in THESIS if label in found]
    if len(labels) < 2:
        return
    ours = sorted(labels, key=lambda label: -found[label].final)
    print("\nOur ranking: " + " > ".join(f"{label} {found[label].final:.1f}" for label in ours))
    print("\n| thesis says | our difference ± SE | our runs |")
    print("|---|---|---|")
    for better, worse in itertools.pairwise(labels):
        a, b = found[better], found[worse]
        diff, se = a.final - b.final, math.hypot(a.sem, b.sem)
        if diff > Z95 * se:
            said = "support it (> 1.96 SE)"
        elif diff > 0:
            said = "same order, not significant"
        else:
            said = "reverse it" + (" (> 1.96 SE)" if -diff > Z95 * se else ", not significant")
        print(f"| {better} > {worse} | {diff:+.1f} ± {se:.1f} | {said} |")


def _checkpoints(found: dict[str, Figures]) -> None:
    episodes = [e for e in CHECKPOINTS if all(e <= f.curve.size for f in found.values())]
    if not episodes:
        return
    print("\nRun-mean % goals (trailing 201 episodes) at episode\n")
    print("| scheme | " + " | ".join(str(e) for e in episodes) + " |")
    print("|---|" + "---|" * len(episodes))
    for label, mine in found.items():
        print(f"| {label} | " + " | ".join(f"{mine.curve[e - 1]:.1f}" for e in episodes) + " |")


def main(results: Path) -> int:
    """Print the comparison; 1 if a banded figure is outside its band."""
    print(
        "| scheme | runs | final % goals ± SE [95 % CI] | Table 6.3 [band] | median run | runs < 5 % "
        "| ep. to 40 % (after ep. 200) | thesis | time (s, sum over runs) | in band |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    found: dict[str, Figures] = {}
    failures = 0
    for label in THESIS:
        mine = figures(results, label)
        if mine is None:
            print(f"| {label} | (no results) | | {THESIS[label][0]:.2f} | | | | {THESIS[label][1]} | | |")
            continue
        found[label] = mine
        failures += not _verdict(label, mine)[1]
        print(_row(label, mine))
    _ranking(found)
    _checkpoints(found)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("results/inwalk_kicking")))
