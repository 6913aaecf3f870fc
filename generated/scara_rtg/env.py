"""SCARA real-time trajectory generation: the environment, generated from specs/scara_rtg.yaml.

Do not edit; regenerate with `drlspec generate specs/scara_rtg.yaml`.

A four-joint SCARA arm must bring its end effector to a goal point that is drawn anew every
episode. Each joint is moved by its own agent in small increments; all agents see only which
side of the goal the tool is on along x, y and z, and share one reward. The learners
therefore have to build an implicit inverse-kinematics model from experience.

Vector layout (`s`): t1, t2, t3, d4, goal_angle, goal_radius, tool_x, tool_y, tool_z,
goal_x, goal_y, goal_z, error, sign_x, sign_y, sign_z. Action vector (`a`): u1, u2, u3, u4.
"""

from __future__ import annotations

import math

import numpy as np
from drlspec.envs.registration import aec_view
from drlspec.envs.views import CentralizedEnv, DecentralizedEnv, EnvDescription
from drlspec.expr.runtime_helpers import clip, deg, sign
from numba import njit
from pettingzoo.utils.env import AECEnv

NAME = "scara_rtg"
N_STATE = 16
N_ACTION_DIMS = 4
MAX_STEPS = 400

# Parameters (spec: parameters)
tolerance = 1.0
goal_height = 2.0


