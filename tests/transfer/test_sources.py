"""Sources of knowledge declared in a spec: built as casadi functions, generated as njit code that
computes the same actions, clipped to the velocity limits, and executed by CoSh with any learner."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np
import pytest
from numba import njit

from drlspec.api import load_spec
from drlspec.codegen.env_plan import variable_ranges, vector_layout
from drlspec.resolved import ResolvedSpec
from drlspec.runtime import run_one
from drlspec.runtime.config import Exploration, RunConfig, Schedule
from drlspec.runtime.features import RBFGrid
from drlspec.runtime.learners.fuzzy_q import FuzzyQConfig
from drlspec.runtime.transfer import TransferConfig
from drlspec.transfer.source import build_source, evaluate_source

ROOT = Path(__file__).resolve().parents[2]
KICKING, DRIBBLING = "specs/inwalk_kicking.yaml", "specs/dribbling.yaml"


def _plan(spec: str, variant: str):
    plan = build_source(ResolvedSpec(load_spec(spec, variant)))
    assert plan is not None
    return plan


def _generated(module: str):
    sys.path.insert(0, str(ROOT))
    try:
        return importlib.import_module(f"generated.{module}")
    finally:
        sys.path.remove(str(ROOT))


def test_kicking_hiq_source_is_piecewise_in_rho():
    """HiQ (kicking facts 5): (120, −0.9φ, −φ) within 100 mm of the ball, else (120, −0.1φ, γ), clipped."""
    plan = _plan(KICKING, "DRL+CoSh-SrcHQ")
    assert plan.dimensions == ("v_x", "v_y", "v_theta") and set(plan.inputs) == {"rho", "gamma", "phi"}
    near = evaluate_source(plan, {"rho": 60.0, "gamma": 12.0, "phi": 20.0})
    far = evaluate_source(plan, {"rho": 400.0, "gamma": 12.0, "phi": 20.0})
    assert near == pytest.approx([120.0, -18.0, -20.0])
    assert far == pytest.approx([120.0, -2.0, 12.0])
    clipped = evaluate_source(plan, {"rho": 60.0, "gamma": -50.0, "phi": 85.0})
    assert clipped == pytest.approx([120.0, -70.0, -30.0])  # −76.5 → −70 mm/s, −85 → −30 °/s


def test_kicking_loq_source_never_aligns_phi():
    plan = _plan(KICKING, "DRL+NeASh-SrcLQ")
    for rho in (20.0, 500.0):
        assert evaluate_source(plan, {"gamma": 5.0, "phi": 20.0} | ({"rho": rho} if "rho" in plan.inputs else {})) == (
            pytest.approx([120.0, -2.0, 5.0])
        )


def test_inputs_are_clipped_to_their_declared_ranges_unless_asked_not_to(tmp_path: Path):
    plan = _plan(KICKING, "DRL+CoSh-SrcLQ")
    assert evaluate_source(plan, {"gamma": 5.0, "phi": 150.0})[1] == pytest.approx(-9.0)  # φ seen as 90°
    text = (
        (ROOT / KICKING)
        .read_text()
        .replace(
            "transfer: {kind: cosh, probability: 1, decay: {kind: exponential, rate: 13}, synchronized: true}",
            "transfer: {kind: cosh, probability: 1, decay: {kind: exponential, rate: 13}, clip_inputs: false}",
        )
    )
    (tmp_path / "k.yaml").write_text(text)
    raw = _plan(str(tmp_path / "k.yaml"), "DRL+CoSh-SrcLQ")
    assert evaluate_source(raw, {"gamma": 5.0, "phi": 150.0})[1] == pytest.approx(-15.0)


def test_generated_source_computes_the_casadi_function():
    """The generated njit ``source`` (straight-line casadi instructions) equals the casadi function."""
    scheme = _generated("ball_dribbling.schemes.drl_transfer")
    plan = _plan(DRIBBLING, "DRL+Transfer")
    layout = ["rho", "gamma", "phi"]
    rng = np.random.default_rng(3)
    s, v = np.zeros(scheme.N_STATE), np.zeros(scheme.N_ACTION_DIMS)
    for _ in range(200):
        rho, gamma, phi = rng.uniform([-50, -80, -80], [700, 80, 80])
        s[:3] = rho, gamma, phi
        s[17], s[18] = abs(gamma), abs(phi)
        scheme.source(s, v)
        inputs = dict(zip(layout, (rho, gamma, phi), strict=True)) | {"abs_gamma": abs(gamma), "abs_phi": abs(phi)}
        np.testing.assert_allclose(v, evaluate_source(plan, {k: inputs[k] for k in plan.inputs}), rtol=1e-12)
        assert 0.0 <= v[0] <= 100.0 and -40.0 <= v[1] <= 40.0 and -40.0 <= v[2] <= 40.0
    assert scheme.RUN.action_source == "neash_index" and scheme.RUN.transfer.source is scheme.source
    assert scheme.RUN.transfer.index_steps == (2.0, 1.0) and not scheme.RUN.transfer.synchronized
    assert scheme.UNSUPPORTED == []


TRANSFER_SCHEMES = [
    (package, spec, label)
    for package, spec in (("inwalk_kicking", KICKING), ("ball_dribbling", DRIBBLING))
    for label in load_spec(spec).spec.variants
    if "transfer" in str(load_spec(spec).spec.variants[label].overrides)
]


@pytest.mark.parametrize(("package", "spec", "label"), TRANSFER_SCHEMES, ids=[t[2] for t in TRANSFER_SCHEMES])
def test_every_generated_source_compiles_to_the_casadi_function(package: str, spec: str, label: str):
    """Piecewise sources included: the njit code takes the branches casadi takes, at random states."""
    scheme = _generated(f"{package}.schemes.{_generated(package).SCHEMES[label]}")
    loaded = load_spec(spec, label)
    plan = _plan(spec, label)
    layout = vector_layout(loaded)
    ranges = variable_ranges(loaded)
    rng = np.random.default_rng(7)
    s, v = np.zeros(scheme.N_STATE), np.zeros(scheme.N_ACTION_DIMS)
    for _ in range(300):
        values = {}
        for name in plan.inputs:
            low, high = ranges[name]
            values[name] = s[layout.index(name)] = rng.uniform(low - 0.2 * (high - low), high + 0.2 * (high - low))
        scheme.source(s, v)
        np.testing.assert_allclose(v, evaluate_source(plan, values), rtol=1e-12, atol=1e-12)


def test_generated_kicking_schemes_carry_their_transfer():
    hq = (ROOT / "generated/inwalk_kicking/schemes/drl_neash_srchq.py").read_text()
    assert "UNSUPPORTED: list[str] = []" in hq and 'action_source="neash"' in hq
    assert "v_y = -0.9 * phi if rho < 100 else -0.1 * phi" in hq and "noise_scale=25.0" in hq
    lq = (ROOT / "generated/inwalk_kicking/schemes/drl_cosh_srclq.py").read_text()
    assert 'action_source="cosh"' in lq and 'Schedule(1.0, "exp", 13.0)' in lq


class Recorder:
    """A one-dimensional Python world that records every executed action."""

    N_STATE, N_AGENTS, N_ACTION_DIMS = 1, 1, 1

    def __init__(self) -> None:
        self.executed: list[float] = []

    def reset(self, s, rng):
        s[0] = 0.0

    def step(self, s, a, rng, s_next):
        self.executed.append(float(a[0]))
        s_next[0] = min(s[0] + 0.1, 1.0)

    def rewards(self, s, a, s_next, r):
        r[0] = -abs(a[0] - 30.0) / 30.0

    def success(self, s):
        return s[0] >= 1.0

    def failure(self, s):
        return False


@njit
def _thirty(s, v):
    v[0] = 29.0  # nearest speed: 30


def test_cosh_drives_a_fuzzy_q_learner():
    """The fuzzy learner executes its own blend; under CoSh with p = 1 it executes the source's action."""
    grid = RBFGrid(centres=(np.array([0.0, 1.0]),), widths=(np.array([0.5, 0.5]),))
    ex = Exploration("egreedy", Schedule(0.5), ties="first")
    config = FuzzyQConfig(grid, np.array([0]), np.array([[0.0], [30.0], [60.0]]), np.array([0]), 0.3, 0.9, 0.5, ex)
    transfer = TransferConfig("cosh", _thirty, np.array([0.0]), np.array([60.0]), Schedule(1.0))
    world = Recorder()
    with_source = RunConfig((config,), max_steps=50, action_source="cosh", transfer=transfer)
    run_one(world, with_source, 3, np.random.SeedSequence(1))
    assert world.executed and set(world.executed) == {30.0}
    own = Recorder()
    run_one(own, RunConfig((config,), max_steps=50, rbf_cutoff=50.0), 3, np.random.SeedSequence(1))
    assert set(own.executed) != {30.0}
