"""The 'differential_robot_pushing' simulator, kinematic fidelity (thesis §5.3; docs/code-facts.md §4).

The Miabot model of the original code, step for step: the requested speeds are saturated
to the acceleration limits, scaled by one multiplicative noise draw and clipped to the speed
limits; the ball rolls with friction; the robot moves (its turning speed, in °/s, also
shifts it sideways in mm/s, as coded); contact within 65 mm and ±35° kicks the ball along
the robot's new heading; the perceived (ρ, γ, φ, ω) are the truth times one perception
draw, clipped to the observation limits; the goal is the ball's step crossing y = 0
between the posts.

The state vector holds the registry's variables in their order (:data:`SLOTS`): what the
learners perceive (ρ, γ, φ, ω), the ground truth the terminal tests read (poses,
``true_*``), and what makes the world Markov (speeds, ball speed and direction).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from drlspec.envs.simulators._geometry import (
    BALL_NOISE_LIMIT,
    BALL_NOISE_SCALE,
    VELOCITY_NOISE_GAIN,
    ball_noise,
    clip,
    goal_crossing,
    jit,
    limited_change,
    moved_robot,
    noisy,
    perception_factor,
    relative_geometry,
    rolled_ball,
    wrap_mod,
)
from drlspec.envs.simulators._settings import world_settings
from drlspec.resolved.simulators import PUSHING, PushingParameters

SLOTS = {name: index for index, name in enumerate(PUSHING.variables)}
"""Index of every registry variable in the state vector."""

RHO, GAMMA, PHI, OMEGA = (SLOTS[n] for n in ("rho", "gamma", "phi", "omega"))
SPEED, TRUE_OMEGA = SLOTS["speed"], SLOTS["true_omega"]
ROBOT_X, ROBOT_Y, ROBOT_THETA = SLOTS["robot_x"], SLOTS["robot_y"], SLOTS["robot_theta"]
BALL_X, BALL_Y, BALL_SPEED, BALL_DIRECTION = (SLOTS[n] for n in ("ball_x", "ball_y", "ball_speed", "ball_direction"))
GOAL, GOAL_OFFSET = SLOTS["goal"], SLOTS["goal_offset"]
TRUE_RHO, TRUE_GAMMA, TRUE_PHI = SLOTS["true_rho"], SLOTS["true_gamma"], SLOTS["true_phi"]

TIME_STEP = 0.2
"""Ts of the original (s); a ``time_step`` entry in the parameters overrides it."""

VELOCITY_SPREAD = (0.15, 0.03)
"""ν = noise · (0.15, 0.03): the bounds of the velocity noise factor per component."""

KICK_SPEED_GAIN = 1.5
KICK_SPEED_NOISE = 78.24
KICK_DIRECTION_NOISE = 10.0
"""Kick: V_b = (|ω| + 1.5·|v_x| + 78.24·n₂)·cos(d_prev − θ_new), d_b = θ_new + 10·n₁ (°)."""

START_ACCEPT_MARGIN = 1.1
"""Training starts are redrawn until ρ, |γ|, |φ| ≤ 1.1 × the observation limits."""

TEST_START_ACCEPT = (1.0, 0.25, 0.9)
"""Greedy-test starts: ρ ≤ 1 ×, |γ| ≤ 0.25 ×, |φ| ≤ 0.9 × the observation limits."""


def settings(parameters: dict[str, Any]) -> tuple[PushingParameters, float]:
    """The validated simulator parameters and the time step."""
    return world_settings(PushingParameters, parameters, TIME_STEP)


@jit
def move(
    s: np.ndarray,
    v: float,
    w: float,
    n1: float,
    n2: float,
    friction: float,
    dt: float,
    target_x: float,
    radius: float,
    angle: float,
    out: np.ndarray,
) -> None:
    """One call of the original's motion model: ball, robot, geometry, contact (``out`` may be ``s``)."""
    direction, ball_speed, theta = s[BALL_DIRECTION], s[BALL_SPEED], s[ROBOT_THETA]
    bx, by, ball_speed = rolled_ball(s[BALL_X], s[BALL_Y], direction, ball_speed, friction, dt)
    rx, ry = moved_robot(s[ROBOT_X], s[ROBOT_Y], theta, v, w, dt)  # ω moves it sideways too, as coded
    theta += w * dt
    rho, gamma, phi = relative_geometry(rx, ry, theta, bx, by, target_x, 0.0, True)
    if -angle <= gamma <= angle and rho < radius:
        alignment = math.radians(direction) - (math.atan2(0.0, v) + math.radians(theta))
        ball_speed = (abs(w) + KICK_SPEED_GAIN * abs(v) + KICK_SPEED_NOISE * n2) * math.cos(alignment)
        direction = KICK_DIRECTION_NOISE * n1 + theta
        ball_speed = max(ball_speed, 0.0)
    out[SPEED], out[TRUE_OMEGA] = v, w
    out[ROBOT_X], out[ROBOT_Y], out[ROBOT_THETA] = rx, ry, wrap_mod(theta)
    out[BALL_X], out[BALL_Y], out[BALL_SPEED], out[BALL_DIRECTION] = bx, by, ball_speed, wrap_mod(direction)
    out[TRUE_RHO], out[TRUE_GAMMA], out[TRUE_PHI] = rho, wrap_mod(gamma), wrap_mod(phi)


