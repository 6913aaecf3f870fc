"""The reference loop is the kernel's oracle: same seed ⇒ identical returns and steps."""

from __future__ import annotations

import dataclasses
import importlib
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.runtime import has_compiled_form, run_one, run_reference
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import RBFGrid, TabularGrid
from drlspec.runtime.learners.sarsa import SarsaLearner

from .reference_configs import envs_3dmc as env
from .reference_configs import schemes_3dmc as schemes

ROOT = Path(__file__).resolve().parents[2]
MC3D = sorted(p.stem for p in (ROOT / "generated" / "mountain_car_3d" / "schemes").glob("[a-z]*.py"))
SCARA = sorted(p.stem for p in (ROOT / "generated" / "scara_rtg" / "schemes").glob("[a-z]*.py"))


def _generated(package: str, module: str):
    sys.path.insert(0, str(ROOT))
    try:
        return importlib.import_module(f"generated.{package}.schemes.{module}")
    finally:
        sys.path.remove(str(ROOT))


def _same(world, run: RunConfig, episodes: int, seed: int = 5) -> None:
    assert has_compiled_form(world, run)
    fast = run_one(world, run, episodes, np.random.SeedSequence(seed))
    slow = run_reference(world, run, episodes, np.random.SeedSequence(seed))
    np.testing.assert_array_equal(fast.steps, slow.steps)
    np.testing.assert_array_equal(fast.returns, slow.returns)
    assert fast.weights is not None and slow.weights is not None
    assert len(fast.weights) == len(slow.weights) == run.n_learners
    for mine, theirs, learner in zip(fast.weights, slow.weights, run.learners, strict=True):
        assert mine.shape == (learner.features.n_features, learner.n_actions)
        np.testing.assert_array_equal(mine, theirs)
    assert any(np.any(w != lc.q_init) for w, lc in zip(fast.weights, run.learners, strict=True))


def test_all_generated_schemes_are_covered():
    assert len(MC3D) == 10 and len(SCARA) == 4


@pytest.mark.parametrize("module", MC3D)
def test_3dmc_kernel_equals_reference(module):
    scheme = _generated("mountain_car_3d", module)
    _same(scheme, scheme.RUN, 3)


@pytest.mark.parametrize("module", SCARA)
def test_scara_kernel_equals_reference(module):
    scheme = _generated("scara_rtg", module)
    _same(scheme, scheme.RUN, 6)


def _tabular(trace: str, lam: float, coord: Coordination, ex: Exploration, **run) -> RunConfig:
    nodes = (np.linspace(-1.2, 0.6, 10), np.linspace(-0.07, 0.07, 8))
    q_init = run.pop("q_init", 0.0)
    table = np.array([[-1.0], [0.0], [1.0]])
    learners = tuple(
        LearnerConfig(
            TabularGrid(nodes), np.array(sidx), table, np.array([k]), 0.3, 0.99, lam, ex, trace, q_init=q_init
        )
        for k, sidx in enumerate(([0, 1], [2, 3]))
    )
    return RunConfig(learners, coord, max_steps=800, **run)


