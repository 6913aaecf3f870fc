"""``drlspec tune``: the thesis's grid hill climber over a variant's parameters, each evaluation R runs.

The points' runs are kept in ``<out>/points/`` (the cache of evaluated points), so an interrupted
tuning resumes: the climb is deterministic given its evaluations, replays what is stored and
trains only what is missing. The report of the path is ``<out>/TUNE.md`` with ``path.png``.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from drlspec.errors import UsageError
from drlspec.experiments.store import results_lock
from drlspec.tune.climb import Climb, Index, Options
from drlspec.tune.evaluate import Estimate, Evaluator, Point, point_name
from drlspec.tune.params import Dimension, parse_param, resolve_path
from drlspec.tune.report import Outcome, write_report

__all__ = ["Options", "Outcome", "Request", "tune"]


@dataclass(frozen=True)
class Request:
    """What to tune and how."""

    spec: str
    variant: str
    params: Sequence[str]
    """``NAME=LOW:HIGH:STEP`` each."""
    options: Options
    out: Path
    start: dict[str, float] = field(default_factory=dict)
    """Start values by parameter name (default: the variant's own values)."""
    episodes: int | None = None
    window: float | None = None
    """Final-window fraction of the objective (default: the spec's ``final_window``)."""
    confirm: int = 0
    """Runs of a final batch of the best and the shipped point each (0: none)."""
    workers: int = 1
    backend: Any = None
    quiet: bool = False


class _Progress:
    """One line per evaluation on stderr."""

    def __init__(self, evaluator: Evaluator, climb: Climb | None, quiet: bool):
        self.evaluator, self.climb, self.quiet = evaluator, climb, quiet

    def __call__(self, index: Index, runs: int) -> Estimate:
        point = self.evaluator_point(index)
        stored = self.evaluator.stored_runs(point) >= runs
        estimate = self.evaluator.estimate(point, runs)
        if not self.quiet and self.climb is not None:
            number = len(self.climb.evaluations) + 1
            name = point_name(self.evaluator.dimensions, point)
            incumbent = self.climb.cache.get(self.climb.incumbent)
            best = "" if incumbent is None else f"  (incumbent {incumbent.mean:,.2f} ± {incumbent.sem:,.2f})"
            sys.stderr.write(
                f"[{number:3d}/{self.climb.options.budget}] {name}: {estimate.mean:,.2f} ± {estimate.sem:,.2f} "
                f"({runs} runs{', stored' if stored else ''}){best}\n"
            )
        return estimate

    def evaluator_point(self, index: Index) -> Point:
        return tuple(d.value(i) for d, i in zip(self.evaluator.dimensions, index, strict=True))


def _start(dimensions: list[Dimension], evaluator: Evaluator, start: dict[str, float]) -> Index:
    known = {d.name for d in dimensions} | {d.dotted for d in dimensions}
    unknown = [name for name in start if name not in known]
    if unknown:
        raise UsageError(f"--start {', '.join(unknown)}: not a tuned --param")
    values = []
    for dimension, shipped in zip(dimensions, evaluator.shipped, strict=True):
        values.append(start.get(dimension.name, start.get(dimension.dotted, shipped)))
    return tuple(d.snap(v) for d, v in zip(dimensions, values, strict=True))


def _check_corners(evaluator: Evaluator, start: Point) -> None:
    """Validate the grid's extremes before training anything: a bad range fails now, with the validator's message."""
    for k, dimension in enumerate(evaluator.dimensions):
        for index in (0, dimension.nodes - 1):
            evaluator.scheme((*start[:k], dimension.value(index), *start[k + 1 :]))


def tune(request: Request) -> Outcome:
    """Climb, confirm (optionally) and write the report; the outcome."""
    dimensions = [parse_param(text) for text in request.params]
    if not dimensions:
        raise UsageError("give at least one --param NAME=LOW:HIGH:STEP")
    paths = [resolve_path(d.name) for d in dimensions]
    if len(set(paths)) != len(paths):
        raise UsageError("--param: each setting may be tuned once")
    with results_lock(request.out):
        evaluator = Evaluator(
            request.spec,
            request.variant,
            dimensions,
            request.out,
            episodes=request.episodes,
            window=request.window,
            workers=request.workers,
            backend=request.backend,
        )
        try:
            return _tune(request, evaluator)
        finally:
            evaluator.close()


def _tune(request: Request, evaluator: Evaluator) -> Outcome:
    dimensions = evaluator.dimensions
    start = _start(dimensions, evaluator, request.start)
    progress = _Progress(evaluator, None, request.quiet)
    _check_corners(evaluator, progress.evaluator_point(start))
    climb = Climb(request.options, progress, tuple(d.nodes for d in dimensions))
    progress.climb = climb
    best = climb.run(start)
    confirmation: dict[str, Estimate] = {}
    if request.confirm:
        confirmation["best"] = evaluator.estimate(progress.evaluator_point(best), request.confirm)
        confirmation["shipped"] = evaluator.estimate(evaluator.shipped, request.confirm)
    scheme = evaluator.scheme(progress.evaluator_point(start))[1]
    higher = bool(scheme.EXPERIMENT["performance"]["higher_is_better"])
    title = f"tune {request.variant} of {request.spec}: {', '.join(request.params)}"
    outcome = Outcome(
        title, climb, start, best, lambda i: point_name(dimensions, progress.evaluator_point(i)), confirmation, higher
    )
    write_report(outcome, request.out)
    return outcome
