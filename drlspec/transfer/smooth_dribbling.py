"""One step of the ``biped_dribbling`` kinematic world as a smooth casadi function (tune-source's NLP).

The equations are those of :mod:`drlspec.envs.simulators.biped_dribbling` (docs/code-facts.md §6.2):
acceleration limit, speed limits, ball roll with friction, omnidirectional robot motion, the
relative geometry (ρ, γ, φ) in the new robot frame, the contact kick.  What is relaxed, and only
this:

* **noise at its mean**: the velocity factor is 1, the kick's direction and speed draws are 0 and
  the perception factor is 1 (so the perceived ρ, γ, φ are the true ones);
* **saturations are smooth**: every ``min``/``max`` (the acceleration limit ``±Δv_max``, the speed
  limits ``[v_min, v_max]``, the kick speed's ``max(·, 0)``) becomes
  ``½(a + b ∓ √((a − b)² + ε²))`` with ``ε = Relaxation.saturation``: exact to ``ε²/(4·d)`` at a
  distance ``d`` from the kink;
* **the friction stop** ``√(V² − 2F·V·Ts)`` if positive else 0 becomes ``√(V·pos(V − 2F·Ts) + δ²) − δ``
  (``pos`` the smooth ``max(·, 0)``, ``δ = Relaxation.saturation``): 0 for a ball at rest, no infinite slope;
* **the contact test** ``ρ < r`` (an ``if``) becomes the blend weight
  ``w = ½(1 + tanh((r − ρ)/κ))``, ``κ = Relaxation.contact`` (mm), between the rolled ball and the kicked
  ball (its speed and its direction);
* **no angle wrap**: γ and φ are not wrapped to [−180°, 180°) (the same while they stay inside), and β's
  sign test ``atan2(b) < atan2(t)`` is the sign of the cross product t × b (the same away from the
  ±180° cut behind the robot), so β is ``atan2(t × b, t·(t − b))`` with no ``acos`` clipping.

The agents' action discretisation is not part of the world: tune-source's NLP requests the source's
continuous velocities (:mod:`drlspec.transfer.tune_rollout`).  With a tiny :class:`Relaxation` the
function matches the compiled world step by step wherever no kink is within a few ε
(``tests/transfer/test_tune_rollouts.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi

from drlspec.envs.simulators.biped_dribbling import (
    GAIT_FULL_SCALE,
    KICK_SPEED_GAIN,
    gait_limits,
    settings,
)

WORLD_STATE = (
    "speed_x",
    "speed_y",
    "speed_theta",
    "robot_x",
    "robot_y",
    "robot_theta",
    "ball_x",
    "ball_y",
    "ball_speed",
    "ball_direction",
)
"""The world variables a step reads and writes (names of the simulator's state vector), in this order."""

OBSERVED = ("rho", "gamma", "phi")
"""What a step also returns: the relative geometry after it (perceived = true at the mean noise)."""

_DEG = 180.0 / casadi.pi


@dataclass(frozen=True)
class Relaxation:
    """Widths of the smooth relaxations (see the module docstring)."""

    saturation: float = 0.5
    """ε of the smooth min/max (speeds in mm/s or °/s) and δ of the friction stop."""
    contact: float = 2.0
    """κ (mm) of the contact blend."""
    angle: float = 0.5
    """ε (°) of the smooth |·| a source's ``abs(γ)``/``abs(φ)`` inputs use."""


def smooth_max(a: Any, b: Any, eps: float) -> Any:
    """``max(a, b)`` relaxed: ``½(a + b + √((a − b)² + ε²))``."""
    return 0.5 * (a + b + casadi.sqrt((a - b) ** 2 + eps**2))


def smooth_min(a: Any, b: Any, eps: float) -> Any:
    """``min(a, b)`` relaxed: ``½(a + b − √((a − b)² + ε²))``."""
    return 0.5 * (a + b - casadi.sqrt((a - b) ** 2 + eps**2))


def smooth_clip(x: Any, low: float, high: float, eps: float) -> Any:
    """``clip(x, low, high)`` relaxed."""
    return smooth_min(smooth_max(x, low, eps), high, eps)


def smooth_abs(x: Any, eps: float) -> Any:
    """``|x|`` relaxed: ``√(x² + ε²) − ε`` (0 at 0)."""
    return casadi.sqrt(x**2 + eps**2) - eps


def geometry(rx: Any, ry: Any, theta: Any, bx: Any, by: Any, tx: float, ty: float) -> tuple[Any, Any, Any]:
    """(ρ, γ, φ) of ball and target seen from the robot at (rx, ry) heading θ (°), unwrapped."""
    c, s = casadi.cos(theta / _DEG), casadi.sin(theta / _DEG)
    t_x, t_y = (tx - rx) * c + (ty - ry) * s, -(tx - rx) * s + (ty - ry) * c
    b_x, b_y = (bx - rx) * c + (by - ry) * s, -(bx - rx) * s + (by - ry) * c
    alpha = casadi.atan2(t_y, t_x) * _DEG
    gamma = casadi.atan2(b_y, b_x) * _DEG
    beta = casadi.atan2(t_x * b_y - t_y * b_x, t_x * (t_x - b_x) + t_y * (t_y - b_y)) * _DEG
    rho = casadi.sqrt(b_x**2 + b_y**2)
    return rho, gamma, alpha - beta - gamma


def step_function(parameters: dict[str, Any], relaxation: Relaxation = Relaxation()) -> Any:
    """``casadi.Function`` ``(z, v) → (z', o)``: world state z (:data:`WORLD_STATE`), requested velocities v,
    the next world state and the observed (ρ, γ, φ) after the step (:data:`OBSERVED`)."""
    p, dt = settings(parameters)
    max_change, _, low, high = gait_limits(p)
    (tx, ty), friction, radius = (float(c) for c in p.target), float(p.ball_friction), float(p.contact_radius)
    eps = relaxation.saturation
    z, v = casadi.SX.sym("z", len(WORLD_STATE)), casadi.SX.sym("v", 3)
    old = dict(zip(WORLD_STATE, casadi.vertsplit(z), strict=True))
    speeds = []
    for j, name in enumerate(("speed_x", "speed_y", "speed_theta")):
        change = smooth_clip(v[j] - old[name], -max_change[j], max_change[j], eps)
        speeds.append(smooth_clip(old[name] + change, low[j], high[j], eps))
    vx, vy, vt = speeds
    direction, theta = old["ball_direction"], old["robot_theta"]
    bx = old["ball_x"] + casadi.cos(direction / _DEG) * old["ball_speed"] * dt
    by = old["ball_y"] + casadi.sin(direction / _DEG) * old["ball_speed"] * dt
    speed = old["ball_speed"]
    rolled = casadi.sqrt(speed * smooth_max(speed - 2.0 * friction * dt, 0.0, eps) + eps**2) - eps
    heading = theta / _DEG
    rx = old["robot_x"] + (casadi.cos(heading) * vx - casadi.sin(heading) * vy) * dt
    ry = old["robot_y"] + (casadi.sin(heading) * vx + casadi.cos(heading) * vy) * dt
    new_theta = theta + vt * dt
    rho, gamma, phi = geometry(rx, ry, new_theta, bx, by, tx, ty)
    gait = casadi.sqrt(vx**2 + vy**2)
    alignment = direction / _DEG - (casadi.atan2(vy, vx) + heading)
    kicked = smooth_max(KICK_SPEED_GAIN * gait * casadi.cos(alignment) * gait / GAIT_FULL_SCALE, 0.0, eps)
    contact = 0.5 * (1.0 + casadi.tanh((radius - rho) / relaxation.contact))
    bearing = casadi.atan2(by - ry, bx - rx) * _DEG
    new = [vx, vy, vt, rx, ry, new_theta, bx, by]
    new += [rolled + contact * (kicked - rolled), direction + contact * (bearing - direction)]
    return casadi.Function("dribbling_step", [z, v], [casadi.vertcat(*new), casadi.vertcat(rho, gamma, phi)])


__all__ = ["OBSERVED", "WORLD_STATE", "Relaxation", "geometry", "smooth_abs", "smooth_clip", "step_function"]
