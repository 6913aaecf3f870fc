"""``tune-source --method rollouts``: the smooth world against the compiled one, the NLP, the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import casadi
import numpy as np
import pytest
from drlspec_cli.app import app
from typer.testing import CliRunner

from drlspec.envs.simulators import biped_dribbling as world
from drlspec.errors import UsageError
from drlspec.experiments.source_eval import SourceEvaluation
from drlspec.experiments.source_tune import _scheme, choose_method
from drlspec.spec.build import load_spec
from drlspec.transfer.smooth_dribbling import OBSERVED, WORLD_STATE, Relaxation, step_function
from drlspec.transfer.tune import TuneResult
from drlspec.transfer.tune_controller import LinearController
from drlspec.transfer.tune_rollout import RolloutSettings, fit_rollouts, rollout_cost, start_states

ROOT = Path(__file__).resolve().parents[2]
SPEC = str(ROOT / "specs" / "dribbling.yaml")
PARAMETERS = {**world.settings({})[0].model_dump(), "time_step": 0.2}
TIGHT = Relaxation(saturation=1e-6, contact=1e-3, angle=1e-6)
runner = CliRunner()


def _compiled_mean_step(s: np.ndarray, a: np.ndarray) -> np.ndarray:
    """The compiled world's step with every noise draw at its mean (velocity factor 1, kick noise 0)."""
    p, dt = world.settings(PARAMETERS)
    max_change, spread, low, high = world.gait_limits(p)
    vx, vy, vt = world.gait_speeds(s, a, 0.0, max_change, spread, low, high)
    out = s.copy()
    world.move(s, vx, vy, vt, 0.0, 0.0, p.ball_friction, dt, *p.target, p.contact_radius, out)
    world.observe(out, 1.0)
    return out


def _relaxation_inactive(s: np.ndarray, a: np.ndarray, after: np.ndarray) -> bool:
    """No kink of the relaxed world within a margin: saturations, friction stop, contact test, angle wrap."""
    p, dt = world.settings(PARAMETERS)
    max_change, _, low, high = world.gait_limits(p)
    speeds = (world.SPEED_X, world.SPEED_Y, world.SPEED_THETA)
    for j, slot in enumerate(speeds):
        change = a[j] - s[slot]
        requested = s[slot] + np.clip(change, -max_change[j], max_change[j])
        if min(abs(abs(change) - max_change[j]), abs(requested - low[j]), abs(requested - high[j])) < 1e-2:
            return False
    ball = s[world.BALL_SPEED]
    if ball != 0.0 and abs(ball - 2 * p.ball_friction * dt) < 1e-2:
        return False
    if abs(after[world.TRUE_RHO] - p.contact_radius) < 0.05:
        return False
    return bool(abs(after[world.TRUE_GAMMA]) < 170 and abs(after[world.TRUE_PHI]) < 170)


