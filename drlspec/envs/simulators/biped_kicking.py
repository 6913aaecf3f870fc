"""The 'biped_kicking' simulator, kinematic fidelity (thesis §6.4.1; docs/code-facts.md §8).

The world of the original in-walk kicking code (the dribbling ``mov.c`` with the kicking
settings, ``../shared/research/kicking-facts.md`` facts 1–4), step for step:

* while the ball is at rest (ball state 0) the robot executes the requested (v_x, v_y, v_θ);
  once it moves (states 1, 2) the request is replaced by (0, 0, 0), so the robot brakes
  under the acceleration limit (V_max/3 per step) while the ball rolls;
* the executed speeds are the request after the acceleration limit, one multiplicative noise
  factor clip(1 + 0.3·n, 1 ± ν) and the speed limits;
* the ball rolls first (x += V·Ts along its direction, V ← √(V² − 2·F_r·V·Ts) or 0), then
  the robot moves in its own frame; a contact is ρ < 50 mm after that motion and **always**
  overwrites the ball: direction = bearing robot→ball + 20·n₁, speed
  max(0, (10|v| + 78.24·n₂)·cos(d_prev − (∠v + θ_prev))·|v|/100) with n₁, n₂ = clip(0.008·N(0, 1), ±2);
* the ball state follows the speed change dV: > 2 → 1, < −2 → 2, else 2 → 3 once V < 2;
* a goal is the true ball at x ≤ 0 with |y| < ``goal_width`` (the post-to-post distance used
  as a half-width, as coded); the shoot-zone term ``shot_reward`` is paid while the ball is
  at 0 < x < x_b0/3 between the lines from the ball's start to the posts (±goal_width/2);
* the perceived (ρ, γ, φ) are the truth times one perception factor U(1 ± 0.0025·noise),
  then clipped to the observation limits; the first state of an episode is noise-free.

The start (fact 1): the ball at rest at ``ball_start`` with the robot→ball bearing as its
previous direction; the robot pose uniform in the ``robot_start`` box, redrawn until the
``start_acceptance`` test passes. The state vector holds the registry's variables in their
order (:data:`SLOTS`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from drlspec.envs.simulators._geometry import (
    BALL_NOISE_SCALE,
    VELOCITY_NOISE_GAIN,
    ball_noise,
    clip,
    jit,
    limited_change,
    moved_robot,
    noisy,
    perception_factor,
    relative_geometry,
    rolled_ball,
    wrap_fmod,
)
from drlspec.envs.simulators._settings import world_settings
from drlspec.envs.simulators.biped_dribbling import KICK_DIRECTION_NOISE, kick_speed
from drlspec.resolved.simulators import KICKING, KickingParameters

SLOTS = {name: index for index, name in enumerate(KICKING.variables)}
"""Index of every registry variable in the state vector."""

RHO, GAMMA, PHI = SLOTS["rho"], SLOTS["gamma"], SLOTS["phi"]
ROBOT_X, ROBOT_Y, ROBOT_THETA = SLOTS["robot_x"], SLOTS["robot_y"], SLOTS["robot_theta"]
BALL_X, BALL_Y, BALL_SPEED, BALL_DIRECTION = (SLOTS[n] for n in ("ball_x", "ball_y", "ball_speed", "ball_direction"))
SPEED_X, SPEED_Y, SPEED_THETA = SLOTS["speed_x"], SLOTS["speed_y"], SLOTS["speed_theta"]
GOAL, SHOT_REWARD = SLOTS["goal"], SLOTS["shot_reward"]
BALL_STATE, REQUEST_EXECUTED = SLOTS["ball_state"], SLOTS["request_executed"]

TIME_STEP = 0.2
"""Ts of the original (s); a ``time_step`` entry in the parameters overrides it."""

VELOCITY_SPREAD = (0.15, 0.15, 0.03)
"""ν = noise · (0.15, 0.15, 0.03): the bounds of the velocity noise factor per component (kicking's values)."""

ACCELERATION_DIVISOR = 3.0
"""The largest change of each speed in one step is its limit / 3."""

STATE_CHANGE = 2.0
"""Ball-state machine: a speed change beyond ±2 mm/s is a kick (1) or braking (2); braking below 2 mm/s: stopped (3)."""

SHOT_GAIN, SHOT_CENTRE_GAIN, SHOT_SPREAD = 10.0, 4.0, 250.0
"""R_shoot = 10·((1 + |x_b − x_z|/x_z)² − 1) + 4·exp(−|y_b|/250) in the shoot zone, x_z = x_b0/3 (kicking-facts 4)."""

MAX_START_DRAWS = 1_000_000
"""A start region that accepts no pose is an error, not an endless loop."""


def settings(parameters: dict[str, Any]) -> tuple[KickingParameters, float]:
    """The validated simulator parameters and the time step."""
    return world_settings(KickingParameters, parameters, TIME_STEP)


@jit
def next_ball_state(state: float, speed_before: float, speed_after: float) -> float:
    """The ball-state machine of the original episode loop (0 rest, 1 kicked, 2 braking, 3 stopped)."""
    change = speed_after - speed_before
    if change > STATE_CHANGE:
        return 1.0
    if change < -STATE_CHANGE:
        return 2.0
    if state == 2.0 and speed_after < STATE_CHANGE:
        return 3.0
    return state


@jit
def shot_reward(bx: float, by: float, start_x: float, start_y: float, half_goal: float) -> float:
    """The shoot-zone term: 0 < x_b < x_b0/3 and y_b between the lines from the ball's start to the posts."""
    zone = start_x - 2.0 * start_x / 3.0
    if not 0.0 < bx < zone:
        return 0.0
    along = (start_x - bx) / start_x
    upper = start_y + (half_goal - start_y) * along
    lower = start_y + (-half_goal - start_y) * along
    if not lower < by < upper:
        return 0.0
    return SHOT_GAIN * ((1.0 + abs(bx - zone) / zone) ** 2 - 1.0) + SHOT_CENTRE_GAIN * math.exp(-abs(by) / SHOT_SPREAD)


@jit
def move(
    s: np.ndarray,
    vx: float,
    vy: float,
    vt: float,
    n1: float,
    n2: float,
    friction: float,
    dt: float,
    radius: float,
    out: np.ndarray,
) -> None:
    """One call of ``mov.c`` toward the goal centre (0, 0): ball, robot, contact, true geometry in ``out``."""
    direction, speed, theta = s[BALL_DIRECTION], s[BALL_SPEED], s[ROBOT_THETA]
    bx, by, speed = rolled_ball(s[BALL_X], s[BALL_Y], direction, speed, friction, dt)
    rx, ry = moved_robot(s[ROBOT_X], s[ROBOT_Y], theta, vx, vy, dt)
    new_theta = theta + vt * dt
    rho, gamma, phi = relative_geometry(rx, ry, new_theta, bx, by, 0.0, 0.0, False)
    new_direction = direction
    if rho < radius:
        new_direction = KICK_DIRECTION_NOISE * n1 + math.degrees(math.atan2(by - ry, bx - rx))
        speed = kick_speed(vx, vy, theta, direction, n2)
    out[SPEED_X], out[SPEED_Y], out[SPEED_THETA] = vx, vy, vt
    out[ROBOT_X], out[ROBOT_Y], out[ROBOT_THETA] = rx, ry, new_theta
    out[BALL_X], out[BALL_Y], out[BALL_SPEED], out[BALL_DIRECTION] = bx, by, speed, new_direction
    out[RHO], out[GAMMA], out[PHI] = rho, wrap_fmod(gamma), wrap_fmod(phi)


@jit
def observe(out: np.ndarray, factor: float, limits: tuple[float, float, float]) -> None:
    """Perceived ρ, γ, φ: the truth in ``out`` times the perception factor, clipped to the observation limits."""
    out[RHO] = clip(out[RHO] * factor, 0.0, limits[0])
    out[GAMMA] = clip(out[GAMMA] * factor, -limits[1], limits[1])
    out[PHI] = clip(out[PHI] * factor, -limits[2], limits[2])


@jit
def score(out: np.ndarray, start_x: float, start_y: float, goal_width: float) -> None:
    """The goal flag and the shoot-zone term of the true ball position."""
    bx, by = out[BALL_X], out[BALL_Y]
    out[GOAL] = 1.0 if bx <= 0.0 and abs(by) < goal_width else 0.0
    out[SHOT_REWARD] = shot_reward(bx, by, start_x, start_y, 0.5 * goal_width)


Triple = tuple[float, float, float]


def gait_limits(p: KickingParameters) -> tuple[Triple, Triple, Triple, Triple]:
    """Per (v_x, v_y, v_θ): max change per step, noise spread ν, lower and upper limits."""
    vx_max, vy_max, vt_max = (float(v) for v in p.max_speed)
    max_change = (vx_max / ACCELERATION_DIVISOR, vy_max / ACCELERATION_DIVISOR, vt_max / ACCELERATION_DIVISOR)
    spread_x, spread_y, spread_t = (p.noise * nu for nu in VELOCITY_SPREAD)
    return max_change, (spread_x, spread_y, spread_t), (0.0, -vy_max, -vt_max), (vx_max, vy_max, vt_max)


@jit
def gait_speeds(
    s: np.ndarray, request: Triple, draw: float, max_change: Triple, spread: Triple, low: Triple, high: Triple
) -> Triple:
    """The executed (v_x, v_y, v_θ): ``request`` after the acceleration limit, one noise factor and the limits."""
    factor = 1.0 + VELOCITY_NOISE_GAIN * draw
    vx = noisy(limited_change(s[SPEED_X], request[0], max_change[0]), factor, spread[0], low[0], high[0])
    vy = noisy(limited_change(s[SPEED_Y], request[1], max_change[1]), factor, spread[1], low[1], high[1])
    vt = noisy(limited_change(s[SPEED_THETA], request[2], max_change[2]), factor, spread[2], low[2], high[2])
    return vx, vy, vt


def make_reset(parameters: dict[str, Any]) -> Callable[..., None]:
    """``reset(s, rng)``: ball at rest at ``ball_start``, robot drawn from the start box until accepted."""
    p, dt = settings(parameters)
    ball_x, ball_y = p.ball_start
    x_lo, x_hi, y_lo, y_hi, t_lo, t_hi = p.robot_start
    rho_lo, rho_hi, phi_max, gamma_max = p.start_acceptance
    limits = p.observation_limits
    goal_width = p.goal_width

    @jit
    def reset(s: np.ndarray, rng: np.random.Generator) -> None:
        s[:] = 0.0
        s[BALL_X], s[BALL_Y] = ball_x, ball_y
        accepted = False
        for _ in range(MAX_START_DRAWS):
            s[ROBOT_X] = rng.random() * (x_hi - x_lo) + x_lo
            s[ROBOT_Y] = rng.random() * (y_hi - y_lo) + y_lo
            s[ROBOT_THETA] = rng.random() * (t_hi - t_lo) + t_lo
            s[BALL_DIRECTION] = math.degrees(math.atan2(ball_y - s[ROBOT_Y], ball_x - s[ROBOT_X]))
            move(s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, dt, 0.0, s)
            accepted = rho_lo <= s[RHO] <= rho_hi and abs(s[PHI]) < phi_max and abs(s[GAMMA]) < gamma_max
            if accepted:
                break
        if not accepted:
            raise ValueError("biped_kicking: no start pose passed the start_acceptance test")
        observe(s, 1.0, limits)
        score(s, ball_x, ball_y, goal_width)
        s[REQUEST_EXECUTED] = 1.0

    return reset


def make_step(parameters: dict[str, Any]) -> Callable[..., None]:
    """``step(s, a, rng, s_next)`` with ``a = (v_x, v_y, v_θ)`` requested (ignored while the ball moves)."""
    p, dt = settings(parameters)
    friction, radius, noise, limits, goal_width = (
        p.ball_friction,
        p.contact_radius,
        p.noise,
        p.observation_limits,
        p.goal_width,
    )
    ball_x, ball_y = p.ball_start
    max_change, spread, low, high = gait_limits(p)
    sigma_ball = noise * BALL_NOISE_SCALE

    @jit
    def step(s: np.ndarray, a: np.ndarray, rng: np.random.Generator, out: np.ndarray) -> None:
        state = s[BALL_STATE]
        executed = state == 0.0
        request = (a[0], a[1], a[2]) if executed else (0.0, 0.0, 0.0)
        vx, vy, vt = gait_speeds(s, request, rng.standard_normal(), max_change, spread, low, high)
        n1 = ball_noise(sigma_ball, rng.standard_normal())
        n2 = ball_noise(sigma_ball, rng.standard_normal())
        speed_before = s[BALL_SPEED]
        move(s, vx, vy, vt, n1, n2, friction, dt, radius, out)
        out[BALL_STATE] = next_ball_state(state, speed_before, out[BALL_SPEED])
        out[REQUEST_EXECUTED] = 1.0 if executed else 0.0
        observe(out, perception_factor(rng, noise), limits)
        score(out, ball_x, ball_y, goal_width)

    return step
