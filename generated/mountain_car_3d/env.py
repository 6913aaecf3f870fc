"""3D mountain car: the environment, generated from specs/mountain_car_3d.yaml.

Do not edit; regenerate with `drlspec generate specs/mountain_car_3d.yaml`.

An under-powered car on a 3D surface must reach the north-east summit (x ≥ 0.5 and y ≥ 0.5).
Taylor and Stone's extension of the classic mountain car; the 9-action version lets both
force components act in the same step, which makes it decentralizable.

Vector layout (`s`): x, x_dot, y, y_dot. Action vector (`a`): fx, fy.
"""

from __future__ import annotations

import math

import numpy as np
from drlspec.envs.registration import aec_view
from drlspec.envs.views import CentralizedEnv, DecentralizedEnv, EnvDescription
from drlspec.expr.runtime_helpers import clip
from numba import njit
from pettingzoo.utils.env import AECEnv

NAME = "mountain_car_3d"
N_STATE = 4
N_ACTION_DIMS = 2
MAX_STEPS = 5000

# Parameters (spec: parameters)
goal_position = 0.5
power = 0.001
gravity = 0.0025
friction = 0.999


@njit
def reset(s, rng):
    """Draw the initial state into ``s`` (spec: problem.reset)."""
    x = -math.pi / 6.0
    x_dot = 0.0
    y = -math.pi / 6.0
    y_dot = 0.0
    s[0] = x
    s[1] = x_dot
    s[2] = y
    s[3] = y_dot


@njit
def step(s, a, rng, s_next):
    """Advance one step (spec: dynamics); write ``s_next``."""
    x = s[0]
    x_dot = s[1]
    y = s[2]
    y_dot = s[3]
    fx = a[0]
    fy = a[1]
    heading = math.atan2(fy, fx)
    force_x = abs(fx) * math.cos(heading)
    force_y = abs(fy) * math.sin(heading)
    x_dot = clip(friction * (x_dot + power * force_x - gravity * math.cos(3.0 * x)), -0.07, 0.07)
    y_dot = clip(friction * (y_dot + power * force_y - gravity * math.cos(3.0 * y)), -0.07, 0.07)
    x = x + x_dot
    y = y + y_dot
    x_dot = 0.0 if x <= -1.2 or x >= 0.6 else x_dot
    y_dot = 0.0 if y <= -1.2 or y >= 0.6 else y_dot
    x = clip(x, -1.2, 0.6)
    y = clip(y, -1.2, 0.6)
    s_next[0] = x
    s_next[1] = x_dot
    s_next[2] = y
    s_next[3] = y_dot


@njit
def success(s) -> bool:
    """The episode succeeded (spec: problem.terminal.success)."""
    x = s[0]
    y = s[2]
    return x >= goal_position and y >= goal_position


@njit
def failure(s) -> bool:
    """The episode failed (spec: problem.terminal.failure)."""
    return False


@njit
def joint_reward(s, a, s_next, r):
    """The centralized reward (spec: rewards.global)."""
    x = s_next[0]
    y = s_next[2]
    r[0] = 0.0 if x >= goal_position and y >= goal_position else -1.0


@njit
def dimension_rewards(s, a, s_next, r):
    """One reward per action dimension: that of the agent controlling it."""
    x = s_next[0]
    y = s_next[2]
    r[0] = 0.0 if x >= goal_position else -1.0
    r[1] = 0.0 if y >= goal_position else -1.0


DESCRIPTION = EnvDescription(
    name=NAME,
    vector_names=["x", "x_dot", "y", "y_dot"],
    low=np.array([-1.2, -0.07, -1.2, -0.07]),
    high=np.array([0.6, 0.07, 0.6, 0.07]),
    action_values={
        "fx": [-1.0, 0.0, 1.0],
        "fy": [-1.0, 0.0, 1.0],
    },
    observations={
        "fx": [0, 1, 2, 3],
        "fy": [0, 1, 2, 3],
    },
    max_steps=MAX_STEPS,
    step_draws=False,
    reset=reset,
    step=step,
    success=success,
    failure=failure,
    dimension_rewards=dimension_rewards,
    joint_reward=joint_reward,
)


def gym_env(render_mode: str | None = None) -> CentralizedEnv:
    """The centralized view: a Gymnasium `Env` with one joint (MultiDiscrete) action."""
    return CentralizedEnv(DESCRIPTION, render_mode=render_mode)


def parallel_env(render_mode: str | None = None, max_cycles: int | None = None) -> DecentralizedEnv:
    """The decentralized view: a PettingZoo `ParallelEnv`, one agent per action dimension."""
    return DecentralizedEnv(DESCRIPTION, render_mode=render_mode, max_cycles=max_cycles)


def env(render_mode: str | None = None, max_cycles: int | None = None) -> AECEnv:
    """The decentralized view in PettingZoo's AEC (turn-based) form."""
    return aec_view(parallel_env(render_mode, max_cycles))
