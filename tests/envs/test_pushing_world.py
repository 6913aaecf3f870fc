"""The kinematic ball-pushing world computes what the original code computes (docs/code-facts.md §4)."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from world_helpers import Step, advance, compiled, kinematic_env, trajectory, vector

from drlspec.envs.simulators import _geometry as geo
from drlspec.envs.simulators import differential_robot_pushing as world

S = world.SLOTS


def state(**values: float) -> np.ndarray:
    """A vector with the named slots set (ball at rest far away unless given)."""
    return vector(S, {"ball_x": 400.0, "ball_y": 200.0, "robot_x": 400.0, "robot_y": 700.0} | values)


def drive(step: Step, s: np.ndarray, v_x: float, d_omega: float, seed: int = 0) -> np.ndarray:
    """The state after one step requesting speed ``v_x`` and turn-rate change ``d_omega``."""
    return advance(step, s, (v_x, d_omega), seed)


def test_acceleration_limit_caps_each_steps_change(noiseless: Any) -> None:
    _, step = noiseless
    out = drive(step, state(), 60.0, 5.0)
    assert out[S["speed"]] == 30.0 and out[S["true_omega"]] == 2.5
    out = drive(step, state(speed=50.0, true_omega=1.0), 20.0, -2.0)
    assert out[S["speed"]] == 20.0 and out[S["true_omega"]] == -1.0


def test_speed_limits_clip_after_the_noise(noisy: Any) -> None:
    _, step = noisy
    for seed in range(20):
        out = drive(step, state(speed=60.0, true_omega=5.0), 60.0, 2.0, seed)
        assert out[S["speed"]] <= 60.0 and out[S["true_omega"]] <= 5.0


def test_velocity_noise_is_one_multiplicative_draw_with_bounded_spread(noisy: Any) -> None:
    _, step = noisy
    ratios = []
    for seed in range(200):
        out = drive(step, state(speed=30.0, true_omega=2.0), 30.0, 0.0, seed)
        ratios.append((out[S["speed"]] / 30.0 - 1.0, out[S["true_omega"]] / 2.0 - 1.0))
    r = np.array(ratios)
    assert np.all(np.abs(r[:, 0]) <= 0.0015 + 1e-12) and np.all(np.abs(r[:, 1]) <= 0.0003 + 1e-12)
    assert np.all(np.sign(r[:, 0]) == np.sign(r[:, 1]))  # one draw for both components
    assert r[:, 0].max() == pytest.approx(0.0015) and r[:, 0].min() == pytest.approx(-0.0015)


def test_ball_rolls_and_friction_decelerates_it(noiseless: Any) -> None:
    _, step = noiseless
    s = state(ball_x=100.0, ball_y=100.0, ball_speed=100.0, ball_direction=0.0)
    out = drive(step, s, 0.0, 0.0)
    assert out[S["ball_x"]] == pytest.approx(120.0) and out[S["ball_y"]] == pytest.approx(100.0)
    assert out[S["ball_speed"]] == pytest.approx(math.sqrt(100.0**2 - 2 * 15 * 100.0 * 0.2))
    for _ in range(100):
        out = drive(step, out, 0.0, 0.0)
    assert out[S["ball_speed"]] == 0.0
    # The ball stops once V ≤ 2·F_r·Ts = 6 mm/s.
    assert geo.rolled_speed(6.5, 15.0, 0.2) == pytest.approx(math.sqrt(6.5**2 - 6 * 6.5))
    assert geo.rolled_speed(6.0, 15.0, 0.2) == 0.0


def _ball_at(bearing: float, distance: float, robot: tuple[float, float], heading: float) -> dict[str, float]:
    angle = math.radians(heading + bearing)
    return {"ball_x": robot[0] + distance * math.cos(angle), "ball_y": robot[1] + distance * math.sin(angle)}


@pytest.mark.parametrize(
    ("bearing", "distance", "kicked"),
    [(0.0, 50.0, True), (34.0, 60.0, True), (-34.0, 64.0, True), (36.0, 50.0, False), (0.0, 66.0, False)],
)
def test_contact_rule_kicks_only_within_radius_and_angle(
    noiseless: Any, bearing: float, distance: float, kicked: bool
) -> None:
    _, step = noiseless
    # The robot drives at 30 mm/s heading −90° from (400, 700): it is at (400, 694) after the step.
    ball = _ball_at(bearing, distance, (400.0, 694.0), -90.0)
    out = drive(step, state(speed=30.0, robot_theta=-90.0, ball_direction=-90.0, **ball), 30.0, 0.0)
    assert out[S["true_rho"]] == pytest.approx(distance) and out[S["true_gamma"]] == pytest.approx(bearing)
    assert out[S["ball_speed"]] == (pytest.approx(1.5 * 30.0) if kicked else 0.0)


def test_kick_follows_the_updated_heading_and_the_previous_ball_direction(noiseless: Any) -> None:
    _, step = noiseless
    ball = _ball_at(0.0, 40.0, (400.0, 694.0), -89.0)
    s = state(speed=30.0, true_omega=5.0, robot_theta=-90.0, ball_direction=-80.0, **ball)
    out = drive(step, s, 30.0, 0.0)
    new_heading = -90.0 + 5.0 * 0.2
    assert out[S["robot_theta"]] == pytest.approx(new_heading)
    assert out[S["ball_direction"]] == pytest.approx(new_heading)
    expected = (5.0 + 1.5 * 30.0) * math.cos(math.radians(-80.0 - new_heading))
    assert out[S["ball_speed"]] == pytest.approx(expected)


def test_turning_speed_also_moves_the_robot_sideways(noiseless: Any) -> None:
    _, step = noiseless
    out = drive(step, state(true_omega=5.0, robot_theta=0.0), 0.0, 0.0)
    assert out[S["robot_x"]] == pytest.approx(400.0) and out[S["robot_y"]] == pytest.approx(701.0)
    assert out[S["robot_theta"]] == pytest.approx(1.0)


def test_beta_quirk_forces_beta_to_90_degrees_below_the_x_plus_y_line() -> None:
    # Robot at (300, 400) heading −90°; ball straight ahead at (300, 100): (bx − tx) + (by − ty) < 0.1.
    rho, gamma, phi = geo.relative_geometry(300.0, 400.0, -90.0, 300.0, 100.0, 400.0, 0.0, True)
    _, _, phi_exact = geo.relative_geometry(300.0, 400.0, -90.0, 300.0, 100.0, 400.0, 0.0, False)
    alpha = math.degrees(math.atan2(100.0, 400.0))  # the target (400, 0) is at (400, 100) in the robot frame
    assert rho == pytest.approx(300.0) and gamma == pytest.approx(0.0)
    assert phi == pytest.approx(alpha + 90.0)  # β = −90°: negative, the ball's bearing is below the target's
    assert phi_exact == pytest.approx(
        alpha + math.degrees(math.acos(50000 / (math.hypot(400, 100) * math.hypot(100, 100))))
    )
    # Above the line the two readings agree.
    quirk = geo.relative_geometry(300.0, 700.0, -90.0, 400.0, 200.0, 400.0, 0.0, True)
    exact = geo.relative_geometry(300.0, 700.0, -90.0, 400.0, 200.0, 400.0, 0.0, False)
    assert quirk == pytest.approx(exact)


@pytest.mark.parametrize(
    ("start", "end", "goal"),
    [
        ((400.0, 10.0), (400.0, -10.0), True),
        ((300.0, 10.0), (500.0, -10.0), True),
        ((474.0, 1.0), (474.0, -1.0), True),
        ((475.0, 1.0), (475.0, -1.0), False),
        ((325.0, 1.0), (325.0, -1.0), False),
        ((320.0, 10.0), (320.0, -10.0), False),
        ((400.0, 10.0), (400.0, 0.0), False),
        ((200.0, 10.0), (400.0, -10.0), False),
    ],
)
def test_goal_fires_exactly_when_the_step_crosses_between_the_posts(
    start: tuple[float, float], end: tuple[float, float], goal: bool
) -> None:
    crossed, x = geo.goal_crossing(*start, *end, 325.0, 475.0)
    assert crossed is goal
    if goal:
        assert x == pytest.approx(start[0] + (end[0] - start[0]) * start[1] / (start[1] - end[1]))


def test_goal_and_its_offset_are_written_by_the_step(noiseless: Any) -> None:
    _, step = noiseless
    out = drive(step, state(ball_x=430.0, ball_y=5.0, ball_speed=100.0, ball_direction=-90.0), 0.0, 0.0)
    assert out[S["goal"]] == 1.0 and out[S["goal_offset"]] == pytest.approx(30.0)
    out = drive(step, state(ball_x=300.0, ball_y=5.0, ball_speed=100.0, ball_direction=-90.0), 0.0, 0.0)
    assert out[S["goal"]] == 0.0 and out[S["goal_offset"]] == 0.0


def test_perception_noise_is_one_uniform_factor_of_the_stated_size(noisy: Any) -> None:
    _, step = noisy
    s = state(robot_theta=-95.0, true_omega=3.0, speed=20.0)
    ratios = []
    for seed in range(2000):
        out = drive(step, s, 20.0, 0.0, seed)
        ratio = out[S["rho"]] / out[S["true_rho"]]
        assert out[S["gamma"]] / out[S["true_gamma"]] == pytest.approx(ratio, abs=1e-12)
        assert out[S["omega"]] / out[S["true_omega"]] == pytest.approx(ratio, abs=1e-12)
        ratios.append(ratio - 1.0)
    spread = 0.01 * 0.0025
    r = np.array(ratios)
    assert np.abs(r).max() <= spread and np.abs(r).max() > 0.95 * spread
    assert r.std() == pytest.approx(spread / math.sqrt(3), rel=0.1)


def test_perceived_values_are_clipped_but_the_truth_is_kept(noiseless: Any) -> None:
    _, step = noiseless
    out = drive(step, state(robot_theta=90.0), 0.0, 0.0)  # facing away from the ball
    assert abs(out[S["true_gamma"]]) == pytest.approx(180.0)
    assert abs(out[S["gamma"]]) == 45.0


def _starts(reset: Callable[..., None], n: int) -> np.ndarray:
    rng = np.random.default_rng(7)
    s = np.zeros(len(S))
    rows = []
    for _ in range(n):
        reset(s, rng)
        rows.append(s.copy())
    return np.array(rows)


def test_training_start_distribution() -> None:
    reset, _ = compiled(world)
    starts = _starts(reset, 3000)
    x, y, theta = starts[:, S["robot_x"]], starts[:, S["robot_y"]], starts[:, S["robot_theta"]]
    assert x.min() >= 0 and x.max() <= 800 and x.max() - x.min() > 600
    assert y.min() >= 400 and y.max() <= 800 and y.min() < 420
    assert np.abs(theta).max() <= 180
    assert starts[:, S["true_rho"]].max() <= math.hypot(400, 600)  # the field corner: ρ ≤ 880 never binds
    assert np.abs(starts[:, S["true_gamma"]]).max() <= 49.5 and np.abs(starts[:, S["true_gamma"]]).max() > 45
    assert np.abs(starts[:, S["true_phi"]]).max() <= 49.5
    assert np.all(starts[:, S["ball_x"]] == 400) and np.all(starts[:, S["ball_y"]] == 200)
    assert np.all(starts[:, S["rho"]] == np.minimum(starts[:, S["true_rho"]], 800))  # no perception noise at t=0
    bearing = np.degrees(np.arctan2(200 - y, 400 - x))
    rest = starts[:, S["ball_speed"]] == 0
    assert np.allclose(starts[rest, S["ball_direction"]], bearing[rest])


def test_greedy_test_start_distribution() -> None:
    reset, _ = compiled(world, test_start=True)
    starts = _starts(reset, 2000)
    x, y = starts[:, S["robot_x"]], starts[:, S["robot_y"]]
    assert x.min() >= 80 and x.max() <= 720 and y.min() >= 560 and y.max() <= 800
    assert starts[:, S["true_rho"]].max() <= 800
    assert np.abs(starts[:, S["true_gamma"]]).max() <= 11.25 and np.abs(starts[:, S["true_gamma"]]).max() > 10
    assert np.abs(starts[:, S["true_phi"]]).max() <= 40.5


def test_same_seed_same_trajectory_other_seed_other(noisy: Any) -> None:
    reset, step = noisy

    def weave(seed: int) -> np.ndarray:
        return trajectory(reset, step, len(S), seed, lambda t, s: (45.0, (-2.0, 0.0, 2.0)[t % 3]), 50)

    assert np.array_equal(weave(3), weave(3))
    assert not np.array_equal(weave(3), weave(4))


def _goal_rate(
    step: Callable[..., None], reset: Callable[..., None], policy: Callable[..., tuple[float, float]]
) -> float:
    """Fraction of 300 episodes scored, with the spec's terminal tests (generated env)."""
    env = kinematic_env("ball_pushing")
    rng = np.random.default_rng(11)
    s, out, goals = np.zeros(env.N_STATE), np.zeros(env.N_STATE), 0
    for _ in range(300):
        reset(s, rng)
        for _ in range(env.MAX_STEPS):
            step(s, np.array(policy(s)), rng, out)
            s[:] = out
            if env.success(s):
                goals += 1
            if env.success(s) or env.failure(s):
                break
    return goals / 300