SOFTMAX = {
    "plain": Exploration("softmax", Schedule(0.5, "pct5", 2.0), form="plain", offset=1.0),
    "maxabs": Exploration("softmax", Schedule(2.0, "exp", 3.0), form="maxabs"),
    "lenient_rbf": Exploration("softmax", Schedule(1.0), form="lenient_rbf", offset=0.01, scale=2.0),
    "lenient_tabular": Exploration("softmax", Schedule(1.0), form="lenient_tabular", offset=1e-5, scale=1.5),
    "unshifted": Exploration("softmax", Schedule(0.3), form="plain", offset=1e-5, max_subtract=False),
}
OPTIONS = {
    "replacing+lenient-post": (
        "replacing", 0.9, Coordination("lenient", lenient_k=1.5, lenient_beta=0.9, lenient_test="post_decay"),
        SOFTMAX["lenient_tabular"], {},
    ),
    "none+cadec-bias-clip": (
        "none", 0.0, Coordination("cadec", ca_bias=True, ca_clip_lo=0.0, ca_clip_hi=1.0), SOFTMAX["plain"],
        {"sync_exploration": True},
    ),
    "acc+cainc-executed-lag0": (
        "accumulating", 0.8, Coordination("cainc", ca_prob="executed", ca_lag=0), SOFTMAX["maxabs"], {"q_init": -2.0},
    ),
    "acc+cadec-lag2-start": (
        "accumulating", 0.9, Coordination("cadec", ca_lag=2, ca_start=0.5), SOFTMAX["unshifted"], {"trace_tol": 1e-3},
    ),
    "acc+lenient-allneg-noreject": (
        "accumulating", 0.9,
        Coordination("lenient", lenient_k=2.0, lenient_accept_all_negative=True, lenient_trace_on_reject=False),
        SOFTMAX["lenient_rbf"], {"run_step_budget": 1500, "abort_return": -9.0},
    ),
    "egreedy-first-ties-sync": (
        "accumulating", 0.9, Coordination(), Exploration("egreedy", Schedule(0.2, "pct5", 1.0), ties="first"),
        {"sync_exploration": True},
    ),
}  # fmt: skip


@pytest.mark.parametrize("name", OPTIONS)
def test_kernel_options_equal_reference(name):
    trace, lam, coord, ex, run = OPTIONS[name]
    _same(env, _tabular(trace, lam, coord, ex, **dict(run)), 5, seed=3)


@pytest.mark.parametrize("trace_update", ["single", "results_era_double"])
def test_rbf_trace_updates_equal_reference(trace_update):
    _same(env, schemes.scheme("DRL-ObsL-Lenient", trace_update=trace_update, run_step_budget=4000), 4)


def test_abort_recorded_alike():
    run = schemes.scheme("DRL-ObsL-Ind", run_step_budget=3000)
    result = run_reference(env, run, 6, np.random.SeedSequence(1))
    cut = np.nonzero(result.steps.cumsum() > 3000)[0][0]
    assert np.all(result.steps[cut:] == 5000) and np.all(result.returns[cut:] == -5000.0)
    _same(env, run, 6, seed=1)


def test_q_init_sets_every_initial_action_value():
    grid = RBFGrid.uniform([-1.2, -0.07], [0.6, 0.07], [9, 6])
    ex = Exploration("egreedy", Schedule(0.0))
    lc = LearnerConfig(grid, np.array([0, 1]), np.array([[-1.0], [1.0]]), np.array([0]), 0.1, 0.99, 0.9, ex, q_init=5.0)
    learner = SarsaLearner(lc, RunConfig((lc,)))
    for s in ([-0.5, 0.0, 0, 0], [0.3, 0.05, 0, 0], [-1.2, -0.07, 0, 0]):
        np.testing.assert_allclose(learner.action_values(learner.observe(np.array(s))), 5.0, rtol=1e-14)
    table = LearnerConfig(TabularGrid((np.linspace(0, 1, 4),)), np.array([0]), np.eye(2), np.array([0, 1]),
                          0.1, 0.9, 0.0, ex, q_init=-3.0)  # fmt: skip
    tab = SarsaLearner(table, RunConfig((table,)))
    assert np.array_equal(tab.action_values(tab.observe(np.array([0.4]))), [-3.0, -3.0])


def test_q_init_changes_learning_in_both_paths():
    base = schemes.scheme("DRL-ObsL-Ind")
    optimistic = dataclasses.replace(base, learners=tuple(dataclasses.replace(lc, q_init=0.5) for lc in base.learners))
    a = run_one(env, base, 3, np.random.SeedSequence(2))
    b = run_one(env, optimistic, 3, np.random.SeedSequence(2))
    assert not np.array_equal(a.steps, b.steps)
    _same(env, optimistic, 3, seed=2)