@jit
def observe(out: np.ndarray, factor: float, rho_max: float, angle_max: float, omega_max: float) -> None:
    """The learners' vector X: the truth times the perception factor, clipped to the limits."""
    out[RHO] = clip(out[TRUE_RHO] * factor, 0.0, rho_max)
    out[GAMMA] = clip(out[TRUE_GAMMA] * factor, -angle_max, angle_max)
    out[PHI] = clip(out[TRUE_PHI] * factor, -angle_max, angle_max)
    out[OMEGA] = clip(out[TRUE_OMEGA] * factor, -omega_max, omega_max)


Pair = tuple[float, float]


def drive_limits(p: PushingParameters) -> tuple[Pair, Pair, Pair]:
    """Per (v, ω): max change per step, noise spread ν and upper limit (see :func:`drive_speeds`)."""
    v_max, w_max = (float(x) for x in p.max_speed)
    dv_max, dw_max = (float(x) for x in p.max_acceleration)
    spread_v, spread_w = (p.noise * nu for nu in VELOCITY_SPREAD)
    return (dv_max, dw_max), (spread_v, spread_w), (v_max, w_max)


@jit
def drive_speeds(s: np.ndarray, a: np.ndarray, draw: float, max_change: Pair, spread: Pair, high: Pair) -> Pair:
    """The executed (v, ω) for ``a = (v requested, Δω)``: acceleration limit, one noise factor, the limits.

    ``draw`` is the step's N(0, 1) draw of the velocity noise; v stays in [0, v_max], ω in ±ω_max.
    """
    v = limited_change(s[SPEED], a[0], max_change[0])
    w = limited_change(s[TRUE_OMEGA], s[TRUE_OMEGA] + a[1], max_change[1])
    factor = 1.0 + VELOCITY_NOISE_GAIN * draw
    v = noisy(v, factor, spread[0], 0.0, high[0])
    w = noisy(w, factor, spread[1], -high[1], high[1])
    return v, w


def make_reset(parameters: dict[str, Any]) -> Callable[..., None]:
    """``reset(s, rng)``: a start pose of the training (or greedy-test) distribution."""
    p, dt = settings(parameters)
    field, (ball_x, ball_y), friction = p.field_size, p.ball_start, p.ball_friction
    rho_max, angle_max, _, omega_max = p.observation_limits
    if p.test_start:
        low, high = (0.1 * field, 0.7 * field), (0.9 * field, field)
        accept = tuple(f * limit for f, limit in zip(TEST_START_ACCEPT, p.observation_limits, strict=False))
    else:
        low, high = (0.0, 0.5 * field), (field, field)
        accept = tuple(START_ACCEPT_MARGIN * limit for limit in p.observation_limits[:3])
    (x_low, y_low), (x_high, y_high) = low, high
    accept_rho, accept_gamma, accept_phi = accept
    target_x, radius, angle, sigma = field / 2.0, p.contact_radius, p.contact_angle, p.noise * BALL_NOISE_SCALE

    @jit
    def reset(s: np.ndarray, rng: np.random.Generator) -> None:
        while True:
            x = rng.random() * (x_high - x_low) + x_low
            y = rng.random() * (y_high - y_low) + y_low
            theta = rng.random() * 360.0 - 180.0
            rho, gamma, phi = relative_geometry(x, y, theta, ball_x, ball_y, target_x, 0.0, True)
            if rho <= accept_rho and abs(wrap_mod(gamma)) <= accept_gamma and abs(wrap_mod(phi)) <= accept_phi:
                break
        s[:] = 0.0
        s[ROBOT_X], s[ROBOT_Y], s[ROBOT_THETA], s[BALL_X], s[BALL_Y] = x, y, theta, ball_x, ball_y
        s[BALL_DIRECTION] = math.degrees(math.atan2(ball_y - y, ball_x - x))
        n1 = ball_noise(sigma, rng.standard_normal())
        n2 = ball_noise(sigma, rng.standard_normal())
        move(s, 0.0, 0.0, n1, n2, friction, dt, target_x, radius, angle, s)
        observe(s, 1.0, rho_max, angle_max, omega_max)

    return reset


