"""CoSh and NeASh: the compiled kernel and the reference loop draw alike (same seed ⇒ same episodes),
and the transfer rule does what Eq. 6.1 / Algorithm 6.1 say."""

from __future__ import annotations

import dataclasses
import importlib
import sys
from pathlib import Path

import numpy as np
import pytest
from numba import njit

from drlspec.runtime import has_compiled_form, run_one, run_reference
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import TabularGrid
from drlspec.runtime.transfer import TransferConfig, nearest_row, perturb, triangular_draw

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tests.runtime.reference_configs import envs_3dmc as env


@njit
def bang_bang(s, v):
    """The 3DMC source of knowledge: push along each axis's velocity (docs/code-facts.md §10.3)."""
    v[0] = 1.0 if s[1] >= 0.0 else -1.0
    v[1] = 1.0 if s[3] >= 0.0 else -1.0


def _run(kind: str, **transfer) -> RunConfig:
    nodes = (np.linspace(-1.2, 0.6, 10), np.linspace(-0.07, 0.07, 8))
    table = np.array([[-1.0], [0.0], [1.0]])
    ex = transfer.pop("exploration", Exploration("egreedy", Schedule(0.3, "exp", 3.0)))
    q_init = transfer.pop("q_init", 0.0)
    learners = tuple(
        LearnerConfig(TabularGrid(nodes), np.array(sidx), table, np.array([k]), 0.3, 0.99, 0.9, ex, q_init=q_init)
        for k, sidx in enumerate(([0, 1], [2, 3]))
    )
    settings = {"schedule": Schedule(1.0, "exp", 4.0), **transfer}
    config = TransferConfig(kind, bang_bang, np.array([-1.0, -1.0]), np.array([1.0, 1.0]), **settings)  # type: ignore[arg-type]
    return RunConfig(learners, Coordination(), max_steps=600, action_source=kind, transfer=config)


CASES: dict[str, tuple[str, dict[str, object]]] = {
    "cosh-sync": ("cosh", {"synchronized": True}),
    "cosh-per-agent": ("cosh", {"synchronized": False, "q_init": -1.0}),
    "neash-gaussian": ("neash", {"noise_scale": 4.0, "q_init": 1.0}),
    "neash-triangular-per-agent": ("neash", {"noise": "triangular", "noise_scale": 2.0, "synchronized": False}),
    "neash-softmax-learners": (
        "neash",
        {"noise_scale": 3.0, "exploration": Exploration("softmax", Schedule(0.5, "pct5", 2.0), offset=1.0)},
    ),
}


@pytest.mark.parametrize("name", CASES)
def test_kernel_equals_reference(name):
    kind, transfer = CASES[name]
    run = _run(kind, **transfer)
    assert has_compiled_form(env, run)
    fast = run_one(env, run, 6, np.random.SeedSequence(11))
    slow = run_reference(env, run, 6, np.random.SeedSequence(11))
    np.testing.assert_array_equal(fast.steps, slow.steps)
    np.testing.assert_array_equal(fast.returns, slow.returns)
    assert fast.weights is not None and slow.weights is not None
    for mine, theirs in zip(fast.weights, slow.weights, strict=True):
        np.testing.assert_array_equal(mine, theirs)


def test_the_source_changes_the_run():
    """p = 1 throughout: CoSh executes the bang-bang rule, which climbs both hills in a few hundred steps."""
    run = _run("cosh", schedule=Schedule(1.0))
    with_source = run_one(env, run, 3, np.random.SeedSequence(2))
    alone = run_one(env, dataclasses.replace(run, action_source="own_policy"), 3, np.random.SeedSequence(2))
    assert np.all(with_source.steps < 600)
    assert not np.array_equal(with_source.steps, alone.steps)


def test_no_transfer_once_p_is_zero():
    """p = 0: the transfer rule never fires, so CoSh runs the learners' own episodes (its draws aside)."""
    run = _run("cosh", schedule=Schedule(0.0), synchronized=False)
    assert has_compiled_form(env, run)
    result = run_one(env, run, 2, np.random.SeedSequence(4))
    assert np.all(result.steps == 600)


def test_nearest_row_rounds_halves_up_like_the_original():
    grid = np.arange(0.0, 121.0, 8.0)  # kicking v_x: 1 + round(V/8)
    controls = np.array([0])
    for v, expected in ((0.0, 0), (3.9, 0), (4.0, 1), (119.0, 15), (120.0, 15), (60.0, 8)):
        assert nearest_row(grid, 0, grid.size, controls, 0, 1, np.array([v])) == expected


def test_perturbation_is_clipped_and_scaled_by_the_range():
    out = np.zeros(2)
    perturb(np.array([100.0, 0.0]), np.array([0.0, -70.0]), np.array([120.0, 70.0]), 25.0, 2.0, 0.5, out)
    np.testing.assert_allclose(out, [min(100 + 120 / 25, 120), 140 / 25])
    perturb(np.array([100.0, 0.0]), np.array([0.0, -70.0]), np.array([120.0, 70.0]), 0.0, 2.0, 0.5, out)
    np.testing.assert_allclose(out, [100.0, 0.0])


def test_triangular_draw_is_the_symmetric_triangle():
    u = np.random.default_rng(0).random(200_000)
    t = np.array([triangular_draw(x) for x in u])
    assert t.min() >= -0.5 and t.max() <= 0.5
    assert abs(t.mean()) < 0.005 and abs(t.var() - 1 / 24) < 0.002  # Tri(−½, 0, ½): variance 1/24


ROOT = Path(__file__).resolve().parents[2]
GENERATED = [
    (package, path.stem)
    for package in ("inwalk_kicking", "ball_dribbling")
    for path in sorted((ROOT / "generated" / package / "schemes").glob("drl_*.py"))
    if "transfer=TransferConfig(" in path.read_text(encoding="utf-8")
]


def test_the_shipped_transfer_schemes_are_covered():
    assert len([g for g in GENERATED if g[0] == "inwalk_kicking"]) == 4
    assert {m for p, m in GENERATED if p == "ball_dribbling"} == {"drl_transfer", "drl_cosh", "drl_neash"}


@pytest.mark.parametrize(("package", "module"), GENERATED, ids=[m for _, m in GENERATED])
def test_generated_transfer_schemes_run_alike_in_kernel_and_reference(package: str, module: str):
    scheme = importlib.import_module(f"generated.{package}.schemes.{module}")
    assert has_compiled_form(scheme, scheme.RUN)
    fast = run_one(scheme, scheme.RUN, 3, np.random.SeedSequence(5))
    slow = run_reference(scheme, scheme.RUN, 3, np.random.SeedSequence(5))
    np.testing.assert_array_equal(fast.steps, slow.steps)
    np.testing.assert_array_equal(fast.returns, slow.returns)