def _visited_pairs(count: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """(state, request) pairs along noisy episodes of the later code's controller plus random requests."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(7)))
    reset, step = world.make_reset(PARAMETERS), world.make_step(PARAMETERS)
    s, s_next = np.zeros(len(world.SLOTS)), np.zeros(len(world.SLOTS))
    pairs: list[tuple[np.ndarray, np.ndarray]] = []
    while len(pairs) < count:
        reset(s, rng)
        for _ in range(150):
            rho, gamma, phi = s[world.RHO], s[world.GAMMA], s[world.PHI]
            a = np.array([1.3 * rho - 0.5 * abs(gamma) - 0.5 * abs(phi), -9 * phi, 5 * gamma - 2 * phi])
            a = np.clip(a + rng.uniform(-15, 15, 3), [0, -40, -40], [100, 40, 40])
            pairs.append((s.copy(), a))
            step(s, a, rng, s_next)
            s[:] = s_next
    return pairs


def test_the_smooth_world_matches_the_compiled_one_where_nothing_is_relaxed():
    step = step_function(PARAMETERS, TIGHT)
    slots = [world.SLOTS[n] for n in WORLD_STATE]
    checked = kicked = rolled = 0
    for s, a in _visited_pairs(600):
        expected = _compiled_mean_step(s, a)
        z, o = step(s[slots], a)
        if not _relaxation_inactive(s, a, expected) or np.max(np.abs(np.array(o).ravel()[1:])) > 170:
            continue  # near a kink, or beyond the angle wrap the smooth world leaves out
        np.testing.assert_allclose(np.array(z).ravel(), expected[slots], rtol=1e-7, atol=1e-5)
        truth = expected[[world.TRUE_RHO, world.TRUE_GAMMA, world.TRUE_PHI]]
        np.testing.assert_allclose(np.array(o).ravel(), truth, rtol=1e-7, atol=1e-5)
        checked += 1
        kicked += int(expected[world.TRUE_RHO] < PARAMETERS["contact_radius"])
        rolled += int(expected[world.BALL_SPEED] > 0 and s[world.BALL_SPEED] > 0)
    assert checked > 200 and kicked > 20 and rolled > 50, (checked, kicked, rolled)


def test_the_relaxed_source_is_the_generated_one_inside_its_ranges():
    loaded = load_spec(SPEC, "DRL+CoSh")
    scheme, _ = _scheme(SPEC, "DRL+CoSh")
    controller = LinearController(loaded, TIGHT)
    theta, observed = casadi.SX.sym("t", controller.size), casadi.SX.sym("o", 3)
    request = casadi.Function("r", [theta, observed], [controller.request(theta, observed)])
    rng = np.random.default_rng(3)
    for _ in range(50):
        rho, gamma, phi = rng.uniform(20, 70), rng.uniform(-4, 4), rng.uniform(-4, 4)
        s, v = np.zeros(int(scheme.N_STATE)), np.zeros(3)
        s[[0, 1, 2, 17, 18]] = rho, gamma, phi, abs(gamma), abs(phi)
        scheme.RUN.transfer.source(s, v)
        mine = np.array(request(controller.initial(), [rho, gamma, phi])).ravel()
        np.testing.assert_allclose(mine, v, atol=1e-4)


def test_the_nlp_lowers_its_own_surrogate_from_the_shipped_gains():
    """Tiny case; it fails if IPOPT makes no progress or the cost ignores the gains."""
    loaded = load_spec(SPEC, "DRL+CoSh")
    scheme, _ = _scheme(SPEC, "DRL+CoSh")
    settings = RolloutSettings(horizon=6, starts=6, start_episodes=1, max_iterations=40)
    fit = fit_rollouts(scheme, loaded, settings, seed=11)
    assert fit.starts == 6 and fit.iterations > 0
    assert fit.surrogate_after < fit.surrogate_before - 1.0, (fit.surrogate_before, fit.surrogate_after)
    assert any(f.gains_after != f.gains_before for f in fit.fitted)
    again = fit_rollouts(scheme, loaded, settings, seed=11)
    assert again.fitted == fit.fitted  # seeded start states, deterministic solver


def test_start_states_are_seeded_and_the_cost_reads_the_gains():
    loaded = load_spec(SPEC, "DRL+CoSh")
    scheme, _ = _scheme(SPEC, "DRL+CoSh")
    settings = RolloutSettings(horizon=5, starts=4, start_episodes=1)
    first, second = start_states(scheme, loaded, settings, 5), start_states(scheme, loaded, settings, 5)
    np.testing.assert_array_equal(first, second)
    assert not np.array_equal(first, start_states(scheme, loaded, settings, 6))
    controller = LinearController(loaded, settings.relaxation)
    cost = rollout_cost(controller, PARAMETERS, settings)
    z0, o0 = first[0, [world.SLOTS[n] for n in WORLD_STATE]], first[0, [world.SLOTS[n] for n in OBSERVED]]
    stopped = controller.initial() * 0.0
    assert float(cost(stopped, z0, o0)) != pytest.approx(float(cost(controller.initial(), z0, o0)))


def test_rollouts_refuse_other_problems_and_policy_mixups():
    refused = runner.invoke(app, ["tune-source", str(ROOT / "specs" / "inwalk_kicking.yaml"), "--source",
                                  "DRL+CoSh-SrcHQ", "--method", "rollouts"])  # fmt: skip
    assert refused.exit_code == 2, refused.output
    assert "--method rollouts supports the linear sources of the biped_dribbling kinematic world" in refused.output
    assert "Traceback" not in refused.output
    with pytest.raises(UsageError, match="give --policy"):
        choose_method("policy", None)
    with pytest.raises(UsageError, match="drop --policy"):
        choose_method("rollouts", "run.npz")
    assert choose_method(None, None) == "rollouts" and choose_method(None, "run.npz") == "policy"


def test_tune_source_by_rollouts_end_to_end(tmp_path: Path):
    out = tmp_path / "results"
    result = runner.invoke(app, ["tune-source", SPEC, "--source", "DRL+CoSh", "--horizon", "5", "--starts", "4",
                                 "--start-episodes", "1", "--max-iterations", "15", "--episodes", "3",
                                 "--out", str(out)])  # fmt: skip
    assert result.exit_code == 0, result.output
    assert "start states × 5 steps of the smooth kinematic world" in result.output
    assert "NLP surrogate fitness" in result.output and "source alone: fitness" in result.output
    report = json.loads((out / "DRL+CoSh" / "tuned.json").read_text())
    assert report["method"] == "rollouts" and report["nlp"]["surrogate_after"] <= report["nlp"]["surrogate_before"]
    assert {f["dimension"] for f in report["fitted"]} == {"v_x", "v_y", "v_theta"}
    assert runner.invoke(app, ["validate", str(out / "DRL+CoSh" / "tuned_spec.yaml")]).exit_code == 0


def test_the_report_says_when_the_tuned_source_is_no_better():
    def alone(value: float) -> SourceEvaluation:
        return SourceEvaluation("DRL+CoSh", 1, 3, 0, "fitness", value, [value], 10.0, 0.0)

    nlp: dict[str, float | int | str] = {"surrogate_before": 60.0, "surrogate_after": 20.0}
    nlp |= {"status": "Solve_Succeeded", "iterations": 9, "seconds": 1.0}
    worse = TuneResult("DRL+CoSh", "rollouts", "x", 4, [], alone(50.0), alone(55.0), [], nlp)
    better = TuneResult("DRL+CoSh", "rollouts", "x", 4, [], alone(50.0), alone(45.0), [], nlp)
    assert not worse.improved() and "does not improve the true fitness" in worse.text()
    assert better.improved() and "does not improve" not in better.text()
    goals = TuneResult("k", "rollouts", "x", 4, [], alone(30.0), alone(35.0), [], nlp, higher_is_better=True)
    assert goals.improved()
