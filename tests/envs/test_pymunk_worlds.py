"""The pymunk worlds: the kinematic worlds' variables and interface, with contact by collision."""

from __future__ import annotations

import inspect
import math
import warnings
from collections.abc import Callable, Iterator
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test
from world_helpers import ROOT, Step, kinematic_env, pymunk_packages, pymunk_spec, trajectory, vector

from drlspec.api import has_errors, load_spec, validate
from drlspec.envs.simulators import _pymunk_space as contact
from drlspec.envs.simulators import biped_dribbling, differential_robot_pushing, pymunk_dribbling, pymunk_pushing
from drlspec.resolved.simulators import PUSHING
from drlspec.runtime import has_compiled_form, run_one

P, D = pymunk_pushing.SLOTS, pymunk_dribbling.SLOTS


def pushing_state(**values: float) -> np.ndarray:
    """A pushing state vector with the given variables set (the rest 0)."""
    return vector(P, values)


def run(step: Step, s: np.ndarray, action: tuple[float, ...], steps: int, seed: int = 0) -> list[np.ndarray]:
    """The states after each of ``steps`` steps under one constant action."""
    rng, out, states = np.random.default_rng(seed), np.empty_like(s), []
    for _ in range(steps):
        step(s, np.array(action), rng, out)
        s = out.copy()
        states.append(s)
    return states


@pytest.fixture(scope="module")
def push_step() -> Step:
    return pymunk_pushing.make_step({"noise": 0.0})


def test_both_worlds_share_the_layout_and_units_of_the_kinematic_ones() -> None:
    """From one start, driving straight far from the ball, both fidelities write the same vector."""
    for kinematic, physical, slots, action in (
        (differential_robot_pushing, pymunk_pushing, P, (45.0, 0.0)),
        (biped_dribbling, pymunk_dribbling, D, (-50.0, 30.0, 0.0)),
    ):
        assert physical.SLOTS == kinematic.SLOTS
        s = np.zeros(len(slots))
        kinematic.make_reset({})(s, np.random.default_rng(4))
        if kinematic is biped_dribbling:
            s[D["ball_x"]] = 2000.0  # out of reach, so neither world's contact plays a part
        ours = run(physical.make_step({}), s.copy(), action, 3, seed=9)
        theirs = run(kinematic.make_step({}), s.copy(), action, 3, seed=9)
        np.testing.assert_allclose(ours, theirs, rtol=1e-9, atol=1e-9)


def test_acceleration_and_speed_limits_hold(push_step: Step) -> None:
    states = run(push_step, pushing_state(robot_x=100.0, robot_y=700.0), (500.0, 9.0), 6)
    speeds = [0.0] + [s[P["speed"]] for s in states]
    omegas = [0.0] + [s[P["true_omega"]] for s in states]
    assert np.allclose(np.diff(speeds)[:2], 30.0) and max(speeds) == 60.0
    assert np.allclose(np.diff(omegas)[:2], 2.5) and max(omegas) == 5.0
    gait = run(pymunk_dribbling.make_step({"noise": 0.0}), np.zeros(len(D)), (-100.0, 99.0, -99.0), 4)
    assert [g[D["speed_x"]] for g in gait] == [1.0] * 4  # the forward offset
    assert gait[0][D["speed_y"]] == pytest.approx(40 / 3) and gait[-1][D["speed_y"]] == 40.0
    assert gait[0][D["speed_theta"]] == -20.0 and gait[-1][D["speed_theta"]] == -40.0


def _push(step: Step, offset: float, steps: int = 12) -> list[np.ndarray]:
    """The robot drives north at the ball, which sits ``offset`` mm to its left (its +y side)."""
    s = pushing_state(robot_x=400.0 - offset, robot_y=200.0, robot_theta=90.0, ball_x=400.0, ball_y=290.0)
    s[P["speed"]] = 60.0
    return run(step, s, (60.0, 0.0), steps)


def test_a_pushed_ball_moves_then_rolls_to_a_stop(push_step: Step) -> None:
    pushed = _push(push_step, 0.0, 5)[-1]
    assert pushed[P["ball_speed"]] > 60.0 and pushed[P["ball_y"]] > 290.0
    pushed[P["speed"]] = 0.0
    rolling = run(push_step, pushed, (0.0, 0.0), 60)
    speeds = np.array([pushed[P["ball_speed"]]] + [s[P["ball_speed"]] for s in rolling])
    moving = speeds[speeds > 3.0]
    assert np.allclose(-np.diff(moving), 15.0 * 0.2)  # rolling friction F_r = 15 mm/s²
    assert speeds[-1] == 0.0 and rolling[-1][P["ball_y"]] == rolling[-2][P["ball_y"]]
    assert rolling[-1][P["robot_y"]] == pytest.approx(pushed[P["robot_y"]])


