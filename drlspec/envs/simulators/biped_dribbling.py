"""The 'biped_dribbling' simulator, kinematic fidelity (thesis §5.4; docs/code-facts.md §6, ``mov.c``).

The omnidirectional gait model of the original, step for step: the requested (v_x, v_y,
v_θ) are saturated to the acceleration limits, scaled by one multiplicative noise draw and
clipped to the speed limits (v_x ≥ 1 mm/s); the ball rolls with friction; the robot moves in
its own frame; within 30 mm the ball is kicked away from the robot with a speed that scales
with the gait speed and its alignment with the ball's previous direction; the perceived
(ρ, γ, φ) and ball x are the truth times one perception draw (not clipped: the rewards read
them as they are, and the tabular grid clips by itself).

The state vector holds the registry's variables in their order (:data:`SLOTS`).

Performance indices (docs/code-facts.md §6.5): :func:`make_tally` counts the fault steps and
keeps the robot's x; :func:`episode_indices` turns them into %TFS, %SFmax and the fitness F.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from drlspec.envs.simulators._geometry import (
    BALL_NOISE_LIMIT,
    BALL_NOISE_SCALE,
    PERCEPTION_SCALE,
    VELOCITY_NOISE_GAIN,
    ball_noise,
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
from drlspec.resolved.simulators import DRIBBLING, DribblingParameters

SLOTS = {name: index for index, name in enumerate(DRIBBLING.variables)}
"""Index of every registry variable in the state vector."""

RHO, GAMMA, PHI = SLOTS["rho"], SLOTS["gamma"], SLOTS["phi"]
SPEED_X, SPEED_Y, SPEED_THETA = SLOTS["speed_x"], SLOTS["speed_y"], SLOTS["speed_theta"]
ROBOT_X, ROBOT_Y, ROBOT_THETA = SLOTS["robot_x"], SLOTS["robot_y"], SLOTS["robot_theta"]
BALL_X, BALL_Y, BALL_SPEED, BALL_DIRECTION = (SLOTS[n] for n in ("ball_x", "ball_y", "ball_speed", "ball_direction"))
TRUE_RHO, TRUE_GAMMA, TRUE_PHI = SLOTS["true_rho"], SLOTS["true_gamma"], SLOTS["true_phi"]
PERCEIVED_BALL_X = SLOTS["perceived_ball_x"]

TIME_STEP = 0.2
"""Ts of the original (s); a ``time_step`` entry in the parameters overrides it."""

VELOCITY_SPREAD = (0.15, 0.05, 0.03)
"""ν = noise · (0.15, 0.05, 0.03): the bounds of the velocity noise factor per component."""

KICK_DIRECTION_BASE_NOISE = 0.12
"""σ of the kick direction noise is 0.12 + 0.8·noise (nonzero even for noise = 0)."""

KICK_DIRECTION_NOISE = 20.0
KICK_SPEED_GAIN = 10.0
KICK_SPEED_NOISE = 78.24
GAIT_FULL_SCALE = 100.0
"""Kick: d = 20·n₁ + bearing robot→ball; V_b = (10·|v| + 78.24·n₂)·cos(d_prev − (∠v + θ_prev))·|v|/100."""


@jit
def kick_speed(vx: float, vy: float, theta_prev: float, previous_direction: float, n2: float) -> float:
    """V0 of a contact: the gait speed, its alignment with the ball's previous direction, the speed noise."""
    gait = math.sqrt(vx * vx + vy * vy)
    alignment = math.radians(previous_direction) - (math.atan2(vy, vx) + math.radians(theta_prev))
    speed = (KICK_SPEED_GAIN * gait + KICK_SPEED_NOISE * n2) * math.cos(alignment) * gait / GAIT_FULL_SCALE
    return max(speed, 0.0)


