"""The thesis's grid hill climber (Appendix A, Algorithm A.1, as ``hillDLF.m`` codes it), made noise-aware.

As the original: the start is snapped to the grid and evaluated; each sweep goes through the
dimensions in order and evaluates x ± p·step for p = 1 … peaks (the minus side first, clipped to
the range, skipping points already evaluated), then moves the centre to the best evaluated point;
with ``one_dim_per_try`` it keeps exploring the same dimension while the centre moves. A sweep that
does not improve the best point ends the search. Unlike the original, ``budget`` (evaluations of
a batch) is enforced.

Noise-aware (``plain=False``): the centre moves to a better-looking point only when it beats the
incumbent by more than the two batches' combined standard error. When it looks better by less,
both are re-evaluated with another batch each (up to ``max_runs``) and compared again; the
decision is recorded with what the plain climber, which trusts one batch, would have done.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from drlspec.tune.evaluate import Estimate

Index = tuple[int, ...]
"""A grid point as one index per dimension."""


class BudgetExhausted(Exception):
    """No evaluation is left in the budget."""


@dataclass(frozen=True)
class Options:
    """How the climber searches."""

    runs: int
    """Runs per batch (one evaluation)."""
    budget: int
    """Evaluations (batches) allowed, re-evaluations included."""
    peaks: int = 4
    one_dim_per_try: bool = True
    plain: bool = False
    """The original's rule: move on any improvement of one batch's mean."""
    max_runs: int = 0
    """Runs a point may accumulate through re-evaluation (default 3 batches)."""

    @property
    def cap(self) -> int:
        """Largest batch a point is re-evaluated to."""
        return self.max_runs or 3 * self.runs


@dataclass(frozen=True)
class Evaluation:
    """One batch evaluated (a new point or more runs of one)."""

    number: int
    point: Index
    runs: int
    estimate: Estimate
    incumbent: Index


@dataclass(frozen=True)
class Decision:
    """Whether the centre moved from ``incumbent`` to ``challenger``, and what the plain climber would have done."""

    incumbent: Index
    challenger: Index
    accepted: bool
    plain_moves: bool
    """One batch each said the challenger is better (the original would have moved)."""
    reevaluations: int
    reversed: bool
    """After re-evaluation the challenger was not better at all: noise fooled the first batch."""
    difference: float
    margin: float


@dataclass
class Climb:
    """The state and history of a climb."""

    options: Options
    evaluate: Callable[[Index, int], Estimate]
    """Trains (or reads back) the first ``runs`` runs of a point and scores them."""
    sizes: tuple[int, ...]
    """Grid nodes per dimension."""
    cache: dict[Index, Estimate] = field(default_factory=dict)
    evaluations: list[Evaluation] = field(default_factory=list)
    decisions: list[Decision] = field(default_factory=list)
    incumbent: Index = ()
    stopped: str = ""
    _refused: set[tuple[Index, Index]] = field(default_factory=set)

    def _batch(self, point: Index, runs: int) -> Estimate:
        if len(self.evaluations) >= self.options.budget:
            raise BudgetExhausted
        estimate = self.evaluate(point, runs)
        self.cache[point] = estimate
        self.evaluations.append(Evaluation(len(self.evaluations) + 1, point, runs, estimate, self.incumbent))
        return estimate

    def _neighbours(self, centre: Index, dimension: int) -> list[Index]:
        found = []
        for sign in (-1, 1):
            for step in range(1, self.options.peaks + 1):
                index = min(max(centre[dimension] + sign * step, 0), self.sizes[dimension] - 1)
                found.append((*centre[:dimension], index, *centre[dimension + 1 :]))
        return list(dict.fromkeys(found))

    def _challenger(self) -> Index | None:
        candidates = [p for p in self.cache if p != self.incumbent and (p, self.incumbent) not in self._refused]
        return min(candidates, key=lambda p: (self.cache[p].score, p), default=None)

    def _decide(self, challenger: Index) -> bool:
        incumbent = self.incumbent
        first = self.options.runs
        plain = self.cache[challenger].first(first).score < self.cache[incumbent].first(first).score
        if self.options.plain:
            self.decisions.append(Decision(incumbent, challenger, plain, plain, 0, False, 0.0, 0.0))
            return plain
        reevaluations = 0
        while True:
            a, b = self.cache[incumbent], self.cache[challenger]
            difference, margin = a.score - b.score, math.hypot(a.sem, b.sem)
            if difference > margin or difference <= 0 or not self._can_add(incumbent, challenger):
                break
            for point in (incumbent, challenger):
                if self.cache[point].runs < self.options.cap:
                    self._batch(point, self.cache[point].runs + self.options.runs)
            reevaluations += 1
        accepted = difference > margin
        if not accepted:
            self._refused.add((challenger, incumbent))
        reversed_ = plain and difference <= 0
        self.decisions.append(
            Decision(incumbent, challenger, accepted, plain, reevaluations, reversed_, difference, margin)
        )
        return accepted

    def _can_add(self, *points: Index) -> bool:
        needed = sum(self.cache[p].runs < self.options.cap for p in points)
        return needed > 0 and len(self.evaluations) + needed <= self.options.budget

    def _explore(self, dimension: int) -> None:
        while True:
            for point in self._neighbours(self.incumbent, dimension):
                if point not in self.cache:
                    self._batch(point, self.options.runs)
            challenger = self._challenger()
            if challenger is None or self.cache[challenger].score >= self.cache[self.incumbent].score:
                return
            moved = self._decide(challenger)
            if moved:
                self.incumbent = challenger
            if not moved or not self.options.one_dim_per_try:
                return

    def run(self, start: Index) -> Index:
        """Climb from ``start``; the best point found (the incumbent when the search ended)."""
        try:
            self.incumbent = start
            if start not in self.cache:
                self._batch(start, self.options.runs)
            while True:
                before = self.incumbent
                for dimension in range(len(self.sizes)):
                    self._explore(dimension)
                if self.incumbent == before:
                    self.stopped = "a full sweep did not improve the best point"
                    break
        except BudgetExhausted:
            self.stopped = f"the budget of {self.options.budget} evaluations was used up"
        return self.incumbent