def test_the_outline_deflects_an_off_centre_ball(push_step: Step) -> None:
    """The robot drives north (90°) at the ball; where its outline meets the ball sets where it goes.

    Centred in the notch, or on a horn's flat face, the ball goes straight; on a notch bevel it
    is pushed across the centre line; on a front corner it glances off outward. (``offset`` > 0:
    the ball is on the robot's right, east of its centre line.)
    """

    def direction(offset: float) -> float:
        return float(_push(push_step, offset)[-1][P["ball_direction"]])

    assert direction(0.0) == pytest.approx(90.0, abs=0.5) and direction(25.0) == pytest.approx(90.0, abs=0.5)
    bevel_right, bevel_left = direction(10.0), direction(-10.0)
    corner_right, corner_left = direction(50.0), direction(-50.0)
    assert bevel_right > 100.0 and bevel_left < 80.0 and bevel_right - 90.0 == pytest.approx(90.0 - bevel_left)
    assert corner_right < 70.0 and corner_left > 110.0 and 90.0 - corner_right == pytest.approx(corner_left - 90.0)


def test_goal_fires_when_the_ball_crosses_between_the_posts(push_step: Step) -> None:
    for ball_x, scored in ((420.0, True), (300.0, False), (490.0, False)):
        s = pushing_state(robot_x=100.0, robot_y=700.0, ball_x=ball_x, ball_y=5.0, ball_speed=50.0)
        s[P["ball_direction"]] = -90.0
        after = run(push_step, s, (0.0, 0.0), 1)[0]
        assert after[P["ball_y"]] < 0.0
        assert after[P["goal"]] == float(scored)
        assert after[P["goal_offset"]] == (pytest.approx(20.0) if scored else 0.0)


def test_same_seed_same_trajectory_and_a_step_is_a_function_of_the_state() -> None:
    def chase(seed: int) -> np.ndarray:
        reset, step = pymunk_pushing.make_reset({}), pymunk_pushing.make_step({})
        return trajectory(reset, step, len(P), seed, lambda t, s: (60.0, 2.0 if s[P["gamma"]] > 0 else -2.0), 150, 3)

    assert np.array_equal(chase(3), chase(3))
    assert not np.array_equal(chase(3), chase(4))
    step = pymunk_pushing.make_step({})
    touching = _push(step, 10.0, 4)[-2]
    first = run(step, touching.copy(), (60.0, 2.0), 1, seed=5)[0]
    run(step, _push(step, -20.0, 8)[-1], (30.0, -2.0), 5)
    assert np.array_equal(run(step, touching.copy(), (60.0, 2.0), 1, seed=5)[0], first)


def test_the_broad_phase_skips_the_engine_without_changing_the_result() -> None:
    space = contact.ContactSpace(pymunk_pushing.MIABOT, contact.BallModel(21.35, 46.0, 15.0), 10)
    robot, ball, command = (100.0, 600.0, 33.0), (400.0, 200.0, 80.0, 120.0), (55.0, 0.0, 4.7)
    assert space._apart(robot, ball, command, 0.2)
    coasted, simulated = space._coast(robot, ball, command, 0.2), space._collide(robot, ball, command, 0.2)
    np.testing.assert_allclose(np.concatenate(coasted), np.concatenate(simulated), rtol=1e-12)


def test_dribbling_feet_push_the_ball_ahead_which_then_stops() -> None:
    step = pymunk_dribbling.make_step({"noise": 0.0})
    s = np.zeros(len(D))
    pymunk_dribbling.make_reset({"noise": 0.0})(s, np.random.default_rng(0))
    states = run(step, s, (100.0, 0.0, 0.0), 40)
    assert min(x[D["true_rho"]] for x in states) < pymunk_dribbling.FEET_FRONT + pymunk_dribbling.BALL_RADIUS + 1
    assert states[-1][D["ball_x"]] > states[-1][D["robot_x"]] + 140.0
    assert max(x[D["ball_speed"]] for x in states) > 150.0
    assert abs(states[-1][D["ball_y"]]) < 50.0  # only the kick-direction noise moves it sideways
    stopped = run(step, states[-1], (-100.0, 0.0, 0.0), 20)
    assert stopped[-1][D["ball_speed"]] == 0.0


# --- the generated environments of a spec that chooses `world: pymunk` ---


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Callable[[str], ModuleType]]:
    """``generated(module)`` imports a module of the pymunk variants of both problems."""
    yield from pymunk_packages(tmp_path_factory.mktemp("pymunk_envs"))