def settings(parameters: dict[str, Any]) -> tuple[DribblingParameters, float]:
    """The validated simulator parameters and the time step."""
    return world_settings(DribblingParameters, parameters, TIME_STEP)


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
    target_x: float,
    target_y: float,
    radius: float,
    out: np.ndarray,
) -> None:
    """One call of ``mov.c``: ball, robot, geometry, kick (``out`` may be ``s``)."""
    direction, ball_speed, theta = s[BALL_DIRECTION], s[BALL_SPEED], s[ROBOT_THETA]
    bx, by, ball_speed = rolled_ball(s[BALL_X], s[BALL_Y], direction, ball_speed, friction, dt)
    rx, ry = moved_robot(s[ROBOT_X], s[ROBOT_Y], theta, vx, vy, dt)
    new_theta = theta + vt * dt
    rho, gamma, phi = relative_geometry(rx, ry, new_theta, bx, by, target_x, target_y, False)
    new_direction = direction
    if rho < radius:
        new_direction = KICK_DIRECTION_NOISE * n1 + math.degrees(math.atan2(by - ry, bx - rx))
        ball_speed = kick_speed(vx, vy, theta, direction, n2)
    out[SPEED_X], out[SPEED_Y], out[SPEED_THETA] = vx, vy, vt
    out[ROBOT_X], out[ROBOT_Y], out[ROBOT_THETA] = rx, ry, new_theta
    out[BALL_X], out[BALL_Y], out[BALL_SPEED], out[BALL_DIRECTION] = bx, by, ball_speed, new_direction
    out[TRUE_RHO], out[TRUE_GAMMA], out[TRUE_PHI] = rho, wrap_fmod(gamma), wrap_fmod(phi)


@jit
def observe(out: np.ndarray, factor: float) -> None:
    """Perceived ρ, γ, φ and ball x: the truth times the perception factor (robot x stays exact)."""
    out[RHO] = out[TRUE_RHO] * factor
    out[GAMMA] = out[TRUE_GAMMA] * factor
    out[PHI] = out[TRUE_PHI] * factor
    out[PERCEIVED_BALL_X] = out[BALL_X] * factor


Triple = tuple[float, float, float]


def gait_limits(p: DribblingParameters) -> tuple[Triple, Triple, Triple, Triple]:
    """Per (v_x, v_y, v_θ): max change per step, noise spread ν, lower and upper limits (see :func:`gait_speeds`)."""
    vx_max, vy_max, vt_max = (float(v) for v in p.max_speed)
    dvx_max, dvy_max, dvt_max = (float(v) for v in p.max_acceleration)
    spread_x, spread_y, spread_t = (p.noise * nu for nu in VELOCITY_SPREAD)
    low = (float(p.min_forward_speed), -vy_max, -vt_max)
    return (dvx_max, dvy_max, dvt_max), (spread_x, spread_y, spread_t), low, (vx_max, vy_max, vt_max)


@jit
def gait_speeds(
    s: np.ndarray, a: np.ndarray, draw: float, max_change: Triple, spread: Triple, low: Triple, high: Triple
) -> Triple:
    """The executed (v_x, v_y, v_θ): the requested ``a`` after the acceleration limit, one noise factor and the limits.

    ``draw`` is the step's N(0, 1) draw of the velocity noise.
    """
    vx = limited_change(s[SPEED_X], a[0], max_change[0])
    vy = limited_change(s[SPEED_Y], a[1], max_change[1])
    vt = limited_change(s[SPEED_THETA], a[2], max_change[2])
    factor = 1.0 + VELOCITY_NOISE_GAIN * draw
    vx = noisy(vx, factor, spread[0], low[0], high[0])
    vy = noisy(vy, factor, spread[1], low[1], high[1])
    vt = noisy(vt, factor, spread[2], low[2], high[2])
    return vx, vy, vt


def make_reset(parameters: dict[str, Any]) -> Callable[..., None]:
    """``reset(s, rng)``: robot at the origin facing the target, the ball just ahead, v = (v_x min, 0, 0)."""
    p, dt = settings(parameters)
    (ball_x, ball_y), (target_x, target_y) = p.ball_start, p.target
    friction, radius, v_start = p.ball_friction, p.contact_radius, p.min_forward_speed
    sigma_direction = KICK_DIRECTION_BASE_NOISE + p.noise * BALL_NOISE_SCALE
    sigma_speed = p.noise * BALL_NOISE_SCALE

    @jit
    def reset(s: np.ndarray, rng: np.random.Generator) -> None:
        s[:] = 0.0
        s[BALL_X], s[BALL_Y] = ball_x, ball_y
        s[BALL_DIRECTION] = math.degrees(math.atan2(ball_y, ball_x))
        n1 = ball_noise(sigma_direction, rng.standard_normal())
        n2 = ball_noise(sigma_speed, rng.standard_normal())
        move(s, v_start, 0.0, 0.0, n1, n2, friction, dt, target_x, target_y, radius, s)
        observe(s, 1.0)

    return reset


