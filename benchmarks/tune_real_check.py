"""The real check of ``drlspec tune``: from deliberately poor parameters back to the shipped ones' performance.

Usage: ``python benchmarks/tune_real_check.py [scara|3dmc] [--out DIR] [--plain]``.

Starts the thesis's hill climber (noise-aware, or the original rule with ``--plain``) far from the
shipped parameters — SCARA DRL-Ind at α 0.7, ε 0.1 on the original's grid (α 0.1…0.7 step 0.1,
ε 0.01…0.1 step 0.01, peaks 2); 3DMC DRL-ObsL-Ind at α 0.5, λ 0.3 (α 0.05…0.5 step 0.05, λ 0.2…0.9
step 0.1, peaks 4) — with 8 runs per evaluation, then trains 25 runs of the best point and of the
shipped parameters (same seeds). It passes when the tuned performance is within one standard
error of the shipped one (or better). It also replays the path: the first evaluation after which
the incumbent, trained 25 times, was already within one SE — the budget the climb needed.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from drlspec.tune import Options, Request, tune
from drlspec.tune.evaluate import Estimate

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Case:
    """One real case: the spec, the variant, the grid and the poor start."""

    spec: str
    variant: str
    params: tuple[str, ...]
    start: dict[str, float]
    peaks: int
    budget: int


CASES = {
    "scara": Case(
        "specs/scara_rtg.yaml",
        "DRL-Ind",
        ("alpha=0.1:0.7:0.1", "epsilon=0.01:0.1:0.01"),
        {"alpha": 0.7, "epsilon": 0.1},
        peaks=2,
        budget=60,
    ),
    "3dmc": Case(
        "specs/mountain_car_3d.yaml",
        "DRL-ObsL-Ind",
        ("alpha=0.05:0.5:0.05", "lambda=0.2:0.9:0.1"),
        {"alpha": 0.5, "lambda": 0.3},
        peaks=4,
        budget=60,
    ),
}
RUNS = 8
CONFIRM = 25


def within(tuned: Estimate, shipped: Estimate) -> bool:
    """Whether ``tuned`` is no worse than ``shipped`` by more than one of ``shipped``'s standard errors."""
    return tuned.score <= shipped.score + shipped.sem


@dataclass(frozen=True)
class Check:
    """What the real check measured."""

    evaluations: int
    runs_trained: int
    tuned: Estimate
    shipped: Estimate
    needed: int | None
    """The first evaluation after which the incumbent was within one SE of the shipped parameters."""
    seconds: float
    passed: bool


def real_check(name: str, out: Path, *, plain: bool = False, workers: int = 1) -> Check:
    """Run the case ``name`` into ``out``."""
    case = CASES[name]
    options = Options(runs=RUNS, budget=case.budget, peaks=case.peaks, plain=plain)
    request = Request(
        case.spec, case.variant, case.params, options, out, case.start, confirm=CONFIRM, workers=workers, quiet=True
    )
    start = time.perf_counter()
    outcome = tune(request)
    tuned, shipped = outcome.confirmation["best"], outcome.confirmation["shipped"]
    needed = _needed(outcome, request, shipped)
    climb = outcome.climb
    runs = sum(estimate.runs for estimate in climb.cache.values())
    return Check(
        len(climb.evaluations), runs, tuned, shipped, needed, time.perf_counter() - start, within(tuned, shipped)
    )


def _needed(outcome, request: Request, shipped: Estimate) -> int | None:
    """Replay the incumbents in order, each trained ``CONFIRM`` times; the evaluation that made the first good one."""
    from drlspec.experiments.store import results_lock
    from drlspec.tune.evaluate import Evaluator
    from drlspec.tune.params import parse_param

    dimensions = [parse_param(p) for p in request.params]
    with results_lock(request.out):
        evaluator = Evaluator(request.spec, request.variant, dimensions, request.out, workers=request.workers)
        try:
            for evaluation in outcome.climb.evaluations:
                # the incumbent once this evaluation was decided: the next one's, or the final best
                after = _incumbent_after(outcome, evaluation.number)
                values = tuple(d.value(i) for d, i in zip(dimensions, after, strict=True))
                if within(evaluator.estimate(values, CONFIRM), shipped):
                    return evaluation.number
        finally:
            evaluator.close()
    return None


def _incumbent_after(outcome, number: int) -> tuple[int, ...]:
    evaluations = outcome.climb.evaluations
    if number < len(evaluations):
        following = evaluations[number]
        return following.incumbent or following.point
    return outcome.best


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", nargs="?", choices=sorted(CASES), default="scara")
    parser.add_argument("--out", type=Path)
    parser.add_argument("--plain", action="store_true")
    parser.add_argument("--jobs", type=int, default=1)
    args = parser.parse_args()
    out = args.out or ROOT / "results" / "tune_check" / (args.case + ("_plain" if args.plain else ""))
    check = real_check(args.case, out, plain=args.plain, workers=args.jobs)
    print(
        f"{args.case}: {check.evaluations} evaluations of {RUNS} runs ({check.runs_trained} runs), "
        f"{check.seconds:.0f} s"
    )
    print(f"tuned:   {check.tuned.mean:,.2f} ± {check.tuned.sem:,.2f} ({check.tuned.runs} runs)")
    print(f"shipped: {check.shipped.mean:,.2f} ± {check.shipped.sem:,.2f} ({check.shipped.runs} runs)")
    print(
        f"within one SE of the shipped parameters: {'yes' if check.passed else 'NO'}; the incumbent was first "
        f"within after evaluation {check.needed}"
    )
    print(f"path: {out / 'TUNE.md'}")
    return 0 if check.passed else 1


if __name__ == "__main__":
    sys.exit(main())
