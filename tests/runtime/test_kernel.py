"""Whole-run kernel on the hand-written 3DMC: determinism, smoke runs, abort, variants."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from drlspec.runtime.api import RunResult, final_window, run_one
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, Schedule
from drlspec.runtime.features import TabularGrid

from .reference_configs import envs_3dmc as env
from .reference_configs import envs_3dmc_crl as env_crl
from .reference_configs import schemes_3dmc as schemes


def _run(label: str, episodes: int = 4, seed: int = 1, **kw) -> RunResult:
    module = env_crl if label.startswith("CRL") else env
    return run_one(module, schemes.scheme(label, **kw), episodes, np.random.SeedSequence(seed))


def test_same_seed_bit_identical():
    a, b = _run("DRL-ObsF-Ind"), _run("DRL-ObsF-Ind")
    assert np.array_equal(a.returns, b.returns) and np.array_equal(a.steps, b.steps)
    c = _run("DRL-ObsF-Ind", seed=2)
    assert not np.array_equal(a.returns, c.returns)


def test_smoke_shapes_and_ranges():
    r = _run("DRL-ObsF-Ind", episodes=5)
    assert r.returns.shape == (5, 2) and r.steps.shape == (5,)
    assert r.performance.shape == (5,)
    assert np.all(r.returns <= 0) and np.all(r.steps <= 5000) and np.all(r.steps > 0)
    # individual half-goal rewards: each agent's return ≥ −steps
    assert np.all(r.returns >= -r.steps[:, None])
    assert np.all(r.performance == r.returns.mean(axis=1))


def test_crl_return_is_minus_steps_plus_one():
    r = _run("CRL-9a", episodes=3)
    solved = r.steps < 5000
    assert np.all(r.returns[solved, 0] == -(r.steps[solved] - 1))


@pytest.mark.parametrize("label", ["DRL-ObsL-CAdec", "DRL-ObsF-CAinc", "DRL-ObsL-Lenient", "CRL-5a"])
def test_schemes_run(label):
    r = _run(label, episodes=3)
    assert np.all(np.isfinite(r.returns))


def test_run_step_budget_abort():
    r = _run("DRL-ObsL-Ind", episodes=6, run_step_budget=3000)
    cut = np.nonzero(r.steps.cumsum() > 3000)[0][0]
    assert np.all(r.steps[cut:] == 5000) and np.all(r.returns[cut:] == -5000.0)


def test_single_trace_update_differs_from_results_era():
    a = _run("DRL-ObsF-Ind", episodes=3)
    b = _run("DRL-ObsF-Ind", episodes=3, trace_update="single")
    assert not np.array_equal(a.returns, b.returns)


def _tabular_cfg(trace: str, lam: float, coord: str):
    nodes = (np.linspace(-1.2, 0.6, 10), np.linspace(-0.07, 0.07, 8))
    ex = Exploration("softmax", Schedule(0.5, "pct5", 2.0), form="plain", offset=1.0)
    learners = tuple(
        LearnerConfig(
            TabularGrid(nodes),
            np.array(sidx),
            np.array([[-1.0], [0.0], [1.0]]),
            np.array([k]),
            0.3,
            0.99,
            lam,
            ex,
            trace,
        )
        for k, sidx in enumerate(([0, 1], [2, 3]))
    )
    base = schemes.scheme("DRL-ObsL-Ind")
    co = Coordination(
        coord, lenient_k=1.5, lenient_beta=0.9, lenient_test="post_decay", ca_bias=True, ca_clip_lo=0.0, ca_clip_hi=1.0
    )
    return dataclasses.replace(base, learners=learners, coordination=co, sync_exploration=True)


@pytest.mark.parametrize(("trace", "lam", "coord"), [("replacing", 0.9, "lenient"), ("none", 0.0, "cadec")])
def test_tabular_learners_run(trace, lam, coord):
    cfg = _tabular_cfg(trace, lam, coord)
    r = run_one(env, cfg, 3, np.random.SeedSequence(4))
    assert np.all(np.isfinite(r.returns)) and np.all(r.steps > 0)


def test_final_window_matlab_convention():
    w = final_window(300)
    assert (w.start, w.stop) == (269, 300)
    assert final_window(2000).stop - final_window(2000).start == 201
    assert final_window(100).stop - final_window(100).start == 11


def test_env_reward_slots_checked():
    with pytest.raises(ValueError, match="reward slots"):
        run_one(env_crl, schemes.scheme("DRL-ObsF-Ind"), 1, np.random.SeedSequence(0))


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"max_steps": 0}, "max_steps must be at least 1"),
        ({"run_step_budget": -1}, "run_step_budget"),
        ({"learners": ()}, "at least one learner"),
        ({"coordination": Coordination("cadec", ca_lag=3)}, "ca_lag"),
    ],
)
def test_run_config_refuses_meaningless_runs(change, message):
    with pytest.raises(ValueError, match=message):
        dataclasses.replace(schemes.scheme("DRL-ObsF-Ind"), **change)
