"""The kinematic 'biped_kicking' world pins the facts of the original kicking code (kicking-facts facts 1–4)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from drlspec.envs.simulators import biped_kicking as world
from drlspec.envs.simulators import pymunk_kicking
from drlspec.envs.simulators.biped_kicking import (
    BALL_DIRECTION,
    BALL_SPEED,
    BALL_STATE,
    BALL_X,
    BALL_Y,
    GAMMA,
    GOAL,
    PHI,
    REQUEST_EXECUTED,
    RHO,
    ROBOT_THETA,
    ROBOT_X,
    ROBOT_Y,
    SHOT_REWARD,
    SPEED_X,
    SPEED_Y,
)

N = len(world.SLOTS)
QUIET = {"noise": 0.0}


def _functions(parameters: dict[str, Any]) -> tuple[Any, Any]:
    return world.make_reset(parameters), world.make_step(parameters)


RESET, STEP = _functions(QUIET)


def _behind_ball(gap: float = 73.9, speed: float = 120.0) -> np.ndarray:
    """Robot on the x axis behind the ball at (1500, 0), facing the goal at speed ``speed``; ball at rest."""
    s = np.zeros(N)
    s[BALL_X], s[BALL_DIRECTION] = 1500.0, 180.0
    s[ROBOT_X], s[ROBOT_THETA], s[SPEED_X] = 1500.0 + gap, 180.0, speed
    return s


def _steps(s: np.ndarray, action: tuple[float, float, float], n: int, step: Any = STEP) -> list[np.ndarray]:
    rng = np.random.default_rng(0)
    states = []
    for _ in range(n):
        nxt = np.zeros(N)
        step(s, np.array(action), rng, nxt)
        states.append(nxt)
        s = nxt
    return states


def test_a_straight_120_mm_s_kick_gives_1440_mm_s_and_rolls_about_1390_mm() -> None:
    states = _steps(_behind_ball(), (120.0, 0.0, 0.0), 12)
    kick = states[0]
    assert kick[BALL_SPEED] == pytest.approx(1440.0)
    assert kick[BALL_STATE] == 1.0 and kick[REQUEST_EXECUTED] == 1.0
    rest = next(s for s in states if s[BALL_SPEED] == 0.0)
    assert 1500.0 - rest[BALL_X] == pytest.approx(1388.7, abs=1.0)
    assert rest[SHOT_REWARD] == pytest.approx(10.0 * ((1.0 + (500.0 - rest[BALL_X]) / 500.0) ** 2 - 1.0) + 4.0)
    assert states[-1][BALL_STATE] == 3.0 and states[-1][GOAL] == 0.0


def test_while_the_ball_rolls_the_request_is_replaced_by_a_stop() -> None:
    states = _steps(_behind_ball(), (120.0, 0.0, 0.0), 5)
    assert [s[REQUEST_EXECUTED] for s in states] == [1.0, 0.0, 0.0, 0.0, 0.0]
    # 120 mm/s still requested, but the robot brakes under the 120/3 acceleration limit
    assert [s[SPEED_X] for s in states[1:4]] == pytest.approx([80.0, 40.0, 0.0])
    assert [s[BALL_STATE] for s in states[:3]] == [1.0, 2.0, 2.0]


def test_the_kick_speed_scales_with_the_square_of_the_gait_speed_and_the_alignment() -> None:
    # Moving sideways at 45° to the ball's previous direction: V0 = 0.1·|v|²·cos 45°.
    s = _behind_ball(gap=55.0)
    s[SPEED_X], s[SPEED_Y] = 60.0, 60.0
    kick = _steps(s, (60.0, 60.0, 0.0), 1)[0]
    assert kick[BALL_SPEED] == pytest.approx(0.1 * 7200.0 * math.cos(math.radians(45.0)), rel=1e-9)


def test_every_contact_overwrites_the_ball_even_with_zero_speed() -> None:
    # The ball's previous direction points at the robot: cos Δ < 0 gives V0 = 0, and the
    # direction becomes the bearing robot → ball anyway.
    s = _behind_ball()
    s[BALL_DIRECTION] = 0.0
    kick = _steps(s, (120.0, 0.0, 0.0), 1)[0]
    assert kick[BALL_SPEED] == 0.0
    assert math.cos(math.radians(kick[BALL_DIRECTION])) == pytest.approx(-1.0)
    assert kick[BALL_STATE] == 0.0 and kick[REQUEST_EXECUTED] == 1.0


def test_a_touch_below_2_mm_s_keeps_the_robot_in_control() -> None:
    s = _behind_ball(gap=50.5, speed=4.0)
    touch = _steps(s, (4.0, 0.0, 0.0), 1)[0]
    assert 0.0 < touch[BALL_SPEED] <= 2.0
    assert touch[BALL_STATE] == 0.0
    again = _steps(touch, (4.0, 0.0, 0.0), 1)[0]
    assert again[REQUEST_EXECUTED] == 1.0


def test_no_contact_at_50_mm_or_more() -> None:
    s = _behind_ball(gap=50.0 + 24.0 + 1e-6)
    assert _steps(s, (120.0, 0.0, 0.0), 1)[0][BALL_SPEED] == 0.0


def test_a_contact_while_the_ball_rolls_kicks_it_again() -> None:
    s = _behind_ball(gap=55.0)
    s[BALL_SPEED], s[BALL_STATE] = 30.0, 2.0
    nxt = _steps(s, (0.0, 0.0, 0.0), 1)[0]  # the robot brakes 120 → 80 mm/s and still catches the ball
    assert nxt[BALL_SPEED] == pytest.approx(0.1 * 80.0**2)
    assert nxt[BALL_STATE] == 1.0


def test_the_start_distribution_is_the_accepted_box() -> None:
    rng = np.random.default_rng(1)
    s = np.zeros(N)
    poses, truths = [], []
    for _ in range(2000):
        RESET(s, rng)
        poses.append((s[ROBOT_X], s[ROBOT_Y], s[ROBOT_THETA]))
        probe = s.copy()
        world.move(probe, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.2, 0.0, probe)
        truths.append((probe[RHO], probe[GAMMA], probe[PHI]))
        assert (s[BALL_X], s[BALL_Y], s[BALL_SPEED], s[BALL_STATE]) == (1500.0, 0.0, 0.0, 0.0)
        bearing = math.degrees(math.atan2(-s[ROBOT_Y], 1500.0 - s[ROBOT_X]))
        assert s[BALL_DIRECTION] == pytest.approx(bearing)
        assert s[RHO] == 800.0  # ρ ≥ 950 is perceived clipped to the observation limit
    xs, ys, thetas = np.array(poses).T
    rho, gamma, phi = np.array(truths).T
    assert xs.min() >= 400.0 and xs.max() <= 2400.0 and abs(ys).max() <= 1200.0 and abs(thetas).max() <= 180.0
    assert rho.min() >= 950.0 and rho.max() <= 1050.0
    assert abs(gamma).max() < 30.0 and abs(phi).max() < 90.0
    assert ys.min() < -800.0 and ys.max() > 800.0 and thetas.min() < 0.0 < thetas.max()


@pytest.mark.parametrize(
    ("x", "y", "goal"), [(-1.0, 1499.0, 1.0), (0.0, 0.0, 1.0), (-1.0, 1500.0, 0.0), (1.0, 0.0, 0.0)]
)
def test_the_goal_is_x_at_most_0_with_y_inside_1500(x: float, y: float, goal: float) -> None:
    s = np.zeros(N)
    s[BALL_X], s[BALL_Y], s[ROBOT_X] = x, y, 3000.0
    assert _steps(s, (0.0, 0.0, 0.0), 1)[0][GOAL] == goal


@pytest.mark.parametrize(("x", "y", "reward"), [(250.0, 0.0, 16.5), (250.0, 300.0, 12.5 + 4 * math.exp(-1.2))])
def test_the_shoot_zone_reward(x: float, y: float, reward: float) -> None:
    assert world.shot_reward(x, y, 1500.0, 0.0, 750.0) == pytest.approx(reward)


@pytest.mark.parametrize(("x", "y"), [(250.0, 700.0), (600.0, 0.0), (-10.0, 0.0)])
def test_no_shoot_zone_reward_outside_the_cone(x: float, y: float) -> None:
    assert world.shot_reward(x, y, 1500.0, 0.0, 750.0) == 0.0


@pytest.mark.parametrize(
    ("robot_x", "robot_y", "gamma", "phi"),
    [(1500.0, -100.0, 70.0, 90.0), (1400.0, -50.0, 26.565, 90.0), (1400.0, 0.0, 0.0, -90.0)],
)
def test_the_perceived_state_is_clipped_to_the_observation_limits(
    robot_x: float, robot_y: float, gamma: float, phi: float
) -> None:
    s = np.zeros(N)
    s[BALL_X], s[ROBOT_X], s[ROBOT_Y] = 1500.0, robot_x, robot_y  # true |γ| up to 90°, |φ| from 90° to 180°
    seen = _steps(s, (0.0, 0.0, 0.0), 1)[0]
    assert seen[RHO] == pytest.approx(math.hypot(1500.0 - robot_x, robot_y))
    assert seen[GAMMA] == pytest.approx(gamma, abs=1e-3) and seen[PHI] == pytest.approx(phi)


def test_the_kick_noise_has_no_fixed_term() -> None:
    """Direction σ = 20 · 0.8 · noise = 0.16° at noise 0.01 (the dribbling code's extra 0.12 is absent)."""
    _, step = _functions({"noise": 0.01})
    rng = np.random.default_rng(2)
    errors = []
    for _ in range(400):
        s, nxt = _behind_ball(), np.zeros(N)
        step(s, np.array([120.0, 0.0, 0.0]), rng, nxt)
        bearing = math.degrees(math.atan2(nxt[BALL_Y] - nxt[ROBOT_Y], nxt[BALL_X] - nxt[ROBOT_X]))
        errors.append((nxt[BALL_DIRECTION] - bearing + 180.0) % 360.0 - 180.0)
    assert np.std(errors) == pytest.approx(0.16, rel=0.15)


PYMUNK_STEP = pymunk_kicking.make_step(QUIET)
FEET_FRONT_GAP = 110.0 + 32.5 + 10.0
"""Robot reference point 10 mm behind touching: the feet box reaches 110 mm ahead, the ball's radius is 32.5 mm."""


def test_pymunk_a_frontal_touch_kicks_at_the_code_s_speed_along_the_heading() -> None:
    states = _steps(_behind_ball(gap=FEET_FRONT_GAP), (120.0, 0.0, 0.0), 12, PYMUNK_STEP)
    kick = states[0]
    assert kick[BALL_SPEED] == pytest.approx(1440.0) and kick[BALL_STATE] == 1.0
    assert kick[BALL_DIRECTION] == pytest.approx(180.0, abs=1e-6)
    assert [s[REQUEST_EXECUTED] for s in states[:3]] == [1.0, 0.0, 0.0]
    rest = next(s for s in states if s[BALL_SPEED] == 0.0)
    assert 1500.0 - rest[BALL_X] == pytest.approx(1400.0, abs=25.0)  # engine friction: F_r·t, to first order
    assert states[-1][BALL_STATE] == 3.0


def test_pymunk_the_feet_box_sends_the_ball_along_its_face_not_along_the_bearing() -> None:
    # Ball 60 mm to the robot's left, ahead of the feet: the kinematic rule would send it along the
    # bearing robot → ball (about 20° off the heading); the box's front face sends it straight on.
    s = _behind_ball(gap=FEET_FRONT_GAP)
    s[ROBOT_Y] = 60.0
    kick = _steps(s, (120.0, 0.0, 0.0), 1, PYMUNK_STEP)[0]
    bearing = math.degrees(math.atan2(kick[BALL_Y] - kick[ROBOT_Y], kick[BALL_X] - kick[ROBOT_X]))
    assert kick[BALL_SPEED] > 0.0
    off_heading = abs((kick[BALL_DIRECTION] - 180.0 + 180.0) % 360.0 - 180.0)
    assert off_heading < 1.0 < abs((bearing - 180.0 + 180.0) % 360.0 - 180.0)


def test_pymunk_no_touch_no_kick_even_within_50_mm_of_the_reference_point() -> None:
    # The ball beside the robot's centre, 45 mm away but outside the feet box: the code's circle would kick it.
    s = np.zeros(N)
    s[BALL_X], s[BALL_Y], s[ROBOT_X], s[ROBOT_Y], s[ROBOT_THETA] = 1500.0, 0.0, 1500.0, -(90.0 + 32.5 + 5.0), 0.0
    assert _steps(s.copy(), (0.0, 0.0, 0.0), 1, PYMUNK_STEP)[0][BALL_SPEED] == 0.0
