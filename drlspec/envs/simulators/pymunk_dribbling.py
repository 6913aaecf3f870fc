"""The 'biped_dribbling' simulator, pymunk fidelity (thesis §5.4; docs/code-facts.md §6).

The same variables, inputs, limits, noise and start state as the kinematic world
(:mod:`.biped_dribbling`, whose state layout :data:`SLOTS` this world shares), with the
ball–robot interaction done by a physics engine instead of the ``mov.c`` kick rule:

* the robot's feet are one box (the NAO's two feet side by side: 160 mm long, from 50 mm
  behind to 110 mm ahead of the robot's reference point, 180 mm wide) driven by the gait's
  (v_x, v_y, v_θ) in the robot frame;
* the ball is the SPL street-hockey ball (65 mm, 55 g) rolling with the friction F_r of the
  parameters; the feet hit it elastically (restitution 1: a foot at v sends it off at ≈ 2·v);
* the requested speeds pass the same acceleration limit, multiplicative noise and speed
  limits (v_x ≥ the forward offset);
* after a step with contact the ball's direction and speed get the kinematic world's kick
  noise (20·n₁ °, 78.24·n₂·|v|/100 mm/s); ``contact_radius`` is not used (the validator refuses it here);
* ρ, γ, φ, the perceived ball x and the start state are computed exactly as in the kinematic
  world (its ``reset`` is this world's ``reset``), and so are the fitness terms (``make_tally``,
  ``episode_indices``), which read only the state.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from drlspec.envs.simulators._geometry import (
    BALL_NOISE_SCALE,
    ball_noise,
    jit,
    relative_geometry,
    wrap_fmod,
)
from drlspec.envs.simulators._pymunk_space import BallModel, ContactSpace, RobotOutline, perception
from drlspec.envs.simulators.biped_dribbling import (
    BALL_DIRECTION,
    BALL_SPEED,
    BALL_X,
    BALL_Y,
    GAIT_FULL_SCALE,
    KICK_DIRECTION_BASE_NOISE,
    KICK_DIRECTION_NOISE,
    KICK_SPEED_NOISE,
    N_TERMS,
    ROBOT_THETA,
    ROBOT_X,
    ROBOT_Y,
    SLOTS,
    SPEED_THETA,
    SPEED_X,
    SPEED_Y,
    TRUE_GAMMA,
    TRUE_PHI,
    TRUE_RHO,
    episode_indices,
    gait_limits,
    gait_speeds,
    make_reset,
    make_tally,
    observe,
    settings,
)

__all__ = ["FEET", "N_TERMS", "SLOTS", "episode_indices", "make_reset", "make_step", "make_tally"]

FEET_BACK, FEET_FRONT, FEET_HALF_WIDTH = 50.0, 110.0, 90.0
"""The feet box in the robot frame (mm): x from −50 to 110, y from −90 to 90."""

FEET = RobotOutline(
    polygons=(
        (
            (-FEET_BACK, -FEET_HALF_WIDTH),
            (FEET_FRONT, -FEET_HALF_WIDTH),
            (FEET_FRONT, FEET_HALF_WIDTH),
            (-FEET_BACK, FEET_HALF_WIDTH),
        ),
    ),
    elasticity=1.0,
)
"""The NAO's feet as one box."""

BALL_RADIUS, BALL_MASS = 32.5, 55.0
"""The SPL ball of the thesis's time (mm, g)."""

SUBSTEPS = 10
"""Physics steps per control step (20 ms each at Ts = 0.2 s: the ball moves ≤ 4 mm per substep)."""


def make_step(parameters: dict[str, Any]) -> Callable[..., None]:
    """``step(s, a, rng, s_next)`` with ``a = (v_x, v_y, v_θ)`` requested, over a pymunk space.

    The gait and perception are compiled (two calls per step); the physics runs in pymunk.
    """
    p, dt = settings(parameters)
    space = ContactSpace(FEET, BallModel(BALL_RADIUS, BALL_MASS, p.ball_friction), SUBSTEPS)
    (target_x, target_y), noise = p.target, p.noise
    max_change, spread, low, high = gait_limits(p)
    sigma_direction = KICK_DIRECTION_BASE_NOISE + noise * BALL_NOISE_SCALE
    sigma_speed = noise * BALL_NOISE_SCALE

    @jit
    def gait(s: np.ndarray, a: np.ndarray, z0: float, z1: float, z2: float) -> tuple[float, float, float, float, float]:
        """(v_x, v_y, v_θ) after the acceleration limit, the velocity noise and the limits; the kick noise (n₁, n₂).

        ``z0, z1, z2`` are the step's three N(0, 1) draws, in the kinematic world's order.
        """
        vx, vy, vt = gait_speeds(s, a, z0, max_change, spread, low, high)
        return vx, vy, vt, ball_noise(sigma_direction, z1), ball_noise(sigma_speed, z2)

    @jit
    def sense(
        out: np.ndarray,
        u: float,
        vx: float,
        vy: float,
        vt: float,
        rx: float,
        ry: float,
        theta: float,
        bx: float,
        by: float,
        speed: float,
        direction: float,
    ) -> None:
        """Write the new vector: speeds, poses, ball, ground truth and perception (U(0, 1) draw ``u``)."""
        rho, gamma, phi = relative_geometry(rx, ry, theta, bx, by, target_x, target_y, False)
        out[SPEED_X], out[SPEED_Y], out[SPEED_THETA] = vx, vy, vt
        out[ROBOT_X], out[ROBOT_Y], out[ROBOT_THETA] = rx, ry, theta
        out[BALL_X], out[BALL_Y], out[BALL_SPEED], out[BALL_DIRECTION] = bx, by, speed, direction
        out[TRUE_RHO], out[TRUE_GAMMA], out[TRUE_PHI] = rho, wrap_fmod(gamma), wrap_fmod(phi)
        observe(out, perception(u, noise))

    def step(s: np.ndarray, a: np.ndarray, rng: np.random.Generator, out: np.ndarray) -> None:
        """One control step: the gait as in the kinematic world, then physics and perception."""
        vx, vy, vt, n1, n2 = gait(s, a, rng.standard_normal(), rng.standard_normal(), rng.standard_normal())
        robot = (float(s[ROBOT_X]), float(s[ROBOT_Y]), float(s[ROBOT_THETA]))
        ball = (float(s[BALL_X]), float(s[BALL_Y]), float(s[BALL_SPEED]), float(s[BALL_DIRECTION]))
        m = space.advance(robot, ball, (vx, vy, vt), dt)
        speed, direction = m.ball_speed, m.ball_direction
        if m.touched:
            speed = max(speed + KICK_SPEED_NOISE * n2 * math.hypot(vx, vy) / GAIT_FULL_SCALE, 0.0)
            direction = float(wrap_fmod(direction + KICK_DIRECTION_NOISE * n1))
        sense(out, rng.random(), vx, vy, vt, m.robot_x, m.robot_y, m.robot_theta, m.ball_x, m.ball_y, speed, direction)

    return step
