"""The hill climber on synthetic objectives: the original's search order and cache, the budget, and the
noise-aware rule (refusing moves inside the combined standard error, counting what fooled the plain rule)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from drlspec.tune.climb import Climb, Index, Options
from drlspec.tune.evaluate import Estimate
from drlspec.tune.report import noise_summary


def _exact(objective: Callable[[Index], float]) -> Callable[[Index, int], Estimate]:
    """Noise-free batches: every run of a point scores the objective (lower is better)."""
    return lambda point, runs: Estimate((objective(point),) * runs, higher_is_better=False)


def _bowl(point: Index) -> float:
    return (point[0] - 7) ** 2 + 2.0 * (point[1] - 2) ** 2


def test_plain_climber_finds_the_minimum_of_a_bowl_and_never_evaluates_a_point_twice() -> None:
    climb = Climb(Options(runs=4, budget=200, peaks=4, plain=True), _exact(_bowl), sizes=(10, 6))
    assert climb.run((0, 5)) == (7, 2)
    points = [e.point for e in climb.evaluations]
    assert len(points) == len(set(points))
    assert climb.stopped == "a full sweep did not improve the best point"


def test_the_search_order_is_the_originals() -> None:
    """Start, then x − p·step for p = 1..peaks, then x + p·step, clipped and without repeats."""
    climb = Climb(Options(runs=2, budget=7, peaks=3, plain=True), _exact(lambda p: 10.0 - p[0]), sizes=(6, 3))
    climb.run((1, 1))
    assert [e.point for e in climb.evaluations] == [(1, 1), (0, 1), (2, 1), (3, 1), (4, 1), (5, 1), (5, 0)]
    assert climb.stopped.startswith("the budget of 7")


def test_one_dim_per_try_keeps_exploring_the_dimension_while_the_centre_moves() -> None:
    def slope(point: Index) -> float:
        return -float(point[0])

    along = Climb(Options(runs=2, budget=100, peaks=1, plain=True), _exact(slope), sizes=(6, 2))
    along.run((0, 0))
    first_other = next(e.number for e in along.evaluations if e.point[1] == 1)
    assert [e.point for e in along.evaluations[: first_other - 1]] == [(k, 0) for k in range(6)]
    once = Climb(Options(runs=2, budget=100, peaks=1, plain=True, one_dim_per_try=False), _exact(slope), sizes=(6, 2))
    once.run((0, 0))
    assert once.evaluations[2].point == (1, 1)  # after one step along x the next dimension is explored


def test_noise_aware_refuses_a_move_within_the_combined_standard_error() -> None:
    """The challenger's first batch looks better by less than its noise; more runs show it is not better."""
    noise = {(0,): [10.0, 20.0, 30.0, 30.0, 30.0, 30.0], (1,): [16.0, 20.0, 18.0, 18.0, 18.0, 18.0]}

    def noisy(point: Index, runs: int) -> Estimate:
        values = noise.get(point, [50.0] * 6)
        return Estimate(tuple(values[:runs]), higher_is_better=False)

    climb = Climb(Options(runs=2, budget=20, peaks=1), noisy, sizes=(3,))
    assert climb.run((1,)) == (1,)
    decision = climb.decisions[0]
    assert decision.plain_moves and not decision.accepted and decision.reversed
    assert decision.reevaluations >= 1
    plain = Climb(Options(runs=2, budget=20, peaks=1, plain=True), noisy, sizes=(3,))
    assert plain.run((1,)) == (0,)  # the original's rule moves on the first batch
    assert "noise fooled the first batch" in noise_summary(climb)
    assert "would have moved 1 times" in noise_summary(climb)


def test_noise_aware_accepts_a_clear_improvement_at_once() -> None:
    rng = np.random.default_rng(3)
    draws = {k: tuple(rng.normal(100.0 - 30.0 * k, 1.0, 12)) for k in range(4)}
    climb = Climb(
        Options(runs=4, budget=40, peaks=1),
        lambda p, runs: Estimate(draws[p[0]][:runs], higher_is_better=False),
        sizes=(4,),
    )
    assert climb.run((0,)) == (3,)
    assert all(d.accepted and d.reevaluations == 0 for d in climb.decisions)


def test_higher_is_better_is_maximised() -> None:
    climb = Climb(
        Options(runs=2, budget=50, peaks=2, plain=True),
        lambda p, runs: Estimate((float(-abs(p[0] - 3)),) * runs, higher_is_better=True),
        sizes=(8,),
    )
    assert climb.run((7,)) == (3,)