@njit
def reset(s, rng):
    """Draw the initial state into ``s`` (spec: problem.reset)."""
    t1 = 0.0
    t2 = 0.0
    t3 = 0.0
    d4 = 2.0
    goal_angle = -math.pi + (math.pi - -math.pi) * rng.random()
    goal_radius = 20.0 + (38.0 - 20.0) * rng.random()
    w0 = t1
    w1 = math.cos(w0)
    w2 = 20.0
    w3 = t2
    w4 = math.cos(w3)
    w4 = w2 * w4
    w5 = w1 * w4
    w0 = math.sin(w0)
    w3 = math.sin(w3)
    w3 = w2 * w3
    w6 = w0 * w3
    w5 = w5 - w6
    w6 = w2 * w1
    w5 = w5 + w6
    tool_x = w5
    w4 = w0 * w4
    w1 = w1 * w3
    w4 = w4 + w1
    w2 = w2 * w0
    w4 = w4 + w2
    tool_y = w4
    w4 = 4.0
    w2 = d4
    w4 = w4 - w2
    tool_z = w4
    goal_x = abs(goal_radius * math.cos(goal_angle))
    goal_y = abs(goal_radius * math.sin(goal_angle))
    goal_z = goal_height
    error = math.sqrt((goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0)
    sign_x = sign(goal_x - tool_x)
    sign_y = sign(goal_y - tool_y)
    sign_z = sign(goal_z - tool_z)
    s[0] = t1
    s[1] = t2
    s[2] = t3
    s[3] = d4
    s[4] = goal_angle
    s[5] = goal_radius
    s[6] = tool_x
    s[7] = tool_y
    s[8] = tool_z
    s[9] = goal_x
    s[10] = goal_y
    s[11] = goal_z
    s[12] = error
    s[13] = sign_x
    s[14] = sign_y
    s[15] = sign_z


@njit
def step(s, a, rng, s_next):
    """Advance one step (spec: dynamics); write ``s_next``."""
    t1 = s[0]
    t2 = s[1]
    t3 = s[2]
    d4 = s[3]
    goal_angle = s[4]
    goal_radius = s[5]
    u1 = a[0]
    u2 = a[1]
    u3 = a[2]
    u4 = a[3]
    t1 = clip(t1 + u1, -3.141592653589793, 3.141592653589793)
    t2 = clip(t2 + u2, -3.141592653589793, 3.141592653589793)
    t3 = clip(t3 + u3, -3.141592653589793, 3.141592653589793)
    d4 = clip(d4 + u4, 0.0, 2.0)
    w0 = t1
    w1 = math.cos(w0)
    w2 = 20.0
    w3 = t2
    w4 = math.cos(w3)
    w4 = w2 * w4
    w5 = w1 * w4
    w0 = math.sin(w0)
    w3 = math.sin(w3)
    w3 = w2 * w3
    w6 = w0 * w3
    w5 = w5 - w6
    w6 = w2 * w1
    w5 = w5 + w6
    tool_x = w5
    w4 = w0 * w4
    w1 = w1 * w3
    w4 = w4 + w1
    w2 = w2 * w0
    w4 = w4 + w2
    tool_y = w4
    w4 = 4.0
    w2 = d4
    w4 = w4 - w2
    tool_z = w4
    goal_x = abs(goal_radius * math.cos(goal_angle))
    goal_y = abs(goal_radius * math.sin(goal_angle))
    goal_z = goal_height
    error = math.sqrt((goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0)
    sign_x = sign(goal_x - tool_x)
    sign_y = sign(goal_y - tool_y)
    sign_z = sign(goal_z - tool_z)
    s_next[0] = t1
    s_next[1] = t2
    s_next[2] = t3
    s_next[3] = d4
    s_next[4] = goal_angle
    s_next[5] = goal_radius
    s_next[6] = tool_x
    s_next[7] = tool_y
    s_next[8] = tool_z
    s_next[9] = goal_x
    s_next[10] = goal_y
    s_next[11] = goal_z
    s_next[12] = error
    s_next[13] = sign_x
    s_next[14] = sign_y
    s_next[15] = sign_z


@njit
def success(s) -> bool:
    """The episode succeeded (spec: problem.terminal.success)."""
    t2 = s[1]
    error = s[12]
    return error <= tolerance and t2 >= 0.0


@njit
def failure(s) -> bool:
    """The episode failed (spec: problem.terminal.failure)."""
    return False


@njit
def joint_reward(s, a, s_next, r):
    """The centralized reward (spec: rewards.global)."""
    t2 = s_next[1]
    tool_x = s_next[6]
    tool_y = s_next[7]
    tool_z = s_next[8]
    goal_x = s_next[9]
    goal_y = s_next[10]
    goal_z = s_next[11]
    r[0] = (
        100000000.0 / (1.0 + (goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0)
        if (goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0 <= tolerance**2.0
        and t2 >= 0.0
        else -(10.0 + 0.1 * abs(deg(t2)) if t2 < 0.0 else 1.0)
        * ((goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0) ** 2.5
        / 10000.0
    )


@njit
def dimension_rewards(s, a, s_next, r):
    """One reward per action dimension: that of the agent controlling it."""
    t2 = s_next[1]
    tool_x = s_next[6]
    tool_y = s_next[7]
    tool_z = s_next[8]
    goal_x = s_next[9]
    goal_y = s_next[10]
    goal_z = s_next[11]
    reward = (
        100000000.0 / (1.0 + (goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0)
        if (goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0 <= tolerance**2.0
        and t2 >= 0.0
        else -(10.0 + 0.1 * abs(deg(t2)) if t2 < 0.0 else 1.0)
        * ((goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0) ** 2.5
        / 10000.0
    )
    r[0] = reward
    r[1] = reward
    r[2] = reward
    r[3] = reward


DESCRIPTION = EnvDescription(
    name=NAME,
    vector_names=[
        "t1",
        "t2",
        "t3",
        "d4",
        "goal_angle",
        "goal_radius",
        "tool_x",
        "tool_y",
        "tool_z",
        "goal_x",
        "goal_y",
        "goal_z",
        "error",
        "sign_x",
        "sign_y",
        "sign_z",
    ],
    low=np.array(
        [
            -3.141592653589793,
            -3.141592653589793,
            -3.141592653589793,
            0.0,
            -3.141592653589793,
            20.0,
            -42.0,
            -42.0,
            2.0,
            0.0,
            0.0,
            0.0,
            0.0,
            -1.0,
            -1.0,
            -1.0,
        ]
    ),
    high=np.array(
        [
            3.141592653589793,
            3.141592653589793,
            3.141592653589793,
            2.0,
            3.141592653589793,
            38.0,
            42.0,
            42.0,
            4.0,
            38.0,
            38.0,
            4.0,
            80.0,
            1.0,
            1.0,
            1.0,
        ]
    ),
    action_values={
        "u1": [-0.02, -0.01, 0.0, 0.01, 0.02],
        "u2": [-0.02, -0.01, 0.0, 0.01, 0.02],
        "u3": [-0.02, -0.01, 0.0, 0.01, 0.02],
        "u4": [-0.02, -0.01, 0.0, 0.01, 0.02],
    },
    observations={
        "u1": [13, 14, 15],
        "u2": [13, 14, 15],
        "u3": [13, 14, 15],
        "u4": [13, 14, 15],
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
