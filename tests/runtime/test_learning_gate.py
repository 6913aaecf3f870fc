"""The episode-side learning rules: update gate, learning-rate ramp, fixed first action, early abort.

A three-step chain world (x = 0 → 1 → 2 → 3, reward 1 per step, one tabular learner) makes
every weight computable by hand; each rule is checked on the compiled kernel and on the
reference loop, which must agree bit for bit. The kicking scheme checks the same on a real
world: same seed ⇒ identical episodes from both loops, with all four rules on.
"""

from __future__ import annotations

import dataclasses
import importlib
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from numba import njit

from drlspec.runtime.api import _run_compiled, has_compiled_form
from drlspec.runtime.config import Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import TabularGrid
from drlspec.runtime.reference import run_reference
from drlspec.runtime.results import RunResult


@njit(cache=True)
def _reset(s, rng):
    s[0] = 0.0


@njit(cache=True)
def _step(s, a, rng, s_next):
    s_next[0] = s[0] + 1.0


@njit(cache=True)
def _rewards(s, a, s_next, r):
    r[0] = 1.0


@njit(cache=True)
def _success(s):
    return s[0] >= 3.0


@njit(cache=True)
def _failure(s):
    return False


@njit(cache=True)
def _closed_into_two(s, a, s_next):
    return s_next[0] != 2.0


@njit(cache=True)
def _open(s, a, s_next):
    return True


@njit(cache=True)
def _never(s):
    return False


@njit(cache=True)
def _always(s):
    return True


def _chain(gate: Any = _open, unless: Any = _never) -> SimpleNamespace:
    return SimpleNamespace(
        N_STATE=1,
        N_AGENTS=1,
        N_ACTION_DIMS=1,
        reset=_reset,
        step=_step,
        rewards=_rewards,
        success=_success,
        failure=_failure,
        update_gate=gate,
        abort_unless=unless,
    )


def _learner(n_actions: int = 1, lam: float = 0.5, **options: Any) -> LearnerConfig:
    exploration = Exploration("egreedy", Schedule(0.0), ties="first", fixed_first=options.pop("fixed_first", None))
    return LearnerConfig(
        features=TabularGrid((np.linspace(0.0, 3.0, 4),)),
        state_idx=np.array([0]),
        action_values=np.arange(n_actions, dtype=np.float64).reshape(-1, 1),
        controls=np.array([0]),
        alpha=0.5,
        gamma=1.0,
        lam=lam,
        exploration=exploration,
        **options,
    )


def _both(world: SimpleNamespace, run: RunConfig, episodes: int = 1) -> RunResult:
    """The kernel's result, after checking the reference loop gives the same."""
    assert has_compiled_form(world, run)
    kernel = _run_compiled(world, run, episodes, np.random.SeedSequence(7))
    reference = run_reference(world, run, episodes, np.random.SeedSequence(7))  # type: ignore[arg-type]
    np.testing.assert_array_equal(kernel.steps, reference.steps)
    np.testing.assert_array_equal(kernel.returns, reference.returns)
    assert kernel.weights is not None and reference.weights is not None
    np.testing.assert_array_equal(kernel.weights[0], reference.weights[0])
    return kernel


def test_a_closed_gate_neither_updates_nor_decays_the_traces() -> None:
    # t1: δ = 1, e0 = 1 → W0 = 0.5; t2 (closed): nothing; t3: δ = 1, e0 = γλ·1 = 0.5, e2 = 1.
    result = _both(_chain(gate=_closed_into_two), RunConfig((_learner(),)))
    assert result.weights is not None
    np.testing.assert_allclose(result.weights[0][:, 0], [0.75, 0.0, 0.5, 0.0])


def test_an_open_gate_learns_every_step() -> None:
    result = _both(_chain(), RunConfig((_learner(),)))
    assert result.weights is not None
    np.testing.assert_allclose(result.weights[0][:, 0], [0.875, 0.75, 0.5, 0.0])


def test_the_learning_rate_ramps_up_within_every_episode() -> None:
    # factors 0.5, 0.75, 0.875 on steps 1–3 of each episode; λ = 0, δ = 1 on every step of episode 1.
    result = _both(_chain(), RunConfig((_learner(lam=0.0, ramp_start=0.5, ramp_keep=0.5),)))
    assert result.weights is not None
    np.testing.assert_allclose(result.weights[0][:, 0], [0.25, 0.375, 0.4375, 0.0])


def test_the_fixed_first_action_replaces_the_greedy_one() -> None:
    # Greedy with first-index ties picks action 0 everywhere; the first step must execute action 1.
    result = _both(_chain(), RunConfig((_learner(n_actions=2, lam=0.0, fixed_first=1),)))
    assert result.weights is not None
    table = result.weights[0]
    assert table[0, 1] == 0.5 and table[0, 0] == 0.0
    assert table[1, 0] == 0.5 and table[1, 1] == 0.0


@pytest.mark.parametrize(("unless", "steps"), [(_never, [3, 3, 1, 1]), (_always, [3, 3, 3, 3])])
def test_the_early_abort_rule_cuts_the_second_half_unless_an_episode_got_there(unless: Any, steps: list[int]) -> None:
    run = RunConfig((_learner(),), early_abort_after=0.5, early_abort_steps=1)
    assert _both(_chain(unless=unless), run, episodes=4).steps.tolist() == steps


def test_the_early_abort_rule_is_off_by_default() -> None:
    assert _both(_chain(unless=_never), RunConfig((_learner(),)), episodes=4).steps.tolist() == [3, 3, 3, 3]


def test_kicking_kernel_and_reference_loop_give_identical_episodes() -> None:
    scheme = importlib.import_module("generated.inwalk_kicking.schemes.drl_ind")
    # Early abort from episode 6 of 12 (no episode of a fresh learner gets the ball near the goal).
    run = dataclasses.replace(scheme.RUN, early_abort_after=0.5)
    kernel = _run_compiled(scheme, run, 12, np.random.SeedSequence(3))
    reference = run_reference(scheme, run, 12, np.random.SeedSequence(3))
    np.testing.assert_array_equal(kernel.steps, reference.steps)
    np.testing.assert_array_equal(kernel.returns, reference.returns)
    np.testing.assert_array_equal(kernel.outcomes, reference.outcomes)
    assert kernel.weights is not None and reference.weights is not None
    for ours, theirs in zip(kernel.weights, reference.weights, strict=True):
        np.testing.assert_array_equal(ours, theirs)
    assert kernel.steps[:6].min() > 1 and kernel.steps[6:].tolist() == [1] * 6
