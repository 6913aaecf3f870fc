"""Hand-written 3D mountain car (docs/code-facts.md §3.1–§3.3) in the generated-environment form.

Tests-only helper: the real environment is generated from YAML.  Not cached on disk
(``@njit`` without ``cache=True``): the tests import this module under more than one name,
and numba's cache records the module name.  DRL variant: two agents
(x-force, y-force) with individual half-goal rewards.  State layout [x, x_dot, y, y_dot].
"""

from __future__ import annotations

import numpy as np
from numba import njit

N_STATE = 4
N_AGENTS = 2
N_ACTION_DIMS = 2
POS_MIN, POS_MAX, VEL_MAX, GOAL = -1.2, 0.6, 0.07, 0.5


@njit
def reset(s, rng):
    """x = y = −π/6, velocities 0 (every episode)."""
    s[0] = -np.pi / 6.0
    s[1] = 0.0
    s[2] = -np.pi / 6.0
    s[3] = 0.0


@njit
def _axis(x, v, f, s_next, i):
    v2 = 0.999 * (v + 0.001 * f - 0.0025 * np.cos(3.0 * x))
    v2 = min(max(v2, -VEL_MAX), VEL_MAX)
    x2 = x + v2
    if x2 <= POS_MIN or x2 >= POS_MAX:
        v2 = 0.0
    s_next[i] = min(max(x2, POS_MIN), POS_MAX)
    s_next[i + 1] = min(max(v2, -VEL_MAX), VEL_MAX)


@njit
def step(s, a, rng, s_next):
    """Rescale the force pair (diagonals → ±1/√2), then the per-axis dynamics of §3.2."""
    th = np.arctan2(a[1], a[0])
    _axis(s[0], s[1], abs(a[0]) * np.cos(th), s_next, 0)
    _axis(s[2], s[3], abs(a[1]) * np.sin(th), s_next, 2)


@njit
def rewards(s, a, s_next, r):
    """Individual half-goal rewards: 0 if the agent's coordinate ≥ 0.5 else −1."""
    r[0] = 0.0 if s_next[0] >= GOAL else -1.0
    r[1] = 0.0 if s_next[2] >= GOAL else -1.0


@njit
def success(s_next):
    """Joint goal: x ≥ 0.5 and y ≥ 0.5."""
    return s_next[0] >= GOAL and s_next[2] >= GOAL


@njit
def failure(s_next):
    """3DMC has no failure state."""
    return False
