"""Biped in-walk kicking: the environment, generated from specs/inwalk_kicking.yaml.

Do not edit; regenerate with `drlspec generate specs/inwalk_kicking.yaml`.

A humanoid robot walks up to a ball 1.5 m in front of the goal and scores by pushing it with
the inertia of its gait, without a dedicated kick motion. One agent learns each component of
the gait's velocity request. Two hand-tuned controllers of the linear form of Eq. (6.5), a
good one and a poor one, serve as sources of knowledge for control sharing (CoSh) and nearby
action sharing (NeASh).

Vector layout (`s`): rho, gamma, phi, robot_x, robot_y, robot_theta, ball_x, ball_y,
ball_speed, goal, shot_reward, ball_direction, speed_x, speed_y, speed_theta, ball_state,
request_executed. Action vector (`a`): v_x, v_y, v_theta.
"""

from __future__ import annotations

import math

import numpy as np
from drlspec.envs.registration import aec_view
from drlspec.envs.simulators import biped_kicking as simulator
from drlspec.envs.views import CentralizedEnv, DecentralizedEnv, EnvDescription
from numba import njit
from pettingzoo.utils.env import AECEnv

NAME = "inwalk_kicking"
N_STATE = 17
N_ACTION_DIMS = 3
MAX_STEPS = 1001

# Parameters (spec: parameters)
rho_max = 800.0
gamma_max = 70.0
phi_max = 90.0
goal_bonus = 200.0
goal_spread = 500.0
vx_max = 120.0

SIMULATOR_PARAMETERS = {
    "noise": 0.01,
    "ball_start": [1500.0, 0.0],
    "goal_width": 1500.0,
    "ball_friction": 750.0,
    "contact_radius": 50.0,
    "max_speed": [120.0, 70.0, 30.0],
    "robot_start": [400.0, 2400.0, -1200.0, 1200.0, -180.0, 180.0],
    "start_acceptance": [950.0, 1050.0, 90.0, 30.0],
    "observation_limits": [800.0, 70.0, 90.0],
    "time_step": 0.2,
}
simulator_reset = simulator.make_reset(SIMULATOR_PARAMETERS)
simulator_step = simulator.make_step(SIMULATOR_PARAMETERS)


@njit
def reset(s, rng):
    """Draw the initial state into ``s`` (the simulator's), then the derived quantities."""
    simulator_reset(s, rng)


@njit
def step(s, a, rng, s_next):
    """Advance one step (the simulator's), then the derived quantities of ``s_next``."""
    simulator_step(s, a, rng, s_next)


@njit
def success(s) -> bool:
    """The episode succeeded (spec: problem.terminal.success)."""
    goal = s[9]
    return goal > 0.0


@njit
def failure(s) -> bool:
    """The episode failed (spec: problem.terminal.failure)."""
    gamma = s[1]
    phi = s[2]
    robot_x = s[3]
    robot_y = s[4]
    ball_x = s[6]
    ball_y = s[7]
    ball_state = s[15]
    return (
        ball_state == 3.0
        or robot_x > 4500.0
        or ball_x > 4500.0
        or robot_y > 3000.0
        or ball_y > 3000.0
        or robot_x < 0.0
        or abs(gamma) > 120.0
        or abs(phi) > 160.0
    )


@njit
def joint_reward(s, a, s_next, r):
    """The centralized reward (spec: rewards.global)."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    ball_y = s_next[7]
    goal = s_next[9]
    shot_reward = s_next[10]
    r[0] = (
        goal_bonus * math.exp(-abs(ball_y) / goal_spread)
        if goal > 0.0
        else -(rho / rho_max + abs(gamma) / gamma_max + abs(phi) / phi_max) + shot_reward
    )


@njit
def dimension_rewards(s, a, s_next, r):
    """One reward per action dimension: that of the agent controlling it."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    ball_y = s_next[7]
    goal = s_next[9]
    shot_reward = s_next[10]
    reward = (
        goal_bonus * math.exp(-abs(ball_y) / goal_spread)
        if goal > 0.0
        else -(rho / rho_max + abs(gamma) / gamma_max + abs(phi) / phi_max) + shot_reward
    )
    r[0] = reward
    r[1] = reward
    r[2] = reward


DESCRIPTION = EnvDescription(
    name=NAME,
    vector_names=[
        "rho",
        "gamma",
        "phi",
        "robot_x",
        "robot_y",
        "robot_theta",
        "ball_x",
        "ball_y",
        "ball_speed",
        "goal",
        "shot_reward",
        "ball_direction",
        "speed_x",
        "speed_y",
        "speed_theta",
        "ball_state",
        "request_executed",
    ],
    low=np.array(
        [
            0.0,
            -70.0,
            -90.0,
            0.0,
            -3000.0,
            -np.inf,
            0.0,
            -3000.0,
            -np.inf,
            0.0,
            0.0,
            -np.inf,
            -np.inf,
            -np.inf,
            -np.inf,
            0.0,
            0.0,
        ]
    ),
    high=np.array(
        [
            800.0,
            70.0,
            90.0,
            4500.0,
            3000.0,
            np.inf,
            4500.0,
            3000.0,
            np.inf,
            1.0,
            34.0,
            np.inf,
            np.inf,
            np.inf,
            np.inf,
            3.0,
            1.0,
        ]
    ),
    action_values={
        "v_x": [
            0.0,
            8.0,
            16.0,
            24.0,
            32.0,
            40.0,
            48.0,
            56.0,
            64.0,
            72.0,
            80.0,
            88.0,
            96.0,
            104.0,
            112.0,
            120.0,
        ],
        "v_y": [
            -70.0,
            -60.0,
            -50.0,
            -40.0,
            -30.0,
            -20.0,
            -10.0,
            0.0,
            10.0,
            20.0,
            30.0,
            40.0,
            50.0,
            60.0,
            70.0,
        ],
        "v_theta": [
            -30.0,
            -26.25,
            -22.5,
            -18.75,
            -15.0,
            -11.25,
            -7.5,
            -3.75,
            0.0,
            3.75,
            7.5,
            11.25,
            15.0,
            18.75,
            22.5,
            26.25,
            30.0,
        ],
    },
    observations={
        "v_x": [0, 1, 2],
        "v_y": [0, 1, 2],
        "v_theta": [0, 1, 2],
    },
    max_steps=MAX_STEPS,
    step_draws=True,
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