def test_the_spec_chooses_the_world_and_an_unknown_one_is_refused_where_it_is_written(tmp_path: Path) -> None:
    spec = pymunk_spec(tmp_path, "ball_pushing.yaml", "ball_pushing", PUSHING.name)
    assert not has_errors(validate(str(spec)))
    assert load_spec(str(spec)).spec.dynamics.world == "pymunk"  # type: ignore[union-attr]
    assert load_spec(str(ROOT / "specs" / "ball_pushing.yaml")).spec.dynamics.world == "kinematic"  # type: ignore[union-attr]
    spec.write_text(spec.read_text(encoding="utf-8").replace("world: pymunk", "world: bullet"), encoding="utf-8")
    (finding,) = [f for f in validate(str(spec)) if f.severity == "error"]
    line = spec.read_text(encoding="utf-8").splitlines().index("  world: bullet") + 1
    assert (finding.path, finding.line, finding.column) == ("dynamics.world", line, 10)


def checker_warnings(module: ModuleType) -> list[str]:
    """Run Gymnasium's check_env and PettingZoo's parallel API and seed tests; the warnings they gave."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(module.gym_env(), skip_render_check=True)
        parallel_api_test(module.parallel_env(), num_cycles=100)
        parallel_seed_test(module.parallel_env)
    return [str(w.message) for w in caught]


@pytest.mark.parametrize("problem", ["ball_pushing", "ball_dribbling"])
def test_generated_env_uses_the_pymunk_world_and_passes_the_checkers(generated: Any, problem: str) -> None:
    """The checkers pass without a warning on both worlds (bounds: see test_observation_bounds.py)."""
    module = generated(f"{problem}_pymunk.env")
    assert "pymunk" in module.simulator.__name__ and "@njit" not in inspect.getsource(module.step)
    assert checker_warnings(module) == checker_warnings(kinematic_env(problem)) == []


def test_terminal_tests_of_the_spec_read_the_pymunk_state(generated: Any) -> None:
    env = generated("ball_pushing_pymunk.env")
    s = pushing_state(robot_x=400.0, robot_y=700.0, ball_x=420.0, ball_y=5.0, ball_speed=50.0)
    s[P["ball_direction"]] = -90.0
    after = run(env.step, s, (0.0, 0.0), 1)[0]
    assert env.success(after) and after[P["goal"]] == 1.0
    inside = pushing_state(robot_x=400.0, robot_y=700.0, ball_x=400.0, ball_y=200.0)
    assert not env.success(inside) and not env.failure(inside)
    assert env.failure(pushing_state(robot_x=-1.0, robot_y=700.0, ball_x=400.0, ball_y=200.0))


def test_a_pymunk_scheme_trains_on_the_python_path(generated: Any) -> None:
    scheme = generated("ball_pushing_pymunk.schemes.drl_ind")
    assert not has_compiled_form(scheme, scheme.RUN)
    first = run_one(scheme, scheme.RUN, 3, np.random.SeedSequence(1))
    again = run_one(scheme, scheme.RUN, 3, np.random.SeedSequence(1))
    assert np.array_equal(first.returns, again.returns) and np.array_equal(first.steps, again.steps)
    assert first.steps.min() > 0


def go_to_ball(s: np.ndarray) -> tuple[float, float]:
    """Turn toward the ball (corrected by the alignment φ), full speed once it is ahead."""
    wanted = np.clip(0.2 * s[P["gamma"]] - 0.1 * s[P["phi"]], -5, 5)
    omega = s[P["omega"]]
    return (60.0 if abs(s[P["gamma"]]) < 10 else 15.0), (
        2.0 if wanted > omega + 1 else -2.0 if wanted < omega - 1 else 0.0
    )


def goal_rate(world: Any, env: ModuleType, episodes: int = 300) -> float:
    """Fraction of greedy-test episodes the scripted controller scores, with the spec's terminal tests."""
    reset, step = world.make_reset({"test_start": True}), world.make_step({"test_start": True})
    rng, s, out, goals = np.random.default_rng(11), np.zeros(len(P)), np.zeros(len(P)), 0
    for _ in range(episodes):
        reset(s, rng)
        for _ in range(env.MAX_STEPS):
            step(s, np.array(go_to_ball(s)), rng, out)
            s[:] = out
            if env.success(s) or env.failure(s):
                goals += bool(env.success(s))
                break
    return goals / episodes


def test_a_scripted_pusher_scores_on_pymunk_about_as_on_kinematic(generated: Any) -> None:
    env = generated("ball_pushing_pymunk.env")
    kinematic, physical = goal_rate(differential_robot_pushing, env), goal_rate(pymunk_pushing, env)
    print(f"scripted go-to-ball, greedy-test starts: kinematic {kinematic:.1%}, pymunk {physical:.1%}")
    assert 0.35 <= physical <= 0.9 and abs(physical - kinematic) < 0.25
    assert math.isclose(goal_rate(pymunk_pushing, env, 20), goal_rate(pymunk_pushing, env, 20))