def make_step(parameters: dict[str, Any]) -> Callable[..., None]:
    """``step(s, a, rng, s_next)`` with ``a = (v_x, v_y, v_θ)`` requested."""
    p, dt = settings(parameters)
    (target_x, target_y), friction, radius, noise = p.target, p.ball_friction, p.contact_radius, p.noise
    max_change, spread, low, high = gait_limits(p)
    sigma_direction = KICK_DIRECTION_BASE_NOISE + noise * BALL_NOISE_SCALE
    sigma_speed = noise * BALL_NOISE_SCALE

    @jit
    def step(s: np.ndarray, a: np.ndarray, rng: np.random.Generator, out: np.ndarray) -> None:
        vx, vy, vt = gait_speeds(s, a, rng.standard_normal(), max_change, spread, low, high)
        n1 = ball_noise(sigma_direction, rng.standard_normal())
        n2 = ball_noise(sigma_speed, rng.standard_normal())
        move(s, vx, vy, vt, n1, n2, friction, dt, target_x, target_y, radius, out)
        observe(out, perception_factor(rng, noise))

    return step


N_TERMS = 2
"""Per-episode terms of the fitness: [number of fault steps, robot x after the last step]."""


def make_tally(parameters: dict[str, Any]) -> Callable[..., None]:
    """``tally(s_next, terms)``: count a fault step (ground truth beyond the thresholds), keep robot x."""
    rho_th, gamma_th, phi_th = settings(parameters)[0].fault_thresholds

    @jit
    def tally(s: np.ndarray, terms: np.ndarray) -> None:
        if s[TRUE_RHO] > rho_th or abs(s[TRUE_GAMMA]) > gamma_th or abs(s[TRUE_PHI]) > phi_th:
            terms[0] += 1.0
        terms[1] = s[ROBOT_X]

    return tally


def episode_indices(
    outcomes: np.ndarray, steps: np.ndarray, terms: np.ndarray, time_step: float
) -> dict[str, np.ndarray]:
    """%TFS, %SFmax and F = (100 − %SFmax + %TFS)/2 per episode (arrays of any matching shape).

    The original tests failure before success, and the time limit ends an episode as a failure,
    so %SFmax = robot x / episode time (as % of 100 mm/s) only for an episode that ended by the
    success test alone; every other episode has %SFmax = 0.
    """
    from drlspec.runtime.codes import OUTCOME_FAILURE, OUTCOME_SUCCESS

    seconds = steps * time_step
    succeeded = (outcomes & OUTCOME_SUCCESS != 0) & (outcomes & OUTCOME_FAILURE == 0)
    sf_max = np.where(succeeded, 100.0 * terms[..., 1] / seconds / GAIT_FULL_SCALE, 0.0)
    tfs = 100.0 * terms[..., 0] / steps
    return {"fitness": (100.0 - sf_max + tfs) / 2.0, "SFmax_pct": sf_max, "TFS_pct": tfs}


def variable_ranges(parameters: dict[str, Any]) -> dict[str, tuple[float, float]]:
    """A finite range for every variable, the Gymnasium and PettingZoo views' bounds where the spec declares none.

    Limits the physics keeps (speeds, wrapped angles, the kick law's largest speed and noise)
    and a live region of twice the target distance otherwise (the heading is not wrapped: a
    full turn either way). Both worlds share them. The views clip what they return to these
    ranges; the physics, rewards and terminal tests never see the clipped values.
    """
    p, _ = settings(parameters)
    vx_max, vy_max, vt_max = (float(v) for v in p.max_speed)
    gait = math.hypot(vx_max, vy_max)
    kick = (KICK_SPEED_GAIN * gait + KICK_SPEED_NOISE * BALL_NOISE_LIMIT) * gait / GAIT_FULL_SCALE
    reach = 2.0 * math.hypot(*p.target)
    spread = 1.0 + p.noise * PERCEPTION_SCALE
    turn, kicked = (-180.0, 180.0), 180.0 + KICK_DIRECTION_NOISE * BALL_NOISE_LIMIT
    ranges = {
        "rho": (0.0, reach * spread),
        "gamma": (-180.0 * spread, 180.0 * spread),
        "phi": (-180.0 * spread, 180.0 * spread),
        "speed_x": (float(p.min_forward_speed), vx_max),
        "speed_y": (-vy_max, vy_max),
        "speed_theta": (-vt_max, vt_max),
        "robot_x": (-reach, reach),
        "robot_y": (-reach, reach),
        "robot_theta": (-360.0, 360.0),
        "ball_x": (-reach, reach),
        "ball_y": (-reach, reach),
        "ball_speed": (0.0, kick),
        "ball_direction": (-kicked, kicked),
        "true_rho": (0.0, reach),
        "true_gamma": turn,
        "true_phi": turn,
        "perceived_ball_x": (-reach * spread, reach * spread),
    }
    return {name: (float(math.floor(low)), float(math.ceil(high))) for name, (low, high) in ranges.items()}
