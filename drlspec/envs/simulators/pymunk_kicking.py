"""The 'biped_kicking' simulator, pymunk fidelity (thesis §6.4.1; docs/code-facts.md §8).

The same variables, inputs, limits, noise, start state and rules as the kinematic world
(:mod:`.biped_kicking`, whose state layout :data:`SLOTS` and ``reset`` this world shares), with
*where and which way* the robot touches the ball decided by a physics engine:

* the robot's feet are the dribbling world's box (:data:`.pymunk_dribbling.FEET`: 160 × 180 mm)
  and the ball the SPL ball (65 mm), in a fresh pymunk space per step that can touch, instead of
  the code's ρ < 50 mm circle around the robot's reference point;
* a touch sends the ball along the engine's outgoing direction (the contact normal of the feet
  box, not the bearing robot → ball) plus the code's 20·n₁ degrees, at the **in-walk kick speed
  of the code** max(0, (10|v| + 78.24·n₂)·cos Δ·|v|/100): an elastic foot alone would send it off
  at about twice the foot's speed (≈ 240 mm/s, rolling ≈ 40 mm at friction 750), and no episode
  could score, so the code's kick law stands for the swing of the kicking leg;
* the ball rolls under the engine's constant deceleration F_r (the code's √(V² − 2·F_r·V·Ts) to
  first order: a 1440 mm/s kick rolls ≈ 1397 mm instead of ≈ 1389 mm);
* everything else is the kinematic world's: the request replaced by a stop while the ball
  moves, the gait's acceleration limit, noise and limits, the ball-state machine, the goal and
  shoot-zone tests on the true ball, and the clipped perception.

``contact_radius`` is not used (the validator refuses it for this world). The physics runs in
Python, so schemes on this world train on the reference loop.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from drlspec.envs.simulators._geometry import BALL_NOISE_SCALE, ball_noise, jit, relative_geometry, wrap_fmod
from drlspec.envs.simulators._pymunk_space import BallModel, ContactSpace, perception
from drlspec.envs.simulators.biped_kicking import (
    BALL_DIRECTION,
    BALL_SPEED,
    BALL_STATE,
    BALL_X,
    BALL_Y,
    GAMMA,
    KICK_DIRECTION_NOISE,
    PHI,
    REQUEST_EXECUTED,
    RHO,
    ROBOT_THETA,
    ROBOT_X,
    ROBOT_Y,
    SLOTS,
    SPEED_THETA,
    SPEED_X,
    SPEED_Y,
    gait_limits,
    gait_speeds,
    kick_speed,
    make_reset,
    next_ball_state,
    observe,
    score,
    settings,
)
from drlspec.envs.simulators.pymunk_dribbling import BALL_MASS, BALL_RADIUS, FEET, SUBSTEPS

__all__ = ["SLOTS", "make_reset", "make_step"]


def make_step(parameters: dict[str, Any]) -> Callable[..., None]:
    """``step(s, a, rng, s_next)`` with ``a = (v_x, v_y, v_θ)`` requested (ignored while the ball moves)."""
    p, dt = settings(parameters)
    space = ContactSpace(FEET, BallModel(BALL_RADIUS, BALL_MASS, p.ball_friction), SUBSTEPS)
    noise, limits, goal_width = p.noise, p.observation_limits, p.goal_width
    ball_x, ball_y = p.ball_start
    max_change, spread, low, high = gait_limits(p)
    sigma_ball = noise * BALL_NOISE_SCALE

    @jit
    def gait(s: np.ndarray, a: np.ndarray, z0: float, z1: float, z2: float) -> tuple[float, float, float, float, float]:
        """(v_x, v_y, v_θ) executed and the kick noise (n₁, n₂), from the step's three N(0, 1) draws."""
        request = (a[0], a[1], a[2]) if s[BALL_STATE] == 0.0 else (0.0, 0.0, 0.0)
        vx, vy, vt = gait_speeds(s, request, z0, max_change, spread, low, high)
        return vx, vy, vt, ball_noise(sigma_ball, z1), ball_noise(sigma_ball, z2)

    @jit
    def sense(out: np.ndarray, s: np.ndarray, u: float, speeds: np.ndarray, poses: np.ndarray) -> None:
        """Write the new vector from the speeds (v_x, v_y, v_θ) and poses (robot x, y, θ, ball x, y, V, d)."""
        out[SPEED_X], out[SPEED_Y], out[SPEED_THETA] = speeds[0], speeds[1], speeds[2]
        out[ROBOT_X], out[ROBOT_Y], out[ROBOT_THETA] = poses[0], poses[1], poses[2]
        out[BALL_X], out[BALL_Y], out[BALL_SPEED], out[BALL_DIRECTION] = poses[3], poses[4], poses[5], poses[6]
        rho, gamma, phi = relative_geometry(poses[0], poses[1], poses[2], poses[3], poses[4], 0.0, 0.0, False)
        out[RHO], out[GAMMA], out[PHI] = rho, wrap_fmod(gamma), wrap_fmod(phi)
        out[BALL_STATE] = next_ball_state(s[BALL_STATE], s[BALL_SPEED], poses[5])
        out[REQUEST_EXECUTED] = 1.0 if s[BALL_STATE] == 0.0 else 0.0
        observe(out, perception(u, noise), limits)
        score(out, ball_x, ball_y, goal_width)

    def step(s: np.ndarray, a: np.ndarray, rng: np.random.Generator, out: np.ndarray) -> None:
        """One control step: the gait, the physics of the touch, the code's kick speed, the rules."""
        vx, vy, vt, n1, n2 = gait(s, a, rng.standard_normal(), rng.standard_normal(), rng.standard_normal())
        robot = (float(s[ROBOT_X]), float(s[ROBOT_Y]), float(s[ROBOT_THETA]))
        ball = (float(s[BALL_X]), float(s[BALL_Y]), float(s[BALL_SPEED]), float(s[BALL_DIRECTION]))
        m = space.advance(robot, ball, (vx, vy, vt), dt)
        speed, direction = m.ball_speed, m.ball_direction
        if m.touched:
            speed = float(kick_speed(vx, vy, robot[2], ball[3], n2))
            direction = m.ball_direction + KICK_DIRECTION_NOISE * n1
        poses = np.array([m.robot_x, m.robot_y, m.robot_theta, m.ball_x, m.ball_y, speed, direction])
        sense(out, s, rng.random(), np.array([vx, vy, vt]), poses)

    return step