def _go_to_ball_and_push(s: np.ndarray) -> tuple[float, float]:
    """Turn toward the ball (corrected by the alignment φ), full speed once it is ahead."""
    wanted = np.clip(0.2 * s[S["gamma"]] - 0.1 * s[S["phi"]], -5, 5)
    omega = s[S["omega"]]
    return (60.0 if abs(s[S["gamma"]]) < 10 else 15.0), (
        2.0 if wanted > omega + 1 else -2.0 if wanted < omega - 1 else 0.0
    )


def test_a_scripted_pusher_scores_at_the_rate_of_the_thesis_greedy_tests() -> None:
    """The thesis's learned policies score 62–77 % from the test starts; a hand controller does too."""
    reset, step = compiled(world, test_start=True)
    rate = _goal_rate(step, reset, _go_to_ball_and_push)
    assert 0.55 <= rate <= 0.9
    assert _goal_rate(step, reset, lambda s: (0.0, 0.0)) == 0.0


def test_terminal_tests_read_the_truth_not_the_clipped_perception() -> None:
    env = kinematic_env("ball_pushing")
    s = np.zeros(env.N_STATE)
    s[S["robot_x"]], s[S["robot_y"]], s[S["ball_x"]], s[S["ball_y"]] = 400.0, 700.0, 400.0, 200.0
    s[S["gamma"]], s[S["true_gamma"]] = 45.0, 171.0
    assert env.failure(s) and not env.success(s)
    s[S["true_gamma"]] = 169.0
    assert not env.failure(s)
    s[S["ball_y"]], s[S["goal"]] = -3.0, 1.0
    assert env.success(s)
