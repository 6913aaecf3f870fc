"""Compiled geometry and actuation shared by the kinematic robot-soccer worlds (docs/code-facts.md §4.2, §6.2).

Angles are in degrees, as in the original simulators. Every helper is a scalar ``njit``
function (no allocation), cached on disk and inlined into the worlds' ``reset``/``step``.
Division by zero gives inf/NaN as in MATLAB and C (``error_model="numpy"``), never an exception.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_RAD = math.pi / 180.0
_DEG = 180.0 / math.pi

VELOCITY_NOISE_GAIN = 0.3
"""The velocity noise factor is ``clip(1 + 0.3·n, 1 − ν, 1 + ν)`` with one n ~ N(0, 1) per step."""

PERCEPTION_SCALE = 0.0025
"""Perception noise: the observed vector is scaled by U(1 − p, 1 + p), p = noise · 0.0025."""

BALL_NOISE_SCALE = 0.8
"""Ball noise: σ = noise · 0.8 per component (plus a fixed 0.12 on the dribbling kick direction)."""

BALL_NOISE_LIMIT = 2.0
"""The ball noise draws are clipped to ±2."""

jit = njit(cache=True, error_model="numpy")


@jit
def clip(x: float, low: float, high: float) -> float:
    """Saturate ``x`` to ``[low, high]``."""
    return low if x < low else high if x > high else x


@jit
def wrap_mod(angle: float) -> float:
    """MATLAB ``mod(angle, 360)`` shifted to (−180, 180] (the pushing code's angle wrap)."""
    wrapped = angle % 360.0
    return wrapped - 360.0 if wrapped > 180.0 else wrapped


@jit
def wrap_fmod(angle: float) -> float:
    """C ``fmod`` wrap to [−180, 180) (``constrainAngle`` of the dribbling simulator)."""
    wrapped = np.fmod(angle + 180.0, 360.0)
    if wrapped < 0.0:
        wrapped += 360.0
    return wrapped - 180.0


@jit
def limited_change(previous: float, requested: float, max_change: float) -> float:
    """The new speed: the requested change, saturated to ``±max_change`` per step."""
    change = requested - previous
    if abs(change) > max_change:
        return previous + math.copysign(max_change, change)
    return previous + change


@jit
def noisy(speed: float, factor: float, spread: float, low: float, high: float) -> float:
    """``speed`` times ``clip(factor, 1 − spread, 1 + spread)``, then clipped to its limits."""
    return clip(speed * clip(factor, 1.0 - spread, 1.0 + spread), low, high)


@jit
def ball_noise(sigma: float, draw: float) -> float:
    """One ball-noise component: ``clip(σ·n, −2, 2)``."""
    return clip(sigma * draw, -BALL_NOISE_LIMIT, BALL_NOISE_LIMIT)


@jit
def rolled_speed(speed: float, friction: float, dt: float) -> float:
    """Ball speed after one step of friction: ``sqrt(V² − 2·F_r·V·Ts)``, or 0 once that is ≤ 0."""
    squared = speed * speed - speed * 2.0 * friction * dt
    return math.sqrt(squared) if squared > 0.0 else 0.0


@jit
def rolled_ball(
    x: float, y: float, direction: float, speed: float, friction: float, dt: float
) -> tuple[float, float, float]:
    """Ball (x, y, speed) after one step: it moves ``speed·dt`` along ``direction`` (°), then friction slows it."""
    bx = x + math.cos(math.radians(direction)) * speed * dt
    by = y + math.sin(math.radians(direction)) * speed * dt
    return bx, by, rolled_speed(speed, friction, dt)


@jit
def moved_robot(x: float, y: float, theta: float, forward: float, sideways: float, dt: float) -> tuple[float, float]:
    """Robot (x, y) after one step at ``forward`` and ``sideways`` speeds in its frame, heading ``theta`` (°)."""
    rx = x + math.cos(math.radians(theta)) * forward * dt + math.cos(math.radians(theta + 90.0)) * sideways * dt
    ry = y + math.sin(math.radians(theta)) * forward * dt + math.sin(math.radians(theta + 90.0)) * sideways * dt
    return rx, ry


@jit
def to_robot_frame(px: float, py: float, theta: float, x: float, y: float) -> tuple[float, float]:
    """Field point (x, y) in the frame of a robot at (px, py) heading ``theta`` (°)."""
    dx, dy = x - px, y - py
    along = dx * math.cos(theta * _RAD) + dy * math.sin(theta * _RAD)
    across = dx * math.cos((theta + 90.0) * _RAD) + dy * math.sin((theta + 90.0) * _RAD)
    return along, across


@jit
def relative_geometry(
    px: float, py: float, theta: float, bx: float, by: float, tx: float, ty: float, beta_quirk: bool
) -> tuple[float, float, float]:
    """(ρ, γ, φ) of the ball and target seen from the robot, before any angle wrap.

    ρ = |ball|, γ = bearing of the ball, φ = α − β − γ with α the bearing of the target and
    β the signed angle at the target between robot and ball (negative when the ball's
    bearing is below the target's). With ``beta_quirk`` (the pushing code) cos β is forced
    to 0 whenever it was inside [−1, 1] and (b_x − t_x) + (b_y − t_y) < 0.1 (docs/code-facts.md §4.2).
    """
    tr_x, tr_y = to_robot_frame(px, py, theta, tx, ty)
    br_x, br_y = to_robot_frame(px, py, theta, bx, by)
    alpha = math.atan2(tr_y, tr_x) * _DEG
    norm_t = math.sqrt(tr_x * tr_x + tr_y * tr_y)
    norm_bt = math.sqrt((br_x - tr_x) ** 2 + (br_y - tr_y) ** 2)
    cos_beta = (tr_x * (tr_x - br_x) + tr_y * (tr_y - br_y)) / (norm_t * norm_bt)
    if cos_beta > 1.0:
        cos_beta = 1.0
    elif cos_beta < -1.0:
        cos_beta = -1.0
    elif beta_quirk and (bx - tx) + (by - ty) < 0.1:
        cos_beta = 0.0
    beta = math.acos(cos_beta) * _DEG
    gamma = math.atan2(br_y, br_x) * _DEG
    if math.atan2(br_y, br_x) < math.atan2(tr_y, tr_x):
        beta = -beta
    rho = math.sqrt(br_x * br_x + br_y * br_y)
    return rho, gamma, alpha - beta - gamma


@jit
def goal_crossing(
    x_prev: float, y_prev: float, x_now: float, y_now: float, left_post: float, right_post: float
) -> tuple[bool, float]:
    """Whether the ball's step crossed the goal line y = 0 between the posts, and where.

    The original's test: the line through the previous and current ball positions meets
    y = 0 at x, the current y is below 0, and left_post < x < right_post (strictly).
    """
    x = (x_now - x_prev) * (0.0 - y_prev) / (y_now - y_prev) + x_prev
    return y_now < 0.0 and left_post < x < right_post, x


@jit
def perception_factor(rng: np.random.Generator, noise: float) -> float:
    """One multiplicative perception-noise draw U(1 − p, 1 + p), p = noise · 0.0025."""
    spread = noise * PERCEPTION_SCALE
    return rng.random() * 2.0 * spread - spread + 1.0
