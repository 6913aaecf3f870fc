"""The 'differential_robot_pushing' simulator, pymunk fidelity (thesis §5.3; docs/code-facts.md §4).

The same variables, inputs, limits, noise and start distribution as the kinematic world
(:mod:`.differential_robot_pushing`, whose state layout :data:`SLOTS` this world shares),
with the ball–robot interaction done by a physics engine instead of the contact rule:

* the robot is a Miabot Pro: a 75 mm cube whose front is irregular — two wheel-guard horns
  10 mm proud of the chassis with bevelled inner faces, leaving a notch in the middle — so a
  ball met in the notch is pushed straight while one met off-centre is deflected;
* the ball is a golf ball (42.7 mm, 46 g) rolling with the friction F_r of the parameters;
* the requested speeds pass the same acceleration limit, multiplicative noise and speed
  limits; the robot then drives as a unicycle (ω turns it; unlike the kinematic world's
  quirk, ω does not also shift it sideways);
* after a step with contact, the ball's direction and speed get the kinematic world's kick
  noise (10·n₁ °, 78.24·n₂ mm/s); ``contact_radius`` and ``contact_angle`` are not used (the
  validator refuses them here);
* ρ, γ, φ, ω, the perception noise, the goal-line crossing and the start poses are computed
  exactly as in the kinematic world (its ``reset`` is this world's ``reset``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from drlspec.envs.simulators._geometry import (
    BALL_NOISE_SCALE,
    ball_noise,
    goal_crossing,
    jit,
    relative_geometry,
    wrap_mod,
)
from drlspec.envs.simulators._pymunk_space import BallModel, ContactSpace, RobotOutline, mirrored, perception
from drlspec.envs.simulators.differential_robot_pushing import (
    BALL_DIRECTION,
    BALL_SPEED,
    BALL_X,
    BALL_Y,
    GOAL,
    GOAL_OFFSET,
    KICK_DIRECTION_NOISE,
    KICK_SPEED_NOISE,
    ROBOT_THETA,
    ROBOT_X,
    ROBOT_Y,
    SLOTS,
    SPEED,
    TRUE_GAMMA,
    TRUE_OMEGA,
    TRUE_PHI,
    TRUE_RHO,
    drive_limits,
    drive_speeds,
    make_reset,
    observe,
    settings,
)

__all__ = ["MIABOT", "SLOTS", "make_reset", "make_step"]

HALF_SIDE = 37.5
"""Half the Miabot Pro's side (mm)."""

HORN_DEPTH = 10.0
"""How far the wheel-guard horns stand proud of the chassis front (mm)."""

NOTCH_BASE, NOTCH_MOUTH = 10.0, 18.0
"""Half-widths (mm) of the front notch at its base and at its mouth (the bevelled horn faces)."""

_FRONT = HALF_SIDE - HORN_DEPTH
_LEFT_HORN = ((_FRONT, NOTCH_BASE), (HALF_SIDE, NOTCH_MOUTH), (HALF_SIDE, HALF_SIDE), (_FRONT, HALF_SIDE))

MIABOT = RobotOutline(
    polygons=(
        ((-HALF_SIDE, -HALF_SIDE), (_FRONT, -HALF_SIDE), (_FRONT, HALF_SIDE), (-HALF_SIDE, HALF_SIDE)),
        _LEFT_HORN,
        mirrored(_LEFT_HORN),
    ),
    elasticity=0.5,
)
"""The Miabot Pro's outline; restitution 0.5 makes a push at v leave the ball at ≈ 1.5·v, the
kinematic world's kick speed."""

GOLF_BALL_RADIUS, GOLF_BALL_MASS = 21.35, 46.0
"""The ball of the Miabot soccer field (mm, g)."""

SUBSTEPS = 10
"""Physics steps per control step (20 ms each at Ts = 0.2 s: the ball moves ≤ 3 mm per substep)."""


def make_step(parameters: dict[str, Any]) -> Callable[..., None]:
    """``step(s, a, rng, s_next)`` with ``a = (v_x requested, Δω)``, over a pymunk space.

    Actuation and perception are compiled (two calls per step); the physics runs in pymunk.
    """
    p, dt = settings(parameters)
    space = ContactSpace(MIABOT, BallModel(GOLF_BALL_RADIUS, GOLF_BALL_MASS, p.ball_friction), SUBSTEPS)
    field, noise = p.field_size, p.noise
    max_change, spread, high = drive_limits(p)
    rho_max, angle_max, _, omega_max = p.observation_limits
    target_x, sigma = field / 2.0, noise * BALL_NOISE_SCALE
    left_post, right_post = target_x - p.goal_width / 2.0, target_x + p.goal_width / 2.0

    @jit
    def actuate(s: np.ndarray, a: np.ndarray, z0: float, z1: float, z2: float) -> tuple[float, float, float, float]:
        """(v, ω) after the acceleration limit, the velocity noise and the speed limits; the ball noise (n₁, n₂).

        ``z0, z1, z2`` are the step's three N(0, 1) draws, in the kinematic world's order.
        """
        v, w = drive_speeds(s, a, z0, max_change, spread, high)
        return v, w, ball_noise(sigma, z1), ball_noise(sigma, z2)

    @jit
    def sense(
        s: np.ndarray,
        out: np.ndarray,
        u: float,
        v: float,
        w: float,
        rx: float,
        ry: float,
        theta: float,
        bx: float,
        by: float,
        speed: float,
        direction: float,
    ) -> None:
        """Write the new vector: speeds, poses, ball, ground truth, perception (U(0, 1) draw ``u``), goal test."""
        rho, gamma, phi = relative_geometry(rx, ry, theta, bx, by, target_x, 0.0, True)
        out[SPEED], out[TRUE_OMEGA] = v, w
        out[ROBOT_X], out[ROBOT_Y], out[ROBOT_THETA] = rx, ry, wrap_mod(theta)
        out[BALL_X], out[BALL_Y], out[BALL_SPEED], out[BALL_DIRECTION] = bx, by, speed, wrap_mod(direction)
        out[TRUE_RHO], out[TRUE_GAMMA], out[TRUE_PHI] = rho, wrap_mod(gamma), wrap_mod(phi)
        observe(out, perception(u, noise), rho_max, angle_max, omega_max)
        goal, crossing = goal_crossing(s[BALL_X], s[BALL_Y], bx, by, left_post, right_post)
        out[GOAL] = 1.0 if goal else 0.0
        out[GOAL_OFFSET] = abs(crossing - target_x) if goal else 0.0

    def step(s: np.ndarray, a: np.ndarray, rng: np.random.Generator, out: np.ndarray) -> None:
        """One control step: actuation as in the kinematic world, then physics, perception, goal test."""
        v, w, n1, n2 = actuate(s, a, rng.standard_normal(), rng.standard_normal(), rng.standard_normal())
        robot = (float(s[ROBOT_X]), float(s[ROBOT_Y]), float(s[ROBOT_THETA]))
        ball = (float(s[BALL_X]), float(s[BALL_Y]), float(s[BALL_SPEED]), float(s[BALL_DIRECTION]))
        m = space.advance(robot, ball, (v, 0.0, w), dt)
        speed, direction = m.ball_speed, m.ball_direction
        if m.touched:
            speed, direction = max(speed + KICK_SPEED_NOISE * n2, 0.0), direction + KICK_DIRECTION_NOISE * n1
        sense(s, out, rng.random(), v, w, m.robot_x, m.robot_y, m.robot_theta, m.ball_x, m.ball_y, speed, direction)

    return step