def make_step(parameters: dict[str, Any]) -> Callable[..., None]:
    """``step(s, a, rng, s_next)`` with ``a = (v_x requested, Δω)``."""
    p, dt = settings(parameters)
    field, friction, noise = p.field_size, p.ball_friction, p.noise
    max_change, spread, high = drive_limits(p)
    rho_max, angle_max, _, omega_max = p.observation_limits
    target_x, radius, angle, sigma = field / 2.0, p.contact_radius, p.contact_angle, noise * BALL_NOISE_SCALE
    left_post, right_post = target_x - p.goal_width / 2.0, target_x + p.goal_width / 2.0

    @jit
    def step(s: np.ndarray, a: np.ndarray, rng: np.random.Generator, out: np.ndarray) -> None:
        v, w = drive_speeds(s, a, rng.standard_normal(), max_change, spread, high)
        n1 = ball_noise(sigma, rng.standard_normal())
        n2 = ball_noise(sigma, rng.standard_normal())
        move(s, v, w, n1, n2, friction, dt, target_x, radius, angle, out)
        observe(out, perception_factor(rng, noise), rho_max, angle_max, omega_max)
        goal, crossing = goal_crossing(s[BALL_X], s[BALL_Y], out[BALL_X], out[BALL_Y], left_post, right_post)
        out[GOAL] = 1.0 if goal else 0.0
        out[GOAL_OFFSET] = abs(crossing - target_x) if goal else 0.0

    return step


def variable_ranges(parameters: dict[str, Any]) -> dict[str, tuple[float, float]]:
    """A finite range for every variable, the Gymnasium and PettingZoo views' bounds where the spec declares none.

    Limits the physics keeps (speeds, wrapped angles) and the field's live region otherwise;
    both worlds share them. The views clip what they return to these ranges; the physics,
    rewards and terminal tests never see the clipped values.
    """
    p, _ = settings(parameters)
    v_max, w_max = (float(x) for x in p.max_speed)
    kick = w_max + 2.0 * v_max + KICK_SPEED_NOISE * BALL_NOISE_LIMIT  # an elastic hit at most doubles the speed
    rho_max, angle_max, _, omega_max = p.observation_limits
    turn = (-180.0, 180.0)
    ranges = {
        "rho": (0.0, rho_max),
        "gamma": (-angle_max, angle_max),
        "phi": (-angle_max, angle_max),
        "omega": (-omega_max, omega_max),
        "speed": (0.0, v_max),
        "robot_x": (0.0, p.field_size),
        "robot_y": (0.0, p.field_size),
        "robot_theta": turn,
        "ball_x": (0.0, p.field_size),
        "ball_y": (0.0, p.field_size),
        "goal": (0.0, 1.0),
        "goal_offset": (0.0, p.goal_width / 2.0),
        "ball_speed": (0.0, kick),
        "ball_direction": turn,
        "true_rho": (0.0, math.sqrt(2.0) * p.field_size),
        "true_gamma": turn,
        "true_phi": turn,
        "true_omega": (-w_max, w_max),
    }
    return {name: (float(math.floor(low)), float(math.ceil(high))) for name, (low, high) in ranges.items()}
