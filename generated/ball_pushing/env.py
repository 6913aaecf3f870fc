"""Ball-pushing with a differential robot: the environment, generated from specs/ball_pushing.yaml.

Do not edit; regenerate with `drlspec generate specs/ball_pushing.yaml`.

A small differential-drive robot (Miabot Pro) has to push a ball, placed 20 cm in front of
an 800 × 800 mm field's goal, across the goal line between the posts. It chooses a forward
speed and a change of its turning speed; the decentralized model gives each of the two an
agent, both learning from the same reward.

Vector layout (`s`): rho, gamma, phi, omega, speed, robot_x, robot_y, robot_theta, ball_x,
ball_y, goal, goal_offset, ball_speed, ball_direction, true_rho, true_gamma, true_phi,
true_omega. Action vector (`a`): v_x, d_omega.
"""

from __future__ import annotations

import numpy as np
from drlspec.envs.registration import aec_view
from drlspec.envs.simulators import differential_robot_pushing as simulator
from drlspec.envs.views import CentralizedEnv, DecentralizedEnv, EnvDescription
from numba import njit
from pettingzoo.utils.env import AECEnv

NAME = "ball_pushing"
N_STATE = 18
N_ACTION_DIMS = 2
MAX_STEPS = 500

# Parameters (spec: parameters)
field = 800.0
rho_max = 800.0
angle_max = 45.0
half_goal = 75.0

SIMULATOR_PARAMETERS = {
    "noise": 0.01,
    "field_size": 800.0,
    "goal_width": 150.0,
    "ball_friction": 15.0,
    "contact_radius": 65.0,
    "contact_angle": 35.0,
    "max_speed": [60.0, 5.0],
    "max_acceleration": [30.0, 2.5],
    "ball_start": [400.0, 200.0],
    "observation_limits": [800.0, 45.0, 45.0, 5.0],
    "test_start": False,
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
    goal = s[10]
    return goal > 0.0


@njit
def failure(s) -> bool:
    """The episode failed (spec: problem.terminal.failure)."""
    robot_x = s[5]
    robot_y = s[6]
    ball_x = s[8]
    ball_y = s[9]
    true_gamma = s[15]
    true_phi = s[16]
    return (
        robot_x < 0.0
        or robot_x > field
        or robot_y < 0.0
        or robot_y > field
        or ball_x < 0.0
        or ball_x > field
        or ball_y < 0.0
        or ball_y > field
        or abs(true_gamma) > 170.0
        or abs(true_phi) > 170.0
    )


@njit
def joint_reward(s, a, s_next, r):
    """The centralized reward (spec: rewards.global)."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    goal = s_next[10]
    goal_offset = s_next[11]
    r[0] = (
        10.0 * (1.1 - goal_offset / half_goal)
        if goal > 0.0
        else -(rho_max * rho + angle_max * abs(gamma) + angle_max * abs(phi)) / (rho_max**2.0 + 2.0 * angle_max**2.0)
    )


@njit
def dimension_rewards(s, a, s_next, r):
    """One reward per action dimension: that of the agent controlling it."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    goal = s_next[10]
    goal_offset = s_next[11]
    reward = (
        10.0 * (1.1 - goal_offset / half_goal)
        if goal > 0.0
        else -(rho_max * rho + angle_max * abs(gamma) + angle_max * abs(phi)) / (rho_max**2.0 + 2.0 * angle_max**2.0)
    )
    r[0] = reward
    r[1] = reward


DESCRIPTION = EnvDescription(
    name=NAME,
    vector_names=[
        "rho",
        "gamma",
        "phi",
        "omega",
        "speed",
        "robot_x",
        "robot_y",
        "robot_theta",
        "ball_x",
        "ball_y",
        "goal",
        "goal_offset",
        "ball_speed",
        "ball_direction",
        "true_rho",
        "true_gamma",
        "true_phi",
        "true_omega",
    ],
    low=np.array(
        [
            0.0,
            -45.0,
            -45.0,
            -5.0,
            0.0,
            0.0,
            0.0,
            -180.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            -180.0,
            0.0,
            -180.0,
            -180.0,
            -5.0,
        ]
    ),
    high=np.array(
        [
            800.0,
            45.0,
            45.0,
            5.0,
            60.0,
            800.0,
            800.0,
            180.0,
            800.0,
            800.0,
            1.0,
            75.0,
            282.0,
            180.0,
            1132.0,
            180.0,
            180.0,
            5.0,
        ]
    ),
    action_values={
        "v_x": [0.0, 15.0, 30.0, 45.0, 60.0],
        "d_omega": [-2.0, 0.0, 2.0],
    },
    observations={
        "v_x": [0, 1, 2, 3],
        "d_omega": [0, 1, 2, 3],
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
